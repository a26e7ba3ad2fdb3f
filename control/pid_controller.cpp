#include "control/pid_controller.h"

#include "control/yaml_fields.h"

namespace limbic {

namespace {
Eigen::Vector4d integralLimits(const PidGains& g) {
  return {g.axes[0].integral_limit, g.axes[1].integral_limit, g.axes[2].integral_limit,
          g.axes[3].integral_limit};
}
}  // namespace

PidGains PidGains::fromYaml(const YAML::Node& root, const std::string& where) {
  namespace yf = yaml_fields;
  requireCascadeSections(root, where);
  PidGains g;
  g.position_xy = PositionLoopGains::fromYaml(yf::section(root, "position_xy", where), where + ": position_xy");
  for (int i = 0; i < 4; ++i) {
    const std::string axis_where = where + ": " + kInnerAxisNames[i];
    const YAML::Node node = yf::section(root, kInnerAxisNames[i], where);
    yf::requireKnownKeys(node, {"kp", "ki", "kd", "integral_limit"}, axis_where);
    g.axes[i] = {yf::gain(node, "kp", axis_where), yf::gain(node, "ki", axis_where),
                 yf::gain(node, "kd", axis_where), yf::nonNegative(node, "integral_limit", axis_where)};
  }
  return g;
}

YAML::Node PidGains::toYaml() const {
  YAML::Node root;
  root["position_xy"] = position_xy.toYaml();
  for (int i = 0; i < 4; ++i) {
    YAML::Node node;
    node["kp"] = axes[i].kp;
    node["ki"] = axes[i].ki;
    node["kd"] = axes[i].kd;
    node["integral_limit"] = axes[i].integral_limit;
    root[kInnerAxisNames[i]] = node;
  }
  return root;
}

PidController::PidController(const PidGains& gains, const QuadrotorParams& nominal)
    : gains_(gains),
      nominal_mass_kg_(nominal.mass_kg),
      gravity_mps2_(nominal.gravity_mps2),
      errors_(gains.position_xy, integralLimits(gains), nominal.gravity_mps2) {}

ControlInput PidController::compute(const ReferenceSample& reference, const QuadrotorState& measured,
                                    double dt_s) {
  const InnerLoopErrors e = errors_.update(reference, measured, dt_s);
  ControlInput u;
  for (int i = 0; i < 4; ++i) {
    const PidAxisGains& g = gains_.axes[i];
    u[i] = g.kp * e.axis[i].error + g.ki * e.axis[i].integral + g.kd * e.axis[i].rate;
  }
  u[0] = collectiveThrust(u[0], reference, measured, nominal_mass_kg_, gravity_mps2_);
  return u;
}

std::unique_ptr<Controller> PidController::clone() const { return std::make_unique<PidController>(*this); }

}  // namespace limbic
