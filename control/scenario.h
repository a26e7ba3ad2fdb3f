#pragma once
/// \file
/// The seed's section-2.4 scenarios and `runScenario`, which flies one scenario with one
/// controller and returns the metrics and (optionally) the logged time series. Deterministic:
/// the same inputs give bit-identical results, so a tuner can call it thousands of times.
///
/// Geometry (start (1,0,0), seed section 2.4 and figure 2.5):
///   takeoff      set-point (1,0,1) from t = 0 (a 1 m step), 10 s.
///   square       waypoints (1,0,0) → (1,0,1) → (6,0,1) → (6,5,1) → (1,5,1) → (1,1,1) → (1,1,2)
///                → (3,1,2): climb to 1 m, the 5 m × 5 m square at 1 m/s, the 1 m climb 1 m before
///                the start corner, then 2 m on along +X, ending at (3,1,2) as in figure 2.5.
///                Trapezoidal legs with 1 m/s² ramps, stopping at each corner; 5 s hover at the end.
///   disturbance  square plus a 2 N·m pitch torque for 20 ms at t = 10 s (cruise of the +Y leg). With
///                OS4's rotors the largest pitch moment is about 2.2 N·m, so a much longer 2 N·m
///                pulse could not be rejected by any controller; the seed does not state one.
///   uncertainty  square with every plant parameter ×1.1 ("uncertainty_plus10") and ×0.9
///                ("uncertainty_minus10"), controller gains and nominal model unchanged. A uniform
///                factor cancels in thrust/mass, so a third plant ("uncertainty_adverse") has
///                every parameter 10 % off in the harmful direction (ParameterScaling::adverse):
///                thrust/weight falls by 18 % and the hover feed-forward is 22 % short.

#include <Eigen/Core>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "control/controller.h"
#include "control/reference.h"
#include "control/simulator.h"

namespace limbic {

struct Scenario {
  std::string name;
  std::shared_ptr<const Reference> reference;
  Eigen::Vector3d start_position_m = Eigen::Vector3d::Zero();
  double duration_s = 0.0;
  Disturbances disturbances;
  ParameterScaling plant_scaling;  ///< applied to the plant only (QuadrotorParams::scaled)
};

/// "takeoff", "square", "disturbance", "uncertainty".
std::vector<std::string> scenarioNames();
/// The scenario(s) of one name ("uncertainty" gives the +10 %, −10 % and adverse plants); throws
/// std::invalid_argument for an unknown name.
std::vector<Scenario> makeScenarios(const std::string& name);

/// Metrics of the flown part of a flight. A flight ends early when it leaves the stability
/// envelope or diverges (a non-finite state, input or rotor command); the metrics then cover
/// only the first flight_time_s seconds. NaN marks a metric that does not exist (settling
/// never reached, energy with first-order rotors, RMSE of a flight with no finite step).
struct FlightMetrics {
  bool stable = false;  ///< finite, attitude within 60°, position error within 50 m, to the end
  bool diverged = false;  ///< stopped at a non-finite state, input or rotor command
  double diverged_at_s = std::numeric_limits<double>::quiet_NaN();  ///< end of the diverged period
  double rmse_position_m = 0.0;
  double max_position_error_m = 0.0;
  double max_attitude_deg = 0.0;  ///< max |φ|, |θ| and |ψ − ψ_ref|
  double overshoot_z_m = 0.0;     ///< max(0, z − z_ref) over the flight
  /// Time after the reference stops until the position error stays within the settling band;
  /// NaN if it is outside the band at the end.
  double settling_time_s = 0.0;
  double control_effort = 0.0;  ///< ∫ Σ U_i² dt of the desired inputs
  double energy_j = 0.0;        ///< electrical energy (DC-motor model); NaN with first-order rotors
  std::uint64_t sim_steps = 0;  ///< RK4 physics steps flown
  double flight_time_s = 0.0;   ///< simulated time flown, which the metrics cover
};

/// One control step of the log.
struct FlightSample {
  double time_s = 0.0;
  ReferenceSample reference;
  QuadrotorState state;          ///< true plant state at time_s
  ControlInput desired_input;    ///< U1..U4 computed at time_s
  Eigen::Vector4d rotor_speed_command = Eigen::Vector4d::Zero();
};

struct FlightResult {
  std::string scenario;
  std::string controller;
  FlightMetrics metrics;
  std::vector<FlightSample> log;  ///< empty unless RunOptions::record_log
};

struct RunOptions {
  SimulationConfig simulation;
  bool record_log = true;
  double settling_band_m = 0.02;
};

/// Flies `scenario` with a reset copy of `controller`, on the nominal model scaled by the
/// scenario's factor.
FlightResult runScenario(const Scenario& scenario, const Controller& controller,
                         const QuadrotorParams& nominal, const RunOptions& options = {});

}  // namespace limbic
