#include "planning/evaluation/compare_shard.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <stdexcept>

#include "planning/evaluation/build_info.h"
#include "planning/evaluation/compare_config_json.h"
#include "planning/evaluation/output_file.h"

namespace limbic {
namespace {

using nlohmann::json;

constexpr const char* kShardKind = "limbic compare shard";

json optionalNumber(const std::optional<double>& value) {
  if (!value || !std::isfinite(*value)) return nullptr;
  return *value;
}

std::optional<double> readOptional(const json& value) {
  if (value.is_null()) return std::nullopt;
  return value.get<double>();
}

PlannerStatus statusFromString(const std::string& text) {
  for (const PlannerStatus status :
       {PlannerStatus::kExactSolution, PlannerStatus::kApproximateSolution,
        PlannerStatus::kTimeout, PlannerStatus::kStopped, PlannerStatus::kInfeasible,
        PlannerStatus::kInvalidInput}) {
    if (toString(status) == text) return status;
  }
  throw std::invalid_argument("unknown status '" + text + "'");
}

// Doubles are written shortest-round-trip (nlohmann), so a merged path is bit-identical.
json runJson(const CompareRun& run) {
  const PlannerStats& stats = run.result.stats;
  json path = json::array();
  for (const Eigen::Vector3d& p : run.result.path) path.push_back({p.x(), p.y(), p.z()});
  return {{"case", run.case_index},
          {"run", run.run},
          {"seed", run.seed},
          {"status", toString(run.result.status)},
          {"path_m", std::move(path)},
          {"planning_time_s", stats.planning_time_s},
          {"collision_checks", stats.collision_checks},
          {"iterations", stats.iterations},
          {"raw_length_m", optionalNumber(stats.raw_length_m)},
          {"time_to_cost_threshold_s", optionalNumber(stats.time_to_cost_threshold_s)},
          {"counters", stats.counters}};
}

CompareRun runFromJson(const json& value) {
  CompareRun run;
  run.case_index = value.at("case").get<std::size_t>();
  run.run = value.at("run").get<int>();
  run.seed = value.at("seed").get<std::uint64_t>();
  run.result.status = statusFromString(value.at("status").get<std::string>());
  for (const json& p : value.at("path_m")) {
    run.result.path.emplace_back(p.at(0).get<double>(), p.at(1).get<double>(),
                                 p.at(2).get<double>());
  }
  PlannerStats& stats = run.result.stats;
  stats.planning_time_s = value.at("planning_time_s").get<double>();
  stats.collision_checks = value.at("collision_checks").get<std::uint64_t>();
  stats.iterations = value.at("iterations").get<std::uint64_t>();
  stats.raw_length_m = readOptional(value.at("raw_length_m"));
  stats.time_to_cost_threshold_s = readOptional(value.at("time_to_cost_threshold_s"));
  stats.counters = value.at("counters").get<std::map<std::string, double>>();
  return run;
}

/// One shard file as read, with what identifies its study.
struct ShardFile {
  std::string file;
  CompareShard shard;
  json study;  ///< config but jobs, and the build: equal across one study's shards
  CompareConfig config;
  std::vector<CompareRun> runs;
  std::time_t started = 0;
  double wall_time_s = 0.0;
};

json studyIdentity(const json& shard_json) {
  json study = shard_json.at("config");
  study.erase("jobs");  // a shard may use any number of threads
  return {{"config", study},
          {"limbic_version", shard_json.at("limbic_version")},
          {"git_commit", shard_json.at("git_commit")}};
}

ShardFile readShard(const std::string& file) {
  std::ifstream in(file);
  if (!in) {
    throw std::invalid_argument(file + ": cannot read (is it a `limbic compare --shard` --out "
                                "folder?)");
  }
  ShardFile shard;
  shard.file = file;
  try {
    const json value = json::parse(in);
    if (value.at("kind") != kShardKind) throw std::invalid_argument("not a compare shard");
    if (value.at("schema_version") != kOutputSchemaVersion) {
      throw std::invalid_argument("schema_version " + value.at("schema_version").dump() +
                                  ", this limbic reads " + std::to_string(kOutputSchemaVersion));
    }
    shard.shard.index = value.at("shard").at("index").get<int>();
    shard.shard.count = value.at("shard").at("count").get<int>();
    if (shard.shard.count < 1 || shard.shard.index < 1 || shard.shard.index > shard.shard.count) {
      throw std::invalid_argument("shard " + value.at("shard").dump() + " out of range");
    }
    shard.study = studyIdentity(value);
    shard.config = compareConfigFromJson(value.at("config"), file);
    shard.started = value.at("started_unix_s").get<std::time_t>();
    shard.wall_time_s = value.at("wall_time_s").get<double>();
    for (const json& run : value.at("runs")) shard.runs.push_back(runFromJson(run));
  } catch (const json::exception& e) {
    throw std::invalid_argument(file + ": malformed shard file (" + std::string(e.what()) + ")");
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.rfind(file, 0) == 0) throw;
    throw std::invalid_argument(file + ": malformed shard file (" + what + ")");
  }
  return shard;
}

/// The shards as given, in shard order; each of 1..N exactly once, all of one study.
std::vector<ShardFile> checkedShards(std::vector<ShardFile> shards) {
  const ShardFile& first = shards.front();
  std::vector<const ShardFile*> by_index(static_cast<std::size_t>(first.shard.count), nullptr);
  for (const ShardFile& shard : shards) {
    if (shard.shard.count != first.shard.count) {
      throw std::invalid_argument(shard.file + ": shard of " + std::to_string(shard.shard.count) +
                                  ", but " + first.file + " is a shard of " +
                                  std::to_string(first.shard.count));
    }
    if (shard.study != first.study) {
      throw std::invalid_argument(shard.file + ": from a different study than " + first.file +
                                  " (configuration or limbic build differ)");
    }
    const ShardFile*& slot = by_index[static_cast<std::size_t>(shard.shard.index - 1)];
    if (slot) {
      throw std::invalid_argument(shard.file + ": shard " + std::to_string(shard.shard.index) +
                                  "/" + std::to_string(shard.shard.count) +
                                  " is also given as " + slot->file);
    }
    slot = &shard;
  }
  for (std::size_t k = 0; k < by_index.size(); ++k) {
    if (!by_index[k]) {
      throw std::invalid_argument("shard " + std::to_string(k + 1) + "/" +
                                  std::to_string(by_index.size()) + " of " + first.file +
                                  "'s study is missing");
    }
  }
  std::sort(shards.begin(), shards.end(), [](const ShardFile& a, const ShardFile& b) {
    return a.shard.index < b.shard.index;
  });
  return shards;
}

}  // namespace

