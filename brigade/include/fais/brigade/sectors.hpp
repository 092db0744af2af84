#pragma once
// K-means sectors of a city for the B0 baseline (strategies.md 1.1: ADF's sample brigades look
// for fires in their own K-means cluster of buildings first, k = the number of fire brigades).

#include <vector>

#include "fais/core/world.hpp"

namespace fais::brigade {

/// Buildings grouped into `k` sectors by Lloyd's K-means on their centres (Eigen), started from
/// `k` buildings evenly spaced in id order and run to convergence (at most 100 rounds): the same
/// map and k always give the same sectors. Sectors are numbered by their centre (x, then y).
struct Sectors {
  std::vector<int> of_building;  ///< sector per building, in map.buildings order
  int count = 0;
};
Sectors kmeans_sectors(const Map& map, int k);

}  // namespace fais::brigade
