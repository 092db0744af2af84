#pragma once
// `fais bench assign`: the station's mission assignment (issue 13). Ipopt on the relaxed LP
// (cold, and warm from a previous cycle's instance that differs by a few brigades' moves) beside
// the exact min-cost flow on the same random instances, 10x20, 30x60 and 60x100. Printed, never
// asserted.

namespace fais::bench {

int bench_assign();

}  // namespace fais::bench
