#include "fais/station/station_node.hpp"

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

#include "fais/agent/session.hpp"
#include "fais/msg/kernel.h"
#include "fais/transport/topics.hpp"
#include "fais/agent/think_times.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/predict/radiation.hpp"
#include "fais/station/station.hpp"
#include "fais/teams/teams.hpp"

namespace fais::station {

StationCommand to_command(EntityId me, int cycle, const std::vector<agent::Mission>& missions, const agent::Channels& channels,
                          bool subscribe, std::size_t new_missions) {
  StationCommand out{agent::rest_command(me, cycle, "station"), {}};
  const std::size_t presence = std::min(new_missions, missions.size());
  std::vector<agent::Record> records(missions.begin(), missions.begin() + static_cast<std::ptrdiff_t>(presence));
  // After the new missions, and every cycle: that the station is there. Brigades that hear
  // nothing from it for a while assign themselves (brigade.hpp, local_assignment); copies said
  // again come after it, so they never crowd it out.
  records.emplace_back(agent::AgentReport{me, me, 0, 10000, 0, agent::Activity::kIdle, kNoEntity, cycle});
  records.insert(records.end(), missions.begin() + static_cast<std::ptrdiff_t>(presence), missions.end());
  // A centre's voice is dropped by the kernel (rcrs-model.md 4): missions go by radio only.
  agent::Channels radio_only = channels;
  radio_only.voice.channel = -1;
  for (const std::size_t i : agent::say(out.command, records, radio_only, subscribe)) {
    if (i < presence) out.unsent.push_back(missions[i]);
    if (i > presence) out.unsent.push_back(missions[i - 1]);
  }
  return out;
}

void add_station_options(CLI::App& app, StationNodeOptions& o) {
  app.add_option("--without", o.without, "switch a module off: traffic (traffic control), critical (the critical section), prediction")
      ->check(CLI::IsMember({"traffic", "critical", "prediction"}));
  app.add_option("--team", o.team, "the team whose station this is (fais/teams: " + teams::names_text(teams::names(false, true)) + ")")
      ->check(CLI::IsMember(teams::names(false, true)));
  app.add_option("--want", o.wanted, "agent id to ask for (default: any free fire station)");
  app.add_option("--map", o.map_dir, "the run's map folder: its config (extinguishing, tank, comms)")->required();
  app.add_option("--config", o.config_file, "the station's settings (station/station.cfg)")->required()->check(CLI::ExistingFile);
  app.add_option("--seed", o.seed, "the run's seed");
  app.add_option("--report", o.report_file, "JSON report written at the end");
  app.add_option("--cache", o.cache_dir, "view-factor cache folder, as the fire simulator's (prediction's radiation input; default: none)");
  app.add_option("--timeout", o.timeout_s, "seconds without a sense before giving up");
  transport::add_node_flags(app, o.flags);
}

/// FAIS-oracle's eyes (teams.hpp): every building's true state, from the kernel's world delta of
/// each cycle, folded into the station's sense as if it saw the whole city. The sense of cycle t
/// gets the truth after cycle t-1, as a sense does; it waits for that delta (deterministic runs),
/// at most a second, and counts the cycles it had to go without.
struct Oracle {
  explicit Oracle(transport::Participant& participant) : deltas(participant, [this] { arrived.notify(); }) {}
  transport::Wakeup arrived;  ///< before the reader, whose DDS thread notifies it
  transport::Reader<msg::WorldDelta> deltas;
  std::map<EntityId, agent::SeenBuilding> truth;
  int newest = 0;   ///< the last cycle whose delta was folded in
  int missed = 0;   ///< senses thought on without the previous cycle's delta

