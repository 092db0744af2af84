#pragma once
// Helpers for multi-process tests: the executables of this build, a private DDS domain per test
// process, scratch folders, and log reading. Processes are fais::launch::Process (the launcher's
// own), so tests start children exactly as `fais run` does.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "fais/launch/process.hpp"

namespace fais_test {

/// A domain of its own: ctest runs test cases in parallel, each in its own process. 201..232
/// are free of fais_run's 1 + pid % 200 only by chance, so mix the pid into the whole range.
inline int private_domain() { return 1 + static_cast<int>(::getpid() % 232); }

inline std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

inline std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (!line.empty()) out.push_back(line);
  }
  return out;
}

/// A scratch folder removed with its contents at the end of the test.
class ScratchDir {
public:
  explicit ScratchDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("fais_e2e_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + tag);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::filesystem::path bundled_map(const std::string& name) { return std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / name; }

}  // namespace fais_test
