#include "fais/brigade/policy.hpp"

#include <stdexcept>

#include "fais/brigade/brigade_config.hpp"
#include "fais/brigade/fais_policy.hpp"
#include "fais/brigade/mrl_hull_policy.hpp"
#include "fais/brigade/sample_nearest.hpp"

namespace fais::brigade {

const std::map<std::string, int>& Policy::rule_counts() const {
  static const std::map<std::string, int> kNone;
  return kNone;
}

std::unique_ptr<Policy> make_policy(teams::BrigadePolicy policy, Moves& moves, EntityId me, const BrigadeConfig& config) {
  switch (policy) {
    case teams::BrigadePolicy::kFais:
      return std::make_unique<FaisPolicy>(moves, me, config);
    case teams::BrigadePolicy::kSampleNearest:
      return std::make_unique<SampleNearestPolicy>(moves.world(), me, false);
    case teams::BrigadePolicy::kSampleStation:
      return std::make_unique<SampleNearestPolicy>(moves.world(), me, true);
    case teams::BrigadePolicy::kMrlHull:
      return std::make_unique<MrlHullPolicy>(moves.world(), me, config.extinguish_max_l, config.extinguish_range_mm, config.mrl);
    case teams::BrigadePolicy::kNull:
      return std::make_unique<NullPolicy>();
  }
  throw std::logic_error("make_policy: a team policy with no case");
}

}  // namespace fais::brigade
