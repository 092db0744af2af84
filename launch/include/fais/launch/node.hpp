#pragma once
// `./fais node`: the processes one host contributes to a run started elsewhere with
// `fais run --remote firesim,agents ...`. It builds the run's context as `fais run` does, from the
// same options (map, scenario, seed, agents, QoS, domain, drops), so every process it starts gets
// the command line it would get on the run's own host: the run plays as it would on one machine.
//
// A node folder (runs/<map>-node-<yyyymmdd-hhmmss>-<pid>/) holds node.json (options, host, the
// processes with their command lines and exit status, the outcome) and one log per process.
// node.json is written before the first process starts and rewritten at every change.

#include <cstdint>
#include <filesystem>
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/stop_signal.hpp"
#include "fais/launch/roles.hpp"

namespace fais::launch {

/// What `fais node` is told. The run's options must be the ones its `fais run` was given (map,
/// scenario, seed, agents, mode, domain, QoS, discovery server, drops), or the processes here
/// play a different run.
struct NodeOptions : RunSettings {
  /// What to start here: "firesim", "agents" (all the run's scripted brigades) or "agent_<id>".
  std::vector<std::string> processes;
};

/// Starts the processes, waits until every one has ended (they end when the kernel shuts the run
/// down) and returns an exit code: 0 all ended with exit code 0, 1 one failed (the others are then
/// stopped), 130 interrupted by `stop`. Throws fais::InputError on bad options, before starting
/// anything. Progress lines ("[fais node] ...") go to `out`.
int run_node(const NodeOptions& options, StopLatch& stop, std::ostream& out);

}  // namespace fais::launch
