#include "planning/evaluation/regress.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include "planning/evaluation/compare.h"
#include "planning/evaluation/output_file.h"
#include "planning/planner.h"

namespace limbic {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

constexpr double kDefaultMinSuccessRate = 1.0;
constexpr double kDefaultLengthTolerance = 0.25;
constexpr std::int64_t kMaxRuns = 10'000;
/// The fine check samples four times as densely as CollisionChecker::segmentFree must.
constexpr double kFineSamplesPerRadius = 8.0;

/// nlohmann's parser keeps the last of two equal keys; a golden file means one of them.
class DuplicateKeyGuard {
 public:
  explicit DuplicateKeyGuard(std::string where) : where_(std::move(where)) {}
  bool operator()(int /*depth*/, json::parse_event_t event, json& parsed) {
    if (event == json::parse_event_t::object_start) keys_.emplace_back();
    if (event == json::parse_event_t::object_end) keys_.pop_back();
    if (event == json::parse_event_t::key && !keys_.back().insert(parsed.get<std::string>()).second) {
      throw std::invalid_argument(where_ + ": key '" + parsed.get<std::string>() +
                                  "' given twice");
    }
    return true;
  }

 private:
  std::string where_;
  std::vector<std::set<std::string>> keys_;
};

json readJson(const fs::path& file) {
  if (fs::is_directory(file)) throw std::invalid_argument(file.string() + ": is a directory");
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot read " + file.string());
  try {
    return json::parse(in, DuplicateKeyGuard(file.string()));
  } catch (const json::exception& e) {
    throw std::invalid_argument(file.string() + ": not valid JSON (" + e.what() + ")");
  }
}

template <typename T>
T field(const json& object, const std::string& key, const std::string& where) {
  if (!object.is_object() || !object.contains(key)) {
    throw std::invalid_argument(where + ": missing field '" + key + "'");
  }
  try {
    return object.at(key).get<T>();
  } catch (const json::exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' has the wrong type");
  }
}

template <typename T>
T optionalField(const json& object, const std::string& key, T fallback, const std::string& where) {
  return object.contains(key) ? field<T>(object, key, where) : fallback;
}

std::vector<fs::path> goldenFiles(const std::string& dir) {
  if (!fs::is_directory(dir)) throw std::invalid_argument("--golden: no folder " + dir);
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  }
  if (files.empty()) throw std::invalid_argument("--golden: no *.json file in " + dir);
  std::sort(files.begin(), files.end());
  return files;
}

/// A misspelt key ("min_sucess_rate") would silently loosen the expectation it meant to set.
void requireKnownKeys(const json& object, std::initializer_list<const char*> known,
                      const std::string& where) {
  if (!object.is_object()) throw std::invalid_argument(where + ": expected an object");
  for (const auto& [key, value] : object.items()) {
    const bool listed = std::any_of(known.begin(), known.end(),
                                    [&key = key](const char* k) { return key == k; });
    if (!listed) throw std::invalid_argument(where + ": unknown key '" + key + "'");
  }
}

CompareConfig studyConfig(const json& golden, const fs::path& file) {
  const std::string where = file.string();
  requireKnownKeys(golden, {"world", "runs", "seed", "time_limit_s", "planners", "cases"}, where);
  if (!field<json>(golden, "runs", where).is_number_integer()) {
    throw std::invalid_argument(where + ": field 'runs' must be an integer");
  }
  if (const auto runs = field<std::int64_t>(golden, "runs", where); runs > kMaxRuns) {
    throw std::invalid_argument(where + ": field 'runs' must be at most " +
                                std::to_string(kMaxRuns));
  }
  CompareConfig config;
  config.world_files = {(file.parent_path() / field<std::string>(golden, "world", where))
                            .lexically_normal()
                            .string()};
  config.runs = field<int>(golden, "runs", where);
  if (config.runs < 1) {
    throw std::invalid_argument(where + ": field 'runs' must be at least 1, got " +
                                std::to_string(config.runs));
  }
  if (!field<json>(golden, "seed", where).is_number_unsigned()) {
    throw std::invalid_argument(where + ": field 'seed' must be an integer >= 0");
  }
  config.seed = field<std::uint64_t>(golden, "seed", where);
  config.time_limit_s = field<double>(golden, "time_limit_s", where);
  if (!(config.time_limit_s > 0.0) || config.time_limit_s > kMaxTimeLimit_s) {
    std::ostringstream why;
    why << where << ": field 'time_limit_s' must be > 0 and at most " << kMaxTimeLimit_s << " s";
    throw std::invalid_argument(why.str());
  }
  const json planners = field<json>(golden, "planners", where);
  if (!planners.is_object() || planners.empty()) {
    throw std::invalid_argument(where + ": field 'planners' must map planner names to params");
  }
  for (const auto& [name, params] : planners.items()) {
    config.planners.push_back(name);
    config.planner_params[name] = field<PlannerParams>(planners, name, where + ": planners");
  }
  return config;
}

