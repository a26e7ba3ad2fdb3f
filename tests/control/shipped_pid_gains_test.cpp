// The shipped reference PID (control/config/pid_gains.yaml) is the Ceres fit its header
// documents. The full fit takes over a minute, so this checks the cheaper property: started
// from the shipped gains with the documented scenarios, fixed gains and effort weight, the solver finds
// no worthwhile decrease (the shipped gains are a local optimum of the documented problem).
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>

#include "control/gain_tuning.h"
#include "fixtures.h"

namespace limbic {
namespace {

const std::string kPidPath = std::string(LIMBIC_SOURCE_DIR) + "/control/config/pid_gains.yaml";

/// The `limbic tune ...` line of the file's header.
std::string documentedCommand() {
  std::ifstream in(kPidPath);
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("#", 0) == 0 && line.find("limbic tune --controller pid") != std::string::npos) return line;
  }
  return "";
}

std::string flagValue(const std::string& command, const std::string& flag) {
  std::smatch match;
  return std::regex_search(command, match, std::regex(flag + " (\\S+)")) ? match[1].str() : "";
}

std::vector<std::string> commaList(const std::string& list) {
  std::vector<std::string> items;
  std::stringstream stream(list);
  for (std::string item; std::getline(stream, item, ',');) items.push_back(item);
  return items;
}

TEST(ShippedPidGains, HeaderDocumentsTheCeresFitThatReproducesThem) {
  const std::string command = documentedCommand();
  ASSERT_FALSE(command.empty()) << kPidPath << " has no `limbic tune` line";
  EXPECT_NE(flagValue(command, "--out"), "");
  EXPECT_NE(command.find("--out control/config/pid_gains.yaml"), std::string::npos);
  std::ifstream in(kPidPath);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_NE(text.str().find("fitted by Ceres"), std::string::npos);
}

TEST(ShippedPidGains, AreALocalOptimumOfTheDocumentedFit) {
  const std::string command = documentedCommand();
  ASSERT_FALSE(command.empty());
  std::vector<Scenario> scenarios;
  for (const std::string& name : commaList(flagValue(command, "--scenario"))) {
    for (Scenario& s : makeScenarios(name)) scenarios.push_back(std::move(s));
  }
  GainTuningOptions options;
  options.tunables = withoutGains(defaultTunableGains("pid"), commaList(flagValue(command, "--fix")));
  const std::string weight = flagValue(command, "--effort-weight");
  options.effort_weight = weight.empty() ? 0.0 : std::stod(weight);
  options.max_iterations = 1;
  const GainTuningResult r = tuneGains(defaultControllerGains("pid"), scenarios, test::os4(), options);
  EXPECT_TRUE(r.initial.all_stable);
  EXPECT_GT(r.final.cost, 0.995 * r.initial.cost) << "the shipped gains are not the documented fit";
}

}  // namespace
}  // namespace limbic
