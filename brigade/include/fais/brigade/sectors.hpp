#pragma once
// K-means sectors of a city for B0 and FAIS's search (strategies.md 1.1: ADF's sample brigades look
// for fires in their own K-means cluster of buildings first, k = the number of fire brigades).

#include <map>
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

/// Each fire brigade of the scenario's sector (ADF's KMeansClustering.assignAgents): the sectors
/// take turns, each taking the unassigned brigade nearest its centre (the mean of its buildings'
/// centres), until every brigade has one. ADF measures by path; here by straight line from where
/// the scenario puts the brigade, so that every brigade computes the same answer cheaply. Ties go
/// to the lower id. Keyed by brigade id.
std::map<EntityId, int> brigade_sectors(const World& world, const Sectors& sectors);

/// One sector per fire brigade of the scenario (k = their number, strategies.md 1.1), and
/// brigade `me`'s (0 if it is not one of them): B0's and FAIS's search sectors.
struct BrigadeSector {
  std::vector<int> of_building;  ///< in map.buildings order
  int mine = 0;
};
BrigadeSector brigade_sector(const World& world, EntityId me);

}  // namespace fais::brigade
