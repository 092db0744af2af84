#include "fais/station/station.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/station/hull.hpp"

namespace fais::station {

namespace {
/// A station whose first sense came after this cycle is a restart: no critical section.
constexpr int kLateJoinCycle = 5;
}  // namespace

StationConfig StationConfig::from(const Config& map_config, const Config& station_config) {
  StationConfig c;
  c.value = ValuationConfig::from(station_config);
  c.candidates = static_cast<int>(station_config.get_int("station.candidates", c.candidates));
  c.mission_cycles = static_cast<int>(station_config.get_int("station.mission-cycles", c.mission_cycles));
  c.critical_cycles = static_cast<int>(station_config.get_int("station.critical-cycles", c.critical_cycles));
  c.report_max_age = static_cast<int>(station_config.get_int("station.report-max-age", c.report_max_age));
  c.need_area_m2 = station_config.get_double("station.need.area-per-brigade", c.need_area_m2);
  c.need_max = static_cast<int>(station_config.get_int("station.need.max", c.need_max));
  c.need_counts_missions = station_config.get_bool("station.need.count-missions", c.need_counts_missions);
  const int max_sum = static_cast<int>(map_config.get_int("fire.extinguish.max-sum", 1000));
  c.useful_shot_l = std::max(1, max_sum / 3);  // as the brigades' water urge (urges.hpp)
  c.tank_max_l = static_cast<int>(map_config.get_int("fire.tank.maximum", c.tank_max_l));
  c.extinguish_range_mm = static_cast<int>(map_config.get_int("fire.extinguish.max-distance", c.extinguish_range_mm));
  c.traffic = station_config.get_bool("station.traffic", c.traffic);
  c.infernos_last = station_config.get_bool("station.infernos-last", c.infernos_last);
  c.jam_cycles = static_cast<int>(station_config.get_int("station.traffic.jam-cycles", c.jam_cycles));
  c.traffic_near_m = station_config.get_double("station.traffic.near", c.traffic_near_m);
  c.prediction = station_config.get_bool("station.prediction", c.prediction);
  c.prediction_networks = station_config.get_string("station.prediction.networks", c.prediction_networks);
  c.prediction_water_need = station_config.get_bool("station.prediction.water-need", c.prediction_water_need);
  c.prediction_spread_weight = station_config.get_double("station.prediction.spread-weight", c.prediction_spread_weight);
  return c;
}

void switch_off(StationConfig& config, const std::vector<std::string>& modules) {
  for (const std::string& m : modules) {
    if (m == "traffic") {
      config.traffic = false;
    } else if (m == "critical") {
      config.critical_cycles = 0;
    } else if (m == "prediction") {
      config.prediction = false;
    } else {
      throw InputError("--without: no station module '" + m + "' (traffic, critical, prediction)");
    }
  }
}

Station::Station(const World& world, const RoadGraph& graph, EntityId me, StationConfig config)
    : world_(world),
      graph_(graph),
      me_(me),
      config_(config),
      beliefs_(world, me),
      roads_(graph),
      near_(world.map, config.value.neighbour_radius_m),
      lp_(config.lp) {
  for (const AgentStart& a : world.scenario.agents) {
    if (a.kind != AgentKind::kFireBrigade) continue;
    brigade_ids_.push_back(a.id);
    start_of_[a.id] = a.location;
  }
  std::sort(brigade_ids_.begin(), brigade_ids_.end());
}

std::map<EntityId, Station::BrigadeView> Station::know_brigades() const {
  std::map<EntityId, BrigadeView> out;
  for (const EntityId id : brigade_ids_) {
    BrigadeView v;
    v.position = start_of_.at(id);
    v.water_l = config_.tank_max_l;
    const auto it = beliefs_.agents().find(id);
    if (id == me_) {
      // A brigade assigning itself (the station-less mode) knows its own state first hand.
      const agent::BodyState& self = beliefs_.self();
      v.position = self.position;
      v.water_l = self.water_l;
      v.damage = self.damage;
      v.heard_cycle = beliefs_.cycle();
    } else if (it != beliefs_.agents().end()) {
      const agent::AgentReport& r = it->second;
      v.position = r.position;
      v.water_l = r.water_l;
      v.damage = r.damage;
      v.activity = r.activity;
      v.target = r.target;
      v.heard_cycle = r.cycle;
    }
    out[id] = v;
  }
  return out;
}

std::vector<EntityId> Station::free_brigades() const {
  std::vector<EntityId> free;
  const int cycle = beliefs_.cycle();
  for (const auto& [id, v] : brigades_) {
    if (missions_.contains(id)) continue;
    // Unheard brigades count free only at the start, before anyone could speak (radio from
    // kernel.agents.ignoreuntil): afterwards silence means it is out of reach or gone.
    if (v.heard_cycle < 0 && cycle > config_.report_max_age) continue;
    if (v.heard_cycle >= 0 && cycle - v.heard_cycle > config_.report_max_age) continue;
    if (v.activity == agent::Activity::kRefilling || v.activity == agent::Activity::kToRefuge) continue;
    if (v.water_l < config_.useful_shot_l) continue;
    if (refilling_.contains(id)) continue;
    if (graph_.node_of(v.position) == std::nullopt) continue;
    free.push_back(id);
  }
  return free;
}

void Station::set_predictor(std::shared_ptr<const predict::Predictor> predictor, predict::Radiation radiation) {
  predictor_ = std::move(predictor);
  if (predictor_) layout_.emplace(world_.map, std::move(radiation));
  known_.assign(world_.map.buildings.size(), predict::Seen{});
}

int Station::need_of(EntityId building) const {
  // With prediction: as many brigades as tanks the predicted water fills (a brigade on a mission
  // sprays its tank out), between 1 and need_max.
  if (const auto it = predicted_water_l_.find(building); config_.prediction_water_need && it != predicted_water_l_.end()) {
    const int tanks = static_cast<int>(std::ceil(it->second / std::max(1, config_.tank_max_l)));
    return std::clamp(tanks, 1, std::max(1, config_.need_max));
  }
  const Building* b = world_.map.building(building);
  const agent::BuildingBelief* belief = beliefs_.building(building);
  if (b == nullptr) return 1;
  const int fieryness = belief ? belief->fieryness : 1;
  const double factor = fieryness >= 3 ? 2.0 : fieryness == 2 ? 1.5 : 1.0;
  const double need = std::ceil(b->total_area_m2() * factor / std::max(1.0, config_.need_area_m2));
  return std::clamp(static_cast<int>(need), 1, std::max(1, config_.need_max));
}

double Station::value_of(EntityId building, double distance_sum_m) const {
  std::vector<Point> burning;
  for (const EntityId f : beliefs_.fires()) burning.push_back(world_.map.building(f)->centroid);
  return value_of(building, distance_sum_m, burning);
}

double Station::value_of(EntityId building, double distance_sum_m, const std::vector<Point>& burning) const {
  const Building* b = world_.map.building(building);
  if (b == nullptr) return 0;
  const int index = static_cast<int>(b - world_.map.buildings.data());
  std::vector<Point> neighbours_burning;
  for (const int j : near_.of(index)) {
    const Building& n = world_.map.buildings[static_cast<std::size_t>(j)];
    if (believed_burning(beliefs_, n.id)) neighbours_burning.push_back(n.centroid);
  }
  const double hv = hull_value(b->centroid, neighbours_burning, burning, config_.value);
  return building_value(config_.value, unburnt_neighbours(world_.map, near_, beliefs_, index), hv, distance_sum_m);
}

void Station::end_missions() {
  const int cycle = beliefs_.cycle();
  std::erase_if(missions_, [&](const auto& entry) {
    const agent::Mission& m = entry.second;
    if (cycle > m.until_cycle) return true;                // its time is up: free (the brigade drops it too)
    return !believed_burning(beliefs_, m.target);          // out: the brigade's target-out rule
  });
  if (config_.team == teams::StationPolicy::kSampleStation) {
    // B2: a brigade that went to refill is free again only once full.
    for (const auto& [id, v] : brigades_) {
      if (v.water_l < config_.useful_shot_l || v.activity == agent::Activity::kRefilling) refilling_.insert(id);
      if (v.water_l >= config_.tank_max_l) refilling_.erase(id);
    }
  }
}

agent::Mission Station::mission_for(EntityId brigade, EntityId building, int until_cycle) {
  agent::Mission m{brigade, building, kNoEntity, until_cycle};
  missions_[brigade] = m;
  return m;
}

void Station::forecast() {
  predicted_water_l_.clear();
  threatened_.clear();
  predicted_ignitions_ = -1;
  if (!predictor_) return;
  const int cycle = beliefs_.cycle();
  for (const auto& [id, belief] : beliefs_.buildings()) {
    const Building* building = world_.map.building(id);
    if (building == nullptr) continue;
    auto& known = known_[static_cast<std::size_t>(building - world_.map.buildings.data())];
    if (belief.seen_cycle <= known.cycle) continue;
    known = known.then(belief.seen_cycle, belief.fieryness, static_cast<int>(belief.temperature_c));
  }
  // Each neighbour is asked once a cycle, however many fires it stands beside.
  std::map<int, bool> likely;
  for (const EntityId fire : beliefs_.fires()) {
    const Building* building = world_.map.building(fire);
    if (building == nullptr) continue;
    const int b = static_cast<int>(building - world_.map.buildings.data());
    predicted_water_l_[fire] = predictor_->forecast(predict::features(*layout_, known_, b, cycle)).water_l;
    for (const predict::Layout::Near& n : layout_->near(b)) {
      if (predict::known_burning(known_[static_cast<std::size_t>(n.building)])) continue;
      auto [it, fresh] = likely.try_emplace(n.building, false);
      if (fresh) it->second = predictor_->forecast(predict::features(*layout_, known_, n.building, cycle)).likely[1];
      if (it->second) ++threatened_[fire];
    }
  }
  predicted_ignitions_ = static_cast<int>(std::count_if(likely.begin(), likely.end(), [](const auto& e) { return e.second; }));
}

void Station::observe(const agent::Sense& sense) {
  if (!first_sense_cycle_) first_sense_cycle_ = sense.cycle;
  beliefs_.update(sense);
  for (const auto& [road, belief] : beliefs_.roads()) {
    if (belief.state == agent::RoadState::kClosed) {
      roads_.mark_closed(road, belief.seen_cycle);
    } else {
      roads_.mark_open(road);
    }
  }
  brigades_ = know_brigades();
  end_missions();
  forecast();
  for (const auto& [id, v] : brigades_) {
    // A jam is time spent trying to move without getting anywhere, counted in the brigade's own
    // reports (one not heard again is no evidence of a jam): a brigade that moved, or reported
    // doing anything else (spraying, refilling, or nothing while frozen at the start), starts its
    // count again.
    auto& t = tracks_[id];
    if (v.heard_cycle <= t.heard_cycle) continue;
    const bool trying = v.activity == agent::Activity::kMoving || v.activity == agent::Activity::kTrapped;
    if (t.position != v.position || !trying) {
      t.position = v.position;
      t.since_cycle = v.heard_cycle;
    }
    t.heard_cycle = v.heard_cycle;
  }
}

std::vector<agent::Mission> Station::control_traffic() {
  std::vector<agent::Mission> out;
  if (!config_.traffic) return out;
  const int cycle = beliefs_.cycle();
  std::set<EntityId> stands;
  for (const auto& [id, m] : missions_) {
    if (m.stand != kNoEntity) stands.insert(m.stand);
  }
  for (const auto& [id, v] : brigades_) {
    // Where it is going: the mission's building, else the one it last said it works on (news of
    // this cycle or the last: an older word may be a plan it has dropped).
    const auto mission = missions_.find(id);
    EntityId target = kNoEntity;
    if (mission != missions_.end()) {
      if (mission->second.stand != kNoEntity) continue;  // advised already, or told where to stand
      target = mission->second.target;
    } else if (v.target != kNoEntity && cycle - v.heard_cycle <= 1 && believed_burning(beliefs_, v.target)) {
      target = v.target;
    }
    if (target == kNoEntity) continue;
    if (v.activity != agent::Activity::kMoving && v.activity != agent::Activity::kTrapped) continue;
    const Track& track = tracks_[id];
    if (cycle - track.heard_cycle > 1 || track.heard_cycle - track.since_cycle < config_.jam_cycles) continue;
    const Area* here = world_.map.area(v.position);
    const Building* building = world_.map.building(target);
    if (here == nullptr || building == nullptr) continue;
    const double to_target_mm = distance_mm(here->centroid, building->centroid);
    if (to_target_mm <= config_.extinguish_range_mm || to_target_mm > config_.traffic_near_m * 1000) continue;
    // Jammed near its target: the nearest unburnt building within extinguishing range of the
    // target (where a brigade can spray it from; the paper's figure 5), that it can reach and
    // nobody else was sent to stand in. Not only the valuation's neighbours (30 m): a stand 30-50
    // m away across a street is as good, and often the one a queue need not pass to reach.
    const auto reach = roads_.reach_from(v.position, cycle);
    std::optional<EntityId> best;
    double best_m = 0;
    for (const Building& b : world_.map.buildings) {
      if (b.id == target || !believed_unburnt(beliefs_, b.id) || stands.contains(b.id)) continue;
      if (distance_mm(b.centroid, building->centroid) > config_.extinguish_range_mm) continue;
      const auto node = graph_.node_of(b.id);
      if (!node || reach.hops[*node] < 0) continue;
      if (!best || reach.metres[*node] < best_m) {
        best = b.id;
        best_m = reach.metres[*node];
      }
    }
    if (!best) continue;
    agent::Mission advice = mission != missions_.end() ? mission->second : agent::Mission{id, target, kNoEntity, cycle + config_.mission_cycles};
    advice.stand = *best;
    missions_[id] = advice;
    stands.insert(*best);
    out.push_back(advice);
  }
  return out;
}

std::vector<agent::Mission> Station::think(const agent::Sense& sense) {
  const auto t0 = std::chrono::steady_clock::now();
  observe(sense);
  const int cycle = sense.cycle;
  last_ = StationCycle{};
  last_.predicted_ignitions = predicted_ignitions_;
  last_.cycle = cycle;
  last_.fires = static_cast<int>(beliefs_.fires().size());
  const std::vector<EntityId> free = free_brigades();
  last_.free = static_cast<int>(free.size());
  std::vector<agent::Mission> out;
  if (!free.empty() && last_.fires > 0) {
    out = config_.team == teams::StationPolicy::kSampleStation ? assign_sample(free) : assign_fais(free);
  }
  if (config_.team != teams::StationPolicy::kSampleStation) {
    const auto advice = control_traffic();
    last_.advised = static_cast<int>(advice.size());
    out.insert(out.end(), advice.begin(), advice.end());
  }
  last_.missions = static_cast<int>(out.size());
  last_.think_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

void Station::unsent(const std::vector<agent::Mission>& missions) {
  for (const agent::Mission& m : missions) {
    const auto it = missions_.find(m.brigade);
    if (it != missions_.end() && it->second == m) missions_.erase(it);
  }
}

std::vector<agent::Mission> Station::assign_fais(const std::vector<EntityId>& free) {
  const int cycle = beliefs_.cycle();
  const auto& views = brigades_;
  // Domains: what each free brigade can reach, and how far, over the roads believed open.
  std::vector<RoadGraph::Reach> reach;
  for (const EntityId id : free) reach.push_back(roads_.reach_from(views.at(id).position, cycle));
  // V(b) for every building believed burning: J = the free brigades whose domain holds b.
  struct Candidate {
    EntityId building;
    RoadGraph::Node node;
    double value;
  };
  std::vector<Candidate> candidates;
  std::vector<Point> burning;
  for (const EntityId f : beliefs_.fires()) burning.push_back(world_.map.building(f)->centroid);
  for (const EntityId fire : beliefs_.fires()) {
    const auto node = graph_.node_of(fire);
    if (!node) continue;
    double sum = 0;
    bool reachable = false;
    for (const auto& r : reach) {
      if (r.hops[*node] < 0) continue;
      sum += r.metres[*node];
      reachable = true;
    }
    if (!reachable) continue;  // offered to nobody: outside every domain
    double value = value_of(fire, sum, burning);
    if (const auto it = threatened_.find(fire); it != threatened_.end()) value += config_.prediction_spread_weight * it->second;
    candidates.push_back({fire, *node, value});
  }
  // Infernos last (ADF's rule, strategies.md 1.1): a fieryness-3 building takes far more water
  // for what it saves; offered only after every younger fire.
  auto inferno = [&](EntityId b) { return config_.infernos_last && beliefs_.building(b)->fieryness == kInferno; };
  std::sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    if (inferno(a.building) != inferno(b.building)) return !inferno(a.building);
    return a.value != b.value ? a.value > b.value : a.building < b.building;
  });
  if (candidates.size() > static_cast<std::size_t>(config_.candidates)) candidates.resize(static_cast<std::size_t>(config_.candidates));
  last_.candidates = static_cast<int>(candidates.size());
  if (candidates.empty()) return {};

