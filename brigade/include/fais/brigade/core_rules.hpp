#pragma once
// The core layer (paper, section 4.3): a rule base that filters every decision of the lower
// layers and handles the special cases. The rules are data, one table in core_rules.cpp, each
// with a name (logged when it fires and counted per brigade), the case it handles and what it
// does instead.

#include <span>
#include <string_view>

#include "fais/brigade/fais_policy.hpp"

namespace fais::brigade {

/// What a rule may look at and change.
struct CoreRuleContext {
  FaisPolicy& policy;
  Decision& decision;
};

struct CoreRule {
  std::string_view name;
  std::string_view handles;  ///< the special case, for the log and the docs
  bool (*applies)(const CoreRuleContext&);
  void (*apply)(CoreRuleContext&);
};

/// The rule base, in the order rules are tried; every rule that applies fires.
std::span<const CoreRule> core_rules();

}  // namespace fais::brigade
