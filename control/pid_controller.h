#pragma once
/// \file
/// Cascaded PID baseline (Bouabdallah's structure): the shared X/Y outer loop, then one PID per
/// inner axis, U_l = kp·e + ki·∫e + kd·ė (U1 adds the hover feed-forward and tilt compensation).
///
/// Gains schema (control/config/pid_gains.yaml):
///   controller: pid
///   position_xy: {kp, ki, kd, integral_limit_ms, max_tilt_deg}
///   altitude|roll|pitch|yaw: {kp, ki, kd, integral_limit}   # U in N (altitude) or N·m

#include "control/cascade.h"
#include "control/controller.h"

namespace limbic {

struct PidAxisGains {
  double kp = 0.0, ki = 0.0, kd = 0.0;
  double integral_limit = 0.0;  ///< bound on |∫e| [m·s or rad·s]
};

struct PidGains {
  PositionLoopGains position_xy;
  PidAxisGains axes[4];  ///< altitude, roll, pitch, yaw

  static PidGains fromYaml(const YAML::Node& root, const std::string& where);
  YAML::Node toYaml() const;
};

class PidController final : public Controller {
 public:
  PidController(const PidGains& gains, const QuadrotorParams& nominal);

  std::string name() const override { return "pid"; }
  void reset() override { errors_.reset(); }
  ControlInput compute(const ReferenceSample& reference, const QuadrotorState& measured,
                       double dt_s) override;
  YAML::Node gainsYaml() const override { return gains_.toYaml(); }
  std::unique_ptr<Controller> clone() const override;
  const PidGains& gains() const { return gains_; }

 private:
  PidGains gains_;
  double nominal_mass_kg_;
  double gravity_mps2_;
  CascadeErrors errors_;
};

}  // namespace limbic
