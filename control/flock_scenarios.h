#pragma once
/// \file
/// The named flocking scenarios of `limbic flock`, after the seed's sections, built from the
/// shipped config control/config/flocking.yaml (its header states the d/d_α reading and the
/// c-gains' source):
///   2d, 2d_obstacles   150 agents, 70 s, obstacle-free / the six circles of section 3.4.2
///   3d, 3d_obstacles    50 agents, 70 s, obstacle-free / the six spheres of section 3.4.4
///   resilient_2d       150 agents, 70 s, disturbance 10-20 s and ±10 % uncertainty (4.4.1)
///   resilient_3d        10 agents, 55 s, likewise (4.4.2)
///   delay               20 agents, 40 s, τ = 0.3 s on every link (5.4)
///   world               a mesh world: the caller supplies the obstacles and the leader

#include <yaml-cpp/yaml.h>

#include <string>
#include <vector>

#include "control/flock_simulation.h"

namespace limbic {

struct FlockConfig {
  YAML::Node root;
  std::string source;

  /// Reads and checks `path`; throws std::invalid_argument "<path>: <field> ...".
  static FlockConfig load(const std::string& path);
  /// The shipped config.
  static FlockConfig shipped();

  FlockParams params(int dimension) const;
  const YAML::Node controllers() const { return root["controllers"]; }

  /// `quadrotor_gain_scale`: the factor on the c1 gains for quadrotor agents (the header says why).
  double quadrotorGainScale() const;
  /// A copy whose c1 gains are `scale` times these (c2 = 2√c1 follows) and whose BEL learning
  /// rates are these over scale², so K·SI² of Theorem 3 is unchanged. `scale` must be positive.
  FlockConfig withGainScale(double scale) const;
};

std::vector<std::string> flockScenarioNames();

/// The scenario `name` with the seed's agent count and duration; throws std::invalid_argument
/// "--scenario: ..." for an unknown name.
FlockScenario makeFlockScenario(const std::string& name, const FlockConfig& config, std::uint64_t seed);

/// The controllers that apply to a scenario when the caller names none: the seed's comparison.
std::vector<std::string> defaultFlockControllers(const std::string& scenario);

}  // namespace limbic
