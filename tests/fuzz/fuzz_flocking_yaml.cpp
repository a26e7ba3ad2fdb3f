// libFuzzer target: a flocking config (limbic::FlockConfig::load, then the 2-D and 3-D
// parameters and every controller built from it, as `flock --config` does) on arbitrary
// bytes. Expected rejection: std::invalid_argument.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "control/flock_controllers.h"
#include "control/flock_scenarios.h"
#include "tests/fuzz/fuzz_support.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = (limbic::fuzz::scratchDir("flocking") / "flocking.yaml").string();
  limbic::fuzz::writeInput(path, data, size);
  try {
    const limbic::FlockConfig config = limbic::FlockConfig::load(path);
    for (const int dimension : {2, 3}) {
      const limbic::FlockParams params = config.params(dimension);
      for (const std::string& name : limbic::flockControllerNames()) {
        limbic::makeFlockController(name, config.controllers(), params, path);
      }
    }
    config.quadrotorGainScale();
  } catch (const std::invalid_argument&) {
    // rejected, naming the file and field
  }
  return 0;
}
