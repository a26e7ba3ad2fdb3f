#pragma once
/// \file
/// BELBIC, Algorithm 1 of the seed: one single-input BEL unit per control input U1..U4 with
///   SI_l = K_l1·e + K_l2·∫e + K_l3·ė     (eq. 2.16)
///   ES_l = K_l4·e + K_l5·∫e + K_l6·ė     (eq. 2.17)
///   U_l  = MO_l                           (eq. 2.18; U1 adds the hover feed-forward and tilt
///                                          compensation of the shared cascade)
/// With one input per unit the thalamic path sees max SI = SI and learns alongside the amygdala.
/// X/Y are reached through the attitude: the outer loop is not BEL but the same PID-plus-
/// acceleration-feed-forward loop the PID controller uses (cascade.h, its own gains here); it
/// turns X/Y errors into the desired roll and pitch that the roll/pitch BEL units track. Its
/// integral term holds position against a steady wind.
///
/// Behaviour to expect (seed eq. 2.19: after learning MO = ES): with the shipped (hand-set) gains
/// the ES law is the hand-tuned PID's law (pid_handset_gains.yaml; the default PID is a Ceres
/// refit of it), so a learned BELBIC flies like that PID, and the difference lies in
/// learning. Each update contracts by K·SI² (Theorem 1), so a unit learns fast from large errors
/// and slowly from small ones: after the disturbance scenario the roll and pitch units have
/// reached their target gain (V + V_th − W ≈ 1.0-1.1), the altitude unit ≈ 0.5 and the yaw unit
/// ≈ 0.1. A 2 N·m pitch kick in the first hover, before the pitch unit has learned, peaks at 22.5°
/// against the PID's 13.4° (both recover within 1° in under 1.4 s).
///
/// Gains schema (control/config/bel_gains.yaml):
///   controller: bel
///   position_xy: {kp, ki, kd, integral_limit_ms, max_tilt_deg}
///   altitude|roll|pitch|yaw: {k1, k2, k3, k4, k5, k6, kv, kw, integral_limit}

#include "control/bel_unit.h"
#include "control/cascade.h"
#include "control/controller.h"

namespace limbic {

struct BelbicAxisGains {
  Eigen::Vector3d si_gains = Eigen::Vector3d::Zero();  ///< K_l1..K_l3 on (e, ∫e, ė)
  Eigen::Vector3d es_gains = Eigen::Vector3d::Zero();  ///< K_l4..K_l6 on (e, ∫e, ė)
  BelLearningRates rates;                              ///< K_v, K_w
  double integral_limit = 0.0;                         ///< bound on |∫e|
};

struct BelbicGains {
  PositionLoopGains position_xy;
  BelbicAxisGains axes[4];  ///< altitude, roll, pitch, yaw

  static BelbicGains fromYaml(const YAML::Node& root, const std::string& where);
  YAML::Node toYaml() const;
};

class BelbicController final : public Controller {
 public:
  BelbicController(const BelbicGains& gains, const QuadrotorParams& nominal);

  std::string name() const override { return "bel"; }
  void reset() override;
  ControlInput compute(const ReferenceSample& reference, const QuadrotorState& measured,
                       double dt_s) override;
  YAML::Node gainsYaml() const override { return gains_.toYaml(); }
  std::unique_ptr<Controller> clone() const override;

  const BelbicGains& gains() const { return gains_; }
  /// The BEL unit of U_{axis+1}, for its weights and Theorem-1 report.
  const BelUnit<1>& unit(int axis) const { return units_[axis]; }

 private:
  BelbicGains gains_;
  double nominal_mass_kg_;
  double gravity_mps2_;
  CascadeErrors errors_;
  BelUnit<1> units_[4];
};

}  // namespace limbic
