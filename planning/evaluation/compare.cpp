#include "planning/evaluation/compare.h"

#include <nlohmann/json.hpp>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <exception>
#include <fstream>
#include <limits>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "planning/evaluation/benchmark_log.h"
#include "planning/evaluation/build_info.h"
#include "planning/evaluation/compare_config_json.h"
#include "planning/evaluation/output_file.h"
#include "planning/evaluation/output_format.h"
#include "planning/ompl_planner.h"
#include "planning/planner_params.h"

namespace limbic {
namespace {

void checkConfig(const CompareConfig& config) {
  if (config.world_files.empty()) throw std::invalid_argument("compare: no world given");
  if (config.planners.empty()) throw std::invalid_argument("--planners: no planner given");
  if (config.runs < 1 || config.runs > kMaxCompareRuns) {
    throw std::invalid_argument("--runs must be in [1, " + std::to_string(kMaxCompareRuns) + "], got " +
                                std::to_string(config.runs));
  }
  if (config.jobs < 1 || config.jobs > kMaxCompareJobs) {
    throw std::invalid_argument("--jobs must be in [1, " + std::to_string(kMaxCompareJobs) + "], got " +
                                std::to_string(config.jobs));
  }
  const std::set<std::string> unique(config.planners.begin(), config.planners.end());
  if (unique.size() != config.planners.size()) {
    throw std::invalid_argument("--planners lists a planner twice");
  }
  for (const auto& entry : config.planner_params) {
    if (!unique.count(entry.first)) {
      throw std::invalid_argument("--param given for planner '" + entry.first +
                                  "', which is not in --planners");
    }
  }
  for (const auto& entry : config.planner_time_limits_s) {
    if (!unique.count(entry.first)) {
      throw std::invalid_argument("--time-limit-for given for planner '" + entry.first +
                                  "', which is not in --planners");
    }
  }
  if (!config.time_to_length_of.empty() && !unique.count(config.time_to_length_of)) {
    throw std::invalid_argument("--time-to-length-of: planner '" + config.time_to_length_of +
                                "' is not in --planners");
  }
  if (config.shard) {
    const CompareShard& shard = *config.shard;
    if (shard.count < 1 || shard.index < 1 || shard.index > shard.count) {
      throw std::invalid_argument("--shard: K/N needs 1 <= K <= N, got " +
                                  std::to_string(shard.index) + "/" + std::to_string(shard.count));
    }
    if (!config.time_to_length_of.empty()) {
      throw std::invalid_argument(
          "--shard cannot be combined with --time-to-length-of (every other run's threshold "
          "depends on all of the reference planner's runs)");
    }
  }
}

/// A whole positive number, the entire text; nullopt otherwise.
std::optional<int> parseCount(const std::string& text) {
  if (text.empty() || text.size() > 9) return std::nullopt;
  for (const char c : text) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return std::nullopt;
  }
  return std::stoi(text);
}

/// The parameters a planner runs with in this study; making it once checks name and values.
PlannerParams resolveParams(const CompareConfig& config, const std::string& planner) {
  const auto given = config.planner_params.find(planner);
  PlannerParams params = given == config.planner_params.end() ? PlannerParams{} : given->second;
  const PlannerParams declared = makePlanner(planner, params)->params();
  if (config.simplify && declared.count(kSimplifyParam)) {
    params[kSimplifyParam] = "1";
    makePlanner(planner, params);
  }
  return params;
}

double robotRadius(const World& world, const Query& query) {
  return query.robot_radius_m.value_or(world.defaultRobotRadius());
}

double timeLimit(const CompareConfig& config, const std::string& planner) {
  const auto it = config.planner_time_limits_s.find(planner);
  return it == config.planner_time_limits_s.end() ? config.time_limit_s : it->second;
}

/// Time limits and the goal tolerance are checked by the planners' own contract
/// (problemDefect), reported under the flag that set them.
void requireWellPosed(const CompareCase& c, const CompareConfig& config,
                      const std::string& world_file) {
  const std::optional<ProblemDefect> defect = problemDefect(c.problem);
  if (!defect) return;
  std::string source = world_file + ": query '" + c.query + "': " + toString(defect->field);
  if (defect->field == ProblemField::kTimeLimit) {
    source = config.planner_time_limits_s.count(c.planner) ? "--time-limit-for " + c.planner
                                                           : std::string("--time-limit");
  } else if (defect->field == ProblemField::kGoalTolerance) {
    source = "--goal-tolerance";
  }
  throw std::invalid_argument(source + ": " + defect->what);
}

std::string sanitize(std::string name) {
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-') c = '_';
  }
  return name;
}

