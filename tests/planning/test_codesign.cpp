// The online co-design loop on real worlds: planner, controller and quadrotor model in one
// loop reach the goal, and the flown body never touches an obstacle, moving ones included.
#include "planning/codesign.h"

#include <gtest/gtest.h>

#include <string>

#include "control/yaml_fields.h"

namespace limbic {
namespace {

std::shared_ptr<const World> shippedWorld(const std::string& name) {
  return World::load(std::string(LIMBIC_SOURCE_DIR) + "/worlds/" + name + ".yaml");
}

QuadrotorParams nominalParams() {
  return loadQuadrotorParams(yaml_fields::defaultConfigPath("os4_params.yaml"));
}

CoDesignResult fly(const std::string& world_name, const std::string& controller_name) {
  const auto world = shippedWorld(world_name);
  const Query& query = world->queries().front();
  const QuadrotorParams nominal = nominalParams();
  const auto controller = makeController(defaultControllerGains(controller_name), nominal);
  return flyCoDesign(world, query.robot_radius_m.value_or(world->defaultRobotRadius()),
                     query.start, query.goal, *controller, nominal);
}

struct Flight {
  std::string world;
  std::string controller;
};

class CoDesignFlight : public ::testing::TestWithParam<Flight> {};

TEST_P(CoDesignFlight, ReachesTheGoalWithoutTouchingAnything) {
  const CoDesignResult result = fly(GetParam().world, GetParam().controller);
  EXPECT_FALSE(result.collided) << "first contact at "
                                << (result.first_collision ? result.first_collision->point
                                                           : Eigen::Vector3d::Zero())
                                       .transpose();
  EXPECT_TRUE(result.success);
  EXPECT_GT(result.min_clearance_m, 0.0);
  // The vehicle follows the waypoint it is given: a tracking error of the order of the margin
  // the planner keeps would mean the co-design is not working as one loop.
  EXPECT_LT(result.rmse_to_path_m, 0.15);
  const auto world = shippedWorld(GetParam().world);
  ASSERT_FALSE(result.log.empty());
  EXPECT_LT((result.log.back().position_m - world->queries().front().goal).norm(), 0.2);
}

INSTANTIATE_TEST_SUITE_P(
    Worlds, CoDesignFlight,
    ::testing::Values(Flight{"moving", "bel"}, Flight{"moving", "pid"}, Flight{"window", "bel"},
                      Flight{"bugtrap", "bel"}),
    [](const auto& info) { return info.param.world + "_" + info.param.controller; });

TEST(CoDesign, SameFlightTwice) {
  const CoDesignResult a = fly("moving", "bel");
  const CoDesignResult b = fly("moving", "bel");
  ASSERT_EQ(a.log.size(), b.log.size());
  EXPECT_EQ(a.log.back().position_m, b.log.back().position_m);
}

TEST(CoDesign, SealedGoalIsReportedUnreachableBeforeTheTimeLimit) {
  const auto world = shippedWorld("sealed");
  const Query& query = world->queries().front();
  const QuadrotorParams nominal = nominalParams();
  const auto controller = makeController(defaultControllerGains("bel"), nominal);
  CoDesignOptions options;
  options.max_flight_time_s = 120.0;
  const CoDesignResult result =
      flyCoDesign(world, query.robot_radius_m.value_or(world->defaultRobotRadius()), query.start,
                  query.goal, *controller, nominal, options);
  EXPECT_FALSE(result.success);
  EXPECT_FALSE(result.collided);
  ASSERT_FALSE(result.log.empty());
  EXPECT_LT(result.log.back().time_s, options.max_flight_time_s);
}

TEST(CoDesign, StartOrGoalWithoutTheSafetyMarginIsRejected) {
  const auto world = shippedWorld("window");
  const Query& query = world->queries().front();
  const QuadrotorParams nominal = nominalParams();
  const auto controller = makeController(defaultControllerGains("bel"), nominal);
  const CoDesignOptions options;
  // Walk towards the wall until the body plus margin touches it, then until the body does.
  const CollisionChecker body(world, RobotBody::sphere(0.3));
  const CollisionChecker padded(world, RobotBody::sphere(0.3 + options.safety_margin_m));
  Eigen::Vector3d near_wall = query.start;
  while (padded.pointFree(near_wall)) near_wall.x() += 0.01;
  ASSERT_TRUE(body.pointFree(near_wall));
  Eigen::Vector3d in_wall = near_wall;
  while (body.pointFree(in_wall)) in_wall.x() += 0.01;
  for (const Eigen::Vector3d& start : {near_wall, in_wall, Eigen::Vector3d(1.0, 1.0, -1.0)}) {
    EXPECT_THROW(flyCoDesign(world, 0.3, start, query.goal, *controller, nominal, options),
                 std::invalid_argument);
    EXPECT_THROW(flyCoDesign(world, 0.3, query.start, start, *controller, nominal, options),
                 std::invalid_argument);
  }
}

}  // namespace
}  // namespace limbic
