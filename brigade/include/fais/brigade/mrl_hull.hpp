#pragma once
// B3 MRL-Hull's fire logic (strategies.md 1.2 and 1.7): MRL's brigades, world champions for years,
// reimplemented from that description, DDS-free. Fully distributed: each brigade clusters the fires
// it believes burning, builds each cluster's convex hull from the buildings' apexes (CGAL, through
// station::convex_hull), takes the border ring between the hull scaled by 0.9 and by 1.1 about its
// centre, and targets its nearest cluster:
//   - controllable (cluster energy / 50 < brigades x water per cycle; a cluster that was not must
//     pass / 20 to be again): the ZJU-based cost over the cluster's burning buildings, lowest first;
//   - else the border buildings in a cone toward the most valuable region of the city (regions
//     valued by the unburnt floor area and gas stations in them), nearest first.
// Fires first seen burning more than 30 cycles ago cost 2000 more (old fires are abandoned).
// Where the description leaves a number open (the cluster link distance, the distance factor's
// scale, the region grid, the cone), the choice is named in MrlConfig with the reason.

#include <array>
#include <map>
#include <optional>
#include <set>
#include <vector>

#include "fais/agent/agent_world.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"

namespace fais::brigade {

struct MrlConfig {
  /// Two burning buildings whose outlines come this close belong to one cluster. MRL clusters by
  /// the fire model's neighbours; 30 m is within the fire's radiation reach on RCRS maps.
  int cluster_link_mm = 30000;
  double controllable_divisor = 50;    ///< clusterEnergy / 50 < nFB x maxPower
  double controllable_again_divisor = 20;  ///< the stricter test after being uncontrollable
  double border_inner = 0.9;           ///< border ring: outside the hull scaled by this ...
  double border_outer = 1.1;           ///< ... and inside the hull scaled by this
  int old_fire_cycles = 30;            ///< first seen burning longer ago: +2000
  /// ZJU cost: time to move = (distance - extinguish range) / 40 000 mm per cycle, times the
  /// piecewise factor 1.3 / 1.9 / 2.6 / 3.1 (up to 1, 2, 4 cycles, beyond), times this (our scale:
  /// one cycle away is worth about a fresh-fire discount), capped at distance_cap.
  double distance_weight = 20;
  double distance_cap = 400;
  int region_grid = 4;       ///< regions: the map's extent cut into this x this cells
  double cone_half_deg = 45;  ///< border buildings within this angle of the line to the best region
  /// Per-material constants (resq-fire.{wooden,steel,concrete}_{capacity,energy}) for a
  /// building's heat capacity (energy = temperature x capacity) and its initial fuel.
  std::array<double, 3> capacity_per_m3{1.1, 1.0, 1.5};
  std::array<double, 3> energy_per_m3{2400.0, 800.0, 350.0};
};

/// One cluster of burning buildings, as a brigade believes it.
struct FireCluster {
  std::vector<EntityId> fires;   ///< by id
  std::vector<Point> hull;       ///< convex hull of the fires' apexes, counter-clockwise
  Point centre;                  ///< the hull's vertex mean
  double energy = 0;             ///< sum of temperature x heat capacity
  std::vector<EntityId> border;  ///< fires with an apex in the 0.9-1.1 ring of the hull
};

/// Clusters the believed fires (single-link on outline distance), hull, centre, energy and border
/// ring. Deterministic: clusters in ascending order of their lowest fire id.
std::vector<FireCluster> fire_clusters(const World& world, const agent::AgentWorld& beliefs, const MrlConfig& config);

/// MRL's controllability test, with its hysteresis.
bool controllable(double energy, int brigades, int water_per_cycle_l, bool was_uncontrollable, const MrlConfig& config);

/// The state a B3 brigade keeps from cycle to cycle: when it first believed each fire burning,
/// which clusters were uncontrollable, its last target.
class MrlHull {
public:
  MrlHull(const World& world, int brigades, int water_per_cycle_l, int extinguish_range_mm, MrlConfig config = {});

  /// The building to go for now, from the beliefs and where the brigade is; none without fires.
  std::optional<EntityId> choose_target(const agent::AgentWorld& beliefs, Point me);
  /// The ZJU-based cost of `building` for a brigade at `me` (lower is better; strategies.md 1.2).
  double zju_cost(const agent::AgentWorld& beliefs, EntityId building, Point me, double cluster_scale) const;
  /// The centre of the most valuable region (unburnt floor area and gas stations) as believed.
  Point best_region(const agent::AgentWorld& beliefs) const;
  const MrlConfig& config() const { return config_; }

private:
  double fuel_share(const Building& b) const;

  const World& world_;
  int brigades_;
  int water_per_cycle_l_;
  int extinguish_range_mm_;
  MrlConfig config_;
  double max_fuel_ = 1;
  double mean_area_m2_ = 0;  ///< mean total floor area: a gas station's weight in best_region
  std::map<EntityId, int> first_burning_;     ///< building -> first cycle believed burning
  std::set<EntityId> uncontrollable_fires_;   ///< fires of clusters found uncontrollable last cycle
  std::optional<EntityId> last_target_;
};

}  // namespace fais::brigade
