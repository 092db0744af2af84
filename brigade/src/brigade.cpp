#include "fais/brigade/brigade.hpp"

#include <algorithm>

#include "fais/brigade/core_rules.hpp"
#include "fais/brigade/sectors.hpp"
#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"

namespace fais::brigade {

BrigadeConfig BrigadeConfig::from(const Config& config, const Config& station_config) {
  BrigadeConfig c;
  c.extinguish_max_l = config.get_int("fire.extinguish.max-sum", c.extinguish_max_l);
  c.extinguish_range_mm = config.get_int("fire.extinguish.max-distance", c.extinguish_range_mm);
  c.tank_max_l = config.get_int("fire.tank.maximum", c.tank_max_l);
  c.urges.useful_shot_l = std::max(1, c.extinguish_max_l / 3);
  c.feedback_interval = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.feedback-interval", c.feedback_interval)));
  c.relay_fires_cycles = std::max<int>(0, static_cast<int>(config.get_int("fais.brigade.relay-fires", c.relay_fires_cycles)));
  const std::string planner = config.get_string("fais.brigade.planner", "bfs");
  if (planner != "bfs" && planner != "shortest") {
    const auto where = config.origin("fais.brigade.planner");
    throw InputError((where ? where->file + ":" + std::to_string(where->line) + ": " : std::string()) + "fais.brigade.planner: expected bfs or shortest, got '" + planner + "'");
  }
  c.planner = planner == "shortest" ? RoadKnowledge::Planner::kShortest : RoadKnowledge::Planner::kBfs;
  c.infernos_last = config.get_bool("fais.brigade.infernos-last", c.infernos_last);
  c.sight_range_mm = static_cast<int>(config.get_int("perception.los.max-distance", c.sight_range_mm));
  c.collision_detection = config.get_bool("fais.brigade.collision-detection", c.collision_detection);
  c.collision.strikes = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.strikes", c.collision.strikes)));
  c.collision.block_cycles = std::max<int>(1, static_cast<int>(config.get_int("fais.brigade.collision.block-cycles", c.collision.block_cycles)));
  // The same valuation and assignment as the station's: brigades that take over agree with it.
  c.local_station = station::StationConfig::from(config, station_config);
  c.local_station.infernos_last = c.infernos_last || c.local_station.infernos_last;
  c.local_station.exact_only = true;
  const char* materials[3] = {"wooden", "steel", "concrete"};
  for (std::size_t m = 0; m < 3; ++m) {
    const std::string key = std::string("resq-fire.") + materials[m];
    c.mrl.capacity_per_m3[m] = config.get_double(key + "_capacity", c.mrl.capacity_per_m3[m]);
    c.mrl.energy_per_m3[m] = config.get_double(key + "_energy", c.mrl.energy_per_m3[m]);
  }
  return c;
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

Brigade::Brigade(const World& world, const RoadGraph& graph, EntityId me, BrigadeConfig config)
    : world_(world), graph_(graph), me_(me), config_(config), beliefs_(world, me), roads_(graph), collisions_(config.collision) {
  roads_.set_planner(config_.planner);
  for (const Refuge& r : world.scenario.refuges) refuges_.push_back(r.building);
  refill_points_ = refuges_;
  refill_points_.insert(refill_points_.end(), world.scenario.hydrants.begin(), world.scenario.hydrants.end());
  if (config_.team == teams::BrigadePolicy::kSampleNearest || config_.team == teams::BrigadePolicy::kSampleStation) {
    // One sector per brigade; the i-th brigade by id takes sector i (ADF assigns clusters to
    // agents; by id keeps it deterministic without talking).
    std::vector<EntityId> brigades;
    for (const AgentStart& a : world.scenario.agents) {
      if (a.kind == AgentKind::kFireBrigade) brigades.push_back(a.id);
    }
    std::sort(brigades.begin(), brigades.end());
    const Sectors sectors = kmeans_sectors(world.map, static_cast<int>(std::max<std::size_t>(1, brigades.size())));
    sector_of_building_ = sectors.of_building;
    const auto rank = std::find(brigades.begin(), brigades.end(), me) - brigades.begin();
    my_sector_ = sectors.count > 0 ? static_cast<int>(rank % sectors.count) : 0;
  }
  if (config_.team == teams::BrigadePolicy::kMrlHull) {
    const int brigades = static_cast<int>(world.scenario.count(AgentKind::kFireBrigade));
    mrl_ = std::make_unique<MrlHull>(world, std::max(1, brigades), config_.extinguish_max_l, config_.extinguish_range_mm, config_.mrl);
  }
  if (config_.team == teams::BrigadePolicy::kFais && config_.local_assignment) local_ = std::make_unique<station::Station>(world, graph, me, config_.local_station);
}

std::optional<agent::Mission> Brigade::mission() const {
  if (!station_absent_ || !local_) return beliefs_.mission();
  const auto it = local_->missions().find(me_);
  if (it == local_->missions().end()) return std::nullopt;
  return it->second;
}

Decision Brigade::think(const agent::Sense& sense) {
  beliefs_.update(sense);
  const int cycle = sense.cycle;
  for (const auto& [road, belief] : beliefs_.roads()) {
    if (belief.state == agent::RoadState::kClosed) {
      roads_.mark_closed(road, belief.seen_cycle);
    } else {
      roads_.mark_open(road);
    }
  }
  visited_[beliefs_.self().position] = cycle;
  if (local_) {
    // The station is absent when the scenario has none, or nothing from it decoded lately.
    const bool has_station = world_.scenario.count(AgentKind::kFireStation) > 0;
    const int heard = beliefs_.station_heard_cycle();
    station_absent_ = !has_station || (heard < 0 ? cycle > config_.station_silence_cycles : cycle - heard > config_.station_silence_cycles);
    const auto mine = local_->missions().find(me_);
    const bool busy = mine != local_->missions().end() && cycle <= mine->second.until_cycle;
    // Its own assignment only when it may need a mission: the rest of the time it just listens.
    if (station_absent_ && !busy) {
      local_->think(sense);
    } else {
      local_->observe(sense);
    }
  }
  if (config_.team == teams::BrigadePolicy::kMrlHull) {
    brigades_here_ = 0;
    for (const agent::BodyState& a : sense.agents) {
      if (a.id != me_ && a.kind == AgentKind::kFireBrigade && a.position == beliefs_.self().position) ++brigades_here_;
    }
    Decision decision = decide_mrl_hull();
    last_path_ = decision.path;
    return decision;
  }
  if (config_.team != teams::BrigadePolicy::kFais) {
    Decision decision = config_.team == teams::BrigadePolicy::kNull ? Decision{} : decide_sample_nearest();
    last_path_ = decision.path;
    return decision;
  }
  if (config_.collision_detection) {
    if (const auto hit = collisions_.observe(last_path_, beliefs_.self().position, cycle)) roads_.block_edge(hit->from, hit->to, hit->until);
  }

  Decision decision = decide();
  CoreRuleContext context{*this, decision};
  for (const CoreRule& rule : core_rules()) {
    if (rule.applies(context)) {
      rule.apply(context);
      decision.rules.emplace_back(rule.name);
      ++rule_counts_[std::string(rule.name)];
    }
  }
  last_path_ = decision.action == Decision::Action::kMove ? decision.path : std::vector<EntityId>{};
  return decision;
}

bool Brigade::in_range(EntityId building) const {
  const Building* b = world_.map.building(building);
  return b != nullptr && distance_mm(beliefs_.self().location, b->centroid) <= config_.extinguish_range_mm;
}

bool Brigade::at_refill_point() const {
  return std::find(refill_points_.begin(), refill_points_.end(), beliefs_.self().position) != refill_points_.end();
}

Decision Brigade::go_to(Plan plan, EntityId goal, EntityId target) {
  Decision d;
  d.plan = plan;
  d.target = target;
  const EntityId here = beliefs_.self().position;
  if (goal == here) return d;  // there: rest
  if (auto path = roads_.plan(here, goal, beliefs_.cycle())) {
    d.action = Decision::Action::kMove;
    d.path = std::move(path->areas);
  } else {
    d.no_path = true;
  }
  return d;
}

Decision Brigade::go_to_nearest(Plan plan, const std::vector<EntityId>& goals) {
  Decision d;
  d.plan = plan;
  const EntityId here = beliefs_.self().position;
  if (std::find(goals.begin(), goals.end(), here) != goals.end()) return d;  // there: rest (and refill)
  if (auto path = roads_.plan_to_nearest(here, goals, beliefs_.cycle())) {
    d.action = Decision::Action::kMove;
    d.path = std::move(path->areas);
  } else {
    d.no_path = !goals.empty();
  }
  return d;
}

Decision Brigade::shoot(Plan plan, EntityId target) const {
  Decision d;
  d.plan = plan;
  d.action = Decision::Action::kExtinguish;
  d.target = target;
  d.water_l = std::min(config_.extinguish_max_l, beliefs_.self().water_l);
  return d;
}

Decision Brigade::go_refill() {
  // A refuge fills almost four times as fast as a hydrant: the nearest refuge it can reach, else
  // the nearest hydrant (strategies.md 1.1, ADF's refill order).
  Decision to_refuge = go_to_nearest(Plan::kRefill, refuges_);
  if (!to_refuge.no_path && !refuges_.empty()) return to_refuge;
  return go_to_nearest(Plan::kRefill, refill_points_);
}

std::vector<EntityId> Brigade::roads_in_range(EntityId building) const { return roads_within(building, config_.extinguish_range_mm); }

std::vector<EntityId> Brigade::roads_within(EntityId building, int mm) const {
  std::vector<EntityId> out;
  const Building* b = world_.map.building(building);
  if (b == nullptr) return out;
  for (const Road& r : world_.map.roads) {
    if (distance_mm(r.centroid, b->centroid) <= mm) out.push_back(r.id);
  }
  return out;
}

Decision Brigade::look_closer(const Decision& decision) {
  std::vector<EntityId> near = roads_within(decision.target, config_.sight_range_mm);
  std::erase(near, beliefs_.self().position);
  Decision d = go_to_nearest(decision.plan, near);
  d.target = decision.target;
  return d;
}

std::optional<EntityId> Brigade::nearest_fire(const std::vector<int>& hops) const {
  std::optional<EntityId> best;
  int best_hops = 0;
  for (const EntityId fire : beliefs_.fires()) {
    const auto node = graph_.node_of(fire);
    if (!node || hops[*node] < 0) continue;
    // In range counts as zero hops: a brigade at one fire does not leave it for another.
    // Infernos last: after every younger fire it can reach.
    const bool inferno = config_.infernos_last && beliefs_.building(fire)->fieryness == 3;
    const int h = (inferno ? 1'000'000 : 0) + (in_range(fire) ? 0 : hops[*node]);
    if (!best || h < best_hops) {  // fires() is by id: ties keep the lower id
      best = fire;
      best_hops = h;
    }
  }
  return best;
}

std::optional<EntityId> Brigade::wander_goal(const std::vector<int>& hops) const {
  // Explore systematically: the nearest building the brigade has no news of; when it knows of
  // every reachable one, the one whose news is oldest. Visited areas are not goals again soon.
  std::optional<EntityId> best;
  std::pair<int, int> best_key{0, 0};  // (news age rank, hops)
  for (const Building& b : world_.map.buildings) {
    const auto node = graph_.node_of(b.id);
    if (!node || hops[*node] <= 0) continue;
    const agent::BuildingBelief* belief = beliefs_.building(b.id);
    const int seen = belief ? belief->seen_cycle : -1;
    const std::pair<int, int> key{seen, hops[*node]};
    if (!best || key < best_key) {
      best = b.id;
      best_key = key;
    }
  }
  return best;
}

Decision Brigade::decide() {
  const agent::BodyState& self = beliefs_.self();
  // Heuristic layer first: its pre-emptions leave no other plan.
  BrigadeState state;
  state.hp = self.hp;
  state.damage = self.damage;
  state.water_l = self.water_l;
  state.tank_max_l = config_.tank_max_l;
  state.at_refill_point = at_refill_point();
  state.at_hydrant = state.at_refill_point && std::find(refuges_.begin(), refuges_.end(), self.position) == refuges_.end();
  switch (urge_of(state, config_.urges)) {
    case Urge::kRefugeForInjury:
      return go_to_nearest(Plan::kRefuge, refuges_);
    case Urge::kRefill: {
      if (state.at_refill_point) return go_to_nearest(Plan::kRefill, refill_points_);  // stays: rest
      return go_refill();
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
  if (!target) target = nearest_fire(hops);
  if (target) {
    const agent::BuildingBelief* belief = beliefs_.building(*target);
    const bool burning = belief != nullptr && belief->fieryness >= 1 && belief->fieryness <= 3;
    if (burning && in_range(*target) && self.water_l > 0) return shoot(plan, *target);
    // Toward it: to where the station said to stand, else to the nearest road within range of
    // it (spraying works from outside; burning buildings are no place to stand).
    if (stand != kNoEntity) return go_to(plan, stand, *target);
    // Not where it stands: it is out of range here (agents stop at an area's centre, where they
    // arrive, but may stand anywhere on an area they were placed or stopped in).
    std::vector<EntityId> stands = roads_in_range(*target);
    std::erase(stands, self.position);
    Decision d = go_to_nearest(plan, stands);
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
  if (const auto goal = wander_goal(hops)) return go_to(Plan::kWander, *goal, kNoEntity);
  Decision d;
  d.plan = Plan::kWander;
  d.no_path = !world_.map.buildings.empty();  // nothing left to explore that it can reach
  return d;
}

Decision Brigade::decide_sample_nearest() {
  // strategies.md 1.1 (ADF's SampleBuildingDetector and DefaultExtActionFireFighting): no layers,
  // no collision detection, blockades ignored by the planner (Dijkstra on the whole graph).
  const agent::BodyState& self = beliefs_.self();
  const EntityId here = self.position;
  auto walk = [&](Plan plan, EntityId goal, EntityId target, bool drop_last_building) {
    Decision d;
    d.plan = plan;
    d.target = target;
    if (goal == here) return d;
    if (auto path = graph_.shortest_path(here, goal)) {
      d.action = Decision::Action::kMove;
      d.path = std::move(path->areas);
      if (drop_last_building && d.path.size() > 2 && world_.map.building(d.path.back()) != nullptr) d.path.pop_back();
    } else {
      d.no_path = true;
    }
    return d;
  };
  auto nearest_of = [&](const std::vector<EntityId>& goals) -> std::optional<EntityId> {
    std::optional<EntityId> best;
    double best_mm = 0;
    for (const EntityId g : goals) {
      const auto p = graph_.shortest_path(here, g);
      if (p && (!best || p->length_mm < best_mm)) {
        best = g;
        best_mm = p->length_mm;
      }
    }
    return best;
  };
  // Rest at a refuge when badly hurt (damage >= 100).
  if (self.damage >= 100) {
    if (const auto refuge = nearest_of(refuges_)) return walk(Plan::kRefuge, *refuge, kNoEntity, false);
  }
  // Refill from one full shot or less, to a full tank; refuges first, then hydrants.
  if (self.water_l <= config_.extinguish_max_l) refilling_ = true;
  if (refilling_ && self.water_l >= config_.tank_max_l) refilling_ = false;
  if (refilling_) {
    if (at_refill_point()) {
      Decision d;
      d.plan = Plan::kRefill;
      return d;
    }
    auto goal = nearest_of(refuges_);
    if (!goal) goal = nearest_of(world_.scenario.hydrants);
    if (goal) return walk(Plan::kRefill, *goal, kNoEntity, false);
  }
  // B2: the station's building while it burns (ADF's sample brigade takes the allocator's target).
  std::vector<EntityId> candidates;
  if (const auto& mission = beliefs_.mission(); config_.team == teams::BrigadePolicy::kSampleStation && mission && beliefs_.cycle() <= mission->until_cycle) {
    const agent::BuildingBelief* b = beliefs_.building(mission->target);
    if (b != nullptr && b->fieryness >= 1 && b->fieryness <= 3) candidates.push_back(mission->target);
  }
  // Else burning buildings it knows in its sector, else all; infernos last, then the nearest.
  if (candidates.empty()) {
    for (const EntityId fire : beliefs_.fires()) {
      const auto index = static_cast<std::size_t>(world_.map.building(fire) - world_.map.buildings.data());
      if (index < sector_of_building_.size() && sector_of_building_[index] == my_sector_) candidates.push_back(fire);
    }
  }
  if (candidates.empty()) candidates = beliefs_.fires();
  std::optional<EntityId> target;
  std::pair<int, double> best_key{0, 0};
  for (const EntityId fire : candidates) {
    const std::pair<int, double> key{beliefs_.building(fire)->fieryness == 3 ? 1 : 0,
                                     distance_mm(self.location, world_.map.building(fire)->centroid)};
    if (!target || key < best_key) {
      target = fire;
      best_key = key;
    }
  }
  if (target) {
    if (best_key.second < config_.extinguish_range_mm && self.water_l > 0) return shoot(Plan::kOwnFire, *target);
    return walk(Plan::kOwnFire, *target, *target, true);
  }
  const auto hops = graph_.bfs_hops(here);
  if (const auto goal = wander_goal(hops)) return walk(Plan::kWander, *goal, kNoEntity, false);
  Decision d;
  d.plan = Plan::kWander;
  return d;
}

Decision Brigade::decide_mrl_hull() {
  // strategies.md 1.2 and 1.7, B3: MRL's target choice (mrl_hull.hpp), its water rules and its
  // stuck mode; paths on the road knowledge every FAIS brigade has (blockades it saw or heard of).
  const agent::BodyState& self = beliefs_.self();
  const EntityId here = self.position;
  const bool at_refill = at_refill_point();
  const bool at_refuge = std::find(refuges_.begin(), refuges_.end(), here) != refuges_.end();
  // The refill rate, learned from the tank (FireBrigadeActionStrategy learns it online).
  if (at_refill && last_position_ == here && last_water_l_ >= 0) refill_rate_l_ = std::max(refill_rate_l_, self.water_l - last_water_l_);
  stuck_cycles_ = !last_path_.empty() && last_position_ == here ? stuck_cycles_ + 1 : 0;
  last_position_ = here;
  last_water_l_ = self.water_l;

  // Hurt: to a refuge (moveToRefugeIfDamagedOrTankIsEmpty), as B0 does at damage 100.
  if (self.damage >= 100) {
    Decision d = go_to_nearest(Plan::kRefuge, refuges_);
    if (!d.no_path) return d;
  }
  // Water: out only when the tank is empty; at a refuge until max(2/3 tank, tank + rate - n x rate)
  // (the refuge's output is shared by the n brigades there), at a hydrant min(3 shots, 2/3 tank).
  if (self.water_l <= 0) refilling_ = true;
  if (refilling_) {
    const int two_thirds = config_.tank_max_l * 2 / 3;
    const int enough = at_refuge ? std::min(config_.tank_max_l, std::max(two_thirds, config_.tank_max_l + refill_rate_l_ - brigades_here_ * refill_rate_l_))
                                 : std::min(3 * config_.extinguish_max_l, two_thirds);
    if (at_refill && self.water_l >= enough) {
      refilling_ = false;
    } else if (at_refill) {
      Decision d;
      d.plan = Plan::kRefill;
      return d;
    } else {
      return go_refill();
    }
  }
  // Stuck (StuckFireBrigadeActionStrategy): anything burning in range, heating before burning
  // before inferno, then the nearest.
  if (stuck_cycles_ >= 3) {
    std::optional<EntityId> best;
    std::pair<int, double> best_key{0, 0};
    for (const EntityId fire : beliefs_.fires()) {
      if (!in_range(fire)) continue;
      const std::pair<int, double> key{beliefs_.building(fire)->fieryness, distance_mm(self.location, world_.map.building(fire)->centroid)};
      if (!best || key < best_key) {
        best = fire;
        best_key = key;
      }
    }
    if (best) return shoot(Plan::kOwnFire, *best);
  }
  if (const auto target = mrl_->choose_target(beliefs_, self.location)) {
    if (in_range(*target)) return shoot(Plan::kOwnFire, *target);
    std::vector<EntityId> stands = roads_in_range(*target);
    std::erase(stands, here);
    Decision d = go_to_nearest(Plan::kOwnFire, stands);
    d.target = *target;
    return d;
  }
  const auto hops = roads_.hops_from(here, beliefs_.cycle());
  if (const auto goal = wander_goal(hops)) return go_to(Plan::kWander, *goal, kNoEntity);
  Decision d;
  d.plan = Plan::kWander;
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
