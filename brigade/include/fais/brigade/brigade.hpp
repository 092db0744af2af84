#pragma once
// The FAIS fire brigade's three layers (paper, section 4), DDS-free: each cycle a Sense goes in
// and a Decision comes out.
//   - Heuristic layer: path planning over roads believed open (road_knowledge.hpp), collision
//     detection (collision_detector.hpp), critical injury and water insufficiency (urges.hpp).
//   - Decision layer: obey the station's mission while it lasts; without one, the nearest fire the
//     brigade knows; with no fire known, wander: explore the city systematically.
//   - Core layer: a rule base (core_rules.hpp) that filters every decision for the special cases.
// Extinguishing: the water of each shot within the per-cycle limit and the tank, only on a
// building believed burning and within range.

#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/brigade/collision_detector.hpp"
#include "fais/brigade/mrl_hull.hpp"
#include "fais/brigade/moves.hpp"
#include "fais/brigade/policy.hpp"
#include "fais/agent/road_knowledge.hpp"
#include "fais/brigade/urges.hpp"
#include "fais/core/config.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/station/mission_planner.hpp"
#include "fais/teams/teams.hpp"

namespace fais::brigade {

using agent::RoadKnowledge;  // shared with the station (agents/core)

struct BrigadeConfig {
  /// Who decides (teams.hpp; B3's state is mrl_hull.hpp).
  teams::BrigadePolicy team = teams::BrigadePolicy::kFais;
  int extinguish_max_l = 1000;      ///< fire.extinguish.max-sum: water per brigade per cycle
  int extinguish_range_mm = 50000;  ///< fire.extinguish.max-distance
  int tank_max_l = 15000;           ///< fire.tank.maximum
  int sight_range_mm = 30000;       ///< perception.los.max-distance: what it sees of a building
  UrgeConfig urges;
  /// `fais.brigade.collision-detection` (on: the paper's heuristic layer), `.collision.strikes`,
  /// `.collision.block-cycles`.
  bool collision_detection = true;
  CollisionConfig collision;
  /// Without a station (none in the scenario, killed, or out of earshot: no radio), each FAIS
  /// brigade runs the station's mission planner (valuation, domains, the exact assignment) on its
  /// own world model and obeys its own answer (issue 13, item 8). Deterministic: brigades that
  /// know the same agree.
  bool local_assignment = true;
  /// Feedback at set intervals (paper, section 4.1): its own state and the fires it sees are said
  /// every this many cycles, and at once when what it does changes; news (what changed) always
  /// at once. `fais.brigade.feedback-interval` in the map's config; 1: every cycle.
  int feedback_interval = 1;
  /// `fais.brigade.relay-fires`: after its own news and state, the fires it believes burning on
  /// news at most this many cycles old that it does not see itself, freshest first, in what is
  /// left of its share (a brigade spraying from 30-50 m does not see its fire: line of sight is
  /// 30 m, the hose 50 m, so nobody repeats it and the station forgets nothing but learns little).
  /// 0: off.
  int relay_fires_cycles = 0;
  /// `fais.brigade.infernos-last`: its own choice (and its own assignment's) takes fieryness-3
  /// buildings only after every younger fire (B0's rule).
  bool infernos_last = false;
  /// `fais.brigade.planner`: bfs (the paper: fewest hops) or shortest (by length).
  RoadKnowledge::Planner planner = RoadKnowledge::Planner::kBfs;
  /// `fais.brigade.station-silence`: the station counts absent when nothing from it decoded for
  /// this many cycles (as long as the station counts a brigade unheard: station.report-max-age).
  int station_silence_cycles = 10;
  /// `fais.brigade.road-forget`: a road seen closed and not seen again for this many cycles is
  /// believed open (the scenario opens closed roads at given cycles: traffic.hpp).
  int road_forget_cycles = 20;
  /// `fais.brigade.rule.NAME: false` switches that core rule off (core_rules.hpp); listed here:
  /// the ones switched off.
  std::set<std::string> rules_off;
  /// `fais.brigade.rule.stale-shot-cycles`: the no-visible-fire rule's age of someone else's news.
  int stale_shot_cycles = 2;
  /// Its own planner's settings: the station's (station/station.cfg), its infernos-last rule.
  station::MissionConfig local_missions;
  /// B3 MRL-Hull's constants (the material ones from the map's resq-fire keys).
  MrlConfig mrl;
  /// From the map's config (resq-fire keys, rcrs-model.md 1.9, and any `fais.brigade.*` key),
  /// else `brigade_file` (brigade/brigade.cfg lists every key with its default), else the
  /// built-in default. `station_config`: the station's settings file (station/station.cfg), for
  /// the brigade's own assignment when there is no station; empty: the station's built-in defaults.
  static BrigadeConfig from(const Config& config, const Config& station_config = Config{}, const Config& brigade_file = Config{});
};

/// Every `fais.brigade.*` key BrigadeConfig::from reads (brigade/brigade.cfg lists each).
std::vector<std::string> brigade_keys();

std::string_view to_string(Plan plan);

class Brigade {
public:
  /// `world` and `graph` (of world.map) must outlive the brigade.
  Brigade(const World& world, const RoadGraph& graph, EntityId me, BrigadeConfig config = {});
  // Its layers hold references to its own beliefs and roads: it stays where it was made.
  Brigade(const Brigade&) = delete;
  Brigade& operator=(const Brigade&) = delete;

