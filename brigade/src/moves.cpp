#include "fais/brigade/moves.hpp"

#include <algorithm>

#include "fais/core/geometry.hpp"

namespace fais::brigade {

Moves::Moves(const World& world, const RoadGraph& graph, const agent::AgentWorld& beliefs, agent::RoadKnowledge& roads, MoveLimits limits)
    : world_(world), graph_(graph), beliefs_(beliefs), roads_(roads), limits_(limits) {
  for (const Refuge& r : world.scenario.refuges) refuges_.push_back(r.building);
  refill_points_ = refuges_;
  refill_points_.insert(refill_points_.end(), world.scenario.hydrants.begin(), world.scenario.hydrants.end());
}

bool Moves::in_range(EntityId building) const {
  const Building* b = world_.map.building(building);
  return b != nullptr && distance_mm(beliefs_.self().location, b->centroid) <= limits_.extinguish_range_mm;
}

bool Moves::at_refill_point() const {
  const EntityId here = beliefs_.self().position;
  return std::find(refill_points_.begin(), refill_points_.end(), here) != refill_points_.end() && !held(here);
}

bool Moves::is_hydrant(EntityId area) const {
  const auto& hydrants = world_.scenario.hydrants;
  return std::find(hydrants.begin(), hydrants.end(), area) != hydrants.end();
}

bool Moves::held(EntityId area) const {
  const auto it = held_.find(area);
  return it != held_.end() && beliefs_.cycle() <= it->second;
}

std::vector<EntityId> Moves::free_refill_points() const {
  std::vector<EntityId> out;
  for (const EntityId p : refill_points_) {
    if (!held(p)) out.push_back(p);
  }
  return out;
}

Decision Moves::go_to(Plan plan, EntityId goal, EntityId target) const {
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

Decision Moves::go_to_nearest(Plan plan, const std::vector<EntityId>& goals) const {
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

Decision Moves::shoot(Plan plan, EntityId target) const {
  Decision d;
  d.plan = plan;
  d.action = Decision::Action::kExtinguish;
  d.target = target;
  d.water_l = std::min(limits_.extinguish_max_l, beliefs_.self().water_l);
  return d;
}

Decision Moves::go_refill() const {
  // A refuge fills almost four times as fast as a hydrant: the nearest refuge it can reach, else
  // the nearest hydrant (strategies.md 1.1, ADF's refill order).
  Decision to_refuge = go_to_nearest(Plan::kRefill, refuges_);
  if (!to_refuge.no_path && !refuges_.empty()) return to_refuge;
  return go_to_nearest(Plan::kRefill, held_.empty() ? refill_points_ : free_refill_points());
}

std::vector<EntityId> Moves::roads_in_range(EntityId building) const { return roads_within(building, limits_.extinguish_range_mm); }

std::vector<EntityId> Moves::roads_within(EntityId building, int mm) const {
  std::vector<EntityId> out;
  const Building* b = world_.map.building(building);
  if (b == nullptr) return out;
  for (const Road& r : world_.map.roads) {
    if (distance_mm(r.centroid, b->centroid) <= mm) out.push_back(r.id);
  }
  return out;
}

Decision Moves::look_closer(const Decision& decision) const {
  std::vector<EntityId> near = roads_within(decision.target, limits_.sight_range_mm);
  std::erase(near, beliefs_.self().position);
  Decision d = go_to_nearest(decision.plan, near);
  d.target = decision.target;
  return d;
}

std::optional<EntityId> Moves::nearest_fire(const std::vector<int>& hops) const {
  std::optional<EntityId> best;
  int best_hops = 0;
  for (const EntityId fire : beliefs_.fires()) {
    const auto node = graph_.node_of(fire);
    if (!node || hops[*node] < 0) continue;
    const int h = fire_key(fire, hops[*node]);
    if (!best || h < best_hops) {  // fires() is by id: ties keep the lower id
      best = fire;
      best_hops = h;
    }
  }
  return best;
}

std::optional<EntityId> Moves::nearest_fire(const std::vector<int>& hops, const std::function<bool(EntityId)>& take, std::size_t tries) const {
  std::vector<std::pair<int, EntityId>> order;  // nearest_fire's order: key, then id
  for (const EntityId fire : beliefs_.fires()) {
    const auto node = graph_.node_of(fire);
    if (node && hops[*node] >= 0) order.emplace_back(fire_key(fire, hops[*node]), fire);
  }
  const std::size_t n = std::min(tries, order.size());
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end());
  for (std::size_t i = 0; i < n; ++i) {
    if (take(order[i].second)) return order[i].second;
  }
  return std::nullopt;
}

int Moves::fire_key(EntityId fire, int hops) const {
  // In range counts as zero hops: a brigade at one fire does not leave it for another.
  // Infernos last: after every younger fire it can reach.
  const bool inferno = limits_.infernos_last && beliefs_.building(fire)->fieryness == kInferno;
  return (inferno ? 1'000'000 : 0) + (in_range(fire) ? 0 : hops);
}

std::optional<EntityId> stalest_building(const Map& map, const RoadGraph& graph, const agent::AgentWorld& beliefs, const std::vector<int>& hops) {
  // Explore systematically: the nearest building the brigade has no news of; when it knows of
  // every reachable one, the one whose news is oldest. Visited areas are not goals again soon.
  std::optional<EntityId> best;
  std::pair<int, int> best_key{0, 0};  // (news age rank, hops)
  for (const Building& b : map.buildings) {
    const auto node = graph.node_of(b.id);
    if (!node || hops[*node] <= 0) continue;
    const agent::BuildingBelief* belief = beliefs.building(b.id);
    const int seen = belief ? belief->seen_cycle : -1;
    const std::pair<int, int> key{seen, hops[*node]};
    if (!best || key < best_key) {
      best = b.id;
      best_key = key;
    }
  }
  return best;
}

std::optional<EntityId> Moves::wander_goal(const std::vector<int>& hops) const { return stalest_building(world_.map, graph_, beliefs_, hops); }

}  // namespace fais::brigade
