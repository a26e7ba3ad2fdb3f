#include "control/yaml_fields.h"

#include <cmath>
#include <stdexcept>

namespace limbic::yaml_fields {

YAML::Node loadFile(const std::string& path) {
  try {
    YAML::Node root = YAML::LoadFile(path);
    if (!root.IsMap()) throw std::invalid_argument(path + ": expected a YAML map at the top level");
    return root;
  } catch (const YAML::Exception& e) {
    throw std::invalid_argument(path + ": cannot read (" + e.msg + ")");
  }
}

YAML::Node section(const YAML::Node& node, const std::string& key, const std::string& where) {
  const YAML::Node child = node[key];
  if (!child || !child.IsMap()) throw std::invalid_argument(where + ": missing section '" + key + "'");
  return child;
}

double number(const YAML::Node& node, const std::string& key, const std::string& where) {
  const YAML::Node child = node[key];
  if (!child) throw std::invalid_argument(where + ": missing field '" + key + "'");
  double value = 0.0;
  try {
    value = child.as<double>();
  } catch (const YAML::Exception&) {
    throw std::invalid_argument(where + ": field '" + key + "' is not a number");
  }
  if (!std::isfinite(value)) throw std::invalid_argument(where + ": field '" + key + "' is not finite");
  return value;
}

double positive(const YAML::Node& node, const std::string& key, const std::string& where) {
  const double value = number(node, key, where);
  if (value <= 0.0) throw std::invalid_argument(where + ": field '" + key + "' must be > 0");
  return value;
}

double nonNegative(const YAML::Node& node, const std::string& key, const std::string& where) {
  const double value = number(node, key, where);
  if (value < 0.0) throw std::invalid_argument(where + ": field '" + key + "' must be >= 0");
  return value;
}

std::string defaultConfigPath(const std::string& file_name) {
  return std::string(LIMBIC_CONTROL_CONFIG_DIR) + "/" + file_name;
}

}  // namespace limbic::yaml_fields
