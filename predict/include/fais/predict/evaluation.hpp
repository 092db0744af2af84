#pragma once
// `./fais train`: the held-out split (by map and scenario, never by row), the networks' training,
// and the metrics table beside the baselines (issue 14): precision, recall, F1 and PR-AUC for
// ignition within each horizon, and the mean absolute error of the water need.
#include <functional>
#include <iosfwd>
#include <set>
#include <string>
#include <vector>

#include "fais/predict/dataset.hpp"
#include "fais/predict/network.hpp"

namespace fais::predict {

/// Held out: every scenario of `holdout_maps`, and every scenario s with s % 5 == 0 of the others.
/// Returns true for an example on the held-out side. Whole groups go to one side.
bool held_out(const Example& e, const std::set<std::string>& holdout_maps);

struct BinaryMetrics {
  double precision = 0, recall = 0, f1 = 0, pr_auc = 0;
  int positives = 0, rows = 0;
};
/// At `threshold` (score >= threshold predicts yes); PR-AUC as average precision over the ranking
/// (ties broken pessimistically: a tie counts its negatives before its positives).
BinaryMetrics binary_metrics(const std::vector<double>& scores, const std::vector<int>& truth, double threshold);
/// The threshold that maximises F1 on (scores, truth): chosen on the training side only.
double best_threshold(const std::vector<double>& scores, const std::vector<int>& truth);

struct TrainOptions {
  int hidden = 16;
  int epochs = 200;
  std::uint64_t seed = 1;
};

/// Trains both networks on the training side, prints the table for the held-out side on `out`.
struct Trained {
  Network ignition;
  Network water;
  std::array<double, 3> thresholds{};
};
Trained train_networks(const std::vector<Example>& train, const TrainOptions& options);

/// The metrics table of `ignition`/`water` with `thresholds` beside the baselines, on `rows`.
void print_table(std::ostream& out, const std::vector<Example>& rows, const Network& ignition, const Network& water,
                 const std::array<double, 3>& thresholds, const std::vector<Example>& train_rows);

}  // namespace fais::predict
