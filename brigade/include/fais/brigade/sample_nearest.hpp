#pragma once
// B0 Sample-Nearest (strategies.md 1.1 and 1.7: the current ADF sample's fire logic, no
// coordination), and B2's brigade, which is B0's going where the B2 station sends it.

#include <vector>

#include "fais/brigade/policy.hpp"

namespace fais::brigade {

class SampleNearestPolicy final : public Policy {
public:
  /// `obey_station`: B2's brigade, which takes the station's building while it burns.
  SampleNearestPolicy(const World& world, EntityId me, bool obey_station);
  Decision decide(const agent::Sense& sense, Moves& moves) override;

private:
  bool obey_station_;
  std::vector<int> sector_of_building_;  ///< K-means sector per building (map order)
  int my_sector_ = 0;                    ///< this brigade's sector
  bool refilling_ = false;
};

}  // namespace fais::brigade
