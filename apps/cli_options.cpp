#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <string>
#include <thread>

#include "apps/commands.h"

namespace limbic::app {

std::shared_ptr<const World> loadWorld(const std::string& path) {
  if (!isatty(STDERR_FILENO)) return World::load(path);
  using Clock = std::chrono::steady_clock;
  const Clock::time_point started = Clock::now();
  bool reported = false;
  const auto seconds = [&started] {
    return std::chrono::duration<double>(Clock::now() - started).count();
  };
  const LoadProgress progress = [&](const std::string& stage) {
    if (seconds() < 1.0) return;
    std::cerr << "limbic: " << path << ": " << stage << " (" << std::fixed
              << std::setprecision(1) << seconds() << " s so far)\n";
    reported = true;
  };
  std::shared_ptr<const World> world = World::load(path, progress);
  if (reported) std::cerr << "limbic: " << path << ": loaded in " << seconds() << " s\n";
  return world;
}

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
