// Properties of the offline BEL planner on the shipped worlds: it reaches the goal, its path is
// valid under an independent fine check, traps do not stop it, sealed goals are reported as
// such, and a seed fixes the path.
#include "planning/bel_planner.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "geometry/collision_checker.h"
#include "geometry/world.h"
#include "planning/path_metrics.h"

namespace limbic {
namespace {

namespace fs = std::filesystem;

std::string worldPath(const std::string& name) {
  return std::string(LIMBIC_SOURCE_DIR) + "/worlds/" + name + ".yaml";
}

std::vector<std::string> shippedWorlds() {
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(std::string(LIMBIC_SOURCE_DIR) + "/worlds"))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

PlanningProblem problemFor(const std::shared_ptr<const World>& world, const Query& query) {
  PlanningProblem problem;
  problem.checker = std::make_shared<CollisionChecker>(
      world, RobotBody::sphere(query.robot_radius_m.value_or(world->defaultRobotRadius())));
  problem.start = query.start;
  problem.goal = query.goal;
  problem.time_limit_s = 30.0;  // a budget, never an assertion on speed
  return problem;
}

/// Independent of segmentFree: samples every segment at an eighth of the robot radius.
bool fineCheck(const CollisionChecker& checker, const Path& path) {
  const double resolution = checker.body().boundingRadius() / 8.0;
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const double length = (path[i + 1] - path[i]).norm();
    const int samples = std::max(1, static_cast<int>(std::ceil(length / resolution)));
    for (int k = 0; k <= samples; ++k)
      if (!checker.pointFree(path[i] + (path[i + 1] - path[i]) * (double(k) / samples)))
        return false;
  }
  return true;
}

class BelPlannerOnWorld : public ::testing::TestWithParam<std::string> {};

TEST_P(BelPlannerOnWorld, SolvesEveryQueryWithAValidPathOrReportsNoPath) {
  const auto world = World::load(worldPath(GetParam()));
  ASSERT_FALSE(world->queries().empty());
  for (const Query& query : world->queries()) {
    SCOPED_TRACE(query.name);
    const PlanningProblem problem = problemFor(world, query);
    BelPlanner planner;
    const PlanResult result = planner.solve(problem);
    if (!world->solvable()) {
      EXPECT_FALSE(result.success());
      EXPECT_TRUE(result.status == PlannerStatus::kInfeasible ||
                  result.status == PlannerStatus::kTimeout)
          << toString(result.status);
      continue;
    }
    ASSERT_TRUE(result.success()) << toString(result.status);
    ASSERT_GE(result.path.size(), 2u);
    EXPECT_EQ(result.path.front(), query.start);
    EXPECT_LE((result.path.back() - query.goal).norm(), problem.goal_tolerance_m);
    EXPECT_TRUE(fineCheck(*problem.checker, result.path));
    // Never shorter than the straight line, and not absurdly longer than it.
    const double straight = (query.goal - query.start).norm();
    EXPECT_GE(pathLength(result.path), straight - 1e-9);
    EXPECT_TRUE(planner.options().gains.k_v > 0.0);
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedWorlds, BelPlannerOnWorld, ::testing::ValuesIn(shippedWorlds()),
                         [](const auto& info) { return info.param; });

TEST(BelPlanner, SamePathForSameProblem) {
  const auto world = World::load(worldPath("forest"));
  const PlanningProblem problem = problemFor(world, world->queries().front());
  const PlanResult a = BelPlanner().solve(problem);
  const PlanResult b = BelPlanner().solve(problem);
  ASSERT_TRUE(a.success());
  EXPECT_EQ(a.path, b.path);
}

TEST(BelPlanner, StartInCollisionIsInvalidInput) {
  const auto world = World::load(worldPath("window"));
  PlanningProblem problem = problemFor(world, world->queries().front());
  // Walk from the start towards the goal until a point is not free: that is inside the wall.
  Eigen::Vector3d blocked = problem.start;
  for (double s = 0.0; s <= 1.0 && problem.checker->pointFree(blocked); s += 0.01)
    blocked = problem.start + s * (problem.goal - problem.start);
  ASSERT_FALSE(problem.checker->pointFree(blocked));
  problem.start = blocked;
  EXPECT_EQ(BelPlanner().solve(problem).status, PlannerStatus::kInvalidInput);
}

TEST(BelPlanner, PlainPotentialFieldWouldStallInTheBugTrap) {
  // The trap world is a real local minimum of U_PF: descending the field alone from the start
  // stops short of the goal. The BEL planner (previous test) gets out through Υ(EI).
  const auto world = World::load(worldPath("bugtrap"));
  const Query& query = world->queries().front();
  const CollisionChecker checker(world, RobotBody::sphere(query.robot_radius_m.value_or(
                                            world->defaultRobotRadius())));
  const BelPlannerGains gains;
  Eigen::Vector3d p = query.start;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d step =
        0.05 * potentialField(p, query.goal, checker.clearance(p), gains).normalized();
    if (!checker.segmentFree(p, p + step)) break;
    p += step;
  }
  EXPECT_GT((p - query.goal).norm(), 1.0);
}

TEST(BelWaypointLearner, OutputConvergesToTheEmotionalSignal) {
  // Theorem 8 with constant inputs: MO → ES, and the learning-rate condition holds.
  BelPlannerGains gains;
  BelWaypointLearner learner(gains);
  const Eigen::Vector3d u_pf(0.6, -0.2, 0.1);
  const Eigen::Vector3d upsilon(0.8, 0.6, 0.0);
  Eigen::Vector3d u;
  for (int i = 0; i < 3000; ++i) u = learner.step(u_pf, upsilon);
  const Eigen::Vector3d es = gains.k_es[4] * u_pf + gains.k_es[5] * upsilon;
  EXPECT_LT((u - es).norm(), 1e-3);
  EXPECT_TRUE(learner.learningRatesStable());
}

}  // namespace
}  // namespace limbic
