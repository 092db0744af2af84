#pragma once
// The RoboCup Rescue server's config files: `key: value`, `key +: value` (append), `key = value`
// (the server's "additive" rule: appends too), `!include file`, `#` comments
// (rcrs-model.md 2.3, rescuecore2/config/Config.java). Every value remembers where it was set,
// so a value of the wrong type is reported with its file and line.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

namespace fais {

class Config {
public:
  /// Where a value was last set.
  struct Origin {
    std::string file;
    int line = 0;
  };

  /// Reads a config file and everything it includes (relative to the including file).
  /// Throws InputError naming the file and line of a missing include, an include cycle or a line
  /// that is not `key: value`.
  static Config load(const std::filesystem::path& file);

  /// Reads more files on top of this one, as the server does when given several.
  void merge_file(const std::filesystem::path& file);

  /// Every value of `other` on top of this one, with its origin (a map's config over a
  /// process's settings file: the map's keys win).
  void overlay(const Config& other);

  /// Sets a value from code (command-line overrides); origin names who set it.
  void set(const std::string& key, const std::string& value, const std::string& origin = "override");

  bool contains(const std::string& key) const { return values_.count(key) != 0; }
  std::optional<std::string> find(const std::string& key) const;
  std::optional<Origin> origin(const std::string& key) const;

  std::string get_string(const std::string& key, const std::string& fallback) const;
  /// A path value: a relative one is relative to the folder of the file that set it (so a file
  /// that includes another keeps that file's paths right); `fallback` is returned as it is.
  std::filesystem::path get_path(const std::string& key, const std::filesystem::path& fallback) const;
  /// The typed getters throw InputError "<file>:<line>: <key>: expected an integer, got 'x'".
  std::int64_t get_int(const std::string& key, std::int64_t fallback) const;
  double get_double(const std::string& key, double fallback) const;
  bool get_bool(const std::string& key, bool fallback) const;

  std::size_t size() const { return values_.size(); }
  /// Whether any key starts with `prefix` (which process a settings file speaks to).
  bool has_prefix(const std::string& prefix) const;
  /// Every file read, in order, so processes can log what they used.
  const std::vector<std::string>& files() const { return files_; }

private:
  struct Entry {
    std::string value;
    Origin origin;
  };
  void read(const std::filesystem::path& file, std::vector<std::filesystem::path>& stack);
  [[noreturn]] void wrong_type(const std::string& key, const Entry& e, const char* expected) const;

  std::unordered_map<std::string, Entry> values_;
  std::vector<std::string> files_;
};

}  // namespace fais