/// First sample of the path that a second checker, sampling at radius / 8, finds in collision.
std::string fineCheckFailure(const CollisionChecker& fine, const Path& path) {
  const double step_m = fine.body().boundingRadius() / kFineSamplesPerRadius;
  const auto collides = [&fine](const Eigen::Vector3d& p, std::size_t segment) {
    if (fine.pointFree(p)) return std::string();
    std::ostringstream out;
    out << "path segment " << segment << " collides at (" << p.transpose()
        << ") under the fine check";
    return out.str();
  };
  if (path.size() == 1) return collides(path.front(), 0);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const Eigen::Vector3d& a = path[i];
    const Eigen::Vector3d& b = path[i + 1];
    const int steps = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step_m)));
    for (int k = 0; k <= steps; ++k) {
      const std::string failure = collides(a + (b - a) * (static_cast<double>(k) / steps), i);
      if (!failure.empty()) return failure;
    }
  }
  return {};
}

const json* findCase(const json& cases, const std::string& query, const std::string& planner) {
  for (const json& c : cases) {
    if (c.value("query", "") == query && c.value("planner", "") == planner) return &c;
  }
  return nullptr;
}

std::string judge(const RegressCaseResult& r, double min_success_rate,
                  const std::vector<const CompareRun*>& runs, const CollisionChecker& fine) {
  std::ostringstream why;
  if (r.success_rate < min_success_rate) {
    why << "success rate " << r.success_rate << " below required " << min_success_rate;
    return why.str();
  }
  if (r.median_length_m > r.expected_length_m * (1.0 + r.length_tolerance)) {
    why << "median length " << r.median_length_m << " m exceeds " << r.expected_length_m
        << " m by more than " << 100.0 * r.length_tolerance << " %";
    return why.str();
  }
  for (const CompareRun* run : runs) {
    if (!run->result.success()) continue;
    const std::string failure = fineCheckFailure(fine, run->result.path);
    if (!failure.empty()) return "run " + std::to_string(run->run) + ": " + failure;
  }
  return {};
}

void requireFraction(const json& c, const char* key, double lo, double hi,
                     const std::string& where) {
  if (!c.contains(key)) return;
  const double value = field<double>(c, key, where);
  if (!(value >= lo && value <= hi)) {
    std::ostringstream why;
    why << where << ": field '" << key << "' must lie in [" << lo << ", " << hi << "], got "
        << value;
    throw std::invalid_argument(why.str());
  }
}

/// Every stored case is read before any planning, so a typo costs no run.
void requireValidCases(const json& cases, const std::string& file) {
  if (!cases.is_array()) throw std::invalid_argument(file + ": field 'cases' must be a list");
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::string where = file + ": cases[" + std::to_string(i) + "]";
    const json& c = cases[i];
    requireKnownKeys(c, {"query", "planner", "min_success_rate", "median_length_m", "length_tolerance"},
                     where);
    field<std::string>(c, "query", where);
    field<std::string>(c, "planner", where);
    requireFraction(c, "min_success_rate", 0.0, 1.0, where);
    requireFraction(c, "length_tolerance", 0.0, 10.0, where);
    const double length_m = field<double>(c, "median_length_m", where);
    if (!(length_m > 0.0) || !std::isfinite(length_m)) {
      throw std::invalid_argument(where + ": field 'median_length_m' must be a length > 0");
    }
  }
}

