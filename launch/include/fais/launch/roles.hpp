#pragma once
// The processes of a run and their command lines, built in one place for `fais run` (one host)
// and `fais node` (the processes a host contributes to a run started elsewhere): the same run
// gives every process the same flags wherever it runs, so a team across machines plays the
// run a single host would (same seed, same score).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"
#include "fais/gis/map_loader.hpp"

namespace fais::launch {

/// RunSettings::agents for every fire brigade of the scenario.
inline constexpr int kEveryBrigade = -1;

/// The options a run's processes are built from, the same for `fais run` and for every `fais node`
/// of that run: a node given other values plays a different run.
struct RunSettings {
  std::filesystem::path map_dir;                  ///< a RoboCup Rescue map folder
  std::optional<std::filesystem::path> scenario;  ///< replaces map/scenario.xml
  std::filesystem::path runs_dir = "runs";        ///< where run (and node) folders go
  std::filesystem::path cache_dir;                ///< the fire simulator's view-factor cache; empty: none
  std::filesystem::path qos_file;                 ///< empty: the loopback-only default
  std::optional<int> domain;                      ///< empty: $FAIS_DOMAIN, else 1 + pid % 200
  std::optional<std::uint64_t> seed;              ///< overrides the map's random.seed
  std::optional<int> cycles;                      ///< overrides kernel.timesteps
  std::string mode = "lockstep";                  ///< lockstep | realtime
  std::string log_level = "info";
  std::string discovery_server;                   ///< ADDRESS:PORT for every process; empty: the profile's discovery
  /// "simple": the profile's discovery (every participant finds the others itself); "hosted":
  /// fais run is the discovery server of its run on 127.0.0.1 and every process its client.
  std::string discovery = "simple";
  bool udp_only = false;                          ///< every process leaves shared memory out (tshark sees only UDP)
  /// The run's hub seats as fais run printed them (--seats, for fais node); empty: fais run picks
  /// them, a node uses the defaults.
  std::string seats;
  /// Brigades: the first N fire brigades of the scenario, played by `team`.
  /// -1 (the default): every fire brigade of the scenario, so a first `fais run` plays the whole
  /// team; 0: the fires alone.
  int agents = kEveryBrigade;
  /// Also the scenario's fire stations as scripted agents (--station) with the scripted team;
  /// teams fais and b2 run their station whenever they run brigades (runs_station).
  bool station = false;
  /// Modules switched off (--without): "station" (FAIS brigades alone).
  std::set<std::string> without;
  /// The FAIS station's settings file; empty: station/station.cfg in the source tree.
  std::filesystem::path station_config;
  /// The brigades' settings file (fais.brigade.* keys; the map's config wins); empty:
  /// brigade/brigade.cfg in the source tree.
  std::filesystem::path brigade_config;
  std::vector<std::string> drops;                 ///< --drop specs (faults.hpp)
  /// The run's one start-up deadline, from the launcher's start: every process it starts must
  /// have the map and have joined by then (--start-by), and the kernel starts at it with whoever
  /// joined. A full team of late joiners on 2 cores takes seconds, never minutes.
  int start_timeout_s = 120;
  /// Fork the scripted agents from one process that loaded the map (fork_server.hpp) instead of
  /// exec'ing each, which then pulls the whole map over DDS (--exec-agents). Restarted agents and
  /// a node's agents are always exec'd.
  bool fork_agents = true;
  /// Who plays the brigades: "scripted" (agents/scripted, the test team), or the brigade process
  /// (brigade/) as "fais", "b0" (Sample-Nearest) or "null" (never extinguishes). The fire station
  /// stays a scripted agent until the station exists.
  std::string team = "fais";
};

/// What every process of a run shares.
struct RunContext {
  std::filesystem::path bin_dir;                  ///< where the FAIS executables are (make_run_context: next to this one)
  std::filesystem::path map_dir;                  ///< absolute
  std::optional<std::filesystem::path> scenario;  ///< absolute; replaces map/scenario.xml
  std::filesystem::path dir;                      ///< this host's run folder: logs, record, reports, checkpoints
  std::filesystem::path cache_dir;                ///< view-factor cache; empty: none
  std::filesystem::path qos;                      ///< XML profile file
  std::string discovery_server;                   ///< ADDRESS:PORT, or empty
  bool udp_only = false;                          ///< every process leaves shared memory out (tshark sees UDP only)
  /// Where the hubs sit in discovery (transport::HubSeats), handed to every process (--seats).
  /// Empty: each process's default seats.
  std::string seats;
  int domain = 0;
  std::string log_level = "info";
  std::uint64_t seed = 0;
  std::optional<int> cycles;
  std::string mode = "lockstep";
  /// The agents of the run, which the kernel waits for: team_agents(world, settings).
  std::vector<EntityId> agents;
  std::set<EntityId> stations;                    ///< the run's fire station agents (scripted, or the team's station)
  std::filesystem::path station_config;           ///< RunSettings::station_config, absolute
  std::filesystem::path brigade_config;           ///< RunSettings::brigade_config, absolute
  /// Transport loss per process group ("gis", "kernel", "firesim", "agents"), percent of DATA.
  std::map<std::string, int> drop_data;
  std::vector<std::filesystem::path> kernel_configs;  ///< cfg overlays for the kernel (--noise)
  int simulator_rejoin_ms = 60000;
  /// The start-up deadline as Unix time in ms (settings.start_timeout_s from make_run_context),
  /// given to every process as --start-by.
  std::int64_t start_by_ms = 0;
  std::shared_ptr<const Config> map_config;        ///< the map's config with the run's seed
  std::optional<int> firesim_crash_after_update;  ///< --kill firesim@N:after-update: its first run crashes there
  std::string team = "fais";                      ///< RunSettings::team
  std::set<std::string> without;                  ///< RunSettings::without
};

/// The team's own station runs: teams fais (unless --without station) and b2, with brigades.
bool runs_station(const RunSettings& settings);
/// The run has a station process of its team (the `station` executable, not a scripted one).
bool has_team_station(const RunContext& run);

/// The context of a run on `world` from `settings` (dir left empty: each host's own folder;
/// bin_dir the running executable's folder, build/bin).
/// --seed is the map's random.seed for every process and every draw: the city's floors and
/// materials (the gis is given it too), the fire, the kernel's comms noise and damage, the
/// scripted agents, transport loss. Throws InputError.
RunContext make_run_context(const World& world, const RunSettings& settings);

/// How `fais run` and `fais node` load the map folder: the settings' scenario and seed, notes and
/// warnings to `say` (warnings prefixed "warning: ").
gis::LoadOptions map_load_options(const RunSettings& settings, const std::function<void(const std::string&)>& say);

/// The group a process belongs to for --drop and --remote: "agents" for agent_<id>, else its name.
std::string group_of(const std::string& process);

/// The brigades' ids: the first `n` fire brigades of the scenario (kEveryBrigade: all). InputError if fewer.
std::vector<EntityId> first_brigades(const World& world, int n);

/// The niceness a run gives `process`: agents 10, everything else 0 (as started). The gis, kernel
/// and fire simulator are the run's serial path: a full team of agents starting at once on 2 cores
/// kept the kernel from draining its discovery traffic (an 8 MB backlog, heartbeat storms). kobe,
/// 60 brigades + station: launch to cycle 1 7.6-10.4 s at 0, 5.9-6.4 s at 10 or 19.
inline constexpr int kAgentNiceness = 10;
int niceness_of(const std::string& process);
/// Sets `pid`'s niceness to niceness_of(process) (raising one's own child's is never refused).
void apply_niceness(const std::string& process, int pid);
/// The agent processes of a run: first_brigades(settings.agents), then with --station or
/// runs_station every fire station of the scenario.
std::vector<EntityId> team_agents(const World& world, const RunSettings& settings);

/// The command line of one process: "gis", "kernel", "firesim" or "agent_<id>". `restart`:
/// started again after a kill (the fire simulator resumes from its checkpoint; every restarted
/// process leaves shared memory out, which Fast DDS 2.9 can leave deaf after a SIGKILL).
std::vector<std::string> process_argv(const RunContext& run, const std::string& process, bool restart = false);
/// The command line of the agents' fork server: the agent executable with --fork-server and the
/// gis's map, scenario and seed, so it loads the world the gis serves.
std::vector<std::string> fork_server_argv(const RunContext& run);
/// The executable of the run's brigades: "brigade" for team fais, b0 or null, else
/// "scripted_agent"; the fork server runs it.
std::string brigade_executable(const RunContext& run);
/// The executable an agent process runs: the brigades', or "scripted_agent" for a station.
std::string agent_executable(const RunContext& run, EntityId agent);

/// The flow controller of an agent's command writer (--flow-limit): bytes per period in ms.
struct FlowLimit {
  std::int64_t bytes = 0;
  std::int64_t period_ms = 0;
};
/// From the map's comms budget and think time (config), for `mode` (lockstep or realtime).
FlowLimit agent_flow_limit(const Config& config, const std::string& mode);

/// Where a process with --drop-data writes its counts (fais run reads them into run.json).
std::filesystem::path drop_report_file(const RunContext& run, const std::string& process);

}  // namespace fais::launch
