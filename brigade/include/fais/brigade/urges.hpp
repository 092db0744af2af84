#pragma once
// The heuristic layer's two pre-emptions (paper, section 4.1): a critically injured brigade drops
// every plan but reaching a refuge, and one whose tank cannot make a useful shot drops every
// plan but refilling at the nearest reachable refuge or hydrant. Injury comes first: a refuge
// also refills (rcrs-model.md 1.9), a hydrant does not heal.

#include <string_view>

namespace fais::brigade {

struct UrgeConfig {
  /// Damage (HP lost per cycle, rcrs-model.md) at or above which a brigade is critically injured.
  int critical_damage = 30;
  /// HP at or below which it is critically injured whatever its damage (10000 at start).
  int critical_hp = 3000;
  /// The smallest shot worth making, litres: below it the tank is as good as empty. Default: a
  /// third of fire.extinguish.max-sum (1000 L), so a nearly full shot is not wasted on refilling.
  int useful_shot_l = 330;
  /// A hydrant fills 400 L a cycle against a refuge's 1 500 (rcrs-model.md 1.9): a brigade leaves
  /// one at two thirds of a tank (MRL's rule, strategies.md 1.2) rather than wait 37 cycles.
  double hydrant_leave_fraction = 2.0 / 3.0;
};

/// What the brigade's own state forces on it this cycle.
enum class Urge {
  kNone,
  kRefugeForInjury,  ///< critical injury: to a refuge, nothing else
  kRefill,           ///< water insufficiency: to the nearest refuge or hydrant, nothing else
};

struct BrigadeState {
  int hp = 10000;
  int damage = 0;
  int water_l = 0;
  bool at_refill_point = false;  ///< standing where the tank fills (a refuge, or a hydrant of its own)
  bool at_hydrant = false;       ///< that point is a hydrant
  int tank_max_l = 15000;
};

/// The urge for `state`. A brigade refilling stays until its tank is full (at a hydrant, two
/// thirds full), so it does not shuttle with a third of a tank.
Urge urge_of(const BrigadeState& state, const UrgeConfig& config);
std::string_view to_string(Urge urge);

}  // namespace fais::brigade
