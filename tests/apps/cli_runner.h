#pragma once
// Runs the limbic executable as a user would (a shell command), for command-line tests.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace limbic::testing {

struct CommandRun {
  int exit_code = -1;  ///< -1 when the process did not exit normally (a crash)
  std::string stdout_text;
  std::vector<std::string> stderr_lines;
};

inline std::string readFile(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::string shellQuoted(const std::string& arg) {
  std::string text = "'";
  for (char c : arg) text += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return text + "'";
}

/// Runs `limbic args...` with stdin closed; `scratch` (created if missing) receives the
/// captured streams, so parallel tests need scratch folders of their own.
inline CommandRun runLimbic(const std::vector<std::string>& args,
                            const std::filesystem::path& scratch) {
  std::filesystem::create_directories(scratch);
  const std::filesystem::path out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  std::string command = shellQuoted(LIMBIC_EXECUTABLE);
  for (const std::string& arg : args) command += " " + shellQuoted(arg);
  command += " < /dev/null > " + shellQuoted(out.string()) + " 2> " + shellQuoted(err.string());
  const int status = std::system(command.c_str());
  CommandRun run;
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.stdout_text = readFile(out);
  std::istringstream lines(readFile(err));
  for (std::string line; std::getline(lines, line);) run.stderr_lines.push_back(line);
  return run;
}

/// Text files (CSV, JSON, markdown, logs, YAML) under `dir` with a standalone nan/inf token in
/// any letter case ("-nan", "inf", "NaN"); images are not text and are not read.
inline std::vector<std::string> filesWithNonFiniteTokens(const std::filesystem::path& dir) {
  static const std::set<std::string> kText = {".csv", ".json", ".md", ".log", ".yaml", ".txt"};
  const std::regex token("(^|[^a-z])(nan|inf|infinity)([^a-z]|$)", std::regex::icase);
  std::vector<std::string> bad;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file() || !kText.count(entry.path().extension().string())) continue;
    if (std::regex_search(readFile(entry.path()), token)) bad.push_back(entry.path().string());
  }
  return bad;
}

/// A folder unique to this process and name, emptied.
inline std::filesystem::path freshScratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() /
                                    ("limbic_cli_" + std::to_string(::getpid()) + "_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace limbic::testing
