#pragma once
// Collision detection (paper, section 4.1): a brigade told to move that did not leave its area has
// run into a jam or a blockade on the way to the next area of its path. After `strikes`
// such cycles in a row on the same directed edge, that edge leaves the brigade's graph for
// `block_cycles` cycles (RoadKnowledge::block_edge), then returns as open: jams clear, and a
// police force may clear a blockade. Progress along the path, or another plan, starts the count
// again.

#include <optional>
#include <vector>

#include "fais/core/world.hpp"

namespace fais::brigade {

struct CollisionConfig {
  /// Measured on seeds 6-10 (README, "The FAIS station"): 4 cycles without progress, out for 3,
  /// against 2 and 10 first tried (sakae 0.758 against 0.667, kobe 0.962 against 0.992; off:
  /// 0.756 and 0.901). A jam on our kernel's roads clears if one waits; a detour often meets another.
  int strikes = 4;        ///< cycles without progress on one edge before it is removed
  int block_cycles = 3;   ///< how long a removed edge stays out of the graph
};

/// A directed edge to remove, and the first cycle it is back.
struct BlockedEdge {
  EntityId from = kNoEntity;
  EntityId to = kNoEntity;
  int until = 0;
};

class CollisionDetector {
public:
  explicit CollisionDetector(CollisionConfig config = {}) : config_(config) {}

  /// Once per cycle, with the move the brigade sent last cycle (its path, empty when it did
  /// not move) and the area it is in now. Returns the edge to remove when it has struck out.
  std::optional<BlockedEdge> observe(const std::vector<EntityId>& sent_path, EntityId now, int cycle);

  int strikes() const { return strikes_; }
  const CollisionConfig& config() const { return config_; }

private:
  CollisionConfig config_;
  EntityId from_ = kNoEntity;  ///< the edge being counted
  EntityId to_ = kNoEntity;
  int strikes_ = 0;
};

}  // namespace fais::brigade
