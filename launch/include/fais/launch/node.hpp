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

namespace fais::launch {

/// What `fais node` is told. The run's options must be the ones its `fais run` was given (map,
/// scenario, seed, agents, mode, domain, QoS, discovery server, drops), or the processes here
/// play a different run.
struct NodeOptions {
  std::filesystem::path map_dir;                  ///< the run's map folder, as a copy on this host
  std::optional<std::filesystem::path> scenario;  ///< replaces map/scenario.xml
  std::filesystem::path runs_dir = "runs";        ///< where node folders go
  std::filesystem::path cache_dir;                ///< the fire simulator's view-factor cache; empty: none
  std::filesystem::path qos_file;                 ///< empty: the loopback-only default
  std::optional<int> domain;                      ///< the run's domain; empty: $FAIS_DOMAIN, else an error
  std::optional<std::uint64_t> seed;              ///< the run's --seed; empty: the map's random.seed
  std::optional<int> cycles;                      ///< the run's --cycles (recorded; the kernel counts them)
  std::string mode = "lockstep";                  ///< the run's --mode (recorded; the kernel keeps time)
  std::string log_level = "info";
  std::string discovery_server;                   ///< ADDRESS:PORT; empty: the profile's discovery
  bool udp_only = false;                          ///< every process leaves shared memory out
  int agents = 0;                                 ///< the run's --agents: its scripted brigades
  std::vector<std::string> drops;                 ///< the run's --drop specs (faults.hpp)
  /// What to start here: "firesim", "agents" (all the run's scripted brigades) or "agent_<id>".
  std::vector<std::string> processes;
};

/// Starts the processes, waits until every one has ended (they end when the kernel shuts the run
/// down) and returns an exit code: 0 all ended with exit code 0, 1 one failed (the others are then
/// stopped), 130 interrupted by `stop`. Throws fais::InputError on bad options, before starting
/// anything. Progress lines ("[fais node] ...") go to `out`.
int run_node(const NodeOptions& options, StopLatch& stop, std::ostream& out);

}  // namespace fais::launch
