#pragma once
// Comparisons of two runs' records that the fault and multi-host tests share: the same fire in
// every cycle (score and buildings on fire, from the kernel's cycle table).

#include <catch2/catch.hpp>

#include "kernel_run.hpp"

namespace fais_test {

/// CHECKs that `b` burnt as `a` did, cycle for cycle.
inline void check_same_fire_each_cycle(const Record& a, const Record& b) {
  REQUIRE(a.cycles.size() == b.cycles.size());
  for (std::size_t i = 0; i < a.cycles.size(); ++i) {
    INFO("cycle " << a.cycles[i].cycle);
    CHECK(a.cycles[i].building_damage_score == b.cycles[i].building_damage_score);
    CHECK(a.cycles[i].buildings_on_fire == b.cycles[i].buildings_on_fire);
  }
}

}  // namespace fais_test
