#pragma once
// Child processes of a run: start each FAIS process with its output in a log file, wait for
// exits against a deadline, and stop them all (SIGTERM, then SIGKILL after a grace period).
// Used by `fais run` and by the multi-process tests, so both start processes the same way.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace fais::launch {

/// How a child ended: its exit code, or the signal that killed it.
struct ExitStatus {
  int code = -1;   ///< exit code when exited normally, else -1
  int signal = 0;  ///< terminating signal, else 0
  bool ok() const { return signal == 0 && code == 0; }
  std::string describe() const;
};

/// Pipe ends a child gets as its stdin and stdout (-1: as without them).
struct ChildStdio {
  int in = -1;
  int out = -1;
};

/// One started process. Not copyable; the destructor kills a child still running.
class Process {
public:
  /// Starts `argv[0]` with `argv`; stdout and stderr go to `log` (appended) when given, else
  /// are inherited. `env` entries ("K=V") are added to the parent's environment. With
  /// `stdio.out`, only stderr goes to `log`.
  Process(std::string name, std::vector<std::string> argv, const std::optional<std::filesystem::path>& log = {},
          const std::vector<std::string>& env = {}, ChildStdio stdio = {});
  /// A process this one did not start but is the parent of now (a fork server's child, after
  /// the server exited: fork_server.hpp), handled like one it started.
  static Process adopt(std::string name, pid_t pid);
  ~Process();
  Process(const Process&) = delete;
  Process& operator=(const Process&) = delete;
  Process(Process&& other) noexcept;
  Process& operator=(Process&&) = delete;

  const std::string& name() const { return name_; }
  pid_t pid() const { return pid_; }
  /// Non-blocking: the exit status once the child has ended.
  std::optional<ExitStatus> poll();
  /// Waits until the child ends or the deadline passes.
  std::optional<ExitStatus> wait_until(std::chrono::steady_clock::time_point deadline);
  /// Sends a signal if still running.
  void signal(int sig);
  /// SIGTERM, then SIGKILL if it has not ended after `grace`. Returns how it ended.
  ExitStatus stop(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  /// stop() for many at once: SIGTERM to every one, then one grace for all (one by one, a full
  /// team's hundred stops outlast the caller's own grace). How each ended, in order.
  static std::vector<ExitStatus> stop_all(const std::vector<Process*>& processes, std::chrono::milliseconds grace = std::chrono::milliseconds(3000));

private:
  Process() = default;
  std::string name_;
  pid_t pid_ = -1;
  int pidfd_ = -1;
  std::optional<ExitStatus> status_;
};

/// Resolves a FAIS executable next to the running one (build/bin), so the launcher and the tests
/// start the binaries of the same build.
std::filesystem::path sibling_executable(const std::string& name);
/// The folder of the running executable.
std::filesystem::path executable_dir();

}  // namespace fais::launch
