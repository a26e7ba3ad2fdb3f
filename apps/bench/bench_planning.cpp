// Offline planning speed: the BEL planner against OMPL's RRTConnect on the shipped worlds, same
// world, robot and geometry service (SPEC section 11). Prints time per plan and, as counters,
// the path length and collision checks of the last run.
//
//   build/apps/bench/limbic_bench_planning [--benchmark_filter=forest]
#include <benchmark/benchmark.h>

#include <string>

#include "geometry/collision_checker.h"
#include "geometry/world.h"
#include "planning/path_metrics.h"
#include "planning/planner.h"

namespace {

using namespace limbic;

PlanningProblem problemFor(const std::string& world_name) {
  const auto world = World::load(std::string(LIMBIC_SOURCE_DIR) + "/worlds/" + world_name + ".yaml");
  const Query& query = world->queries().front();
  PlanningProblem problem;
  problem.checker = std::make_shared<CollisionChecker>(
      world, RobotBody::sphere(query.robot_radius_m.value_or(world->defaultRobotRadius())));
  problem.start = query.start;
  problem.goal = query.goal;
  problem.time_limit_s = 10.0;
  return problem;
}

void planOnWorld(benchmark::State& state, const std::string& planner_name,
                 const std::string& world_name) {
  PlanningProblem problem = problemFor(world_name);
  PlanResult result;
  std::uint64_t seed = 1;
  for (auto _ : state) {
    problem.seed = seed++;  // RRTConnect's time varies with the seed; the median tells
    auto planner = makePlanner(planner_name);
    result = planner->solve(problem);
    benchmark::DoNotOptimize(result.path.data());
  }
  state.counters["success"] = result.success() ? 1.0 : 0.0;
  state.counters["length_m"] = pathLength(result.path);
  state.counters["checks"] = static_cast<double>(result.stats.collision_checks);
}

void registerAll() {
  for (const char* world : {"empty_room", "forest", "city", "window", "bugtrap", "maze",
                            "narrow_gap", "climb", "moving"})
    for (const char* planner : {"bel", "rrtconnect"})
      benchmark::RegisterBenchmark((std::string(planner) + "/" + world).c_str(), planOnWorld,
                                   planner, world)
          ->Unit(benchmark::kMillisecond)
          ->Repetitions(5)
          ->ReportAggregatesOnly(true);
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