  Decision think(const agent::Sense& sense);

  const agent::AgentWorld& beliefs() const { return beliefs_; }
  const RoadKnowledge& roads() const { return roads_; }
  /// What the brigade should say this cycle, most useful first: what it saw that is news, then its
  /// own state (feedback to the station).
  std::vector<agent::Record> feedback(const Decision& decision);
  /// How often each core rule fired, by name.
  const std::map<std::string, int>& rule_counts() const { return rule_counts_; }

  // For the core rules (core_rules.cpp).
  /// The heuristic and decision layers' choice for the current beliefs.
  Decision decide();
  bool in_range(EntityId building) const { return moves_.in_range(building); }
  /// Puts back every edge collision detection removed (they are guesses about jams).
  void forget_blocked_edges() { roads_.forget_blocked_edges(); }
  /// Instead of `decision` (a shot at a building it cannot see): toward the nearest road from
  /// which it would see the target; a rest (no_path) when none can be reached.
  Decision look_closer(const Decision& decision) { return moves_.look_closer(decision); }
  /// Ignores the current mission from now on (the target-out rule); a new mission is obeyed.
  void drop_mission();
  /// The mission it follows: the station's, or its own assignment's when the station is absent.
  std::optional<agent::Mission> mission() const;
  /// It assigns itself this cycle (no station heard lately).
  bool station_absent() const { return station_absent_; }
  const BrigadeConfig& config() const { return config_; }

private:
  const World& world_;
  EntityId me_;
  BrigadeConfig config_;
  agent::AgentWorld beliefs_;
  RoadKnowledge roads_;
  Moves moves_;                          ///< the heuristic layer's options, over beliefs_ and roads_
  std::unique_ptr<Policy> policy_;       ///< a baseline team's decision layer; null: FAIS's own (decide)
  bool has_station_;                     ///< the scenario has a fire station
  CollisionDetector collisions_;
  std::vector<EntityId> last_path_;      ///< the move sent last cycle
  std::map<std::string, int> rule_counts_;
  std::optional<agent::Mission> dropped_;  ///< a mission the core layer dropped
  /// FAIS: the station's planner over its own beliefs and roads, run when there is no station.
  std::optional<station::MissionPlanner> planner_;
  bool station_absent_ = false;
  std::optional<agent::Activity> last_said_activity_;  ///< feedback: what it said it did last
};

}  // namespace fais::brigade