json compareConfigJson(const CompareConfig& config) {
  json planner_params = json::object();
  for (const auto& entry : config.planner_params) planner_params[entry.first] = entry.second;
  return {{"worlds", config.world_files},
          {"planners", config.planners},
          {"planner_params", planner_params},
          {"runs", config.runs},
          {"time_limit_s", config.time_limit_s},
          {"planner_time_limits_s", config.planner_time_limits_s},
          {"goal_tolerance_m", config.goal_tolerance_m},
          {"seed", config.seed},
          {"jobs", config.jobs},
          {"simplify", config.simplify},
          {"time_to_length_of", config.time_to_length_of.empty()
                                    ? json(nullptr)
                                    : json(config.time_to_length_of)}};
}

CompareConfig compareConfigFromJson(const json& value, const std::string& file) {
  try {
    CompareConfig config;
    config.world_files = value.at("worlds").get<std::vector<std::string>>();
    config.planners = value.at("planners").get<std::vector<std::string>>();
    config.planner_params =
        value.at("planner_params").get<std::map<std::string, PlannerParams>>();
    config.runs = value.at("runs").get<int>();
    config.time_limit_s = value.at("time_limit_s").get<double>();
    config.planner_time_limits_s =
        value.at("planner_time_limits_s").get<std::map<std::string, double>>();
    config.goal_tolerance_m = value.at("goal_tolerance_m").get<double>();
    config.seed = value.at("seed").get<std::uint64_t>();
    config.jobs = value.at("jobs").get<int>();
    config.simplify = value.at("simplify").get<bool>();
    const json& reference = value.at("time_to_length_of");
    config.time_to_length_of = reference.is_null() ? "" : reference.get<std::string>();
    return config;
  } catch (const json::exception& e) {
    throw std::invalid_argument(file + ": malformed config (" + std::string(e.what()) + ")");
  }
}

void writeCompareShard(const CompareResults& results, const std::string& file) {
  if (!results.config.shard) throw std::invalid_argument("writeCompareShard: not a shard");
  json runs = json::array();
  for (const CompareRun& run : results.runs) runs.push_back(runJson(run));
  const json value = {{"kind", kShardKind},
                      {"schema_version", kOutputSchemaVersion},
                      {"limbic_version", limbicVersion()},
                      {"git_commit", limbicGitCommit()},
                      {"shard",
                       {{"index", results.config.shard->index},
                        {"count", results.config.shard->count}}},
                      {"config", compareConfigJson(results.config)},
                      {"started_unix_s", results.started},
                      {"wall_time_s", results.wall_time_s},
                      {"runs", std::move(runs)}};
  writeFileWhole(file, value.dump() + '\n');
}

CompareResults mergeCompareShards(const std::vector<std::string>& files) {
  if (files.empty()) throw std::invalid_argument("merge: no shard folder given");
  std::vector<ShardFile> read;
  for (const std::string& file : files) read.push_back(readShard(file));
  const std::vector<ShardFile> shards = checkedShards(std::move(read));

  std::vector<CompareRun> runs;
  std::time_t started = shards.front().started;
  std::time_t ended = started;
  for (const ShardFile& shard : shards) {
    started = std::min(started, shard.started);
    ended = std::max(ended, shard.started + static_cast<std::time_t>(std::ceil(shard.wall_time_s)));
    for (const CompareRun& run : shard.runs) {
      const std::size_t position =
          run.case_index * static_cast<std::size_t>(shard.config.runs) +
          static_cast<std::size_t>(std::max(run.run, 0));
      if (!inShard(position, shard.shard)) {
        throw std::invalid_argument(shard.file + ": run " + std::to_string(run.run) +
                                    " of case " + std::to_string(run.case_index) +
                                    " does not belong to shard " +
                                    std::to_string(shard.shard.index));
      }
      runs.push_back(run);
    }
  }
  // The study as shard 1 saw it, loaded again here; the runs say which world files they need.
  const CompareStudy study(shards.front().config);
  return study.assemble(std::move(runs), started, static_cast<double>(ended - started),
                        shards.front().file);
}

}  // namespace limbic
