#pragma once
// What every team test checks of a lockstep run's cycles: each of the `agents` is controlled in
// every cycle (answered or idle, none missing), no command is late, and from the cycle after
// kernel.agents.ignoreuntil (3) on every one answers.

#include <catch2/catch.hpp>

#include <vector>

#include "fais/kernel/run_record.hpp"

namespace fais_test {

inline constexpr int kIgnoreUntilCycle = 3;

inline void check_every_agent_answered(const std::vector<fais::kernel::CycleRow>& cycles, int agents) {
  for (const auto& c : cycles) {
    INFO("cycle " << c.cycle);
    CHECK(c.agents_answered + c.agents_idle == agents);
    CHECK(c.commands_late == 0);
    if (c.cycle > kIgnoreUntilCycle) CHECK(c.agents_answered == agents);
  }
}

}  // namespace fais_test
