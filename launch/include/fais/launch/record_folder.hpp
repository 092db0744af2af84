#pragma once
// The folder a launcher leaves behind (a run folder of `fais run`, a node folder of `fais node`)
// and its JSON record, rewritten whole at every change: written to a temporary file, then
// renamed, so a crash never leaves a half-written record.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace fais::launch {

/// The local time formatted with std::put_time's `format`.
std::string local_time(const char* format);

class RecordFolder {
public:
  /// Creates `runs_dir`/`stem`-<yyyymmdd-hhmmss>-<pid>/, whose record is `file` (e.g. "run.json").
  /// Throws InputError when the folder cannot be created.
  RecordFolder(const std::filesystem::path& runs_dir, const std::string& stem, std::string file);
  const std::filesystem::path& dir() const { return dir_; }
  nlohmann::json& data() { return data_; }
  void save();
  /// The end of a launcher's record: the transport drops, status, exit code, duration and end
  /// time, saved; returns the end line "<what> finished|FAILED in S s: <outcome>; record <dir>".
  std::string finish(const std::string& what, const std::string& outcome, int exit_code, double seconds);
  /// "NAME HOW (STATUS): ITS LAST ERROR LINE; see its log in DIR": a child process of this folder
  /// that ended or failed (its log NAME.log here), with why, from the last line of its log that
  /// says "error:" (a hub that could not take its seat says so there, issue 24).
  std::string child_failure(const std::string& name, const std::string& how, const std::string& status) const;
  /// Reads the --drop-report files of the folder's drops/ into one object by process (an
  /// unreadable one says so), or nullopt when there is no drops/ folder.
  std::optional<nlohmann::json> transport_drops() const;

private:
  std::filesystem::path dir_;
  std::string file_;
  nlohmann::json data_;
};

}  // namespace fais::launch