  void fold() {
    for (const msg::WorldDelta& d : deltas.take()) {
      for (const msg::BuildingState& b : d.buildings()) truth[b.id()] = {b.id(), b.fieryness(), static_cast<double>(b.temperature_c())};
      newest = std::max(newest, static_cast<int>(d.header().cycle()));
    }
  }
  void see_all(agent::Sense& sense) {
    fold();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (newest < sense.cycle - 1 && std::chrono::steady_clock::now() < deadline) {
      arrived.wait_until(deadline);
      fold();
    }
    if (newest < sense.cycle - 1) ++missed;
    std::map<EntityId, agent::SeenBuilding> seen;
    for (const auto& b : sense.buildings) seen[b.id] = b;  // its own eyes are as fresh
    for (const auto& [id, b] : truth) seen.try_emplace(id, b);
    sense.buildings.clear();
    for (auto& [id, b] : seen) sense.buildings.push_back(b);
  }
};

struct StationNode::State {
  Config config;
  agent::AgentLink link;
  std::optional<Oracle> oracle;
  std::optional<Station> station;
  std::shared_ptr<const predict::Predictor> predictor;
  std::filesystem::path networks;
  agent::Channels channels;
  int senses = 0;
  int said = 0;
  int unsaid = 0;
  int critical_cycles = 0;
  int advised = 0;
  int resaid = 0;  ///< missions in force said again (station.mission-resay)
  agent::ThinkTimes think_ms;
  agent::ThinkTimes think_cpu_ms;  ///< the same on this thread's CPU clock (the brigades' measure)
  std::vector<int> fires_known;  ///< by cycle: the burning buildings the station knew of
  std::vector<double> solve_iterations;
  std::map<std::string, int> solve_status;
};

StationNode::StationNode() : state_(std::make_unique<State>()) { keep_solver_memory(); }
StationNode::~StationNode() = default;

void StationNode::configure(const StationNodeOptions& options) {
  using namespace std::chrono_literals;
  using Clock = std::chrono::steady_clock;
  options_ = options;
  State& s = *state_;
  s.config = gis::load_map_config(options_.map_dir, options_.seed);
  const Config station_config = Config::load(options_.config_file);
  StationConfig settings = StationConfig::from(s.config, station_config);
  settings.team = teams::named(options_.team).station;
  switch_off(settings, options_.without);
  agent::join_run(s.link, options_.flags, "station", options_.wanted, nullptr, msg::AGENT_KIND_FIRE_STATION, [&] { return stop_.stopped(); });
  if (teams::named(options_.team).oracle) {
    s.oracle.emplace(*s.link.participant);
    std::cout << "station: ORACLE: this station reads every building's true state from kernel/world_delta (not a legal team)"
              << std::endl;
  }
  // The prediction module: loaded before the first cycle, so that a missing or mismatched
  // network is an error at start that names the file, never a silent fallback.
  if (settings.prediction && settings.team == teams::StationPolicy::kFais) {
    s.networks = settings.prediction_networks;
    // Set in a file, the path is that file's (Config::get_path); the built-in default is the settings file's.
    if (!station_config.contains("station.prediction.networks") && s.networks.is_relative()) {
      s.networks = options_.config_file.parent_path() / s.networks;
    }
    s.predictor = std::make_shared<const predict::Predictor>(predict::Predictor::load(s.networks));
  }
  std::cout << "station: controls agent " << s.link.me << " as team " << options_.team << "; prediction: "
            << (s.predictor ? "FANN networks from " + s.networks.lexically_normal().string() : std::string("off"));
  for (const auto& module : options_.without) std::cout << "; without " << module;
  std::cout << std::endl;
  s.station.emplace(s.link.world, *s.link.graph, s.link.me, settings);
  if (s.predictor) {
    // The networks' radiant inputs: the fire simulator's view factors for this map and seed.
    const auto t0 = Clock::now();
    s.station->set_predictor(s.predictor, predict::radiation_of(s.link.world, s.config, options_.seed.value_or(s.link.world.seed), options_.cache_dir));
    std::cout << "station: radiation table for prediction in " << std::chrono::duration<double, std::milli>(Clock::now() - t0).count()
              << " ms" << std::endl;
  }
  s.channels = agent::channels_from(s.config, agent::radio_share(s.config, s.link.world, true, true));
  std::cout << "station: radio budget " << s.channels.radio.budget.max_total_bytes << " bytes per cycle on channel "
            << s.channels.radio.channel << std::endl;
}

void StationNode::run() {
  State& s = *state_;
  Station& station = *s.station;
  s.link.session->each_sense([&] { return stop_.stopped(); }, std::chrono::seconds(options_.timeout_s), [&](const msg::AgentSense& wire) {
    ++s.senses;
    agent::Sense sense = agent::from_wire(wire);
    if (s.oracle) s.oracle->see_all(sense);
    const double cpu0 = agent::thread_cpu_ms();
    const auto missions = station.think(sense);
    const double cpu_ms = agent::thread_cpu_ms() - cpu0;
    auto command = to_command(s.link.me, sense.cycle, missions, s.channels, sense.cycle <= agent::kSubscribeUntilCycle,
                              static_cast<std::size_t>(std::max(0, station.last_cycle().missions)));
    station.unsent(command.unsent);
    s.link.session->send(command.command);
    const auto& c = station.last_cycle();
    s.think_ms.add(c.think_ms, c.cycle);
    s.think_cpu_ms.add(cpu_ms, c.cycle);
    if (c.cycle >= 0) {
      if (static_cast<std::size_t>(c.cycle) >= s.fires_known.size()) s.fires_known.resize(c.cycle + 1, 0);
      s.fires_known[c.cycle] = c.fires;
    }
    s.said += static_cast<int>(missions.size() - command.unsent.size());
    s.unsaid += static_cast<int>(command.unsent.size());
    if (c.critical) ++s.critical_cycles;
    if (!c.assignment.status.empty()) {
      ++s.solve_status[c.assignment.status];
      s.solve_iterations.push_back(c.assignment.iterations);
    }
    s.advised += c.advised;
    s.resaid += c.resaid;
    if (!missions.empty() || c.critical) {
      std::cout << "station: cycle " << c.cycle << ": " << c.fires << " fires known, " << c.free << " free brigades, " << c.candidates
                << " candidates, " << missions.size() - command.unsent.size() << " missions said";
      if (!command.unsent.empty()) std::cout << " (" << command.unsent.size() << " over the budget)";
      if (c.advised > 0) std::cout << ", " << c.advised << " told where to stand (traffic)";
      if (c.resaid > 0) std::cout << ", " << c.resaid << " in force said again";
      if (c.predicted_ignitions >= 0) std::cout << ", " << c.predicted_ignitions << " predicted to ignite within 3 cycles";
      if (c.critical) std::cout << ", critical section";
      if (!c.assignment.status.empty()) {
        std::cout << ", ipopt " << c.assignment.status << " in " << c.assignment.iterations << " iterations, " << c.assignment.pairs_solved
                  << " pairs, support " << c.assignment.support;
      }
      std::cout << ", " << c.think_ms << " ms" << std::endl;
    }
    for (const auto& m : missions) {
      if (m.stand == kNoEntity) continue;
      std::cout << "station: cycle " << c.cycle << ": brigade " << m.brigade << " jammed near building " << m.target << ": stand in "
                << m.stand << " until cycle " << m.until_cycle << std::endl;
    }
  });
  if (!options_.report_file.empty()) std::ofstream(options_.report_file) << report().dump(2) << "\n";
  std::cout << "station: " << s.senses << " senses, " << s.said << " missions said, " << s.unsaid << " over the budget; prediction "
            << (s.predictor ? "on" : "off") << std::endl;
}

nlohmann::json StationNode::report() const {
  const State& s = *state_;
  nlohmann::json report;
  report["agent"] = s.link.me;
  report["team"] = options_.team;
  report["senses"] = s.senses;
  report["missions_said"] = s.said;
  report["missions_over_budget"] = s.unsaid;
  report["critical_cycles"] = s.critical_cycles;
  report["traffic_advice"] = s.advised;
  report["missions_resaid"] = s.resaid;
  report["solves"] = s.solve_status;
  report["solve_iterations_median"] = agent::median_of(s.solve_iterations);
  report["think_ms"] = s.think_ms.to_json();
  report["think_cpu_ms"] = s.think_cpu_ms.to_json();
  report["fires_known_by_cycle"] = s.fires_known;  // index: cycle (fais report compares them with the fires burning)
  report["messages_decoded"] = s.station ? s.station->beliefs().messages_decoded() : 0;
  report["messages_dropped"] = s.station ? s.station->beliefs().messages_dropped() : 0;
  report["prediction"] = s.predictor ? s.networks.lexically_normal().string() : std::string("off");
  if (s.oracle) report["oracle_cycles_without_truth"] = s.oracle->missed;
  return report;
}

}  // namespace fais::station