CaseSummary summarizeCase(std::size_t case_index, const CompareCase& c,
                      const std::vector<CompareRun>& runs, std::size_t first, int count) {
  CaseSummary summary;
  summary.case_index = case_index;
  summary.runs = count;
  summary.reference_length_m = c.reference_length_m;
  std::vector<double> time_s, checks, length_m, raw_length_m, clearance_m, smoothness_rad;
  std::vector<double> time_to_reference_s;
  for (int r = 0; r < count; ++r) {
    const CompareRun& run = runs[first + static_cast<std::size_t>(r)];
    time_s.push_back(run.result.stats.planning_time_s);
    checks.push_back(static_cast<double>(run.result.stats.collision_checks));
    if (run.time_to_reference_s) time_to_reference_s.push_back(*run.time_to_reference_s);
    if (!run.result.success()) continue;
    ++summary.successes;
    length_m.push_back(run.metrics.length_m);
    if (run.result.stats.raw_length_m) raw_length_m.push_back(*run.result.stats.raw_length_m);
    clearance_m.push_back(run.metrics.min_clearance_m);
    smoothness_rad.push_back(run.metrics.smoothness_rad);
  }
  summary.success_rate = static_cast<double>(summary.successes) / count;
  summary.planning_time_s = quartiles(time_s);
  summary.collision_checks = quartiles(checks);
  summary.length_m = quartiles(length_m);
  summary.raw_length_m = quartiles(raw_length_m);
  summary.min_clearance_m = quartiles(clearance_m);
  summary.smoothness_rad = quartiles(smoothness_rad);
  summary.reached_reference = static_cast<int>(time_to_reference_s.size());
  summary.time_to_reference_s = quartiles(time_to_reference_s);
  return summary;
}

/// The median length of the reference planner's successful runs, per world and query, handed
/// to the other cases of that query (as cost_threshold to the planners in `thresholded`).
void setReferenceLengths(const CompareConfig& config, const std::set<std::string>& thresholded,
                         const std::vector<CompareRun>& runs, std::vector<CompareCase>& cases) {
  const auto runs_per_case = static_cast<std::size_t>(config.runs);
  for (std::size_t ref = 0; ref < cases.size(); ++ref) {
    if (cases[ref].planner != config.time_to_length_of) continue;
    std::vector<double> lengths;
    for (std::size_t r = 0; r < runs_per_case; ++r) {
      const CompareRun& run = runs[ref * runs_per_case + r];
      if (run.result.success()) lengths.push_back(run.metrics.length_m);
    }
    if (lengths.empty()) continue;  // nothing to measure the others against
    const double median_m = quartiles(lengths).median;
    for (CompareCase& c : cases) {
      if (c.world != cases[ref].world || c.query != cases[ref].query || &c == &cases[ref]) continue;
      c.reference_length_m = median_m;
      if (thresholded.count(c.planner)) c.params[kCostThresholdParam] = formatParam(median_m);
    }
  }
}

