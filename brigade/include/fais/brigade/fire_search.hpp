#pragma once
// FAIS's search for fires while some are unknown (issue 27; strategies.md 1.8). The paper's
// wander mode explores only when no fire is known; then every brigade without a mission heads
// for the nearest known fire, and fires nobody has seen grow unseen (the anatomy: the station
// knew 4-18% of the buildings on fire on the suite's maps, the oracle 100%). As the ADF sample
// of 2019 does (SampleKMeans, SampleSearch and its detector giving each known fire its two
// nearest brigades), a brigade with no mission:
//   - takes a known fire only if it is in range, or it is among the `per_fire` brigades nearest
//     that fire of those it knows (itself and every brigade whose feedback it heard lately);
//   - else searches its own sector (K-means over the buildings, k = the scenario's brigades, the
//     i-th by id taking sector i): the nearest building of it never seen, then the nearest with
//     no news for `revisit` cycles, news from others counting (a heard report is as good as a
//     look); its sector all fresh, the city's stalest building it can reach (wander mode's rule).

#include <optional>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/core/world.hpp"

namespace fais::brigade {

struct SearchConfig {
  bool on = true;      ///< `fais.brigade.search`
  int per_fire = 2;    ///< `fais.brigade.search.per-fire`: brigades a known fire draws unasked
  int revisit = 30;    ///< `fais.brigade.search.revisit`: cycles after which news is stale
  int report_age = 10; ///< another brigade's feedback older than this does not count it
};

class FireSearch {
public:
  FireSearch(const World& world, EntityId me, SearchConfig config);

  /// Whether this brigade, standing at `self` on no mission, should take known fire `fire`
  /// itself: fewer than per_fire of the brigades it knows (free or not) are nearer that fire.
  bool draws_me(const agent::AgentWorld& beliefs, EntityId fire) const;
  /// The building to look at next; none when nothing it can reach is stale.
  std::optional<EntityId> goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const;

  int sector() const { return my_sector_; }
  const SearchConfig& config() const { return config_; }

private:
  const World& world_;
  EntityId me_;
  SearchConfig config_;
  std::vector<int> sector_of_building_;  ///< in map.buildings order
  int my_sector_ = 0;
};

}  // namespace fais::brigade
