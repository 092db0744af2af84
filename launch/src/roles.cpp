#include "fais/launch/roles.hpp"

#include <sys/resource.h>

#include <algorithm>

#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/comms_model.hpp"
#include "fais/kernel/kernel_config.hpp"
#include "fais/launch/faults.hpp"
#include "fais/process/process.hpp"
#include "fais/teams/teams.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"

namespace fais::launch {

RunContext make_run_context(const World& world, const RunSettings& settings) {
  if (settings.mode != "lockstep" && settings.mode != "realtime") {
    throw InputError("--mode: '" + settings.mode + "' is neither lockstep nor realtime");
  }
  RunContext run;
  run.bin_dir = executable_dir();
  run.map_dir = std::filesystem::absolute(settings.map_dir);
  if (settings.scenario) run.scenario = std::filesystem::absolute(*settings.scenario);
  run.seed = settings.seed.value_or(world.seed);
  run.domain = transport::domain_for_run(settings.domain);
  run.qos = std::filesystem::absolute(settings.qos_file.empty() ? transport::default_qos_file() : settings.qos_file);
  run.discovery_server = settings.discovery_server;
  run.udp_only = settings.udp_only;
  if (!settings.seats.empty()) run.seats = transport::seats_text(transport::parse_seats(settings.seats));
  run.log_level = settings.log_level;
  run.cycles = settings.cycles;
  run.mode = settings.mode;
  run.cache_dir = settings.cache_dir.empty() ? std::filesystem::path() : std::filesystem::absolute(settings.cache_dir);
  run.agents = team_agents(world, settings);  // refuses more agents than the scenario has
  for (const AgentStart& a : world.scenario.agents) {
    if ((settings.station || runs_station(settings)) && a.kind == AgentKind::kFireStation) run.stations.insert(a.id);
  }
  const teams::Team& team = teams::named(settings.team);
  for (const std::string& module : settings.without) {
    if (std::find(teams::modules().begin(), teams::modules().end(), module) == teams::modules().end()) {
      throw InputError("--without: '" + module + "' is not a module that can be switched off (" + teams::modules_text() + ")");
    }
    if (!team.has_modules) {
      throw InputError("--without " + module + ": only team " + teams::names_text(teams::names_with_modules()) + " has it (this run's team is " + settings.team + ")");
    }
  }
  run.without = settings.without;
  if (!settings.station_config.empty()) run.station_config = std::filesystem::absolute(settings.station_config);
  if (!settings.brigade_config.empty()) run.brigade_config = std::filesystem::absolute(settings.brigade_config);
  run.drop_data = parse_drops(settings.drops);
  run.team = settings.team;
  // Read once: process_argv needs it for every agent (100 of them at a full team).
  run.map_config = std::make_shared<const Config>(gis::load_map_config(run.map_dir, run.seed));
  run.start_by_ms = transport::unix_ms_now() + std::int64_t{settings.start_timeout_s} * 1000;
  return run;
}

gis::LoadOptions map_load_options(const RunSettings& settings, const std::function<void(const std::string&)>& say) {
  gis::LoadOptions load;
  load.scenario = settings.scenario;
  load.seed = settings.seed;
  load.notes = say;
  load.warnings = [say](const std::string& line) { say("warning: " + line); };
  return load;
}

std::string group_of(const std::string& process) { return process.starts_with("agent_") ? "agents" : process; }

std::vector<EntityId> first_brigades(const World& world, int n) {
  std::vector<EntityId> out;
  for (const auto& a : world.scenario.agents) {
    if ((n == kEveryBrigade || static_cast<int>(out.size()) < n) && a.kind == AgentKind::kFireBrigade) out.push_back(a.id);
  }
  if (n == kEveryBrigade) return out;
  if (static_cast<int>(out.size()) < n) {
    throw InputError("--agents " + std::to_string(n) + ": the scenario of " + world.map.name + " has only " +
                     std::to_string(out.size()) + " fire brigades");
  }
  return out;
}

int niceness_of(const std::string& process) { return process.starts_with("agent_") ? kAgentNiceness : 0; }

void apply_niceness(const std::string& process, int pid) {
  if (const int nice = niceness_of(process); nice != 0) ::setpriority(PRIO_PROCESS, static_cast<id_t>(pid), nice);
}

bool runs_station(const RunSettings& settings) {
  if (settings.agents == 0) return false;
  const teams::Team& team = teams::named(settings.team);
  return team.station != teams::StationPolicy::kNone && !settings.without.contains("station");
}

bool has_team_station(const RunContext& run) {
  return !run.stations.empty() && teams::named(run.team).station != teams::StationPolicy::kNone;
}

std::vector<EntityId> team_agents(const World& world, const RunSettings& settings) {
  std::vector<EntityId> out = first_brigades(world, settings.agents);
  if (settings.station || runs_station(settings)) {
    for (const auto& a : world.scenario.agents) {
      if (a.kind == AgentKind::kFireStation) out.push_back(a.id);
    }
  }
  return out;
}

FlowLimit agent_flow_limit(const Config& config, const std::string& mode) {
  // What one agent may say in a cycle (rcrs-model.md 4): every voice channel's messages.max x
  // messages.size and every radio channel's bandwidth, plus the command it rides on.
  constexpr std::int64_t kCommandBytes = 2048;  // a move of ~400 areas, the header, CDR and RTPS overhead
  const kernel::CommsConfig comms = kernel::CommsConfig::from(config);
  std::int64_t per_cycle = kCommandBytes;
  for (const auto& ch : comms.channels) {
    per_cycle += ch.type == kernel::ChannelType::kVoice ? ch.max_messages * ch.max_message_bytes : ch.bandwidth_bytes;
  }
  const int think_ms = kernel::KernelConfig::from(config).think_time_ms;
  // Twice a cycle's budget per period: headroom for a repair or a late-cycle burst. Realtime cycles
  // last the think time; lockstep cycles end as soon as every agent answered (~8 ms on sakae,
  // 120 cycles/s), so there the period is a twentieth of it, which bounds a runaway agent at 40
  // cycles' budget per think time without slowing honest agents.
  const std::int64_t period = mode == "realtime" ? think_ms : std::max(1, think_ms / 20);
  return {2 * per_cycle, period};
}

std::filesystem::path drop_report_file(const RunContext& run, const std::string& process) {
  return run.dir / "drops" / (process + ".json");
}

std::string brigade_executable(const RunContext& run) { return std::string(teams::named(run.team).brigade_executable()); }

std::string agent_executable(const RunContext& run, EntityId agent) {
  if (!run.stations.contains(agent)) return brigade_executable(run);
  return has_team_station(run) ? "station" : "scripted_agent";
}

std::vector<std::string> fork_server_argv(const RunContext& run) {
  // The brigades' program: the station (a scripted agent until it exists) is exec'd.
  std::vector<std::string> argv = {(run.bin_dir / brigade_executable(run)).string(), "--fork-server", "--map", run.map_dir.string(), "--seed",
                                   std::to_string(run.seed)};
  if (run.scenario) argv.insert(argv.end(), {"--scenario", run.scenario->string()});
  return argv;
}

std::vector<std::string> process_argv(const RunContext& run, const std::string& process, bool restart) {
  const std::string exe =
      process.starts_with("agent_") ? agent_executable(run, static_cast<EntityId>(std::stoll(process.substr(6)))) : process;
  std::vector<std::string> argv = {(run.bin_dir / exe).string()};
  auto add = [&](std::initializer_list<std::string> more) { argv.insert(argv.end(), more); };

  if (process == "gis") {
    add({"--map", run.map_dir.string(), "--seed", std::to_string(run.seed)});
    if (run.scenario) add({"--scenario", run.scenario->string()});
  } else if (process == "kernel") {
    add({"--map", run.map_dir.string(), "--mode", run.mode, "--record", (run.dir / "run.sqlite").string(), "--summary",
         (run.dir / "summary.json").string(), "--seed", std::to_string(run.seed), "--simulators", "1", "--expect-agents",
         std::to_string(run.agents.size()), "--simulator-rejoin", std::to_string(run.simulator_rejoin_ms)});
    if (run.cycles) add({"--cycles", std::to_string(*run.cycles)});
    for (const auto& file : run.kernel_configs) add({"--config", file.string()});
  } else if (process == "firesim") {
    add({"--map", run.map_dir.string(), "--seed", std::to_string(run.seed), "--checkpoint", (run.dir / "firesim.checkpoint").string()});
    if (!run.cache_dir.empty()) add({"--cache", run.cache_dir.string()});
    if (restart) add({"--resume"});
    if (!restart && run.firesim_crash_after_update) add({"--crash-after-update", std::to_string(*run.firesim_crash_after_update)});
  } else if (process.starts_with("agent_") && exe == "station") {
    const std::string id = process.substr(6);
    add({"--team", run.team, "--want", id, "--map", run.map_dir.string(), "--seed", std::to_string(run.seed), "--report",
         (run.dir / (process + ".json")).string(), "--config", run.station_config.string(), "--timeout", "120"});
    if (!run.cache_dir.empty()) add({"--cache", run.cache_dir.string()});
    for (const std::string& module : run.without) {
      if (module != "station") add({"--without", module});
    }
    const FlowLimit flow = agent_flow_limit(*run.map_config, run.mode);
    add({"--flow-limit", std::to_string(flow.bytes) + "/" + std::to_string(flow.period_ms)});
  } else if (process.starts_with("agent_") && exe == "brigade") {
    const std::string id = process.substr(6);
    add({"--strategy", run.team, "--want", id, "--map", run.map_dir.string(), "--seed", std::to_string(run.seed), "--report",
         (run.dir / (process + ".json")).string(), "--timeout", "120"});
    if (has_team_station(run)) add({"--with-station"});
    // Its own planner has no prediction (only the station runs the network).
    for (const std::string& module : run.without) {
      if (module != "station" && module != "prediction") add({"--without", module});
    }
    // Its own planner reads the station's settings (a FAIS brigade plans alone without a station).
    if (teams::named(run.team).brigade == teams::BrigadePolicy::kFais && !run.station_config.empty()) {
      add({"--station-config", run.station_config.string()});
    }
    if (!run.brigade_config.empty()) add({"--config", run.brigade_config.string()});
    const FlowLimit flow = agent_flow_limit(*run.map_config, run.mode);
    add({"--flow-limit", std::to_string(flow.bytes) + "/" + std::to_string(flow.period_ms)});
  } else if (process.starts_with("agent_")) {
    const std::string id = process.substr(6);
    // Spray as much as one brigade may per cycle, from as far as allowed (resq-fire.cfg).
    const Config& config = *run.map_config;
    if (run.stations.contains(static_cast<EntityId>(std::stoll(id)))) add({"--kind", "station"});
    add({"--want", id, "--seed", std::to_string(run.seed + static_cast<std::uint64_t>(std::stoll(id))), "--report",
         (run.dir / (process + ".json")).string(), "--spray", std::to_string(config.get_int("fire.extinguish.max-sum", 1000)),
         "--spray-range", std::to_string(config.get_int("fire.extinguish.max-distance", 50000)), "--timeout", "120"});
    const FlowLimit flow = agent_flow_limit(config, run.mode);
    add({"--flow-limit", std::to_string(flow.bytes) + "/" + std::to_string(flow.period_ms)});
  } else {
    throw InputError("no process called '" + process + "' (gis, kernel, firesim, agent_<id>)");
  }

  add({"--domain", std::to_string(run.domain), "--qos", run.qos.string(), "--log-level", run.log_level});
  // A restart (--kill) comes after the start deadline may have passed: it keeps its own.
  if (process != "gis" && !restart) add({"--start-by", std::to_string(run.start_by_ms)});
  if (!run.discovery_server.empty()) add({"--discovery-server", run.discovery_server});
  if (!run.seats.empty()) add({"--seats", run.seats});
  if (restart || run.udp_only) add({"--udp-only"});
  if (auto it = run.drop_data.find(group_of(process)); it != run.drop_data.end() && it->second > 0) {
    // Each process draws its own drops: seeded by the run and the process name.
    std::uint64_t seed = 1469598103934665603ull ^ run.seed;  // FNV-1a over the name: stable everywhere
    for (const char c : process) seed = (seed ^ static_cast<unsigned char>(c)) * 1099511628211ull;
    add({"--drop-data", std::to_string(it->second), "--drop-seed", std::to_string(seed), "--drop-report",
         drop_report_file(run, process).string()});
  }
  return argv;
}

}  // namespace fais::launch