/// Empty cell / null for a number that does not exist.
std::string csvOptional(const std::optional<double>& value) {
  return value ? csvNumber(*value) : std::string();
}
nlohmann::json jsonNumber(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

/// The metrics of compare.csv/json, in column order.
const std::vector<std::pair<std::string, Quartiles CaseSummary::*>>& summaryMetrics() {
  static const std::vector<std::pair<std::string, Quartiles CaseSummary::*>> metrics = {
      {"planning_time_s", &CaseSummary::planning_time_s},
      {"path_length_m", &CaseSummary::length_m},
      {"raw_path_length_m", &CaseSummary::raw_length_m},
      {"min_clearance_m", &CaseSummary::min_clearance_m},
      {"smoothness_rad", &CaseSummary::smoothness_rad},
      {"collision_checks", &CaseSummary::collision_checks},
  };
  return metrics;
}

BenchmarkLogRun toLogRun(const CompareRun& run) {
  const PlanResult& result = run.result;
  BenchmarkLogRun values = {
      {"time REAL", csvNumber(result.stats.planning_time_s)},
      {"solved BOOLEAN", result.success() ? "1" : "0"},
      {"status ENUM", std::to_string(omplStatusCode(result.status))},
      {"approximate solution BOOLEAN",
       result.status == PlannerStatus::kApproximateSolution ? "1" : "0"},
      {"collision checks INTEGER", std::to_string(result.stats.collision_checks)},
      {"iterations INTEGER", std::to_string(result.stats.iterations)},
      {"seed INTEGER", std::to_string(run.seed)},
  };
  // "solution length" is the returned path's, as for every limbic planner; OMPL's own
  // Benchmark would call it "simplified solution length" after simplification.
  if (result.stats.raw_length_m) {
    values["raw solution length REAL"] = csvNumber(*result.stats.raw_length_m);
  }
  if (run.time_to_reference_s) {
    values["time to reference length REAL"] = csvNumber(*run.time_to_reference_s);
  }
  if (!result.path.empty()) {
    values["solution length REAL"] = csvNumber(run.metrics.length_m);
    values["solution clearance REAL"] = csvNumber(run.metrics.min_clearance_m);
    values["solution turning angle REAL"] = csvNumber(run.metrics.smoothness_rad);
    values["solution waypoints INTEGER"] = std::to_string(run.metrics.waypoints);
  }
  return values;
}

std::string setupInfo(const CompareCase& c) {
  const CollisionChecker& checker = *c.problem.checker;
  const Bounds& bounds = checker.world().bounds();
  std::ostringstream out;
  out << "world " << c.world << " (" << checker.world().sourcePath() << ")\n"
      << "query " << c.query << ": start " << c.problem.start.transpose() << ", goal "
      << c.problem.goal.transpose() << ", goal tolerance " << c.problem.goal_tolerance_m
      << " m\n"
      << "robot sphere radius " << checker.body().radius_m << " m\n"
      << "bounds " << bounds.min.transpose() << " .. " << bounds.max.transpose() << '\n';
  return out.str();
}

}  // namespace

CompareShard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  const std::optional<int> index =
      slash == std::string::npos ? std::nullopt : parseCount(text.substr(0, slash));
  const std::optional<int> count =
      slash == std::string::npos ? std::nullopt : parseCount(text.substr(slash + 1));
  if (!index || !count) {
    throw std::invalid_argument("--shard expects K/N (shard K of N, 1 <= K <= N), got '" + text +
                                "'");
  }
  if (*count < 1 || *index < 1 || *index > *count) {
    throw std::invalid_argument("--shard: K/N needs 1 <= K <= N, got '" + text + "'");
  }
  return {*index, *count};
}

Quartiles quartiles(std::vector<double> samples) {
  Quartiles q;
  q.samples = samples.size();
  if (samples.empty()) {
    q.q1 = q.median = q.q3 = std::numeric_limits<double>::quiet_NaN();
    return q;
  }
  std::sort(samples.begin(), samples.end());
  const auto at = [&samples](double fraction) {
    const double index = fraction * static_cast<double>(samples.size() - 1);
    const auto low = static_cast<std::size_t>(std::floor(index));
    const std::size_t high = std::min(low + 1, samples.size() - 1);
    const double a = samples[low], b = samples[high];
    // Equal neighbours (both infinite clearances, say) need no interpolation.
    return a == b ? a : a + (index - static_cast<double>(low)) * (b - a);
  };
  q.q1 = at(0.25);
  q.median = at(0.5);
  q.q3 = at(0.75);
  return q;
}

