#include "fais/brigade/sample_nearest.hpp"

#include <algorithm>

#include "fais/brigade/sectors.hpp"
#include "fais/core/geometry.hpp"

namespace fais::brigade {

SampleNearestPolicy::SampleNearestPolicy(const World& world, EntityId me, bool obey_station) : obey_station_(obey_station) {
  const BrigadeSector sector = brigade_sector(world, me);
  sector_of_building_ = sector.of_building;
  my_sector_ = sector.mine;
}

Decision SampleNearestPolicy::decide(const agent::Sense&, Moves& moves) {
  // strategies.md 1.1 (ADF's SampleBuildingDetector and DefaultExtActionFireFighting): no layers,
  // no collision detection, blockades ignored by the planner (Dijkstra on the whole graph).
  const World& world = moves.world();
  const RoadGraph& graph = moves.graph();
  const agent::AgentWorld& beliefs = moves.beliefs();
  const MoveLimits& limits = moves.limits();
  const agent::BodyState& self = beliefs.self();
  const EntityId here = self.position;
  auto walk = [&](Plan plan, EntityId goal, EntityId target, bool drop_last_building) {
    Decision d;
    d.plan = plan;
    d.target = target;
    if (goal == here) return d;
    if (auto path = graph.shortest_path(here, goal)) {
      d.action = Decision::Action::kMove;
      d.path = std::move(path->areas);
      if (drop_last_building && d.path.size() > 2 && world.map.building(d.path.back()) != nullptr) d.path.pop_back();
    } else {
      d.no_path = true;
    }
    return d;
  };
  auto nearest_of = [&](const std::vector<EntityId>& goals) -> std::optional<EntityId> {
    std::optional<EntityId> best;
    double best_mm = 0;
    for (const EntityId g : goals) {
      const auto p = graph.shortest_path(here, g);
      if (p && (!best || p->length_mm < best_mm)) {
        best = g;
        best_mm = p->length_mm;
      }
    }
    return best;
  };
  // Rest at a refuge when badly hurt.
  if (self.damage >= kBaselineHurtDamage) {
    if (const auto refuge = nearest_of(moves.refuges())) return walk(Plan::kRefuge, *refuge, kNoEntity, false);
  }
  // Refill from one full shot or less, to a full tank; refuges first, then hydrants.
  if (self.water_l <= limits.extinguish_max_l) refilling_ = true;
  if (refilling_ && self.water_l >= limits.tank_max_l) refilling_ = false;
  // ADF's DefaultExtActionFireFighting.calcRefill: it fills only at a refuge, walking past
  // hydrants; at a hydrant only when no refuge can be reached.
  if (refilling_) {
    const bool at_refuge = std::find(moves.refuges().begin(), moves.refuges().end(), here) != moves.refuges().end();
    const auto refuge = at_refuge ? std::optional<EntityId>(here) : nearest_of(moves.refuges());
    if (at_refuge || (!refuge && moves.at_refill_point())) {
      Decision d;
      d.plan = Plan::kRefill;
      return d;
    }
    auto goal = refuge;
    if (!goal) goal = nearest_of(world.scenario.hydrants);
    if (goal) return walk(Plan::kRefill, *goal, kNoEntity, false);
  }
  // B2: the station's building while it burns (ADF's sample brigade takes the allocator's target).
  std::vector<EntityId> candidates;
  if (const auto& mission = beliefs.mission(); obey_station_ && mission && beliefs.cycle() <= mission->until_cycle) {
    const agent::BuildingBelief* b = beliefs.building(mission->target);
    // ADF's CommandExecutorFire obeys whatever its own world model says, until that shows the
    // building out: a building it has no news of is taken too.
    if (b == nullptr || is_burning(b->fieryness)) candidates.push_back(mission->target);
  }
  // Else burning buildings it knows in its sector, else all; infernos last, then the nearest.
  if (candidates.empty()) {
    for (const EntityId fire : beliefs.fires()) {
      const auto index = static_cast<std::size_t>(world.map.building(fire) - world.map.buildings.data());
      if (index < sector_of_building_.size() && sector_of_building_[index] == my_sector_) candidates.push_back(fire);
    }
  }
  if (candidates.empty()) candidates = beliefs.fires();
  std::optional<EntityId> target;
  std::pair<int, double> best_key{0, 0};
  for (const EntityId fire : candidates) {
    const agent::BuildingBelief* belief = beliefs.building(fire);  // none: a mission to a fire it has not heard of
    const std::pair<int, double> key{belief != nullptr && belief->fieryness == kInferno ? 1 : 0,
                                     distance_mm(self.location, world.map.building(fire)->centroid)};
    if (!target || key < best_key) {
      target = fire;
      best_key = key;
    }
  }
  if (target) {
    if (best_key.second < limits.extinguish_range_mm && self.water_l > 0) return moves.shoot(Plan::kOwnFire, *target);
    return walk(Plan::kOwnFire, *target, *target, true);
  }
  const auto hops = graph.bfs_hops(here);
  if (const auto goal = moves.wander_goal(hops)) return walk(Plan::kWander, *goal, kNoEntity, false);
  Decision d;
  d.plan = Plan::kWander;
  return d;
}

}  // namespace fais::brigade
