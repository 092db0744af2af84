#include "fais/station/sample_allocator.hpp"

namespace fais::station {

void SampleAllocator::observe(const std::map<EntityId, BrigadeView>& brigades) {
  // A brigade that went to refill is free again only once full.
  for (const auto& [id, v] : brigades) {
    if (v.water_l < useful_shot_l_ || v.activity == agent::Activity::kRefilling) refilling_.insert(id);
    if (v.water_l >= tank_max_l_) refilling_.erase(id);
  }
}

Allocation SampleAllocator::allocate(const MissionPlanner& planner, const std::vector<EntityId>& free,
                                     const std::vector<RoadGraph::Reach>& reach) {
  const int cycle = planner.beliefs().cycle();
  std::vector<bool> taken(free.size(), false);
  std::set<EntityId> worked;
  for (const auto& [id, m] : planner.missions()) worked.insert(m.target);
  Allocation out;
  for (const EntityId fire : planner.beliefs().fires()) {
    if (worked.contains(fire)) continue;
    const auto node = planner.graph().node_of(fire);
    if (!node) continue;
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < free.size(); ++i) {
      if (taken[i] || reach[i].hops[*node] < 0) continue;
      if (!best || reach[i].metres[*node] < reach[*best].metres[*node]) best = i;
    }
    if (!best) continue;
    taken[*best] = true;
    out.missions.push_back(agent::Mission{free[*best], fire, kNoEntity, cycle + kUntilOutCycles});
  }
  return out;
}

}  // namespace fais::station
