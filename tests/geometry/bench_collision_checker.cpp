// Speed of the collision checker on the shipped forest (70 trunks, 3920 triangles), the world
// the planners' timing targets are set on. A benchmark, not a test: run it by hand.
#include <benchmark/benchmark.h>

#include <random>

#include "geometry/collision_checker.h"

namespace limbic {
namespace {

const CollisionChecker& forestChecker() {
  static const CollisionChecker checker(
      World::load(std::string(LIMBIC_SOURCE_DIR) + "/worlds/forest.yaml"), RobotBody::sphere(0.3));
  return checker;
}

/// Fixed pseudo-random points in the forest's flight corridor.
std::vector<Eigen::Vector3d> forestPoints(std::size_t n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> x(0.0, 40.0), y(0.0, 30.0), z(0.5, 4.5);
  std::vector<Eigen::Vector3d> points;
  for (std::size_t i = 0; i < n; ++i) points.emplace_back(x(rng), y(rng), z(rng));
  return points;
}

void BM_PointFree(benchmark::State& state) {
  const auto& checker = forestChecker();
  const auto points = forestPoints(1024);
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(checker.pointFree(points[i++ % points.size()]));
}
BENCHMARK(BM_PointFree);

void BM_Clearance(benchmark::State& state) {
  const auto& checker = forestChecker();
  const auto points = forestPoints(1024);
  QueryScope scope;
  if (state.range(0) > 0) scope.max_range_m = static_cast<double>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(checker.clearance(points[i++ % points.size()], scope));
  }
}
BENCHMARK(BM_Clearance)->Arg(0)->Arg(3)->ArgName("max_range_m");

void BM_SegmentFree(benchmark::State& state) {
  const auto& checker = forestChecker();
  const auto points = forestPoints(1024);
  const double length_m = static_cast<double>(state.range(0));
  std::size_t i = 0;
  for (auto _ : state) {
    const Eigen::Vector3d& a = points[i++ % points.size()];
    const Eigen::Vector3d b = a + length_m * Eigen::Vector3d(0.8, 0.6, 0.0);
    benchmark::DoNotOptimize(checker.segmentFree(a, b));
  }
}
BENCHMARK(BM_SegmentFree)->Arg(1)->Arg(5)->ArgName("length_m");

}  // namespace
}  // namespace limbic

BENCHMARK_MAIN();
