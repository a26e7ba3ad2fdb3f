// `limbic fly` and `limbic tune` through the command line: a diverging flight exits 3 with one
// stderr line per diverged flight and leaves no "nan" or "inf" in any file it writes; bad flags
// and files exit 2 with one line naming them and write nothing to --out.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

const std::string kSource = LIMBIC_SOURCE_DIR;

struct CommandRun {
  int exit_code = -1;
  std::vector<std::string> stderr_lines;
};

std::string readFile(const fs::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("limbic_fly_outputs_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string quoted(const std::string& arg) {
  std::string text = "'";
  for (char c : arg) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

CommandRun limbic(const std::vector<std::string>& args) {
  const fs::path err = fs::temp_directory_path() / "limbic_fly_outputs_stderr.txt";
  std::string command = quoted(LIMBIC_EXECUTABLE);
  for (const std::string& arg : args) command += " " + quoted(arg);
  command += " > /dev/null 2> " + quoted(err.string());
  const int status = std::system(command.c_str());
  CommandRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::istringstream lines(readFile(err));
  for (std::string line; std::getline(lines, line);) run.stderr_lines.push_back(line);
  return run;
}

/// OS4 with almost no roll inertia: every flight that rolls diverges.
std::string featherlightParams() {
  std::string text = readFile(kSource + "/control/config/os4_params.yaml");
  const std::string from = "ixx_kgm2: 7.5e-3";
  text.replace(text.find(from), from.size(), "ixx_kgm2: 1e-9");
  const fs::path path = fs::temp_directory_path() / "limbic_fly_outputs_featherlight.yaml";
  std::ofstream(path) << text;
  return path.string();
}

/// Files under `dir` with a standalone nan/inf token in any letter case ("-nan", "inf", "NaN").
std::vector<std::string> filesWithNonFiniteTokens(const fs::path& dir) {
  const std::regex token("(^|[^a-z])(nan|inf|infinity)([^a-z]|$)", std::regex::icase);
  std::vector<std::string> bad;
  for (const auto& entry : fs::recursive_directory_iterator(dir)) {
    if (entry.is_regular_file() && std::regex_search(readFile(entry.path()), token)) bad.push_back(entry.path());
  }
  return bad;
}

int countLinesContaining(const std::vector<std::string>& lines, const std::string& text) {
  int count = 0;
  for (const std::string& line : lines) count += line.find(text) != std::string::npos ? 1 : 0;
  return count;
}

int countOccurrences(const std::string& text, const std::string& what) {
  int count = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++count;
  return count;
}

TEST(FlyOutputs, TheTokenCheckFindsNonFiniteNumbers) {
  const fs::path dir = scratch("token_check");
  fs::create_directories(dir);
  std::ofstream(dir / "ok.csv") << "time_s,info,x\n0.1,,2\n";
  EXPECT_TRUE(filesWithNonFiniteTokens(dir).empty());
  std::ofstream(dir / "bad.csv") << "0.1,-NaN,2\n";
  std::ofstream(dir / "bad.json") << "{\"x\": Inf}\n";
  EXPECT_EQ(filesWithNonFiniteTokens(dir).size(), 2u);
}

TEST(FlyOutputs, DivergingScenarioFlightsSayWhenAndWriteOnlyFiniteNumbers) {
  const std::string params = featherlightParams();
  for (const std::string rotor_model : {"dc", "first-order"}) {
    const fs::path out = scratch("scenarios_" + rotor_model);
    const CommandRun run = limbic({"fly", "--scenario", "all", "--controller", "bel,pid", "--params", params,
                            "--rotor-model", rotor_model, "--out", out.string(), "--no-plots"});
    EXPECT_EQ(run.exit_code, 3) << rotor_model;
    EXPECT_TRUE(filesWithNonFiniteTokens(out).empty()) << filesWithNonFiniteTokens(out).front();
    int diverged_summaries = 0;
    for (const auto& entry : fs::recursive_directory_iterator(out)) {
      if (entry.path().filename() == "summary.json") {
        diverged_summaries += countOccurrences(readFile(entry.path()), "\"diverged\": true");
      }
    }
    EXPECT_GT(diverged_summaries, 0) << rotor_model;
    EXPECT_EQ(countLinesContaining(run.stderr_lines, "diverged at t = "), diverged_summaries) << rotor_model;
    EXPECT_EQ(countLinesContaining(run.stderr_lines, "metrics cover the first"), diverged_summaries);
    EXPECT_EQ(countOccurrences(readFile(out / "table.json"), "\"diverged\": true"), diverged_summaries);
    EXPECT_NE(readFile(out / "table.csv").find(",diverged,diverged_at_s,"), std::string::npos);
  }
}

TEST(FlyOutputs, DivergingCoDesignFlightsSayWhenAndWriteOnlyFiniteNumbers) {
  const fs::path out = scratch("codesign");
  const CommandRun run = limbic({"fly", kSource + "/worlds/empty_room.yaml", "--controller", "bel,pid", "--params",
                          featherlightParams(), "--out", out.string(), "--no-plots"});
  EXPECT_EQ(run.exit_code, 3);
  EXPECT_TRUE(filesWithNonFiniteTokens(out).empty()) << filesWithNonFiniteTokens(out).front();
  const std::string summary = readFile(out / "summary.json");
  EXPECT_EQ(countOccurrences(summary, "\"diverged\": true"), 2);
  // The diverged part is not flown, so it cannot fake a collision.
  EXPECT_EQ(countOccurrences(summary, "\"collided\": false"), 2);
  EXPECT_EQ(countLinesContaining(run.stderr_lines, "diverged at t = "), 2);
}

struct BadInput {
  std::vector<std::string> args;  ///< after the command and before --out
  std::string names;              ///< what the one stderr line must name
};

std::vector<BadInput> badInputs() {
  const std::string pid = kSource + "/control/config/pid_gains.yaml";
  const std::string takeoff[] = {"fly", "--scenario", "takeoff", "--controller", "pid", "--no-plots"};
  const auto fly = [&takeoff](std::vector<std::string> extra) {
    std::vector<std::string> args(std::begin(takeoff), std::end(takeoff));
    args.insert(args.end(), extra.begin(), extra.end());
    return args;
  };
  return {
      {{"fly", "--scenario", "takeoff", "--controller", "bel,,pid", "--no-plots"}, "--controller"},
      {{"fly", "--scenario", "takeoff", "--controller", "pid,pid", "--no-plots"}, "--controller"},
      {{"fly", "--scenario", "takeoff", "--controller", "lqr", "--no-plots"}, "--controller"},
      {fly({"--seed", "-1"}), "--seed"},
      {fly({"--seed", "18446744073709551616"}), "--seed"},
      {fly({"--physics-rate", "nan"}), "--physics-rate"},
      {fly({"--physics-rate", "1e308"}), "--physics-rate"},
      {fly({"--control-rate", "0"}), "--control-rate"},
      {fly({"--control-rate", "-inf"}), "--control-rate"},
      {fly({"--physics-rate", "150"}), "--physics-rate"},
      {fly({"--gains", "/dev/null"}), "/dev/null"},
      {fly({"--gains", fs::temp_directory_path().string()}), "is a directory"},
      {fly({"--gains", pid, "--gains", pid}), "--gains"},
      {fly({"--params", fs::temp_directory_path().string()}), "is a directory"},
      {fly({"--query", "diagonal"}), "--query"},
      {{"fly", "--scenario", "hover", "--controller", "pid"}, "--scenario"},
      {{"tune", "--controller", "pid", "--scenario", "takeoff,,square"}, "--scenario"},
      {{"tune", "--controller", "pid", "--scenario", "takeoff", "--fix", "altitude.ki,altitude.ki"}, "--fix"},
      {{"tune", "--controller", "pid", "--scenario", "takeoff", "--effort-weight", "inf"}, "--effort-weight"},
      {{"tune", "--controller", "pid", "--scenario", "takeoff", "--relative-step", "1e308"}, "--relative-step"},
      {{"tune", "--controller", "pid", "--scenario", "takeoff", "--max-iterations", "0"}, "--max-iterations"},
      {{"tune", "--controller", "lqr", "--scenario", "takeoff"}, "--controller"},
  };
}

TEST(FlyOutputs, BadInputsExit2WithOneLineNamingThemAndWriteNothing) {
  for (const BadInput& bad : badInputs()) {
    const fs::path out = scratch("bad_input");
    std::vector<std::string> args = bad.args;
    const bool tune = args.front() == "tune";
    args.insert(args.end(), {"--out", (tune ? out / "gains.yaml" : out).string()});
    std::string shown;
    for (const std::string& arg : bad.args) shown += arg + " ";
    const CommandRun run = limbic(args);
    EXPECT_EQ(run.exit_code, 2) << shown;
    ASSERT_EQ(run.stderr_lines.size(), 1u) << shown;
    EXPECT_NE(run.stderr_lines.front().find(bad.names), std::string::npos) << shown << "→ " << run.stderr_lines.front();
    EXPECT_FALSE(fs::exists(out)) << shown;
  }
}

TEST(FlyOutputs, AnOutPathThatCannotBeCreatedIsBadInput) {
  const fs::path file = scratch("out_is_a_file");
  std::ofstream(file) << "not a folder\n";
  for (const fs::path& out : {file, file / "below", fs::path("/proc/limbic_fly_outputs")}) {
    const CommandRun run = limbic({"fly", "--scenario", "takeoff", "--controller", "pid", "--out", out.string(), "--no-plots"});
    EXPECT_EQ(run.exit_code, 2) << out;
    ASSERT_EQ(run.stderr_lines.size(), 1u) << out;
    EXPECT_EQ(run.stderr_lines.front().rfind("limbic: error: --out: ", 0), 0u) << run.stderr_lines.front();
    const CommandRun tune = limbic({"tune", "--controller", "pid", "--scenario", "takeoff", "--out", (out / "gains.yaml").string()});
    EXPECT_EQ(tune.exit_code, 2) << out;
  }
  EXPECT_EQ(readFile(file), "not a folder\n");
}

}  // namespace
