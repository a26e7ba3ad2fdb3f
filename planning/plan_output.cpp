#include "planning/plan_output.h"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace limbic {
namespace {

std::ofstream openForWriting(const std::string& file) {
  std::ofstream out(file);
  if (!out) throw std::invalid_argument("cannot write " + file);
  out.precision(10);
  return out;
}

void writeBoxRow(std::ostream& out, const std::string& world, const std::string& kind,
                 const std::string& name, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  out << world << ',' << kind << ',' << name;
  for (int i = 0; i < 3; ++i) out << ',' << min[i];
  for (int i = 0; i < 3; ++i) out << ',' << max[i];
  out << '\n';
}

}  // namespace

void prepareOutputDir(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code error;
  fs::create_directories(dir, error);
  const fs::path probe = fs::path(dir) / ".limbic_write_probe";
  if (error || !std::ofstream(probe)) {
    throw std::invalid_argument("output folder " + dir + " is not writable");
  }
  fs::remove(probe, error);
}

void writePathCsv(const std::string& file, const Path& path) {
  std::ofstream out = openForWriting(file);
  out << "x,y,z\n";
  for (const Eigen::Vector3d& p : path) out << p.x() << ',' << p.y() << ',' << p.z() << '\n';
}

void writeObstacleBoxesCsv(const std::string& file, const std::vector<const World*>& worlds) {
  std::ofstream out = openForWriting(file);
  out << "world,kind,name,min_x,min_y,min_z,max_x,max_y,max_z\n";
  for (const World* world : worlds) {
    writeBoxRow(out, world->name(), "bounds", "bounds", world->bounds().min,
                world->bounds().max);
    for (const ObstacleInfo& obstacle : world->staticObstacles()) {
      writeBoxRow(out, world->name(), "static", obstacle.name, obstacle.world_aabb.min(),
                  obstacle.world_aabb.max());
    }
    for (const ObstacleInfo& obstacle : world->movingObstacles()) {
      writeBoxRow(out, world->name(), "moving", obstacle.name, obstacle.world_aabb.min(),
                  obstacle.world_aabb.max());
    }
  }
}

void writePlanSummaryJson(const std::string& file, const PlanSummary& summary) {
  // Non-finite numbers (the clearance of a path in an empty world) are written as null.
  const nlohmann::json json = {
      {"world", summary.world},
      {"query", summary.query},
      {"planner", summary.planner},
      {"params", summary.params},
      {"status", toString(summary.result.status)},
      {"success", summary.result.success()},
      {"planning_time_s", summary.result.stats.planning_time_s},
      {"path_length_m", summary.metrics.length_m},
      {"waypoints", summary.metrics.waypoints},
      {"min_clearance_m", summary.metrics.min_clearance_m},
      {"collision_checks", summary.result.stats.collision_checks},
      {"smoothness_rad", summary.metrics.smoothness_rad},
  };
  openForWriting(file) << json.dump(2) << '\n';
}

}  // namespace limbic
