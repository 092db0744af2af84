// The core layer's rule base (paper, section 4.3), as data: each rule names the special case it
// handles, and `fais.brigade.rule.NAME: false` switches it off. Add a rule here, with its key in
// brigade/brigade.cfg and a test in tests/unit/brigade/test_brigade.cpp.
#include "fais/brigade/core_rules.hpp"

#include <array>

namespace fais::brigade {
namespace {

const std::array<CoreRule, 4> kRules = {{
    {"trapped",
     "no path to anything it wants: every way out is closed or was removed by collision detection",
     [](const CoreRuleContext& c) { return c.decision.no_path; },
     [](CoreRuleContext& c) {
       // Removed edges are guesses about jams that may have cleared: forget them and plan again;
       // if it is still trapped it rests and says so (Activity::kTrapped).
       c.policy.forget_blocked_edges();
       Decision again = c.policy.choose();
       again.rules = c.decision.rules;
       c.decision = again;
     }},
    {"target-out",
     "the station's target is no longer burning (put out, or burnt out) before the mission's time is up",
     [](const CoreRuleContext& c) {
       if (c.decision.plan != Plan::kMission) return false;
       const agent::BuildingBelief* b = c.policy.beliefs().building(c.decision.target);
       return b != nullptr && b->seen_cycle >= 0 && (b->fieryness < 1 || b->fieryness > 3);
     },
     [](CoreRuleContext& c) {
       // Drop the mission (the station counts the brigade free after its time anyway) and choose.
       c.policy.drop_mission();
       Decision again = c.policy.choose();
       again.rules = c.decision.rules;
       c.decision = again;
     }},
    {"no-visible-fire",
     "about to spray a building it cannot see burning: its news is someone else's, older than 2 cycles (it is in range, "
     "out of sight: extinguishing reaches farther than line of sight), so the fire may be out",
     [](const CoreRuleContext& c) {
       if (c.decision.action != Decision::Action::kExtinguish) return false;
       const agent::BuildingBelief* b = c.policy.beliefs().building(c.decision.target);
       return b != nullptr && !b->seen_by_me && c.policy.beliefs().cycle() - b->seen_cycle > c.policy.config().stale_shot_cycles;
     },
     [](CoreRuleContext& c) {
       // Go and look instead of wasting a shot; if it cannot get closer, spray on the report.
       Decision closer = c.policy.look_closer(c.decision);
       if (closer.action != Decision::Action::kMove) return;
       closer.rules = c.decision.rules;
       c.decision = closer;
     }},
    {"mop-up",
     "the building it sprayed last cycle is out (fieryness 5-7) but it sees it still at least mop-up-temperature warm: "
     "heat from its burning neighbours brings such a building back over the ignition point (47, rcrs-model.md 1.3), and "
     "water lying in it keeps cooling it (1.6)",
     [](const CoreRuleContext& c) {
       const double warm = c.policy.config().mop_up_temperature_c;
       const EntityId last = c.policy.last_shot();
       if (warm <= 0 || last == kNoEntity || c.decision.action == Decision::Action::kExtinguish) return false;
       if (c.policy.beliefs().self().water_l <= 0 || !c.policy.in_range(last)) return false;
       const agent::BuildingBelief* b = c.policy.beliefs().building(last);
       return b != nullptr && b->seen_by_me && b->seen_cycle == c.policy.beliefs().cycle() && b->fieryness >= 5 && b->fieryness <= 7 &&
              b->temperature_c >= warm;
     },
     [](CoreRuleContext& c) {
       Decision again = c.policy.shoot(c.decision.plan, c.policy.last_shot());
       again.rules = c.decision.rules;
       c.decision = again;
     }},
}};

}  // namespace

std::span<const CoreRule> core_rules() { return kRules; }

}  // namespace fais::brigade
