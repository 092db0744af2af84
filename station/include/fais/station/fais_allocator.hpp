#pragma once
// The FAIS station's allocation (paper, section 5): V(b) of every building believed burning that
// some free brigade can reach (valuation.hpp, hull.hpp; J = the free brigades whose domain holds
// b), plus the forecast's spread term; the most valuable `candidates` of them. In the critical
// section (the first critical_cycles cycles with a fire known) every free brigade goes to the
// best one it can reach; after it, the candidates go to the free brigades as the degree-limited
// assignment (assignment.hpp), each building at most its need.

#include <optional>

#include "fais/station/mission_planner.hpp"

namespace fais::station {

class FaisAllocator : public MissionAllocator {
public:
  explicit FaisAllocator(AssignmentSolver solve) : solve_(std::move(solve)) {}
  Allocation allocate(const MissionPlanner& planner, const std::vector<EntityId>& free,
                      const std::vector<RoadGraph::Reach>& reach) override;

private:
  AssignmentSolver solve_;
  std::optional<int> first_fire_cycle_;  ///< the critical section counts from it
};

}  // namespace fais::station
