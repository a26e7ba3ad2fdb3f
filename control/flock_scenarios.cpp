#include "control/flock_scenarios.h"

#include <cmath>
#include <memory>
#include <stdexcept>

#include "control/yaml_fields.h"

namespace limbic {

namespace {

namespace yf = yaml_fields;

const std::vector<std::string> kTopKeys = {
    "lattice_2d_m", "lattice_3d_m", "range_factor", "obstacle_spacing_factor", "obstacle_range_factor",
    "epsilon", "a", "b", "h_alpha", "h_beta", "c1_alpha", "c1_beta", "c1_gamma", "dt_s",
    "collision_distance_m", "leader_speed_mps", "init_spacing_factor", "quadrotor_gain_scale", "resilient", "delay",
    "controllers"};

constexpr double kFirstObstacleX = 100.0;  ///< first column of both OBS matrices
constexpr double kAmongObstaclesS = 20.0;  ///< fig. 3.11's time

/// Section 3.4.2's OBS matrix: centres (x, y) and radii.
std::shared_ptr<const ObstacleField> circles2d() {
  const double table[6][3] = {{100, 20, 10}, {110, 60, 4}, {120, 40, 2}, {130, -20, 5}, {150, 40, 5}, {160, 0, 3}};
  std::vector<SphereObstacles::Sphere> spheres;
  for (const auto& row : table) spheres.push_back({Eigen::Vector3d(row[0], row[1], 0.0), row[2]});
  return std::make_shared<SphereObstacles>(spheres);
}

/// Section 3.4.4's OBS matrix: centres (x, y, z) and radii.
std::shared_ptr<const ObstacleField> spheres3d() {
  const double table[6][4] = {{100, 4, 10, 2}, {110, 10, 3, 3}, {110, 0, 5, 2},
                              {130, 2, 4, 1},  {130, 10, 6, 3}, {160, 5, 8, 5}};
  std::vector<SphereObstacles::Sphere> spheres;
  for (const auto& row : table) spheres.push_back({Eigen::Vector3d(row[0], row[1], row[2]), row[3]});
  return std::make_shared<SphereObstacles>(spheres);
}

FlockParams paramsFor(const YAML::Node& root, const std::string& where, double lattice_m, int dimension) {
  FlockParams p;
  p.dimension = dimension;
  p.d_m = lattice_m;
  p.r_m = yf::positive(root, "range_factor", where) * lattice_m;
  p.d_obstacle_m = yf::positive(root, "obstacle_spacing_factor", where) * lattice_m;
  p.r_obstacle_m = yf::positive(root, "obstacle_range_factor", where) * p.d_obstacle_m;
  p.epsilon = yf::positive(root, "epsilon", where);
  p.a = yf::positive(root, "a", where);
  p.b = yf::positive(root, "b", where);
  p.h_alpha = yf::inRange(root, "h_alpha", where, 0.0, 0.999);
  p.h_beta = yf::inRange(root, "h_beta", where, 0.0, 0.999);
  // Olfati-Saber (2006): c2 = 2√c1 for each term.
  p.c1_alpha = yf::positive(root, "c1_alpha", where);
  p.c1_beta = yf::positive(root, "c1_beta", where);
  p.c1_gamma = yf::positive(root, "c1_gamma", where);
  p.c2_alpha = 2.0 * std::sqrt(p.c1_alpha);
  p.c2_beta = 2.0 * std::sqrt(p.c1_beta);
  p.c2_gamma = 2.0 * std::sqrt(p.c1_gamma);
  p.validate(where);
  return p;
}

struct Layout {
  int dimension;
  int agents;
  double duration_s;
  bool lattice_3d;  ///< d = lattice_3d_m (3-D, and chapter 4's d = 4 in both dimensions)
};

Layout layoutOf(const std::string& name) {
  if (name == "2d" || name == "2d_obstacles") return {2, 150, 70.0, false};
  if (name == "3d" || name == "3d_obstacles") return {3, 50, 70.0, true};
  if (name == "resilient_2d") return {2, 150, 70.0, true};
  if (name == "resilient_3d") return {3, 10, 55.0, true};
  if (name == "delay") return {2, 20, 40.0, false};
  if (name == "world") return {3, 20, 60.0, true};
  std::string known;
  for (const std::string& each : flockScenarioNames()) known += (known.empty() ? "" : "|") + each;
  throw std::invalid_argument("--scenario: unknown flocking scenario '" + name + "' (known: " + known + ")");
}

}  // namespace

FlockConfig FlockConfig::load(const std::string& path) {
  FlockConfig config{yf::loadFile(path), path};
  yf::requireKnownKeys(config.root, kTopKeys, path);
  config.params(2);
  config.params(3);
  yf::section(config.root, "controllers", path);
  const YAML::Node resilient = yf::section(config.root, "resilient", path);
  yf::requireKnownKeys(resilient, {"disturbance_start_s", "disturbance_end_s", "disturbance_mps2", "disturbance_hold_s", "uncertainty"},
                       path + ": resilient");
  yf::requireKnownKeys(yf::section(config.root, "delay", path), {"tau_s"}, path + ": delay");
  yf::positive(config.root["delay"], "tau_s", path + ": delay");
  config.quadrotorGainScale();
  return config;
}

double FlockConfig::quadrotorGainScale() const { return yf::inRange(root, "quadrotor_gain_scale", source, 1e-6, 1.0); }

FlockConfig FlockConfig::withGainScale(double scale) const {
  if (!(scale > 0.0) || !std::isfinite(scale)) throw std::invalid_argument(source + ": gain scale must be positive");
  FlockConfig scaled{YAML::Clone(root), source};
  for (const char* key : {"c1_alpha", "c1_beta", "c1_gamma"}) scaled.root[key] = scale * yf::positive(root, key, source);
  // SI (3.19, 4.16, 5.15) is linear in the terms, so SI² scales with scale² and the rates with its inverse.
  for (const auto& entry : scaled.root["controllers"]) {
    YAML::Node controller = entry.second;
    for (const char* key : {"kv", "kw"}) {
      if (controller[key]) controller[key] = controller[key].as<double>() / (scale * scale);
    }
  }
  return scaled;
}

FlockConfig FlockConfig::shipped() { return load(yf::defaultConfigPath("flocking.yaml")); }

FlockParams FlockConfig::params(int dimension) const {
  return paramsFor(root, source, yf::positive(root, dimension == 2 ? "lattice_2d_m" : "lattice_3d_m", source), dimension);
}

std::vector<std::string> flockScenarioNames() {
  return {"2d", "2d_obstacles", "3d", "3d_obstacles", "resilient_2d", "resilient_3d", "delay"};
}

FlockScenario makeFlockScenario(const std::string& name, const FlockConfig& config, std::uint64_t seed) {
  const Layout layout = layoutOf(name);
  const YAML::Node& root = config.root;
  const std::string& where = config.source;
  FlockScenario s;
  s.name = name;
  s.seed = seed;
  s.agents = layout.agents;
  s.duration_s = layout.duration_s;
  s.params = paramsFor(root, where, yf::positive(root, layout.lattice_3d ? "lattice_3d_m" : "lattice_2d_m", where),
                       layout.dimension);
  s.dt_s = yf::positive(root, "dt_s", where);
  s.collision_distance_m = yf::positive(root, "collision_distance_m", where);
  s.init_side_m = yf::positive(root, "init_spacing_factor", where) * s.params.d_m *
                  std::pow(static_cast<double>(s.agents), 1.0 / layout.dimension);
  // The flock starts west of the obstacles of sections 3.4.2/3.4.4 and the γ-agent (3.10, f_r = 0)
  // leads it east from the flock's centre.
  const double leader_speed = yf::nonNegative(root, "leader_speed_mps", where);
  s.init_centre = layout.dimension == 2 ? Eigen::Vector3d(0, 20, 0) : Eigen::Vector3d(0, 5, 6);
  if (name == "2d_obstacles" || name == "3d_obstacles") {
    // The seed gives neither the initial square nor the γ-agent's start; its fig. 3.11 has the
    // flock among the obstacles at t = 20 s. So the γ-agent reaches the first OBS column (x = 100
    // in both matrices) at that time, and the seed's 70 s leave the flock time to re-form (fig. 3.12).
    s.init_centre.x() = kFirstObstacleX - kAmongObstaclesS * leader_speed;
  }
  s.leader.position = s.init_centre;
  s.leader.velocity = Eigen::Vector3d(leader_speed, 0, 0);
  if (name == "2d_obstacles") s.obstacles = circles2d();
  if (name == "3d_obstacles") s.obstacles = spheres3d();
  if (name.rfind("resilient", 0) == 0) {
    const YAML::Node r = root["resilient"];
    const std::string at = where + ": resilient";
    s.disturbance_start_s = yf::nonNegative(r, "disturbance_start_s", at);
    s.disturbance_end_s = yf::nonNegative(r, "disturbance_end_s", at);
    s.disturbance_mps2 = yf::nonNegative(r, "disturbance_mps2", at);
    s.disturbance_hold_s = yf::positive(r, "disturbance_hold_s", at);
    s.uncertainty = yf::inRange(r, "uncertainty", at, 0.0, 0.5);
  }
  if (name == "delay") s.delay_s = yf::positive(root["delay"], "tau_s", where + ": delay");
  s.snapshot_times_s = {0.0, 20.0};
  return s;
}

std::vector<std::string> defaultFlockControllers(const std::string& scenario) {
  if (scenario.rfind("resilient", 0) == 0) return {"olfati", "rbelbic"};
  if (scenario == "delay") return {"olfati", "gtbel"};
  return {"olfati", "olfati_scaled", "belbic"};
}

}  // namespace limbic
