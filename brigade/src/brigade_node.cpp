#include "fais/brigade/brigade_node.hpp"

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

#include "fais/agent/think_times.hpp"
#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/teams/teams.hpp"

namespace fais::brigade {

msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe) {
  msg::AgentCommand command = agent::rest_command(me, cycle, "brigade");
  switch (decision.action) {
    case Decision::Action::kMove:
      command.action(msg::ACTION_KIND_MOVE);
      command.path(decision.path);
      break;
    case Decision::Action::kExtinguish:
      command.action(msg::ACTION_KIND_EXTINGUISH);
      command.target(decision.target);
      command.water_l(decision.water_l);
      break;
    case Decision::Action::kRest:
      command.action(msg::ACTION_KIND_REST);
      break;
  }
  // Radio first: it reaches the whole team, voice only who is within range; what does not fit
  // the radio share goes by voice, still most useful first.
  agent::say(command, feedback, channels, subscribe);
  return command;
}

void add_brigade_options(CLI::App& app, BrigadeNodeOptions& o) {
  app.add_option("--strategy", o.strategy, "the team whose brigade this is (fais/teams: " + teams::names_text(teams::names(true)) + ")")
      ->check(CLI::IsMember(teams::names(true)));
  app.add_option("--station-config", o.station_config,
                 "the station's settings (station/station.cfg), for its own assignment when there is no station")
      ->check(CLI::ExistingFile);
  app.add_option("--config", o.config_file, "the brigade's settings (brigade/brigade.cfg; a fais.brigade.* key in the map's config wins)")
      ->check(CLI::ExistingFile);
  app.add_option("--without", o.without, "switch a module of its own assignment off (when there is no station): traffic, critical")
      ->check(CLI::Validator(
          [](std::string& module) -> std::string {
            if (module == "prediction") {
              return "a brigade's own assignment has no prediction (only the station runs the network); switch it off on the station";
            }
            return module == "traffic" || module == "critical" ? "" : "no module '" + module + "' of its own assignment (traffic, critical)";
          },
          "MODULE"));
  app.add_flag("--with-station", o.with_station, "a FAIS station runs: it keeps its share of the radio (fais.station.radio-share)");
  app.add_option("--want", o.wanted, "agent id to ask for (default: any free fire brigade)");
  app.add_option("--map", o.map_dir, "the run's map folder: its config (extinguishing, tank, comms)")->required();
  app.add_option("--seed", o.seed, "the run's seed");
  app.add_option("--report", o.report_file, "JSON report written at the end");
  app.add_option("--timeout", o.timeout_s, "seconds without a sense before giving up");
  transport::add_node_flags(app, o.flags);
}

struct BrigadeNode::State {
  Config config;
  agent::AgentLink link;
  std::optional<Brigade> brigade;
  Channels channels;
  int senses = 0;
  int planned_alone = 0;  ///< cycles it counted the station absent (its own planner's turn)
  std::map<std::string, int> plans;
  // What it headed for, each time its plan or target changed: the viewer draws missions from it
  // (the kernel's record has the commands, not the station's orders inside the messages).
  nlohmann::json targets = nlohmann::json::array();
  agent::ThinkTimes think_wall;
  agent::ThinkTimes think_cpu;
};

BrigadeNode::BrigadeNode(agent::Preloaded* preloaded) : preloaded_(preloaded), state_(std::make_unique<State>()) {}

BrigadeNode::~BrigadeNode() = default;

void BrigadeNode::configure(const BrigadeNodeOptions& options) {
  using namespace std::chrono_literals;
  options_ = options;
  State& s = *state_;
  // Every setting before the join: a bad file or key is an error at once, holding no agent.
  s.config = gis::load_map_config(options_.map_dir, options_.seed);
  const Config station_config = options_.station_config.empty() ? Config{} : Config::load(options_.station_config);
  const Config brigade_file = options_.config_file.empty() ? Config{} : Config::load(options_.config_file);
  BrigadeConfig brigade_config = BrigadeConfig::from(s.config, station_config, brigade_file);
  const teams::Team& team = teams::named(options_.strategy, "--strategy");
  if (!team.brigade) throw InputError("--strategy " + options_.strategy + ": its brigades are not brigade processes");
  brigade_config.team = *team.brigade;
  station::switch_off(brigade_config.local_missions, options_.without);
  agent::join_run(s.link, options_.flags, "brigade", options_.wanted, preloaded_, msg::AGENT_KIND_FIRE_BRIGADE,
                  [&] { return stop_.stopped(); });
  std::cout << "brigade: controls agent " << s.link.me << std::endl;
  s.brigade.emplace(s.link.world, *s.link.graph, s.link.me, brigade_config);
  s.channels = agent::channels_from(s.config, agent::radio_share(s.config, s.link.world, options_.with_station, false));
}

void BrigadeNode::run() {
  using Clock = std::chrono::steady_clock;
  State& s = *state_;
  std::pair<Plan, EntityId> last_target{Plan::kRest, kNoEntity};
  s.link.session->each_sense([&] { return stop_.stopped(); }, std::chrono::seconds(options_.timeout_s), [&](const msg::AgentSense& wire) {
    ++s.senses;
    const auto t0 = Clock::now();
    const double cpu0 = agent::thread_cpu_ms();
    const agent::Sense sense = agent::from_wire(wire);
    const Decision decision = s.brigade->think(sense);
    const auto command = to_command(s.link.me, sense.cycle, decision, s.brigade->feedback(decision), s.channels,
                                    sense.cycle <= agent::kSubscribeUntilCycle);
    s.think_wall.add(std::chrono::duration<double, std::milli>(Clock::now() - t0).count(), sense.cycle);
    s.think_cpu.add(agent::thread_cpu_ms() - cpu0, sense.cycle);
    s.link.session->send(command);
    if (s.brigade->station_absent()) ++s.planned_alone;
    ++s.plans[std::string(to_string(decision.plan))];
    if (std::pair(decision.plan, decision.target) != last_target) {
      last_target = {decision.plan, decision.target};
      s.targets.push_back({{"cycle", sense.cycle}, {"plan", to_string(decision.plan)}, {"target", decision.target}});
    }
    for (const auto& rule : decision.rules) std::cout << "brigade: cycle " << sense.cycle << ": core rule " << rule << std::endl;
  });
  if (!options_.report_file.empty()) std::ofstream(options_.report_file) << report().dump(2) << "\n";
  std::cout << "brigade: " << s.senses << " senses, rules " << nlohmann::json(s.brigade->rule_counts()).dump() << ", "
            << s.brigade->beliefs().messages_dropped() << " messages dropped\n";
}

nlohmann::json BrigadeNode::report() const {
  const State& s = *state_;
  nlohmann::json report;
  report["agent"] = s.link.me;
  report["strategy"] = options_.strategy;
  report["senses"] = s.senses;
  report["plans"] = s.plans;
  report["station_absent_cycles"] = s.planned_alone;
  report["targets"] = s.targets;
  report["rules"] = s.brigade ? s.brigade->rule_counts() : std::map<std::string, int>{};
  report["messages_decoded"] = s.brigade ? s.brigade->beliefs().messages_decoded() : 0;
  report["messages_dropped"] = s.brigade ? s.brigade->beliefs().messages_dropped() : 0;
  report["think_ms"] = s.think_wall.to_json();
  report["think_cpu_ms"] = s.think_cpu.to_json();
  report["foreign_senses"] = s.link.session ? s.link.session->foreign_senses() : 0;
  return report;
}

}  // namespace fais::brigade
