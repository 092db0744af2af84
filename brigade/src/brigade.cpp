#include "fais/brigade/brigade.hpp"

#include <algorithm>

#include "fais/brigade/core_rules.hpp"
#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"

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
  c.collision_detection = config.get_bool("fais.brigade.collision-detection", c.collision_detection);
  c.collision.strikes = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.strikes", c.collision.strikes)));
  c.collision.block_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.block-cycles", c.collision.block_cycles)));
  c.local_assignment = config.get_bool("fais.brigade.local-assignment", c.local_assignment);
  c.station_silence_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.station-silence", c.station_silence_cycles)));
  c.road_forget_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.road-forget", c.road_forget_cycles)));
  for (const CoreRule& rule : core_rules()) {
    if (!config.get_bool("fais.brigade.rule." + std::string(rule.name), true)) c.rules_off.insert(std::string(rule.name));
  }
  c.stale_shot_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.rule.stale-shot-cycles", c.stale_shot_cycles)));
  // The same valuation and assignment as the station's: brigades that take over agree with it.
  c.local_missions = station::MissionConfig::from(map_config, station_config);
  c.local_missions.infernos_last = c.infernos_last || c.local_missions.infernos_last;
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
                                   "fais.brigade.relay-fires", "fais.brigade.planner", "fais.brigade.infernos-last",
                                   "fais.brigade.collision-detection", "fais.brigade.collision.strikes",
                                   "fais.brigade.collision.block-cycles", "fais.brigade.local-assignment",
                                   "fais.brigade.station-silence", "fais.brigade.road-forget", "fais.brigade.rule.stale-shot-cycles"};
  for (const CoreRule& rule : core_rules()) keys.push_back("fais.brigade.rule." + std::string(rule.name));
  return keys;
}

std::string_view to_string(Plan plan) {
  switch (plan) {
    case Plan::kRest:
      return "rest";
    case Plan::kRefuge:
      return "refuge";
    case Plan::kRefill:
      return "refill";
    case Plan::kMission:
      return "mission";
    case Plan::kOwnFire:
      return "own fire";
    case Plan::kWander:
      return "wander";
  }
  return "?";
}

namespace {

MoveLimits limits_of(const BrigadeConfig& config) {
  return {config.extinguish_max_l, config.extinguish_range_mm, config.tank_max_l, config.sight_range_mm, config.infernos_last};
}

}  // namespace

Brigade::Brigade(const World& world, const RoadGraph& graph, EntityId me, BrigadeConfig config)
    : world_(world),
      me_(me),
      config_(config),
      beliefs_(world, me),
      roads_(graph, config.road_forget_cycles),
      moves_(world, graph, beliefs_, roads_, limits_of(config_)),
      policy_(make_policy(config_.team, world, me, config_)),
      has_station_(world.scenario.count(AgentKind::kFireStation) > 0),
      collisions_(config.collision) {
  roads_.set_planner(config_.planner);
  if (config_.team == teams::BrigadePolicy::kFais && config_.local_assignment) {
    // The exact min-cost flow (the planner's default solver): the LP's optimum, ~20x faster.
    planner_.emplace(world, graph, beliefs_, roads_, me, config_.local_missions);
  }
}

std::optional<agent::Mission> Brigade::mission() const {
  if (!station_absent_ || !planner_) return beliefs_.mission();
  const auto it = planner_->missions().find(me_);
  if (it == planner_->missions().end()) return std::nullopt;
  return it->second;
}

Decision Brigade::think(const agent::Sense& sense) {
  beliefs_.update(sense);
  const int cycle = sense.cycle;
  roads_.follow(beliefs_);
  if (planner_) {
    // The station is absent when the scenario has none, or nothing from it decoded lately.
    const int heard = beliefs_.station_heard_cycle();
    station_absent_ = !has_station_ || (heard < 0 ? cycle > config_.station_silence_cycles : cycle - heard > config_.station_silence_cycles);
    // Its own assignment only when it may need a mission (none still in time when the cycle
    // began): the rest of the time it just listens.
    const auto mine = planner_->missions().find(me_);
    const bool busy = mine != planner_->missions().end() && cycle <= mine->second.until_cycle;
    planner_->observe();
    if (station_absent_ && !busy) planner_->plan();
  }
  if (policy_) {
    // A baseline team's brigade: its own decision layer, no core rules, no collision detection.
    Decision decision = policy_->decide(sense, moves_);
    last_path_ = decision.path;
    return decision;
  }
  if (config_.collision_detection) {
    if (const auto hit = collisions_.observe(last_path_, beliefs_.self().position, cycle)) roads_.block_edge(hit->from, hit->to, hit->until);
  }

  Decision decision = decide();
  CoreRuleContext context{*this, decision};
  for (const CoreRule& rule : core_rules()) {
    if (config_.rules_off.contains(std::string(rule.name))) continue;
    if (rule.applies(context)) {
      rule.apply(context);
      decision.rules.emplace_back(rule.name);
      ++rule_counts_[std::string(rule.name)];
    }
  }
  last_path_ = decision.action == Decision::Action::kMove ? decision.path : std::vector<EntityId>{};
  return decision;
}

