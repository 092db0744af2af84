#include "fais/brigade/collision_detector.hpp"

namespace fais::brigade {

std::optional<BlockedEdge> CollisionDetector::observe(const std::vector<EntityId>& sent_path, EntityId now, int cycle) {
  // Only a move counts, and only when the brigade is still where the move began: anywhere else
  // on (or off) its path is progress, or a new situation.
  if (sent_path.size() < 2 || now != sent_path.front()) {
    strikes_ = 0;
    from_ = to_ = kNoEntity;
    return std::nullopt;
  }
  const EntityId from = sent_path[0];
  const EntityId to = sent_path[1];
  if (from != from_ || to != to_) {
    from_ = from;
    to_ = to;
    strikes_ = 0;
  }
  if (++strikes_ < config_.strikes) return std::nullopt;
  strikes_ = 0;
  from_ = to_ = kNoEntity;
  return BlockedEdge{from, to, cycle + config_.block_cycles};
}

}  // namespace fais::brigade
