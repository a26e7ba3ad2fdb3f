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

TEST(CoDesign, StartInCollisionIsRejected) {
  const auto world = shippedWorld("forest");
  const QuadrotorParams nominal = nominalParams();
  const auto controller = makeController(defaultControllerGains("bel"), nominal);
  const Eigen::Vector3d out_of_bounds(1.0, 1.0, -1.0);
  EXPECT_THROW(flyCoDesign(world, 0.3, out_of_bounds, world->queries().front().goal,
                           *controller, nominal),
               std::invalid_argument);
}

}  // namespace
}  // namespace limbic
