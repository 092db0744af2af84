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
//     look); its sector all fresh, the city's stalest building it can reach (wander mode's rule);
//   - before its sector, heat clues (MRL 2013's HeatTracerDecisionMaker, S.O.S's FireSearch): an
//     unburnt building it believes warm (resq-fire heats a building only by a fire's radiation
//     and air, rcrs-model.md 1.4-1.6: an unburnt one starts at 0 degrees) with no known fire
//     within clue_radius explains it: a fire nobody has seen. The clue draws the per_fire
//     nearest brigades, as a fire does; they look at the buildings within clue_radius of it
//     with no news for clue_recheck cycles, nearest first.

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
  /// `fais.brigade.search.clue-temperature`: an unburnt building this warm (degrees) is a clue; 0: no clues.
  double clue_temperature_c = 20;
  int clue_radius_mm = 50000;  ///< `fais.brigade.search.clue-radius` (metres in the file)
  int clue_recheck = 10;       ///< `fais.brigade.search.clue-recheck`
  /// `fais.brigade.search.per-fire-need`: a fire draws as many as the station's need for it
  /// (floor area and fieryness, station.need.*), at least per_fire. Off: per_fire for every fire.
  bool per_fire_need = false;
};

class FireSearch {
public:
  FireSearch(const World& world, EntityId me, SearchConfig config);

  /// Whether this brigade, standing at `self` on no mission, should take known fire `fire`
  /// itself: fewer than `brigades` (0: per_fire) of the brigades it knows (free or not) are
  /// nearer that fire.
  bool draws_me(const agent::AgentWorld& beliefs, EntityId fire, int brigades = 0) const;
  /// The building to look at next; none when nothing it can reach is stale.
  std::optional<EntityId> goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const;
  /// The building to look at for a heat clue that draws it; none without such a clue.
  std::optional<EntityId> clue_goal(const agent::AgentWorld& beliefs, const RoadGraph& graph, const std::vector<int>& hops) const;

  int sector() const { return my_sector_; }
  const SearchConfig& config() const { return config_; }

private:
  const World& world_;
  EntityId me_;
  SearchConfig config_;
  std::vector<int> sector_of_building_;  ///< in map.buildings order
  /// Per building (map order), the buildings within clue_radius of it, itself included; made
  /// when the search is (clues on).
  const std::vector<std::vector<std::size_t>>& near_buildings() const;
  mutable std::vector<std::vector<std::size_t>> near_;
  int my_sector_ = 0;
};

}  // namespace fais::brigade