  // The critical section: the first critical_cycles cycles with a fire known (the paper's
  // start-up, when the first minutes decide whether a fire can still be held).
  // A station that joined late (restarted after a crash) skips it: the start is long past.
  if (!first_fire_cycle_) first_fire_cycle_ = *first_sense_cycle_ <= kLateJoinCycle ? cycle : -config_.critical_cycles;
  std::vector<agent::Mission> out;
  if (cycle < *first_fire_cycle_ + config_.critical_cycles) {
    last_.critical = true;
    for (std::size_t i = 0; i < free.size(); ++i) {
      for (const Candidate& c : candidates) {  // the best one it can reach
        if (reach[i].hops[c.node] < 0) continue;
        out.push_back(mission_for(free[i], c.building, cycle + config_.mission_cycles));
        break;
      }
    }
    return out;
  }

  AssignmentProblem problem;
  problem.brigades = static_cast<int>(free.size());
  for (const EntityId id : free) problem.brigade_keys.push_back(id);
  // A building's need, less the brigades already on a mission to it (a switch, measured in the
  // README: without it every cycle's free brigades fill each need again).
  std::map<EntityId, int> holders;
  if (config_.need_counts_missions) {
    for (const auto& [id, m] : missions_) ++holders[m.target];
  }
  for (const Candidate& c : candidates) {
    problem.need.push_back(std::max(0, need_of(c.building) - holders[c.building]));
    problem.building_keys.push_back(c.building);
  }
  for (std::size_t i = 0; i < free.size(); ++i) {
    for (std::size_t j = 0; j < candidates.size(); ++j) {
      const auto node = candidates[j].node;
      if (reach[i].hops[node] < 0 || problem.need[j] == 0) continue;
      problem.pairs.push_back({static_cast<int>(i), static_cast<int>(j), reach[i].metres[node]});
    }
  }
  last_.assignment = config_.exact_only ? exact_assignment(problem) : lp_.solve(problem);
  // Most valuable first: the order the budget cuts.
  for (std::size_t j = 0; j < candidates.size(); ++j) {
    for (std::size_t i = 0; i < free.size(); ++i) {
      if (last_.assignment.building_of[i] == static_cast<int>(j)) {
        out.push_back(mission_for(free[i], candidates[j].building, cycle + config_.mission_cycles));
      }
    }
  }
  return out;
}

std::vector<agent::Mission> Station::assign_sample(const std::vector<EntityId>& free) {
  // strategies.md 1.1 (ADF's SampleFireTargetAllocator): each reported fire, one brigade per
  // building, to the nearest free brigade; the mission lasts until the building is out.
  const int cycle = beliefs_.cycle();
  const auto& views = brigades_;
  std::vector<RoadGraph::Reach> reach;
  for (const EntityId id : free) reach.push_back(roads_.reach_from(views.at(id).position, cycle));
  std::vector<bool> taken(free.size(), false);
  std::set<EntityId> worked;
  for (const auto& [id, m] : missions_) worked.insert(m.target);
  std::vector<agent::Mission> out;
  for (const EntityId fire : beliefs_.fires()) {
    if (worked.contains(fire)) continue;
    const auto node = graph_.node_of(fire);
    if (!node) continue;
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < free.size(); ++i) {
      if (taken[i] || reach[i].hops[*node] < 0) continue;
      if (!best || reach[i].metres[*node] < reach[*best].metres[*node]) best = i;
    }
    if (!best) continue;
    taken[*best] = true;
    out.push_back(mission_for(free[*best], fire, cycle + 10000));
  }
  return out;
}

}  // namespace fais::station
