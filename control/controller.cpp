#include "control/controller.h"

#include <map>
#include <stdexcept>

#include "control/belbic_controller.h"
#include "control/geometric_controller.h"
#include "control/pid_controller.h"
#include "control/yaml_fields.h"

namespace limbic {

namespace {

template <typename ControllerType, typename GainsType>
ControllerFactory factoryOf() {
  return [](const YAML::Node& gains, const std::string& where, const QuadrotorParams& nominal) {
    return std::make_unique<ControllerType>(GainsType::fromYaml(gains, where), nominal);
  };
}

ControllerFactory belbicFactory(EmotionalSignal signal) {
  return [signal](const YAML::Node& gains, const std::string& where, const QuadrotorParams& nominal) {
    return std::make_unique<BelbicController>(BelbicGains::fromYaml(gains, where, signal), nominal);
  };
}

/// The registry: one line per controller.
const std::map<std::string, ControllerFactory>& registry() {
  static const std::map<std::string, ControllerFactory> factories = {
      {"bel", belbicFactory(EmotionalSignal::kEffortPenalised)},
      {"belbic_pid_es", belbicFactory(EmotionalSignal::kPidTerms)},
      {"pid", factoryOf<PidController, PidGains>()},
      {"se3", factoryOf<GeometricController, GeometricGains>()},
  };
  return factories;
}

}  // namespace

std::vector<std::string> controllerNames() {
  std::vector<std::string> names;
  for (const auto& entry : registry()) names.push_back(entry.first);
  return names;
}

std::string joinedControllerNames() {
  std::string names;
  for (const std::string& name : controllerNames()) names += (names.empty() ? "" : "|") + name;
  return names;
}

void requireRegisteredController(const std::string& name, const std::string& where) {
  if (registry().count(name) == 0) {
    throw std::invalid_argument(where + ": unknown controller '" + name + "' (known: " + joinedControllerNames() + ")");
  }
}

std::unique_ptr<Controller> makeController(const std::string& name, const YAML::Node& gains,
                                           const QuadrotorParams& nominal, const std::string& where) {
  requireRegisteredController(name, where);
  return registry().at(name)(gains, where, nominal);
}

FitRecord FitRecord::fromYaml(const YAML::Node& node, const std::string& where) {
  namespace yf = yaml_fields;
  if (!node.IsMap()) throw std::invalid_argument(where + ": must be a map");
  yf::requireKnownKeys(node,
                       {"scenarios", "max_iterations", "effort_weight", "relative_step", "init", "fixed",
                        "iterations", "termination", "initial_cost", "final_cost"},
                       where);
  FitRecord r;
  r.scenarios = yf::stringList(node, "scenarios", where);
  r.max_iterations = yf::count(node, "max_iterations", where);
  r.effort_weight = yf::nonNegative(node, "effort_weight", where);
  r.relative_step = yf::positive(node, "relative_step", where);
  r.init = yf::text(node, "init", where);
  r.fixed = node["fixed"] ? yf::stringList(node, "fixed", where) : std::vector<std::string>{};
  r.iterations = yf::count(node, "iterations", where);
  r.termination = yf::text(node, "termination", where);
  r.initial_cost = yf::nonNegative(node, "initial_cost", where);
  r.final_cost = yf::nonNegative(node, "final_cost", where);
  return r;
}

YAML::Node FitRecord::toYaml() const {
  YAML::Node node;
  node["scenarios"] = YAML::Node(YAML::NodeType::Sequence);
  for (const std::string& s : scenarios) node["scenarios"].push_back(s);
  node["max_iterations"] = max_iterations;
  node["effort_weight"] = effort_weight;
  node["relative_step"] = relative_step;
  node["init"] = init;
  for (const std::string& f : fixed) node["fixed"].push_back(f);
  node["iterations"] = iterations;
  node["termination"] = termination;
  node["initial_cost"] = initial_cost;
  node["final_cost"] = final_cost;
  return node;
}

ControllerGains loadControllerGains(const std::string& path) {
  ControllerGains result;
  result.gains = yaml_fields::loadFile(path);
  result.source = path;
  if (const YAML::Node fit = result.gains["fit"]) {
    result.fit = FitRecord::fromYaml(fit, path + ": fit");
    result.gains.remove("fit");
  }
  const YAML::Node name = result.gains["controller"];
  if (!name || !name.IsScalar()) throw std::invalid_argument(path + ": missing field 'controller'");
  result.controller = name.as<std::string>();
  requireRegisteredController(result.controller, path + ": field 'controller'");
  return result;
}

ControllerGains defaultControllerGains(const std::string& name) {
  requireRegisteredController(name, "controller");
  return loadControllerGains(yaml_fields::defaultConfigPath(name + "_gains.yaml"));
}

std::unique_ptr<Controller> makeController(const ControllerGains& gains, const QuadrotorParams& nominal) {
  return makeController(gains.controller, gains.gains, nominal, gains.source);
}

std::string controllerGainsYaml(const Controller& controller) {
  YAML::Node root = controller.gainsYaml();
  root["controller"] = controller.name();
  YAML::Emitter text;
  text << root;
  return std::string(text.c_str()) + "\n";
}

}  // namespace limbic
