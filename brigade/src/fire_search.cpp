#include "fais/brigade/fire_search.hpp"

#include <algorithm>
#include <map>

#include "fais/brigade/moves.hpp"
#include "fais/brigade/sectors.hpp"
#include "fais/core/geometry.hpp"

namespace fais::brigade {

FireSearch::FireSearch(const World& world, EntityId me, SearchConfig config) : world_(world), me_(me), config_(config) {
  const BrigadeSector sector = brigade_sector(world, me);
  sector_of_building_ = sector.of_building;
  my_sector_ = sector.mine;
  // Made now, before the first sense, not at the first clue: on the suite it was the slowest
  // cycle of a brigade's run (Berlin2 seed 103: 21.8 ms at cycle 27; NY1 10.8 ms).
  if (config_.clue_temperature_c > 0) near_buildings();
}

bool FireSearch::draws_me(const agent::AgentWorld& beliefs, EntityId fire, int brigades) const {
  const Building* b = world_.map.building(fire);
  if (b == nullptr) return false;
  const int draws = brigades > 0 ? brigades : config_.per_fire;
  const double mine = distance_mm(beliefs.self().location, b->centroid);
  int nearer = 0;
  for (const auto& [id, report] : beliefs.agents()) {
    if (id == me_ || beliefs.cycle() - report.cycle > config_.report_age) continue;
    const Area* at = world_.map.area(report.position);
    if (at == nullptr) continue;  // not a brigade on the map (the station reports no position)
    const double theirs = distance_mm(at->centroid, b->centroid);
    // Ties go to the lower id, so two brigades at one place do not both stay away.
    if (theirs < mine || (theirs == mine && id < me_)) {
      if (++nearer >= draws) return false;
    }
  }
  return true;
}

const std::vector<std::vector<std::size_t>>& FireSearch::near_buildings() const {
  if (!near_.empty() || world_.map.buildings.empty()) return near_;
  // Buckets of clue_radius on a side: a building's neighbours are in its bucket or the eight
  // around it.
  const auto& buildings = world_.map.buildings;
  const double side = std::max(1, config_.clue_radius_mm);
  std::map<std::pair<long, long>, std::vector<std::size_t>> buckets;
  auto bucket_of = [&](const Point& p) { return std::pair<long, long>(static_cast<long>(p.x / side), static_cast<long>(p.y / side)); };
  for (std::size_t i = 0; i < buildings.size(); ++i) buckets[bucket_of(buildings[i].centroid)].push_back(i);
  near_.resize(buildings.size());
  for (std::size_t i = 0; i < buildings.size(); ++i) {
    const auto [bx, by] = bucket_of(buildings[i].centroid);
    for (long dx = -1; dx <= 1; ++dx) {
      for (long dy = -1; dy <= 1; ++dy) {
        const auto it = buckets.find({bx + dx, by + dy});
        if (it == buckets.end()) continue;
        for (const std::size_t j : it->second) {
          if (distance_mm(buildings[i].centroid, buildings[j].centroid) <= config_.clue_radius_mm) near_[i].push_back(j);
        }
      }
    }
    std::sort(near_[i].begin(), near_[i].end());
  }
  return near_;
}

std::optional<EntityId> FireSearch::clue_goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const {
  if (config_.clue_temperature_c <= 0) return std::nullopt;
  std::optional<EntityId> best;
  int best_hops = 0;
  for (const auto& [id, belief] : beliefs.buildings()) {
    if (belief.fieryness != 0 || belief.temperature_c < config_.clue_temperature_c || beliefs.cycle() - belief.seen_cycle > config_.revisit) continue;
    const Building* clue = world_.map.building(id);
    if (clue == nullptr) continue;
    const auto& near = near_buildings()[static_cast<std::size_t>(clue - world_.map.buildings.data())];
    // Explained by a fire it knows within the radius: not a clue.
    if (std::any_of(near.begin(), near.end(), [&](std::size_t j) {
          const agent::BuildingBelief* b = beliefs.building(world_.map.buildings[j].id);
          return b != nullptr && is_burning(b->fieryness);
        })) {
      continue;
    }
    if (!draws_me(beliefs, id)) continue;
    for (const std::size_t j : near) {
      const Building& b = world_.map.buildings[j];
      const auto node = graph.node_of(b.id);
      if (!node || hops[*node] <= 0) continue;
      const agent::BuildingBelief* seen = beliefs.building(b.id);
      if (seen != nullptr && beliefs.cycle() - seen->seen_cycle < config_.clue_recheck) continue;
      if (!best || hops[*node] < best_hops) {
        best = b.id;
        best_hops = hops[*node];
      }
    }
  }
  return best;
}

std::optional<EntityId> FireSearch::goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const {
  if (const auto clue = clue_goal(beliefs, graph, hops)) return clue;
  const int stale_before = beliefs.cycle() - config_.revisit;
  std::optional<EntityId> in_sector;
  std::pair<int, int> in_sector_key{0, 0};  // never seen first, then stale; nearest first
  for (std::size_t i = 0; i < world_.map.buildings.size(); ++i) {
    if (sector_of_building_[i] != my_sector_) continue;
    const Building& b = world_.map.buildings[i];
    const auto node = graph.node_of(b.id);
    if (!node || hops[*node] <= 0) continue;
    const agent::BuildingBelief* belief = beliefs.building(b.id);
    const int seen = belief ? belief->seen_cycle : -1;
    if (seen >= stale_before) continue;
    // In its sector: the nearest building never seen, then the nearest with stale news.
    const std::pair<int, int> sector_key{seen < 0 ? -1 : 0, hops[*node]};
    if (!in_sector || sector_key < in_sector_key) {
      in_sector = b.id;
      in_sector_key = sector_key;
    }
  }
  if (in_sector) return in_sector;
  return stalest_building(world_.map, graph, beliefs, hops);  // its sector all fresh: wander mode's goal
}

}  // namespace fais::brigade
