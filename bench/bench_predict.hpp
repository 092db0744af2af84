#pragma once
// `fais bench predict`: the station's prediction per cycle (issue 14): features and both networks
// for 1000 buildings (paris's first 1000), with knowledge drawn as a dataset scenario would.
// Printed, never asserted.

namespace fais::bench {

int bench_predict();

}  // namespace fais::bench
