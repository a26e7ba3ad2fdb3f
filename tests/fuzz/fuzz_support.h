#pragma once
// Shared by the fuzz targets: the loaders take paths, so every input is written to a file in
// a scratch folder of this process (several fuzzers and replays may run at once).
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

namespace limbic::fuzz {

/// $TMPDIR/limbic_fuzz_<target>_<pid>, created on first use and removed at normal exit.
/// (After a crash it stays behind, with the input that crashed in it.)
inline const std::filesystem::path& scratchDir(const char* target) {
  struct Dir {
    std::filesystem::path path;
    explicit Dir(const char* name)
        : path(std::filesystem::temp_directory_path() /
               ("limbic_fuzz_" + std::string(name) + "_" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ignored;
      std::filesystem::remove_all(path, ignored);
    }
  };
  static const Dir dir(target);
  return dir.path;
}

/// Overwrites `path` with the input bytes.
inline void writeInput(const std::filesystem::path& path, const uint8_t* data, size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  if (!out) {
    std::fprintf(stderr, "fuzz: cannot write %s\n", path.c_str());
    std::abort();
  }
}

/// A broken promise of the code under test that no sanitizer sees: report and crash, so
/// that libFuzzer keeps the input.
[[noreturn]] inline void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

}  // namespace limbic::fuzz
