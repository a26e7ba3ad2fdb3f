#include <algorithm>
#include <iostream>
#include <string>
#include <thread>

#include "apps/commands.h"

namespace limbic::app {

CLI::Option* addSeedOption(CLI::App* command, std::uint64_t& seed, const std::string& help) {
  const CLI::Validator non_negative(
      [](std::string& text) {
        return text.find('-') == std::string::npos ? std::string()
                                                   : "must be an integer >= 0, got " + text;
      },
      "UINT");
  return command->add_option("--seed", seed, help)->check(non_negative)->capture_default_str();
}

int jobsForThisMachine(int requested) {
  const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (requested <= cores) return requested;
  std::cerr << "limbic: note: --jobs " << requested << " is more than the " << cores
            << " cores here; using " << cores << "\n";
  return cores;
}

}  // namespace limbic::app
