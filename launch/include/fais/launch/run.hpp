#pragma once
// `./fais run`: bring up a run's processes, follow it, print progress and a clear end line,
// leave a run folder, and stop everything it started, also on Ctrl-C or when one process fails.
//
// A run folder (runs/<map>-<yyyymmdd-hhmmss>-<pid>/) holds run.json (options, domain, the
// processes with their command lines and exit status, the outcome) and one log per process.
// run.json is written at the start and rewritten at the end, so a crashed run still says what
// it was.

#include <filesystem>
#include <iosfwd>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/roles.hpp"

namespace fais::launch {

struct RunOptions : RunSettings {
  /// Process groups started elsewhere with `fais node` ("firesim", "agents"): not started here,
  /// but waited for by the kernel.
  std::vector<std::string> remote;
  std::vector<std::string> noise;          ///< --noise specs (faults.hpp)
  std::vector<std::string> kills;          ///< --kill specs
};

/// Runs the system and returns an exit code (0 complete, 1 a process failed or timed out,
/// 2 bad input, 130 interrupted). Progress lines go to `out`; `stop` interrupts.
int run_system(const RunOptions& options, StopLatch& stop, std::ostream& out);

}  // namespace fais::launch
