// station: the FAIS fire station (the paper's section 5, fais/station/station.hpp) as its own
// process. It joins the kernel as the scenario's fire station, builds its world model from its
// senses and the brigades' feedback, and each cycle says missions to free brigades within its
// share of the radio. At the end it writes a JSON report: missions said and left unsaid, the
// assignment's solve times, the critical section's cycles.
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "fais/agent/session.hpp"
#include "fais/agent/think_times.hpp"
#include "fais/agent/wire.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/predict/radiation.hpp"
#include "fais/station/station.hpp"
#include "fais/station/station_node.hpp"
#include "fais/teams/teams.hpp"
#include "fais/transport/node_flags.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

using fais::agent::kSubscribeUntilCycle;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int station_main(int argc, char** argv) {
  fais::station::keep_solver_memory();
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"station: the FAIS fire station (valuation, domains, Ipopt mission assignment)", "station"};
  fais::transport::NodeFlags flags;
  int wanted = -1;
  std::filesystem::path map_dir;
  std::filesystem::path station_config_file;
  std::optional<std::uint64_t> seed;
  std::filesystem::path report_file;
  int timeout_s = 120;
  std::string team = "fais";
  std::vector<std::string> without;
  app.add_option("--without", without, "switch a module off: traffic (traffic control), critical (the critical section)")
      ->check(CLI::IsMember({"traffic", "critical", "prediction"}));
  app.add_option("--team", team, "the team whose station this is (fais/teams: " + fais::teams::names_text(fais::teams::names(false, true)) + ")")
      ->check(CLI::IsMember(fais::teams::names(false, true)));
  app.add_option("--want", wanted, "agent id to ask for (default: any free fire station)");
  app.add_option("--map", map_dir, "the run's map folder: its config (extinguishing, tank, comms)")->required();
  app.add_option("--config", station_config_file, "the station's settings (station/station.cfg)")->required()->check(CLI::ExistingFile);
  app.add_option("--seed", seed, "the run's seed");
  app.add_option("--report", report_file, "JSON report written at the end");
  std::filesystem::path cache_dir;
  app.add_option("--cache", cache_dir, "view-factor cache folder, as the fire simulator's (prediction's radiation input; default: none)");
  app.add_option("--timeout", timeout_s, "seconds without a sense before giving up");
  fais::transport::add_node_flags(app, flags);
  return fais::transport::guarded_main(app, argc, argv, [&] {
    const fais::Config config = fais::gis::load_map_config(map_dir, seed);
    const fais::Config station_config = fais::Config::load(station_config_file);
    fais::station::StationConfig settings = fais::station::StationConfig::from(config, station_config);
    settings.team = fais::teams::named(team).station;
    fais::station::switch_off(settings, without);
    fais::transport::Participant participant(flags.participant("station"));
    fais::agent::Session session(participant, "station", wanted);
    const fais::agent::Joined joined = fais::agent::start_agent(participant, session, nullptr, fais::msg::AGENT_KIND_FIRE_STATION, "station",
                                                                flags.start_deadline(60s), [&] { return stop.stopped(); });
    const fais::World& world = joined.world;
    const fais::EntityId me = joined.me;
    const fais::RoadGraph graph(world.map);
    // The prediction module: loaded before the first cycle, so that a missing or mismatched
    // network is an error at start that names the file, never a silent fallback.
    std::shared_ptr<const fais::predict::Predictor> predictor;
    std::filesystem::path networks;
    if (settings.prediction && settings.team == fais::teams::StationPolicy::kFais) {
      networks = settings.prediction_networks;
      if (networks.is_relative()) networks = station_config_file.parent_path() / networks;
      predictor = std::make_shared<const fais::predict::Predictor>(fais::predict::Predictor::load(networks));
    }
    std::cout << "station: controls agent " << me << " as team " << team << "; prediction: "
              << (predictor ? "FANN networks from " + networks.lexically_normal().string() : std::string("off"));
    for (const auto& module : without) std::cout << "; without " << module;
    std::cout << std::endl;

    fais::station::Station station(world, graph, me, settings);
    if (predictor) {
      // The networks' radiant inputs: the fire simulator's view factors for this map and seed.
      const auto t0 = Clock::now();
      station.set_predictor(predictor, fais::predict::radiation_of(world, config, seed.value_or(world.seed), cache_dir));
      std::cout << "station: radiation table for prediction in "
                << std::chrono::duration<double, std::milli>(Clock::now() - t0).count() << " ms" << std::endl;
    }
    const fais::agent::Channels channels = fais::agent::channels_from(config, fais::agent::radio_share(config, world, true, true));
    std::cout << "station: radio budget " << channels.radio.budget.max_total_bytes << " bytes per cycle on channel " << channels.radio.channel
              << std::endl;
    int senses = 0;
    int said = 0;
    int unsaid = 0;
    int critical_cycles = 0;
    int advised = 0;
    fais::agent::ThinkTimes think_ms;
    std::vector<double> solve_iterations;
    std::map<std::string, int> solve_status;
    session.each_sense([&] { return stop.stopped(); }, std::chrono::seconds(timeout_s), [&](const fais::msg::AgentSense& wire) {
        ++senses;
        const fais::agent::Sense sense = fais::agent::from_wire(wire);
        const auto missions = station.think(sense);
        auto command = fais::station::to_command(me, sense.cycle, missions, channels, sense.cycle <= kSubscribeUntilCycle);
        station.unsent(command.unsent);
        session.send(command.command);
        const auto& c = station.last_cycle();
        think_ms.add(c.think_ms, c.cycle);
        said += static_cast<int>(missions.size() - command.unsent.size());
        unsaid += static_cast<int>(command.unsent.size());
        if (c.critical) ++critical_cycles;
        if (!c.assignment.status.empty()) {
          ++solve_status[c.assignment.status];
          solve_iterations.push_back(c.assignment.iterations);
        }
        advised += c.advised;
        if (!missions.empty() || c.critical) {
          std::cout << "station: cycle " << c.cycle << ": " << c.fires << " fires known, " << c.free << " free brigades, " << c.candidates
                    << " candidates, " << missions.size() - command.unsent.size() << " missions said";
          if (!command.unsent.empty()) std::cout << " (" << command.unsent.size() << " over the budget)";
          if (c.advised > 0) std::cout << ", " << c.advised << " told where to stand (traffic)";
          if (c.predicted_ignitions >= 0) std::cout << ", " << c.predicted_ignitions << " predicted to ignite within 3 cycles";
          if (c.critical) std::cout << ", critical section";
          if (!c.assignment.status.empty()) {
            std::cout << ", ipopt " << c.assignment.status << " in " << c.assignment.iterations << " iterations, " << c.assignment.pairs_solved
                      << " pairs, support " << c.assignment.support;
          }
          std::cout << ", " << c.think_ms << " ms" << std::endl;
        }
        for (const auto& m : missions) {
          if (m.stand == fais::kNoEntity) continue;
          std::cout << "station: cycle " << c.cycle << ": brigade " << m.brigade << " jammed near building " << m.target << ": stand in "
                    << m.stand << " until cycle " << m.until_cycle << std::endl;
        }
    });
    nlohmann::json report;
    report["agent"] = me;
    report["team"] = team;
    report["senses"] = senses;
    report["missions_said"] = said;
    report["missions_over_budget"] = unsaid;
    report["critical_cycles"] = critical_cycles;
    report["traffic_advice"] = advised;
    report["solves"] = solve_status;
    report["solve_iterations_median"] = median_of(solve_iterations);
    report["think_ms"] = think_ms.to_json();
    report["messages_decoded"] = station.beliefs().messages_decoded();
    report["messages_dropped"] = station.beliefs().messages_dropped();
    report["prediction"] = predictor ? networks.lexically_normal().string() : std::string("off");
    if (!report_file.empty()) std::ofstream(report_file) << report.dump(2) << "\n";
    std::cout << "station: " << senses << " senses, " << said << " missions said, " << unsaid << " over the budget; prediction " << (predictor ? "on" : "off")
              << std::endl;
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) { return station_main(argc, argv); }
