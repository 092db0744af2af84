#pragma once
// B3 MRL-Hull's brigade (strategies.md 1.2 and 1.7): MRL's target choice (mrl_hull.hpp), its water
// rules and its stuck mode; paths on the road knowledge every FAIS brigade has (blockades it saw
// or heard of).

#include <vector>

#include "fais/brigade/mrl_hull.hpp"
#include "fais/brigade/policy.hpp"

namespace fais::brigade {

class MrlHullPolicy final : public Policy {
public:
  MrlHullPolicy(const World& world, EntityId me, int extinguish_max_l, int extinguish_range_mm, MrlConfig config);
  Decision decide(const agent::Sense& sense, Moves& moves) override;

private:
  Decision choose(Moves& moves);

  EntityId me_;
  MrlHull mrl_;                        ///< clusters, controllability, its last target
  bool refilling_ = false;
  int brigades_here_ = 0;              ///< other brigades seen in its area (a refuge's share)
  int refill_rate_l_ = 0;              ///< the most water a cycle at a refill point added
  int last_water_l_ = -1;              ///< the tank last cycle
  EntityId last_position_ = kNoEntity; ///< where it stood last cycle
  int stuck_cycles_ = 0;               ///< cycles its moves left it where it was
  std::vector<EntityId> last_path_;    ///< the move it chose last cycle
};

}  // namespace fais::brigade
