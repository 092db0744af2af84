#pragma once
// A uniquely named scratch directory under the system temp directory, removed with everything in
// it when the object goes out of scope; and small text-file helpers for building broken inputs.

#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace fais_test {

class TempDir {
public:
  explicit TempDir(const std::string& tag) {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("fais_unit_" + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + tag);
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

private:
  std::filesystem::path path_;
};

inline std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("test fixture: cannot read " + file.string());
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void write_text(const std::filesystem::path& file, const std::string& text) {
  std::filesystem::create_directories(file.parent_path());
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  if (!out) throw std::runtime_error("test fixture: cannot write " + file.string());
  out << text;
}

/// 1-based line number of a byte offset in a text.
inline int line_at(const std::string& text, std::size_t offset) {
  int line = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) line += text[i] == '\n';
  return line;
}

/// Replaces the first occurrence of `needle` (which must exist) in a file and returns the line it
/// was on, so a test can check that an error names the edited line.
inline int replace_in_file(const std::filesystem::path& file, const std::string& needle, const std::string& with) {
  std::string text = read_text(file);
  const auto at = text.find(needle);
  if (at == std::string::npos) throw std::runtime_error("test fixture: '" + needle + "' not in " + file.string());
  const int line = line_at(text, at);
  text.replace(at, needle.size(), with);
  write_text(file, text);
  return line;
}

/// Line of the first occurrence of `needle` (which must exist) in a file.
inline int line_of(const std::filesystem::path& file, const std::string& needle, std::size_t from = 0) {
  const std::string text = read_text(file);
  const auto at = text.find(needle, from);
  if (at == std::string::npos) throw std::runtime_error("test fixture: '" + needle + "' not in " + file.string());
  return line_at(text, at);
}

}  // namespace fais_test
