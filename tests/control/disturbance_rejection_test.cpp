// Scenario "disturbance" (seed 2.4.3): the square with a 2 N·m pitch torque pulse.
#include <gtest/gtest.h>

#include <cmath>

#include "fixtures.h"

namespace limbic {
namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;
// Bounded recovery time after the pulse ends.
constexpr double kRecoveryTimeS = 1.5;

class DisturbanceRejectionTest : public ::testing::TestWithParam<std::string> {};

TEST_P(DisturbanceRejectionTest, PitchReturnsWithinOneDegreeOfTheUndisturbedFlight) {
  const Scenario disturbed = makeScenarios("disturbance").front();
  ASSERT_EQ(disturbed.disturbances.pulses.size(), 1u);
  const WrenchPulse& pulse = disturbed.disturbances.pulses.front();
  EXPECT_DOUBLE_EQ(pulse.wrench.torque_nm.y(), 2.0);

  const FlightResult with_pulse = test::fly("disturbance", GetParam());
  const FlightResult without = test::fly("square", GetParam());
  ASSERT_TRUE(with_pulse.metrics.stable);
  ASSERT_EQ(with_pulse.log.size(), without.log.size());

  double peak_deviation_deg = 0.0;
  const double recovered_from_s = pulse.start_s + pulse.duration_s + kRecoveryTimeS;
  for (std::size_t k = 0; k < with_pulse.log.size(); ++k) {
    const double t = with_pulse.log[k].time_s;
    const double deviation_deg =
        kRadToDeg * std::abs(with_pulse.log[k].state.euler()[1] - without.log[k].state.euler()[1]);
    if (t < pulse.start_s) {
      EXPECT_LT(deviation_deg, 1e-9) << "t = " << t;
    }
    peak_deviation_deg = std::max(peak_deviation_deg, deviation_deg);
    if (t >= recovered_from_s) {
      EXPECT_LT(deviation_deg, 1.0) << "t = " << t;
    }
  }
  EXPECT_GT(peak_deviation_deg, 5.0);  // the pulse really did hit the vehicle
}

INSTANTIATE_TEST_SUITE_P(Controllers, DisturbanceRejectionTest, ::testing::ValuesIn(controllerNames()));

}  // namespace
}  // namespace limbic