/// Every stored case names one query and planner of the study, once: a case that matches
/// nothing would be dropped without a word.
void requireCasesInStudy(const json& cases, const CompareStudy& study, const std::string& file) {
  std::set<std::pair<std::string, std::string>> seen;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const std::pair<std::string, std::string> key{cases[i].at("query").get<std::string>(),
                                                  cases[i].at("planner").get<std::string>()};
    const bool in_study = std::any_of(
        study.cases().begin(), study.cases().end(),
        [&key](const CompareCase& c) { return c.query == key.first && c.planner == key.second; });
    const std::string where = file + ": cases[" + std::to_string(i) + "]";
    if (!in_study) {
      throw std::invalid_argument(where + ": no query '" + key.first + "' with planner '" +
                                  key.second + "' in this study");
    }
    if (!seen.insert(key).second) throw std::invalid_argument(where + ": case given twice");
  }
}

/// The study of one golden file; its input errors are reported under the file's name.
CompareResults runStudy(const CompareConfig& config, const json& cases, const fs::path& file) {
  std::optional<CompareStudy> study;
  try {
    study.emplace(config);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(file.string() + ": " + e.what());
  }
  requireCasesInStudy(cases, *study, file.string());
  return study->run();
}

/// Runs one golden file; with `update`, rewrites its cases from the measurement.
std::vector<RegressCaseResult> regressFile(const fs::path& file, int jobs, bool update) {
  json golden = readJson(file);
  CompareConfig config = studyConfig(golden, file);
  config.jobs = jobs;
  const json cases = optionalField<json>(golden, "cases", json::array(), file.string());
  requireValidCases(cases, file.string());
  const CompareResults results = runStudy(config, cases, file);
  json updated_cases = json::array();
  std::map<double, std::shared_ptr<const CollisionChecker>> fine_checkers;

  std::vector<RegressCaseResult> outcomes;
  for (const CaseSummary& summary : results.summaries) {
    const CompareCase& c = results.cases[summary.case_index];
    RegressCaseResult r;
    r.golden_file = file.filename().string();
    r.world = c.world;
    r.query = c.query;
    r.planner = c.planner;
    r.success_rate = summary.success_rate;
    r.median_length_m = summary.length_m.median;
    const json* expected = findCase(cases, c.query, c.planner);
    const std::string where = file.string() + ": case " + c.query + "/" + c.planner;
    const double min_success_rate =
        expected ? optionalField(*expected, "min_success_rate", kDefaultMinSuccessRate, where)
                 : kDefaultMinSuccessRate;
    r.length_tolerance =
        expected ? optionalField(*expected, "length_tolerance", kDefaultLengthTolerance, where)
                 : kDefaultLengthTolerance;
    std::vector<const CompareRun*> runs;
    for (const CompareRun& run : results.runs) {
      if (run.case_index == summary.case_index) runs.push_back(&run);
    }
    if (!expected) {
      r.failure = "no expectation stored (run limbic regress --update)";
    } else {
      r.expected_length_m = field<double>(*expected, "median_length_m", where);
      const double radius_m = c.problem.checker->body().radius_m;
      auto& fine = fine_checkers[radius_m];
      if (!fine) {
        fine = std::make_shared<CollisionChecker>(results.worlds.front(),
                                                  RobotBody::sphere(radius_m));
      }
      r.failure = judge(r, min_success_rate, runs, *fine);
    }
    r.passed = r.failure.empty();
    outcomes.push_back(r);
    updated_cases.push_back({{"query", c.query},
                             {"planner", c.planner},
                             {"min_success_rate", std::min(min_success_rate, r.success_rate)},
                             {"median_length_m", std::round(r.median_length_m * 1e4) / 1e4},
                             {"length_tolerance", r.length_tolerance}});
  }
  if (update) {
    golden["cases"] = updated_cases;
    writeFileWhole(file.string(), golden.dump(2) + '\n');
  }
  return outcomes;
}

}  // namespace

bool RegressReport::passed() const {
  return std::all_of(cases.begin(), cases.end(),
                     [](const RegressCaseResult& c) { return c.passed; });
}

std::vector<std::string> RegressReport::failures() const {
  std::vector<std::string> lines;
  for (const RegressCaseResult& c : cases) {
    if (!c.passed) {
      lines.push_back(c.golden_file + ": " + c.world + "/" + c.query + "/" + c.planner + ": " +
                      c.failure);
    }
  }
  return lines;
}

RegressReport runRegression(const RegressOptions& options) {
  RegressReport report;
  for (const fs::path& file : goldenFiles(options.golden_dir)) {
    for (RegressCaseResult& r : regressFile(file, options.jobs, options.update)) {
      report.cases.push_back(std::move(r));
    }
  }
  return report;
}

}  // namespace limbic
