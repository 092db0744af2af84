#pragma once
// A brigade's sense on the grid of grid_map.hpp: where it stands and what is in its tank, nothing
// seen or heard (the tests add that). Shared by the FAIS brigade's and the baselines' tests.

#include "../common/grid_map.hpp"
#include "fais/agent/agent_world.hpp"

namespace fais_test::grid {

inline fais::agent::Sense sense_at(const fais::World& world, EntityId me, int cycle, EntityId position, int water_l, int damage = 0) {
  fais::agent::Sense s;
  s.cycle = cycle;
  s.self.id = me;
  s.self.position = position;
  s.self.location = world.map.area(position)->centroid;
  s.self.water_l = water_l;
  s.self.damage = damage;
  return s;
}

}  // namespace fais_test::grid
