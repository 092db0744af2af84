#include "fais/scenario/jam_site.hpp"

#include <algorithm>
#include <optional>
#include <set>

#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/kernel/traffic.hpp"

namespace fais::scenario {

JamSite find_jam_site(const fais::World& world, const fais::Config& config) {
  const double range_mm = static_cast<double>(config.get_int("fire.extinguish.max-distance", 50000));
  const kernel::Traffic traffic(world.map, kernel::TrafficConfig::from(config));
  std::optional<JamSite> best;
  for (const Building& b : world.map.buildings) {
    // Big enough to burn for a while (rcrs-model.md 1.2: fuel grows with volume).
    if (b.use != BuildingUse::kOrdinary || b.total_area_m2() < 300) continue;
    std::set<EntityId> in_range;
    int room = 0;
    for (const Road& r : world.map.roads) {
      if (distance_mm(r.centroid, b.centroid) > range_mm) continue;
      in_range.insert(r.id);
      room += 2 * traffic.room(r.id)->capacity_per_direction;
    }
    if (in_range.empty()) continue;
    int stands = 0;
    for (const Building& s : world.map.buildings) {
      if (s.id == b.id || s.use != BuildingUse::kOrdinary || distance_mm(s.centroid, b.centroid) > range_mm) continue;
      const auto doors = s.entrances();
      const bool outside = !doors.empty() && std::none_of(doors.begin(), doors.end(), [&](EntityId d) { return in_range.contains(d) || world.map.building(d) != nullptr; });
      stands += outside;
    }
    const JamSite site{b.id, room, stands};
    if (site.stands < 2) continue;
    if (!best || std::pair(site.road_room, -site.stands) < std::pair(best->road_room, -best->stands)) best = site;
  }
  if (!best) throw InputError(world.map.name + ": no building with two or more buildings in extinguishing range that open onto roads outside it");
  return *best;
}

}  // namespace fais::scenario
