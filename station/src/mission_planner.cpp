#include "fais/station/mission_planner.hpp"

#include <algorithm>
#include <cmath>

#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/station/hull.hpp"

namespace fais::station {

int useful_shot_of(const Config& map_config) {
  // rcrs-model.md 1.9: fire.extinguish.max-sum is what one brigade may spray per cycle; less than
  // a third of it left is a shot that barely cools a building.
  const int max_sum = static_cast<int>(map_config.get_int("fire.extinguish.max-sum", 1000));
  return std::max(1, max_sum / 3);
}

MissionConfig MissionConfig::from(const Config& map_config, const Config& station_config) {
  MissionConfig c;
  c.value = ValuationConfig::from(station_config);
  c.candidates = static_cast<int>(station_config.get_int("station.candidates", c.candidates));
  c.mission_cycles = static_cast<int>(station_config.get_int("station.mission-cycles", c.mission_cycles));
  c.critical_cycles = static_cast<int>(station_config.get_int("station.critical-cycles", c.critical_cycles));
  c.report_max_age = static_cast<int>(station_config.get_int("station.report-max-age", c.report_max_age));
  c.late_join_cycle = static_cast<int>(station_config.get_int("station.late-join-cycle", c.late_join_cycle));
  c.need_area_m2 = station_config.get_double("station.need.area-per-brigade", c.need_area_m2);
  for (std::size_t f = 0; f < c.need_factor.size(); ++f) {
    const std::string key = "station.need.factor-" + std::to_string(f + 1);
    c.need_factor[f] = station_config.get_double(key, c.need_factor[f]);
  }
  c.need_max = static_cast<int>(station_config.get_int("station.need.max", c.need_max));
  c.need_counts_missions = station_config.get_bool("station.need.count-missions", c.need_counts_missions);
  c.resay = station_config.get_bool("station.mission-resay", c.resay);
  c.useful_shot_l = useful_shot_of(map_config);
  c.tank_max_l = static_cast<int>(map_config.get_int("fire.tank.maximum", c.tank_max_l));
  c.extinguish_range_mm = static_cast<int>(map_config.get_int("fire.extinguish.max-distance", c.extinguish_range_mm));
  c.traffic = station_config.get_bool("station.traffic", c.traffic);
  c.infernos_last = station_config.get_bool("station.infernos-last", c.infernos_last);
  c.jam_cycles = static_cast<int>(station_config.get_int("station.traffic.jam-cycles", c.jam_cycles));
  c.traffic_near_m = station_config.get_double("station.traffic.near", c.traffic_near_m);
  c.prediction_water_need = station_config.get_bool("station.prediction.water-need", c.prediction_water_need);
  c.prediction_spread_weight = station_config.get_double("station.prediction.spread-weight", c.prediction_spread_weight);
  return c;
}

void switch_off(MissionConfig& config, const std::vector<std::string>& modules) {
  for (const std::string& m : modules) {
    if (m == "traffic") {
      config.traffic = false;
    } else if (m == "critical") {
      config.critical_cycles = 0;
    } else {
      throw InputError("--without: no planner module '" + m + "' (traffic, critical)");
    }
  }
}

MissionPlanner::MissionPlanner(const World& world, const RoadGraph& graph, const agent::AgentWorld& beliefs,
                               const agent::RoadKnowledge& roads, EntityId me, MissionConfig config, AssignmentSolver solve)
    : world_(world),
      graph_(graph),
      beliefs_(beliefs),
      roads_(roads),
      me_(me),
      config_(config),
      near_(world.map, config.value.neighbour_radius_m),
      allocator_(make_allocator(config_, solve ? std::move(solve) : AssignmentSolver([](const AssignmentProblem& p) {
                                             return exact_assignment(p);
                                           }))) {
  for (const AgentStart& a : world.scenario.agents) {
    if (a.kind != AgentKind::kFireBrigade) continue;
    brigade_ids_.push_back(a.id);
    start_of_[a.id] = a.location;
  }
  std::sort(brigade_ids_.begin(), brigade_ids_.end());
}

MissionPlanner::~MissionPlanner() = default;

std::map<EntityId, BrigadeView> MissionPlanner::know_brigades() const {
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

std::vector<EntityId> MissionPlanner::free_brigades() const {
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
    if (allocator_->holds(id)) continue;
    if (graph_.node_of(v.position) == std::nullopt) continue;
    free.push_back(id);
  }
  return free;
}

int MissionPlanner::need_of(EntityId building) const {
  // With prediction: as many brigades as tanks the predicted water fills (a brigade on a mission
  // sprays its tank out), between 1 and need_max.
  if (forecast_ != nullptr && config_.prediction_water_need) {
    if (const auto it = forecast_->water_l.find(building); it != forecast_->water_l.end()) {
      const int tanks = static_cast<int>(std::ceil(it->second / std::max(1, config_.tank_max_l)));
      return std::clamp(tanks, 1, std::max(1, config_.need_max));
    }
  }
  const Building* b = world_.map.building(building);
  const agent::BuildingBelief* belief = beliefs_.building(building);
  if (b == nullptr) return 1;
  const int fieryness = std::clamp(belief ? belief->fieryness : 1, 1, kInferno);
  const double factor = config_.need_factor[static_cast<std::size_t>(fieryness - 1)];
  const double need = std::ceil(b->total_area_m2() * factor / std::max(1.0, config_.need_area_m2));
  return std::clamp(static_cast<int>(need), 1, std::max(1, config_.need_max));
}

double MissionPlanner::value_of(EntityId building, double distance_sum_m, const std::vector<Point>& burning_given) const {
  const Building* b = world_.map.building(building);
  if (b == nullptr) return 0;
  std::vector<Point> own;
  if (burning_given.empty()) {
    for (const EntityId f : beliefs_.fires()) own.push_back(world_.map.building(f)->centroid);
  }
  const std::vector<Point>& burning = burning_given.empty() ? own : burning_given;
  const int index = static_cast<int>(b - world_.map.buildings.data());
  std::vector<Point> neighbours_burning;
  for (const int j : near_.of(index)) {
    const Building& n = world_.map.buildings[static_cast<std::size_t>(j)];
    if (believed_burning(beliefs_, n.id)) neighbours_burning.push_back(n.centroid);
  }
  const double hv = hull_value(b->centroid, neighbours_burning, burning, config_.value);
  return building_value(config_.value, unburnt_neighbours(world_.map, near_, beliefs_, index), hv, distance_sum_m);
}

void MissionPlanner::end_missions() {
  const int cycle = beliefs_.cycle();
  std::erase_if(missions_, [&](const auto& entry) {
    const agent::Mission& m = entry.second;
    if (cycle > m.until_cycle) return true;        // its time is up: free (the brigade drops it too)
    return !believed_burning(beliefs_, m.target);  // out: the brigade's target-out rule
  });
  std::erase_if(said_, [&](const auto& entry) { return !missions_.contains(entry.first); });
  allocator_->observe(brigades_);
}

void MissionPlanner::observe(const Forecast* forecast) {
  if (!first_sense_cycle_) first_sense_cycle_ = beliefs_.cycle();
  forecast_ = forecast;
  brigades_ = know_brigades();
  end_missions();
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

std::vector<agent::Mission> MissionPlanner::control_traffic(const RoadGraph::ArcMask& closures) {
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
    const auto reach = graph_.bfs_reach(v.position, closures);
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

std::vector<agent::Mission> MissionPlanner::plan() {
  const int cycle = beliefs_.cycle();
  last_ = PlanCycle{};
  last_.predicted_ignitions = forecast_ != nullptr ? forecast_->ignitions : -1;
  last_.cycle = cycle;
  last_.fires = static_cast<int>(beliefs_.fires().size());
  const std::vector<EntityId> free = free_brigades();
  last_.free = static_cast<int>(free.size());
  std::vector<agent::Mission> out;
  // Domains: what each brigade can reach, and how far, over the roads believed open.
  const RoadGraph::ArcMask closures = roads_.closures(cycle);
  if (!free.empty() && last_.fires > 0) {
    // Allocators read a domain only at the known fires, so each search stops once it has met them all.
    std::vector<RoadGraph::Node> fire_nodes;
    for (const EntityId fire : beliefs_.fires()) {
      if (const auto node = graph_.node_of(fire)) fire_nodes.push_back(*node);
    }
    std::vector<RoadGraph::Reach> reach;
    for (const EntityId id : free) reach.push_back(graph_.bfs_reach_until(brigades_.at(id).position, fire_nodes, closures));
    Allocation allocation = allocator_->allocate(*this, free, reach);
    last_.candidates = allocation.candidates;
    last_.critical = allocation.critical;
    if (allocation.assignment) last_.assignment = std::move(*allocation.assignment);
    for (const agent::Mission& m : allocation.missions) {
      missions_[m.brigade] = m;
      said_[m.brigade] = {cycle, 0};
    }
    out = std::move(allocation.missions);
  }
  if (allocator_->controls_traffic()) {
    const auto advice = control_traffic(closures);
    last_.advised = static_cast<int>(advice.size());
    for (const agent::Mission& m : advice) said_[m.brigade].cycle = cycle;
    out.insert(out.end(), advice.begin(), advice.end());
  }
  last_.missions = static_cast<int>(out.size());
  resaid_.clear();
  if (config_.resay) {
    std::set<EntityId> said_now;
    for (const agent::Mission& m : out) said_now.insert(m.brigade);
    for (const auto& [id, m] : missions_) {
      const auto said = said_.find(id);
      if (said_now.contains(id) || said == said_.end() || said->second.resays >= kMaxResays) continue;
      const auto view = brigades_.find(id);
      if (view == brigades_.end()) continue;
      const BrigadeView& v = view->second;
      // Heard after it was last said (a report of that cycle was made before it arrived), naming
      // another building, and not away for water or a refuge: it never got it. At most
      // kMaxResays times: a brigade that dropped it (its target-out rule) ignores each copy.
      if (v.heard_cycle <= said->second.cycle || v.target == m.target) continue;
      if (v.activity == agent::Activity::kRefilling || v.activity == agent::Activity::kToRefuge) continue;
      out.push_back(m);
      resaid_[id] = said->second;
      said->second = {cycle, said->second.resays + 1};
    }
    last_.resaid = static_cast<int>(resaid_.size());
  }
  return out;
}

void MissionPlanner::unsent(const std::vector<agent::Mission>& missions) {
  for (const agent::Mission& m : missions) {
    if (const auto resaid = resaid_.find(m.brigade); resaid != resaid_.end()) {
      said_[m.brigade] = resaid->second;  // not said again after all; it stays in force
      continue;
    }
    const auto it = missions_.find(m.brigade);
    if (it != missions_.end() && it->second == m) {
      missions_.erase(it);
      said_.erase(m.brigade);
    }
  }
}

}  // namespace fais::station