CompareStudy::CompareStudy(CompareConfig config) : config_(std::move(config)) {
  checkConfig(config_);
  std::vector<PlannerParams> params;
  for (const std::string& planner : config_.planners) {
    params.push_back(resolveParams(config_, planner));
    if (config_.time_to_length_of.empty() || planner == config_.time_to_length_of) continue;
    if (!makePlanner(planner, params.back())->params().count(kCostThresholdParam)) continue;
    if (params.back().count(kCostThresholdParam)) {
      throw std::invalid_argument("--param " + planner + "." + kCostThresholdParam +
                                  ": --time-to-length-of sets it from " +
                                  config_.time_to_length_of + "'s lengths");
    }
    thresholded_.insert(planner);
  }
  std::map<std::string, std::string> file_of_name;
  for (const std::string& file : config_.world_files) {
    std::shared_ptr<const World> world = World::load(file);
    world_digests_.push_back(worldDigest(*world));
    const auto named = file_of_name.emplace(world->name(), file);
    if (!named.second) {
      // Results, logs and plots are filed by world name: one would overwrite the other.
      throw std::invalid_argument("worlds " + named.first->second + " and " + file +
                                  " are both named '" + world->name() +
                                  "' (give one a name: field)");
    }
    if (world->queries().empty()) {
      throw std::invalid_argument("world " + file + " has no queries");
    }
    // One checker per robot size, shared by every planner and every thread.
    std::map<double, std::shared_ptr<const CollisionChecker>> checkers;
    for (const Query& query : world->queries()) {
      const double radius_m = robotRadius(*world, query);
      auto& checker = checkers[radius_m];
      if (!checker) {
        checker = std::make_shared<CollisionChecker>(world, RobotBody::sphere(radius_m));
      }
      for (std::size_t p = 0; p < config_.planners.size(); ++p) {
        CompareCase c;
        c.world = world->name();
        c.query = query.name;
        c.planner = config_.planners[p];
        c.params = params[p];
        c.problem.checker = checker;
        c.problem.start = query.start;
        c.problem.goal = query.goal;
        c.problem.goal_tolerance_m = config_.goal_tolerance_m;
        c.problem.time_limit_s = timeLimit(config_, c.planner);
        requireWellPosed(c, config_, file);
        cases_.push_back(std::move(c));
      }
    }
    worlds_.push_back(std::move(world));
  }
}

