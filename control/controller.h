#pragma once
/// \file
/// The low-level controller family. Every controller maps (reference, measured state) to the
/// desired U1..U4 once per control period; the simulator turns U into rotor speeds through the
/// saturating inverse mixer. Controllers are made by name from a registry; adding one is one
/// file and one line in controller.cpp.
///
/// Gains files (control/config/*_gains.yaml) are YAML maps with `controller: <name>` and the
/// sections that controller documents; `loadControllerGains` reads them and `controllerGainsYaml`
/// gives their text, so a tuner can refit a file in place (the command line writes the file).

#include <yaml-cpp/yaml.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "control/quadrotor_model.h"
#include "control/reference.h"

namespace limbic {

class Controller {
 public:
  virtual ~Controller() = default;
  /// Registry name ("bel", "pid").
  virtual std::string name() const = 0;
  /// Clears integrators and learned weights: the state of a controller that never ran.
  virtual void reset() = 0;
  /// Clears what belongs to one flight (integrators) and keeps what was learned, for a warm
  /// start; a controller that learns nothing just resets.
  virtual void startFlight() { reset(); }
  /// Control steps so far whose learning broke the controller's convergence condition (BELBIC:
  /// Theorem 1, summed over its units); 0 for controllers that do not learn.
  virtual std::uint64_t learningRateViolations() const { return 0; }
  /// Desired U1..U4 for one control period of `dt_s`. Allocation-free.
  virtual ControlInput compute(const ReferenceSample& reference, const QuadrotorState& measured,
                               double dt_s) = 0;
  /// The gains in the schema the registry reads (without the `controller` key).
  virtual YAML::Node gainsYaml() const = 0;
  /// An independent copy, learned state included (reset() it for a fresh controller).
  virtual std::unique_ptr<Controller> clone() const = 0;
};

/// Builds a controller from its gains section. `where` names the source in error messages.
/// `nominal` is the model the controller designer knows (for the hover feed-forward only);
/// the plant may differ from it.
using ControllerFactory = std::function<std::unique_ptr<Controller>(
    const YAML::Node& gains, const std::string& where, const QuadrotorParams& nominal)>;

/// Names in the registry, sorted.
std::vector<std::string> controllerNames();
/// The same names joined by '|', as error messages and help texts list them.
std::string joinedControllerNames();
/// Throws std::invalid_argument "<where>: unknown controller 'name' (known: ...)" for a name
/// that is not in the registry.
void requireRegisteredController(const std::string& name, const std::string& where);

/// Throws std::invalid_argument for an unknown name or bad gains.
std::unique_ptr<Controller> makeController(const std::string& name, const YAML::Node& gains,
                                           const QuadrotorParams& nominal,
                                           const std::string& where = "gains");

/// How a fitted gains file was made (its optional `fit` section, written by `limbic tune`),
/// so the tuning protocol of every shipped controller can be read back and compared.
struct FitRecord {
  std::vector<std::string> scenarios;  ///< the training set
  int max_iterations = 0;              ///< the solver budget
  double effort_weight = 0.0;
  double relative_step = 0.0;
  std::string init;                    ///< the starting gains file
  std::vector<std::string> fixed;      ///< gains held at their start
  int iterations = 0;                  ///< solver iterations used
  std::string termination;
  double initial_cost = 0.0, final_cost = 0.0;

  static FitRecord fromYaml(const YAML::Node& node, const std::string& where);
  YAML::Node toYaml() const;
};

/// Contents of one gains file.
struct ControllerGains {
  std::string controller;  ///< registry name
  YAML::Node gains;        ///< the whole file but `fit`; sections per controller
  std::string source;      ///< path it was read from, for error messages
  std::optional<FitRecord> fit;
};

/// Reads a gains file; throws std::invalid_argument naming the file and field.
ControllerGains loadControllerGains(const std::string& path);
/// The shipped default gains of a registered controller (control/config/<name>_gains.yaml).
ControllerGains defaultControllerGains(const std::string& name);
/// Builds the controller a gains file describes.
std::unique_ptr<Controller> makeController(const ControllerGains& gains, const QuadrotorParams& nominal);
/// `controller`'s gains as the text of a gains file, in the schema `loadControllerGains` reads.
std::string controllerGainsYaml(const Controller& controller);

}  // namespace limbic
