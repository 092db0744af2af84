#pragma once
// Every setting of a brigade process, from the map's config, brigade/brigade.cfg (every
// `fais.brigade.*` key with its default) and the station's file (for its own assignment).

#include <set>
#include <string>
#include <vector>

#include "fais/agent/road_knowledge.hpp"
#include "fais/brigade/collision_detector.hpp"
#include "fais/brigade/fire_search.hpp"
#include "fais/brigade/mrl_hull.hpp"
#include "fais/brigade/urges.hpp"
#include "fais/core/config.hpp"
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
  /// `fais.brigade.local-mission-cycles`: how long a mission of its own assignment lasts; 0: as
  /// the station's (station.mission-cycles). 10 while the station's are 5 (issue 27: shorter
  /// station missions paid on the rcr2019 suite; shorter own missions lost kobe-spread-none).
  int local_mission_cycles = 10;
  /// `fais.brigade.local-yield`: a mission from its own planner (no station heard) gives way to
  /// a known fire burning in hose range, or one the search's draw gives it that is fewer hops away
  /// than the mission's building (issue 27: an own mission, kept for station.mission-cycles, took
  /// brigades past new fires that B0 put out). A station's mission never gives way. Off.
  bool local_yield = false;
  /// `fais.brigade.hydrant-held-cycles`: a hydrant fills only the lowest-id brigade on it
  /// (rcrs-model.md 1.9); a brigade resting on one whose tank has not risen for two cycles counts
  /// it held by another for this many cycles and refills elsewhere, or goes back to the fire if
  /// it has a useful shot left (issue 27: on NY1 FAIS brigades rested ~2 400 agent-cycles a run
  /// at held hydrants, many with water enough to fight). 0: wait as before.
  int hydrant_held_cycles = 0;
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
  /// `fais.brigade.search` and its `.per-fire`, `.revisit` (fire_search.hpp): a brigade with no
  /// mission searches its sector unless a known fire is in range or draws it. Off: the paper's
  /// wander mode (explore only while no fire is known).
  SearchConfig search;
  /// `fais.brigade.repeat-out`: with its state, the buildings it sees this cycle put out or burnt
  /// (fieryness 4-7) that it has not heard reported for 3 cycles (the ADF sample's
  /// MessageTool.sendInformationMessages): news is said once, and a brigade spraying out of sight
  /// or a station holding a mission would not learn that a fire is out. Off.
  bool repeat_out = false;
  /// `fais.brigade.infernos-last`: its own choice (and its own assignment's) takes fieryness-3
  /// buildings only after every younger fire (B0's rule). On since issue 27: FAIS put about half
  /// its water on infernos, where it does least, while young fires grew; the rcr2019 suite's
  /// tuning seeds left less damage with it (README, "Search").
  bool infernos_last = true;
  /// `fais.brigade.stand-in-sight`: walking to its own target, it makes for the nearest road
  /// within line of sight of the building (perception.los.max-distance), not merely within the
  /// hose's reach (fire.extinguish.max-distance, farther on 8 of the 10 maps), and only if none
  /// is reachable for one within reach. From the edge of reach it cannot see its fire or the
  /// neighbours it ignites; it sprays on others' news, which the no-visible-fire rule trusts
  /// for 2 cycles before it walks closer anyway. Off: the nearest road within reach.
  bool stand_in_sight = false;
  /// `fais.brigade.stand-in-sight.slack`: only if the way to a road in sight is at most this
  /// many areas longer than the way to the nearest road within reach; -1: however much longer.
  int stand_in_sight_slack = -1;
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
  /// `fais.brigade.rule.mop-up-temperature`: the mop-up rule sprays the building it sprayed
  /// last cycle again while it sees it put out but at least this warm (degrees); 0: off.
  double mop_up_temperature_c = 0;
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

}  // namespace fais::brigade