CompareResults CompareStudy::run(const CompareProgress& progress) const {
  CompareResults results;
  results.config = config_;
  results.worlds = worlds_;
  results.world_digests = world_digests_;
  results.cases = cases_;
  results.started = std::time(nullptr);
  const auto started = std::chrono::steady_clock::now();

  const auto runs_per_case = static_cast<std::size_t>(config_.runs);
  results.runs.resize(totalRuns());
  // The reference planner's runs go first: the others' reference lengths come from them.
  std::vector<std::size_t> reference_tasks, other_tasks;
  for (std::size_t task = 0; task < totalRuns(); ++task) {
    if (config_.shard && !inShard(task, *config_.shard)) continue;
    const bool reference = results.cases[task / runs_per_case].planner == config_.time_to_length_of;
    (reference ? reference_tasks : other_tasks).push_back(task);
  }
  const std::size_t total = reference_tasks.size() + other_tasks.size();
  std::size_t finished = 0;
  std::mutex mutex;  // guards finished, failure and the progress callback

  // Runs the given tasks (task t = run t % runs of case t / runs) on config_.jobs threads.
  const auto runTasks = [&](const std::vector<std::size_t>& tasks) {
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    const auto worker = [&] {
      for (std::size_t i = next++; i < tasks.size(); i = next++) {
        const std::size_t task = tasks[i];
        try {
          CompareRun& run = results.runs[task];
          run.case_index = task / runs_per_case;
          run.run = static_cast<int>(task % runs_per_case);
          run.seed = runSeed(run.run);
          const CompareCase& c = results.cases[run.case_index];
          PlanningProblem problem = c.problem;
          problem.seed = run.seed;
          run.result = makePlanner(c.planner, c.params)->solve(problem);
          run.metrics = measurePath(*problem.checker, run.result.path);
          if (c.reference_length_m && run.result.success() &&
              run.metrics.length_m <= *c.reference_length_m) {
            run.time_to_reference_s = run.result.stats.planning_time_s;
          }
        } catch (...) {
          const std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          next = tasks.size();  // stop every worker
          return;
        }
        const std::lock_guard<std::mutex> lock(mutex);
        ++finished;
        if (progress) progress(finished, total);
      }
    };
    const auto thread_count =
        std::min<std::size_t>(static_cast<std::size_t>(config_.jobs), tasks.size());
    std::vector<std::thread> threads;
    for (std::size_t i = 1; i < thread_count; ++i) threads.emplace_back(worker);
    worker();
    for (std::thread& thread : threads) thread.join();
    if (failure) std::rethrow_exception(failure);
  };

  runTasks(reference_tasks);
  if (!config_.time_to_length_of.empty()) {
    setReferenceLengths(config_, thresholded_, results.runs, results.cases);
  }
  runTasks(other_tasks);

  if (config_.shard) {
    std::vector<CompareRun> mine;
    for (std::size_t task = 0; task < results.runs.size(); ++task) {
      if (inShard(task, *config_.shard)) mine.push_back(std::move(results.runs[task]));
    }
    results.runs = std::move(mine);
  } else {
    summarize(results);
  }
  results.wall_time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  return results;
}

void CompareStudy::summarize(CompareResults& results) const {
  const auto runs_per_case = static_cast<std::size_t>(config_.runs);
  for (std::size_t c = 0; c < results.cases.size(); ++c) {
    results.summaries.push_back(summarizeCase(c, results.cases[c], results.runs,
                                                  c * runs_per_case, config_.runs));
  }
}

CompareResults CompareStudy::assemble(std::vector<CompareRun> runs, std::time_t started,
                                      double wall_time_s, const std::string& source) const {
  if (!config_.time_to_length_of.empty()) {
    throw std::invalid_argument(source + ": a study with time_to_length_of cannot be assembled");
  }
  const auto runs_per_case = static_cast<std::size_t>(config_.runs);
  CompareResults results;
  results.config = config_;
  results.config.shard.reset();
  results.worlds = worlds_;
  results.world_digests = world_digests_;
  results.cases = cases_;
  results.started = started;
  results.wall_time_s = wall_time_s;
  results.runs.resize(totalRuns());
  std::vector<bool> seen(totalRuns(), false);
  for (CompareRun& run : runs) {
    const std::string what = source + ": run " + std::to_string(run.run) + " of case " +
                             std::to_string(run.case_index);
    if (run.case_index >= cases_.size() || run.run < 0 ||
        run.run >= config_.runs) {
      throw std::invalid_argument(what + " is not in this study");
    }
    const std::size_t task = run.case_index * runs_per_case + static_cast<std::size_t>(run.run);
    if (seen[task]) throw std::invalid_argument(what + " is given twice");
    if (run.seed != runSeed(run.run)) {
      throw std::invalid_argument(what + " has seed " + std::to_string(run.seed) + ", not " +
                                  std::to_string(runSeed(run.run)));
    }
    seen[task] = true;
    run.metrics = measurePath(*cases_[run.case_index].problem.checker, run.result.path);
    results.runs[task] = std::move(run);
  }
  const auto missing = std::find(seen.begin(), seen.end(), false);
  if (missing != seen.end()) {
    const auto task = static_cast<std::size_t>(missing - seen.begin());
    throw std::invalid_argument(source + ": run " + std::to_string(task % runs_per_case) +
                                " of case " + std::to_string(task / runs_per_case) + " (" +
                                cases_[task / runs_per_case].planner + ") is missing");
  }
  summarize(results);
  return results;
}

