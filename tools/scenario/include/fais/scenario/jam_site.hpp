#pragma once
// Where a crowd sent to one fire jams soonest (issue 13's traffic case, the paper's figure 5),
// for `fais scenario --fire-at-jam-site`: a map fact from the gis's map and the kernel's traffic
// model, nothing else.

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::scenario {

/// Of the buildings with two or more others in extinguishing range that open only onto roads
/// outside that range (where a brigade told to stand need not queue for the roads at the fire;
/// buildings hold any number), the one whose in-range roads hold the fewest brigades in the
/// kernel's traffic model.
struct JamSite {
  EntityId building = kNoEntity;
  int road_room = 0;  ///< brigades the in-range roads hold, both directions
  int stands = 0;     ///< buildings in range whose doors open outside it
};

/// The jam site of `world`'s map under `config` (fire.extinguish.max-distance and the traffic
/// keys); fais::InputError naming the map when no building qualifies.
JamSite find_jam_site(const World& world, const Config& config);

}  // namespace fais::scenario
