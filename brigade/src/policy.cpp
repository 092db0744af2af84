#include "fais/brigade/policy.hpp"

#include "fais/brigade/brigade.hpp"
#include "fais/brigade/mrl_hull_policy.hpp"
#include "fais/brigade/sample_nearest.hpp"

namespace fais::brigade {

std::unique_ptr<Policy> make_policy(teams::BrigadePolicy policy, const World& world, EntityId me, const BrigadeConfig& config) {
  switch (policy) {
    case teams::BrigadePolicy::kFais:
      return nullptr;
    case teams::BrigadePolicy::kSampleNearest:
      return std::make_unique<SampleNearestPolicy>(world, me, false);
    case teams::BrigadePolicy::kSampleStation:
      return std::make_unique<SampleNearestPolicy>(world, me, true);
    case teams::BrigadePolicy::kMrlHull:
      return std::make_unique<MrlHullPolicy>(world, me, config.extinguish_max_l, config.extinguish_range_mm, config.mrl);
    case teams::BrigadePolicy::kNull:
      return std::make_unique<NullPolicy>();
  }
  return nullptr;
}

}  // namespace fais::brigade