std::string hostName() {
  char name[256] = {};
  if (gethostname(name, sizeof(name) - 1) != 0) return "UNKNOWN";
  return name;
}

std::string cpuDescription() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      std::string model = colon == std::string::npos ? line : line.substr(colon + 2);
      return model + ", " + std::to_string(std::thread::hardware_concurrency()) +
             " hardware threads";
    }
  }
  return std::to_string(std::thread::hardware_concurrency()) + " hardware threads";
}

void writeCompareCsv(const CompareResults& results, const std::string& file) {
  std::ostringstream out = outputText();
  out << "world,query,planner,runs,successes,success_rate";
  for (const auto& metric : summaryMetrics()) {
    out << ',' << metric.first << "_q1," << metric.first << "_median," << metric.first << "_q3";
  }
  out << ",reference_length_m,reached_reference_length,time_to_reference_length_s_q1,"
         "time_to_reference_length_s_median,time_to_reference_length_s_q3\n";
  for (const CaseSummary& summary : results.summaries) {
    const CompareCase& c = results.cases[summary.case_index];
    out << c.world << ',' << c.query << ',' << c.planner << ',' << summary.runs << ','
        << summary.successes << ',' << summary.success_rate;
    for (const auto& metric : summaryMetrics()) {
      const Quartiles& q = summary.*(metric.second);
      out << ',' << csvNumber(q.q1) << ',' << csvNumber(q.median) << ',' << csvNumber(q.q3);
    }
    const Quartiles& to = summary.time_to_reference_s;
    out << ',' << csvOptional(summary.reference_length_m) << ','
        << (summary.reference_length_m ? std::to_string(summary.reached_reference) : "") << ','
        << csvNumber(to.q1) << ',' << csvNumber(to.median) << ',' << csvNumber(to.q3) << '\n';
  }
  writeFileWhole(file, out.str());
}

void writeCompareJson(const CompareResults& results, const std::string& file) {
  nlohmann::json json = {
      {"schema_version", kOutputSchemaVersion},
      {"limbic_version", limbicVersion()},
      {"git_commit", limbicGitCommit()},
      {"config", compareConfigJson(results.config)},
      {"machine", {{"host", hostName()}, {"cpu", cpuDescription()}}},
      {"wall_time_s", results.wall_time_s},
      {"cases", nlohmann::json::array()},
  };
  for (const CaseSummary& summary : results.summaries) {
    const CompareCase& c = results.cases[summary.case_index];
    // Non-finite numbers (no successful run, clearance in an empty world) become null.
    nlohmann::json entry = {{"world", c.world},
                            {"query", c.query},
                            {"planner", c.planner},
                            {"params", c.params},
                            {"runs", summary.runs},
                            {"successes", summary.successes},
                            {"success_rate", summary.success_rate}};
    for (const auto& metric : summaryMetrics()) {
      const Quartiles& q = summary.*(metric.second);
      entry[metric.first] = {
          {"q1", q.q1}, {"median", q.median}, {"q3", q.q3}, {"samples", q.samples}};
    }
    // Over the runs that reached the reference length, like path metrics over successes.
    const Quartiles& to = summary.time_to_reference_s;
    entry["reference_length_m"] = jsonNumber(summary.reference_length_m);
    entry["reached_reference_length"] =
        summary.reference_length_m ? nlohmann::json(summary.reached_reference) : nullptr;
    entry["time_to_reference_length_s"] = {
        {"q1", to.q1}, {"median", to.median}, {"q3", to.q3}, {"samples", to.samples}};
    json["cases"].push_back(std::move(entry));
  }
  writeFileWhole(file, json.dump(2) + '\n');
}

