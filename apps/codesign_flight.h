#pragma once
/// \file
/// `limbic fly WORLD`: the online co-design loop (seed chapter 6) in a world, once per
/// controller, with the flown trajectories, the planned waypoints, summary.json and a plot.
/// Also the input checks and output conventions that `fly` (both modes) and `tune` share.

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/simulator.h"

namespace limbic::app {

struct CoDesignFlyRequest {
  std::string world_file;
  std::string query;    ///< empty: the world's first query
  std::string planner;  ///< only "bel" plans online
  std::string out_dir;
  bool plots = true;
  SimulationConfig simulation;
};

/// Flies every controller in `controllers`; exit code 0 when all reached the goal without
/// collision, kExitTaskFailed otherwise.
int runCoDesignFlights(const CoDesignFlyRequest& request,
                       const std::vector<std::unique_ptr<Controller>>& controllers,
                       const QuadrotorParams& nominal);

// Output conventions: a number that does not exist (NaN: never settled, no energy with
// first-order rotors) or is not finite is written as JSON null, an empty CSV cell and "n/a" in
// text and markdown, so no file a command writes contains "nan" or "inf".
nlohmann::json jsonNumber(double value);
std::string csvNumber(double value);
std::string textNumber(double value, int precision);

/// `names` (the items of a comma-separated flag); throws std::invalid_argument "<flag>: ..." for
/// none, an empty item or an item listed twice.
std::vector<std::string> distinctNames(const std::vector<std::string>& names, const std::string& flag);
/// Splits a comma-separated flag value and checks it as distinctNames does.
std::vector<std::string> distinctNames(const std::string& list, const std::string& flag);

/// CLI11 check for a file or folder flag: an empty value would silently mean "not given".
CLI::Validator nonEmpty();

/// Creates the --out folder `dir` and checks that it is writable; throws std::invalid_argument
/// "--out: ..." otherwise.
void prepareOutDir(const std::string& dir);

/// The one stderr line of a diverged flight: "limbic: <command>: <flight> diverged at t = ...".
void reportDivergence(const std::string& command, const std::string& flight, double diverged_at_s,
                      double covered_s);

}  // namespace limbic::app
