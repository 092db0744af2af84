#pragma once
// A fork server for a full team's agent processes. Exec'ing 60-100 agents on 2 cores made each
// pay the dynamic linker (~25 ms of CPU) and pull and decode the whole map over DDS (~40 ms),
// ~7 s of CPU before the first cycle (issue 11). One process loads the map folder once, DDS-free
// and single-threaded, and forks every agent from that state: each child starts with the map in
// memory (shared copy-on-write) and only checks it against the gis's digest over DDS.
//
// Protocol over two pipes (the server's stdin and stdout): one request per line, the child's log
// file then its argv, tab-separated; the server answers each with the child's pid, or
// "error: ..." when it cannot fork. The server exits when its stdin ends, and its children then
// become children of the nearest subreaper: the launcher (become_subreaper()), which waits for
// them like any child it started itself.

#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fais/process/process.hpp"

namespace fais::launch {

/// The server's own command line, which each child overwrites with its argv so that ps, top and
/// /proc/PID/cmdline show the agent, not the server (as setproctitle does).
struct ServerArgs {
  int argc = 0;
  char** argv = nullptr;
};

/// Runs one child per request read from `in_fd`, answering on `out_fd`, until `in_fd` ends.
/// Each child leads its own process group (as Process children do), has stdout and stderr
/// appended to its log, is named after its log file (agent_36540.log: comm "agent_36540"),
/// runs `child_main(argv)` and exits with its result. Call it before any thread or DDS
/// participant exists in the process: a child keeps only the forking thread.
int serve_forks(int in_fd, int out_fd, const std::function<int(std::vector<std::string>&)>& child_main, ServerArgs server = {});

/// Makes the calling process the subreaper of its descendants (PR_SET_CHILD_SUBREAPER): the
/// children of a fork server that exits are reparented to it, so it can wait for them.
void become_subreaper();

/// The launcher's end of a fork server.
class ForkClient {
public:
  /// Starts the server (`argv`, e.g. scripted_agent --fork-server --map ...), its own output in
  /// `log`. Requests may be sent at once; they wait in the pipe while the server loads.
  ForkClient(std::vector<std::string> argv, const std::filesystem::path& log);
  ~ForkClient();
  ForkClient(const ForkClient&) = delete;
  ForkClient& operator=(const ForkClient&) = delete;

  /// Forks a child running `argv` with its output in `log`: its pid. Throws Error when the
  /// server has gone (its log says why) or answers with an error, or an argument holds a tab
  /// or a newline.
  pid_t fork(const std::vector<std::string>& argv, const std::filesystem::path& log,
             std::chrono::steady_clock::time_point deadline);
  /// Ends the requests and waits for the server to exit: afterwards its children are the
  /// caller's (after become_subreaper()) and Process::adopt can wait for them.
  ExitStatus finish(std::chrono::steady_clock::time_point deadline);
  pid_t pid() const { return server_.pid(); }

private:
  // Before server_: its initialisation sets them.
  int requests_ = -1;  ///< write end of the server's stdin
  int answers_ = -1;   ///< read end of the server's stdout
  Process server_;
  std::string pending_;
};

}  // namespace fais::launch
