#pragma once
// B2 Sample-Station's allocation (strategies.md 1.1, 1.7; ADF's SampleFireTargetAllocator): each
// reported fire, by id, to the nearest free brigade, one brigade per building; the mission lasts
// until the building is out, and a brigade that went to refill is free again only once full. No
// traffic control.

#include <set>

#include "fais/station/mission_planner.hpp"

namespace fais::station {

class SampleAllocator : public MissionAllocator {
public:
  explicit SampleAllocator(const MissionConfig& config) : useful_shot_l_(config.useful_shot_l), tank_max_l_(config.tank_max_l) {}
  Allocation allocate(const MissionPlanner& planner, const std::vector<EntityId>& free,
                      const std::vector<RoadGraph::Reach>& reach) override;
  void observe(const std::map<EntityId, BrigadeView>& brigades) override;
  bool holds(EntityId brigade) const override { return refilling_.contains(brigade); }
  bool controls_traffic() const override { return false; }

  /// A B2 mission's time: until its building is out (the planner ends it then).
  static constexpr int kUntilOutCycles = 10000;

private:
  int useful_shot_l_ = 0;
  int tank_max_l_ = 0;
  std::set<EntityId> refilling_;  ///< brigades free again only when full
};

}  // namespace fais::station
