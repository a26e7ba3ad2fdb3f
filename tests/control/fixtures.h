#pragma once
// Shared fixtures of the control tests: the shipped OS4 parameters and default gains.

#include <string>

#include "control/controller.h"
#include "control/quadrotor_model.h"
#include "control/scenario.h"

namespace limbic::test {

inline const QuadrotorParams& os4() {
  static const QuadrotorParams params =
      loadQuadrotorParams(std::string(LIMBIC_SOURCE_DIR) + "/control/config/os4_params.yaml");
  return params;
}

inline std::unique_ptr<Controller> defaultController(const std::string& name) {
  return makeController(defaultControllerGains(name), os4());
}

inline FlightResult fly(const std::string& scenario, const std::string& controller, int variant = 0) {
  return runScenario(makeScenarios(scenario, test::os4()).at(variant), *defaultController(controller), os4());
}

}  // namespace limbic::test
