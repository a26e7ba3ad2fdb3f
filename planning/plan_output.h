#pragma once
/// \file
/// Files every planning command writes, the same for every planner: the path as CSV, the
/// world's obstacle boxes for plots, and the per-plan summary.json.

#include <string>
#include <vector>

#include "geometry/world.h"
#include "planning/path_metrics.h"
#include "planning/planner.h"

namespace limbic {

/// Creates `dir` if needed and proves it writable; throws std::invalid_argument naming it.
void prepareOutputDir(const std::string& dir);

/// x,y,z per waypoint, with a header line.
void writePathCsv(const std::string& file, const Path& path);

/// world,kind,name,min_x,min_y,min_z,max_x,max_y,max_z: one `bounds` row per world, then one
/// row per static obstacle and per moving obstacle (its box at t = 0). Plots draw these boxes.
void writeObstacleBoxesCsv(const std::string& file, const std::vector<const World*>& worlds);

/// What summary.json holds; the same keys for every planner.
struct PlanSummary {
  std::string world;
  std::string query;
  std::string planner;
  PlannerParams params;
  PlanResult result;
  PathMetrics metrics;
};
void writePlanSummaryJson(const std::string& file, const PlanSummary& summary);

}  // namespace limbic
