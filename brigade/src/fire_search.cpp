#include "fais/brigade/fire_search.hpp"

#include <algorithm>

#include "fais/brigade/sectors.hpp"
#include "fais/core/geometry.hpp"

namespace fais::brigade {

FireSearch::FireSearch(const World& world, EntityId me, SearchConfig config) : world_(world), me_(me), config_(config) {
  const BrigadeSector sector = brigade_sector(world, me);
  sector_of_building_ = sector.of_building;
  my_sector_ = sector.mine;
}

bool FireSearch::draws_me(const agent::AgentWorld& beliefs, EntityId fire) const {
  const Building* b = world_.map.building(fire);
  if (b == nullptr) return false;
  const double mine = distance_mm(beliefs.self().location, b->centroid);
  int nearer = 0;
  for (const auto& [id, report] : beliefs.agents()) {
    if (id == me_ || beliefs.cycle() - report.cycle > config_.report_age) continue;
    const Area* at = world_.map.area(report.position);
    if (at == nullptr) continue;  // not a brigade on the map (the station reports no position)
    const double theirs = distance_mm(at->centroid, b->centroid);
    // Ties go to the lower id, so two brigades at one place do not both stay away.
    if (theirs < mine || (theirs == mine && id < me_)) {
      if (++nearer >= config_.per_fire) return false;
    }
  }
  return true;
}

std::optional<EntityId> FireSearch::goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const {
  const int stale_before = beliefs.cycle() - config_.revisit;
  std::optional<EntityId> in_sector;
  std::pair<int, int> in_sector_key{0, 0};  // never seen first, then stale; nearest first
  std::optional<EntityId> anywhere;
  std::pair<int, int> anywhere_key{0, 0};
  for (std::size_t i = 0; i < world_.map.buildings.size(); ++i) {
    const Building& b = world_.map.buildings[i];
    const auto node = graph.node_of(b.id);
    if (!node || hops[*node] <= 0) continue;
    const agent::BuildingBelief* belief = beliefs.building(b.id);
    const int seen = belief ? belief->seen_cycle : -1;
    const std::pair<int, int> key{seen, hops[*node]};
    if (!anywhere || key < anywhere_key) {
      anywhere = b.id;
      anywhere_key = key;
    }
    if (sector_of_building_[i] != my_sector_ || seen >= stale_before) continue;
    // In its sector: the nearest building never seen, then the nearest with stale news.
    const std::pair<int, int> sector_key{seen < 0 ? -1 : 0, hops[*node]};
    if (!in_sector || sector_key < in_sector_key) {
      in_sector = b.id;
      in_sector_key = sector_key;
    }
  }
  if (in_sector) return in_sector;
  return anywhere;
}

}  // namespace fais::brigade
