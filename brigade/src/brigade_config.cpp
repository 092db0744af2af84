#include "fais/brigade/brigade_config.hpp"

#include <algorithm>

#include "fais/brigade/core_rules.hpp"
#include "fais/core/error.hpp"

namespace fais::brigade {

BrigadeConfig BrigadeConfig::from(const Config& map_config, const Config& station_config, const Config& brigade_file) {
  // A fais.brigade.* key in the map's config wins over the brigade's file (README: switches are
  // set per map); the fire and perception keys are the map's own.
  Config config = brigade_file;
  config.overlay(map_config);
  BrigadeConfig c;
  c.extinguish_max_l = map_config.get_int("fire.extinguish.max-sum", c.extinguish_max_l);
  c.extinguish_range_mm = map_config.get_int("fire.extinguish.max-distance", c.extinguish_range_mm);
  c.tank_max_l = map_config.get_int("fire.tank.maximum", c.tank_max_l);
  c.sight_range_mm = static_cast<int>(map_config.get_int("perception.los.max-distance", c.sight_range_mm));
  c.urges.useful_shot_l = station::useful_shot_of(map_config);
  c.urges.critical_damage = static_cast<int>(config.get_int("fais.brigade.urge.critical-damage", c.urges.critical_damage));
  c.urges.critical_hp = static_cast<int>(config.get_int("fais.brigade.urge.critical-hp", c.urges.critical_hp));
  c.urges.hydrant_leave_fraction = config.get_double("fais.brigade.urge.hydrant-leave-fraction", c.urges.hydrant_leave_fraction);
  c.feedback_interval = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.feedback-interval", c.feedback_interval)));
  c.relay_fires_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.relay-fires", c.relay_fires_cycles)));
  const std::string planner = config.get_string("fais.brigade.planner", "bfs");
  if (planner != "bfs" && planner != "shortest") {
    const auto where = config.origin("fais.brigade.planner");
    throw InputError((where ? where->file + ":" + std::to_string(where->line) + ": " : std::string()) + "fais.brigade.planner: expected bfs or shortest, got '" + planner + "'");
  }
  c.planner = planner == "shortest" ? RoadKnowledge::Planner::kShortest : RoadKnowledge::Planner::kBfs;
  c.infernos_last = config.get_bool("fais.brigade.infernos-last", c.infernos_last);
  c.repeat_out = config.get_bool("fais.brigade.repeat-out", c.repeat_out);
  c.stand_in_sight = config.get_bool("fais.brigade.stand-in-sight", c.stand_in_sight);
  c.stand_in_sight_slack = std::max<int>(-1, static_cast<int>(config.get_int("fais.brigade.stand-in-sight.slack", c.stand_in_sight_slack)));
  c.search.on = config.get_bool("fais.brigade.search", c.search.on);
  c.search.per_fire = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.search.per-fire", c.search.per_fire)));
  c.search.per_fire_need = config.get_bool("fais.brigade.search.per-fire-need", c.search.per_fire_need);
  c.search.revisit = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.search.revisit", c.search.revisit)));
  c.search.clue_temperature_c = std::max(0.0, config.get_double("fais.brigade.search.clue-temperature", c.search.clue_temperature_c));
  c.search.clue_radius_mm = static_cast<int>(1000 * std::max(0.0, config.get_double("fais.brigade.search.clue-radius", c.search.clue_radius_mm / 1000.0)));
  c.search.clue_recheck = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.search.clue-recheck", c.search.clue_recheck)));
  c.collision_detection = config.get_bool("fais.brigade.collision-detection", c.collision_detection);
  c.collision.strikes = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.strikes", c.collision.strikes)));
  c.collision.block_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.block-cycles", c.collision.block_cycles)));
  c.local_assignment = config.get_bool("fais.brigade.local-assignment", c.local_assignment);
  c.local_yield = config.get_bool("fais.brigade.local-yield", c.local_yield);
  c.hydrant_held_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.hydrant-held-cycles", c.hydrant_held_cycles)));
  c.station_silence_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.station-silence", c.station_silence_cycles)));
  c.road_forget_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.road-forget", c.road_forget_cycles)));
  for (const CoreRule& rule : core_rules()) {
    if (!config.get_bool("fais.brigade.rule." + std::string(rule.name), true)) c.rules_off.insert(std::string(rule.name));
  }
  c.stale_shot_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.rule.stale-shot-cycles", c.stale_shot_cycles)));
  c.mop_up_temperature_c = std::max(0.0, config.get_double("fais.brigade.rule.mop-up-temperature", c.mop_up_temperature_c));
  // The same valuation and assignment as the station's: brigades that take over agree with it.
  c.local_missions = station::MissionConfig::from(map_config, station_config);
  c.local_missions.infernos_last = c.infernos_last || c.local_missions.infernos_last;
  c.local_mission_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.local-mission-cycles", c.local_mission_cycles)));
  if (c.local_mission_cycles > 0) c.local_missions.mission_cycles = c.local_mission_cycles;
  c.search.report_age = c.local_missions.report_max_age;  // a brigade unheard for longer is not counted
  const char* materials[3] = {"wooden", "steel", "concrete"};
  for (std::size_t m = 0; m < 3; ++m) {
    const std::string key = std::string("resq-fire.") + materials[m];
    c.mrl.capacity_per_m3[m] = map_config.get_double(key + "_capacity", c.mrl.capacity_per_m3[m]);
    c.mrl.energy_per_m3[m] = map_config.get_double(key + "_energy", c.mrl.energy_per_m3[m]);
  }
  return c;
}

std::vector<std::string> brigade_keys() {
  std::vector<std::string> keys = {"fais.brigade.urge.critical-damage", "fais.brigade.urge.critical-hp",
                                   "fais.brigade.urge.hydrant-leave-fraction", "fais.brigade.feedback-interval",
                                   "fais.brigade.relay-fires", "fais.brigade.repeat-out", "fais.brigade.planner", "fais.brigade.infernos-last", "fais.brigade.stand-in-sight", "fais.brigade.stand-in-sight.slack",
                                   "fais.brigade.search", "fais.brigade.search.per-fire", "fais.brigade.search.per-fire-need", "fais.brigade.search.revisit",
                                   "fais.brigade.search.clue-temperature", "fais.brigade.search.clue-radius", "fais.brigade.search.clue-recheck",
                                   "fais.brigade.collision-detection", "fais.brigade.collision.strikes",
                                   "fais.brigade.collision.block-cycles", "fais.brigade.local-assignment", "fais.brigade.local-mission-cycles", "fais.brigade.local-yield", "fais.brigade.hydrant-held-cycles",
                                   "fais.brigade.station-silence", "fais.brigade.road-forget", "fais.brigade.rule.stale-shot-cycles", "fais.brigade.rule.mop-up-temperature"};
  for (const CoreRule& rule : core_rules()) keys.push_back("fais.brigade.rule." + std::string(rule.name));
  return keys;
}

}  // namespace fais::brigade