void writeRunsCsv(const CompareResults& results, const std::string& file) {
  std::ostringstream out = outputText();
  out << "world,query,planner,run,seed,status,success,planning_time_s,collision_checks,"
         "iterations,waypoints,path_length_m,min_clearance_m,smoothness_rad,raw_path_length_m,"
         "reference_length_m,time_to_reference_length_s\n";
  for (const CompareRun& run : results.runs) {
    const CompareCase& c = results.cases[run.case_index];
    out << c.world << ',' << c.query << ',' << c.planner << ',' << run.run << ',' << run.seed
        << ',' << toString(run.result.status) << ',' << run.result.success() << ','
        << csvNumber(run.result.stats.planning_time_s) << ','
        << run.result.stats.collision_checks << ',' << run.result.stats.iterations << ','
        << run.metrics.waypoints << ',' << csvNumber(run.metrics.length_m) << ','
        << csvNumber(run.metrics.min_clearance_m) << ',' << csvNumber(run.metrics.smoothness_rad)
        << ',' << csvOptional(run.result.stats.raw_length_m) << ','
        << csvOptional(c.reference_length_m) << ',' << csvOptional(run.time_to_reference_s) << '\n';
  }
  writeFileWhole(file, out.str());
}

std::vector<std::string> writeCompareLogs(const CompareResults& results, const std::string& dir) {
  // Cases are world-major then query, so each experiment is a contiguous block of cases.
  std::vector<std::string> files;
  const auto runs_per_case = static_cast<std::size_t>(results.config.runs);
  const std::string host = hostName();
  const std::string cpu = cpuDescription();
  for (std::size_t first = 0; first < results.cases.size();) {
    const CompareCase& head = results.cases[first];
    BenchmarkLogExperiment experiment;
    experiment.name = head.world + "." + head.query;
    experiment.host = host;
    experiment.cpu_info = cpu;
    experiment.setup_info = setupInfo(head);
    experiment.start_time = results.started;
    experiment.seed = results.config.seed;
    experiment.time_limit_s = results.config.time_limit_s;
    for (const auto& entry : results.config.planner_time_limits_s) {
      experiment.time_limit_s = std::max(experiment.time_limit_s, entry.second);
    }
    experiment.memory_limit_mb = 0.0;  // limbic sets no memory limit
    experiment.runs_per_planner = results.config.runs;
    std::size_t last = first;
    for (; last < results.cases.size() && results.cases[last].world == head.world &&
           results.cases[last].query == head.query;
         ++last) {
      const CompareCase& c = results.cases[last];
      BenchmarkLogPlanner planner{c.planner, makePlanner(c.planner, c.params)->params(), {}};
      planner.common["time_limit_s"] = csvNumber(c.problem.time_limit_s);
      for (std::size_t r = 0; r < runs_per_case; ++r) {
        const CompareRun& run = results.runs[last * runs_per_case + r];
        planner.runs.push_back(toLogRun(run));
        experiment.total_duration_s += run.result.stats.planning_time_s;
      }
      experiment.planners.push_back(std::move(planner));
    }
    const std::string file = dir + "/" + sanitize(head.world) + "_" + sanitize(head.query) + ".log";
    std::ostringstream out = outputText();
    writeBenchmarkLog(out, experiment);
    writeFileWhole(file, out.str());
    files.push_back(file);
    first = last;
  }
  return files;
}

void writeComparePaths(const CompareResults& results, const std::string& file) {
  std::ostringstream out = outputText();
  out << "world,query,planner,run,x_m,y_m,z_m\n";
  const auto runs_per_case = static_cast<std::size_t>(results.config.runs);
  for (std::size_t c = 0; c < results.cases.size(); ++c) {
    const auto begin = results.runs.begin() + static_cast<std::ptrdiff_t>(c * runs_per_case);
    const auto end = begin + static_cast<std::ptrdiff_t>(runs_per_case);
    const auto found =
        std::find_if(begin, end, [](const CompareRun& run) { return run.result.success(); });
    if (found == end) continue;
    const CompareCase& cc = results.cases[c];
    for (const Eigen::Vector3d& p : found->result.path) {
      out << cc.world << ',' << cc.query << ',' << cc.planner << ',' << found->run << ','
          << p.x() << ',' << p.y() << ',' << p.z() << '\n';
    }
  }
  writeFileWhole(file, out.str());
}

}  // namespace limbic
