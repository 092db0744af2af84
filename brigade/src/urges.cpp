#include "fais/brigade/urges.hpp"

namespace fais::brigade {

Urge urge_of(const BrigadeState& state, const UrgeConfig& config) {
  if (state.hp <= config.critical_hp || state.damage >= config.critical_damage) return Urge::kRefugeForInjury;
  if (state.water_l < config.useful_shot_l) return Urge::kRefill;
  const int enough = state.at_hydrant ? static_cast<int>(state.tank_max_l * config.hydrant_leave_fraction) : state.tank_max_l;
  if (state.at_refill_point && state.water_l < enough) return Urge::kRefill;
  return Urge::kNone;
}

std::string_view to_string(Urge urge) {
  switch (urge) {
    case Urge::kNone:
      return "none";
    case Urge::kRefugeForInjury:
      return "refuge for injury";
    case Urge::kRefill:
      return "refill";
  }
  return "?";
}

}  // namespace fais::brigade