Decision Brigade::decide() {
  const agent::BodyState& self = beliefs_.self();
  // Heuristic layer first: its pre-emptions leave no other plan.
  BrigadeState state;
  state.hp = self.hp;
  state.damage = self.damage;
  state.water_l = self.water_l;
  state.tank_max_l = config_.tank_max_l;
  state.at_refill_point = moves_.at_refill_point();
  state.at_hydrant = state.at_refill_point && std::find(moves_.refuges().begin(), moves_.refuges().end(), self.position) == moves_.refuges().end();
  switch (urge_of(state, config_.urges)) {
    case Urge::kRefugeForInjury:
      return moves_.go_to_nearest(Plan::kRefuge, moves_.refuges());
    case Urge::kRefill: {
      if (state.at_refill_point) return moves_.go_to_nearest(Plan::kRefill, moves_.refill_points());  // stays: rest
      return moves_.go_refill();
    }
    case Urge::kNone:
      break;
  }

  // Decision layer: the station's advice while it lasts, else its own choice.
  const auto mission = this->mission();
  std::optional<EntityId> target;
  Plan plan = Plan::kOwnFire;
  EntityId stand = kNoEntity;
  if (mission && mission != dropped_ && beliefs_.cycle() <= mission->until_cycle && world_.map.building(mission->target) != nullptr) {
    target = mission->target;
    stand = mission->stand;
    plan = Plan::kMission;
  }
  const auto hops = roads_.hops_from(self.position, beliefs_.cycle());
  if (!target) target = moves_.nearest_fire(hops);
  if (target) {
    const agent::BuildingBelief* belief = beliefs_.building(*target);
    const bool burning = belief != nullptr && is_burning(belief->fieryness);
    if (burning && moves_.in_range(*target) && self.water_l > 0) return moves_.shoot(plan, *target);
    // Toward it: to where the station said to stand, else to the nearest road within range of
    // it (spraying works from outside; burning buildings are no place to stand).
    if (stand != kNoEntity) return moves_.go_to(plan, stand, *target);
    // Not where it stands: it is out of range here (agents stop at an area's centre, where they
    // arrive, but may stand anywhere on an area they were placed or stopped in).
    std::vector<EntityId> stands = moves_.roads_in_range(*target);
    std::erase(stands, self.position);
    Decision d = moves_.go_to_nearest(plan, stands);
    d.target = *target;
    return d;
  }
  if (!beliefs_.fires().empty()) {
    // Fires known, none reachable: trapped (the core layer decides).
    Decision d;
    d.plan = Plan::kOwnFire;
    d.no_path = true;
    return d;
  }
  if (const auto goal = moves_.wander_goal(hops)) return moves_.go_to(Plan::kWander, *goal, kNoEntity);
  Decision d;
  d.plan = Plan::kWander;
  d.no_path = !world_.map.buildings.empty();  // nothing left to explore that it can reach
  return d;
}

void Brigade::drop_mission() { dropped_ = mission(); }

std::vector<agent::Record> Brigade::feedback(const Decision& decision) {
  std::vector<agent::Record> out = beliefs_.news();
  const agent::BodyState& self = beliefs_.self();
  agent::Activity activity = agent::Activity::kIdle;
  if (decision.action == Decision::Action::kExtinguish) activity = agent::Activity::kExtinguishing;
  else if (decision.plan == Plan::kRefill) activity = agent::Activity::kRefilling;
  else if (decision.plan == Plan::kRefuge) activity = agent::Activity::kToRefuge;
  else if (decision.action == Decision::Action::kMove) activity = agent::Activity::kMoving;
  if (decision.no_path) activity = agent::Activity::kTrapped;
  const bool due = beliefs_.cycle() % config_.feedback_interval == 0 || activity != last_said_activity_;
  if (!due) return out;  // news only
  last_said_activity_ = activity;
  out.emplace_back(agent::AgentReport{me_, self.position, self.water_l, self.hp, self.damage, activity, decision.target, beliefs_.cycle()});
  // Fires it sees burning now, again: news is said once, and a brigade out of earshot then (or a
  // message lost to noise) would never learn of them.
  for (const EntityId fire : beliefs_.fires()) {
    const agent::BuildingBelief* b = beliefs_.building(fire);
    if (!b->seen_by_me || b->seen_cycle != beliefs_.cycle()) continue;
    const agent::FireReport report{fire, b->fieryness, static_cast<int>(b->temperature_c + 0.5), b->seen_cycle};
    if (std::find(out.begin(), out.end(), agent::Record{report}) == out.end()) out.emplace_back(report);
  }
  if (config_.relay_fires_cycles > 0) {
    std::vector<agent::FireReport> relays;
    for (const EntityId fire : beliefs_.fires()) {
      const agent::BuildingBelief* b = beliefs_.building(fire);
      if (b->seen_by_me && b->seen_cycle == beliefs_.cycle()) continue;  // said above
      if (beliefs_.cycle() - b->seen_cycle > config_.relay_fires_cycles) continue;
      relays.push_back({fire, b->fieryness, static_cast<int>(b->temperature_c + 0.5), b->seen_cycle});
    }
    // Freshest first (the packer drops the tail that does not fit), then by building.
    std::sort(relays.begin(), relays.end(), [](const agent::FireReport& a, const agent::FireReport& b) {
      return a.seen_cycle != b.seen_cycle ? a.seen_cycle > b.seen_cycle : a.building < b.building;
    });
    out.insert(out.end(), relays.begin(), relays.end());
  }
  return out;
}
}  // namespace fais::brigade
