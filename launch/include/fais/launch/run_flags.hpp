#pragma once
// The flags of a run's settings (roles.hpp RunSettings), shared by `fais run` and `fais node`:
// a node must be given the run's own values, so both take them under the same names. Header-only
// over CLI11, for the two mains.

#include <CLI/CLI.hpp>

#include <filesystem>

#include "fais/launch/roles.hpp"
#include "fais/teams/teams.hpp"

namespace fais::launch {

/// Adds --root, --map, --scenario, --runs, --seed, --cycles, --mode, --agents, --drop, --qos,
/// --domain, --log-level, --udp-only and --discovery-server. `node`: the help says each is the
/// run's value, and --map is required (a node has no default map).
inline void add_run_settings_flags(CLI::App& app, RunSettings& s, std::filesystem::path& root, bool node) {
  app.add_option("--root", root, "the FAIS source tree (set by ./fais)");
  auto* map = app.add_option("--map", s.map_dir, node ? "the run's map folder (a copy on this host)" : "map folder (default: the bundled kobe)");
  if (node) map->required();
  app.add_option("--scenario", s.scenario, node ? "the run's scenario file, if it has one" : "a scenario file instead of the map's map/scenario.xml")
      ->check(CLI::ExistingFile);
  app.add_option("--runs", s.runs_dir, "where run and node folders go (default: runs/ in the source tree)");
  app.add_option("--seed", s.seed, node ? "the run's --seed (default: the map's random.seed)" : "random seed (default: the map's random.seed)");
  app.add_option("--cycles", s.cycles, node ? "the run's --cycles (recorded only)" : "cycles to run (default: kernel.timesteps)")
      ->check(CLI::PositiveNumber);
  app.add_option("--mode", s.mode, node ? "the run's --mode" : "lockstep (default) or realtime")->check(CLI::IsMember({"lockstep", "realtime"}));
  app.add_option("--agents", s.agents,
                 node ? "the run's --agents N: its brigades are the scenario's first N (default: every one, as fais run's)"
                      : "brigades to run: the scenario's first N fire brigades, played by --team (default: every one; 0: the fires alone)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--station", s.station,
               node ? "the run's --station" : "also run the scenario's fire stations as scripted agents (a whole team with --agents)");
  app.add_option("--drop", s.drops,
                 "transport loss: [GROUP=]PERCENT of DATA dropped on send by gis, kernel, firesim or agents (default agents); repeatable");
  app.add_option("--qos", s.qos_file, "Fast DDS XML profile file (default: loopback only; across hosts: launch/qos/lan.xml)")
      ->check(CLI::ExistingFile);
  app.add_option("--domain", s.domain,
                 node ? "the run's DDS domain id (fais run prints it; default: $FAIS_DOMAIN)"
                      : "DDS domain id of the run (default: $FAIS_DOMAIN, else 1 + pid % 200)")
      ->check(CLI::Range(0, 232));
  app.add_option("--log-level", s.log_level, "trace, debug, info, warn, error or off");
  app.add_flag("--udp-only", s.udp_only, "every process leaves shared memory out (for tshark, which sees only UDP)");
  app.add_option("--discovery-server", s.discovery_server, "ADDRESS:PORT of a Fast DDS discovery server every process discovers through");
  if (node) {
    app.add_option("--seats", s.seats,
                   "the run's hub seats, as fais run printed them (\"hub seats ...\"; default: fais_run=3,firesim=2,gis=0,kernel=1)");
  }
  if (!node) {
    app.add_option("--discovery", s.discovery,
                   "simple (default: each participant finds the others, so DDS tools and other vendors see the run) or hosted "
                   "(fais run serves discovery on 127.0.0.1: a full team starts faster; tools need --discovery-server)")
        ->check(CLI::IsMember({"simple", "hosted"}));
  }
  if (!node) {
    app.add_flag("--exec-agents", [&s](std::int64_t) { s.fork_agents = false; },
                 "exec each scripted agent, each receiving the whole map over DDS, instead of forking them all from one "
                 "process that loaded it (the default: a full team starts in half the CPU)");
  }
  std::string team_help = "who plays the brigades (default fais):";
  for (const teams::Team& t : teams::all()) team_help += std::string(" ") + std::string(t.name) + " (" + std::string(t.description) + ");";
  team_help.back() = '.';
  app.add_option("--team", s.team, node ? "the run's --team" : team_help)->check(CLI::IsMember(teams::names()));
  app.add_option("--without", s.without,
                 node ? "the run's --without"
                      : "switch a module of team fais off (repeatable): station (FAIS brigades alone, each assigning itself), traffic "
                        "(traffic control), critical (the critical section), prediction (the station's FANN forecast)")
      ->check(CLI::IsMember(std::vector<std::string>(teams::modules().begin(), teams::modules().end())));
  app.add_option("--station-config", s.station_config, "the FAIS station's settings (default: station/station.cfg)")->check(CLI::ExistingFile);
  app.add_option("--brigade-config", s.brigade_config,
                 "the brigades' settings, fais.brigade.* keys (default: brigade/brigade.cfg; a key in the map's config wins)")
      ->check(CLI::ExistingFile);
  app.add_option("--start-timeout", s.start_timeout_s,
                 "seconds from now by which every process must have the map and have joined (one deadline for all; default 120)")
      ->check(CLI::PositiveNumber);
}

/// After parsing: the defaults that depend on --root.
inline void finish_run_settings(const CLI::App& app, RunSettings& s, const std::filesystem::path& root) {
  if (s.map_dir.empty()) s.map_dir = root / "maps" / "kobe";
  if (app.count("--runs") == 0) s.runs_dir = root / "runs";
  s.cache_dir = root / ".cache" / "view_factors";
  if (s.station_config.empty()) s.station_config = root / "station" / "station.cfg";
  if (s.brigade_config.empty()) s.brigade_config = root / "brigade" / "brigade.cfg";
}

}  // namespace fais::launch
