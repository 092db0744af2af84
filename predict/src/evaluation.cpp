#include "fais/predict/evaluation.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <ostream>

namespace fais::predict {

bool held_out(const Example& e, const std::set<std::string>& holdout_maps) {
  return holdout_maps.contains(e.map) || e.scenario % 5 == 0;
}

BinaryMetrics binary_metrics(const std::vector<double>& scores, const std::vector<int>& truth, double threshold) {
  BinaryMetrics m;
  m.rows = static_cast<int>(truth.size());
  int tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < truth.size(); ++i) {
    const bool yes = scores[i] >= threshold;
    if (truth[i] != 0) ++m.positives;
    if (yes && truth[i] != 0) ++tp;
    if (yes && truth[i] == 0) ++fp;
    if (!yes && truth[i] != 0) ++fn;
  }
  m.precision = tp + fp > 0 ? static_cast<double>(tp) / (tp + fp) : 0.0;
  m.recall = tp + fn > 0 ? static_cast<double>(tp) / (tp + fn) : 0.0;
  m.f1 = m.precision + m.recall > 0 ? 2 * m.precision * m.recall / (m.precision + m.recall) : 0.0;
  // Average precision: sum over positives of the precision at its rank.
  std::vector<std::size_t> order(truth.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (scores[a] != scores[b]) return scores[a] > scores[b];
    return truth[a] < truth[b];  // pessimistic ties
  });
  int seen_pos = 0;
  double ap = 0;
  for (std::size_t r = 0; r < order.size(); ++r) {
    if (truth[order[r]] != 0) {
      ++seen_pos;
      ap += static_cast<double>(seen_pos) / static_cast<double>(r + 1);
    }
  }
  m.pr_auc = m.positives > 0 ? ap / m.positives : 0.0;
  return m;
}

double best_threshold(const std::vector<double>& scores, const std::vector<int>& truth) {
  double best = 0.5, best_f1 = -1;
  for (int k = 1; k < 100; ++k) {
    const double t = k / 100.0;
    const double f1 = binary_metrics(scores, truth, t).f1;
    if (f1 > best_f1) {
      best_f1 = f1;
      best = t;
    }
  }
  return best;
}

namespace {

std::vector<const Example*> of_kind(const std::vector<Example>& rows, Example::Kind kind) {
  std::vector<const Example*> out;
  for (const Example& e : rows) {
    if (e.kind == kind) out.push_back(&e);
  }
  return out;
}

/// The neighbour rule (issue 14's baseline): a building with a known-burning neighbour within
/// 5 m ignites (feature band0_burning > 0).
double neighbour_rule(const Example& e) {
  static const std::size_t k = feature_index("band0_burning");
  return e.x[k] > 0 ? 1.0 : 0.0;
}

int fieryness_level(const Example& e) {
  static const std::size_t k = feature_index("fieryness");
  return static_cast<int>(std::lround(e.x[k] * 8));
}

}  // namespace

Trained train_networks(const std::vector<Example>& train, const TrainOptions& options) {
  Trained t{Network(options.hidden, 3, false, options.seed), Network(options.hidden / 2, 1, true, options.seed + 1), {}};
  const auto ignite = of_kind(train, Example::Kind::kIgnite);
  const auto water = of_kind(train, Example::Kind::kWater);
  std::vector<Features> x;
  std::vector<float> y;
  for (const Example* e : ignite) {
    x.push_back(e->x);
    for (const int v : e->ignites) y.push_back(static_cast<float>(v));
  }
  if (!x.empty()) t.ignition.train(x, y, options.epochs);
  // Thresholds that maximise F1 on the training side.
  for (std::size_t h = 0; h < kHorizons.size(); ++h) {
    std::vector<double> s;
    std::vector<int> truth;
    for (const Example* e : ignite) {
      s.push_back(t.ignition.run(e->x)[h]);
      truth.push_back(e->ignites[h]);
    }
    t.thresholds[h] = best_threshold(s, truth);
  }
  x.clear();
  y.clear();
  for (const Example* e : water) {
    x.push_back(e->x);
    y.push_back(water_target(e->water_l));
  }
  if (!x.empty()) t.water.train(x, y, options.epochs);
  return t;
}

void print_table(std::ostream& out, const std::vector<Example>& rows, const Network& ignition, const Network& water,
                 const std::array<double, 3>& thresholds, const std::vector<Example>& train_rows) {
  const auto ignite = of_kind(rows, Example::Kind::kIgnite);
  char line[256];
  std::snprintf(line, sizeof line, "%-16s %8s %6s %6s | %9s %7s %7s %7s", "predictor", "horizon", "rows", "pos", "precision", "recall", "F1", "PR-AUC");
  out << line << "\n";
  for (std::size_t h = 0; h < kHorizons.size(); ++h) {
    std::vector<int> truth;
    std::vector<double> net, rule, none, model;
    for (const Example* e : ignite) {
      truth.push_back(e->ignites[h]);
      net.push_back(ignition.run(e->x)[h]);
      rule.push_back(neighbour_rule(*e));
      none.push_back(0.0);
      model.push_back(e->model_says[h]);
    }
    const struct {
      const char* name;
      const std::vector<double>* scores;
      double threshold;
    } predictors[] = {{"network", &net, thresholds[h]}, {"neighbour rule", &rule, 0.5}, {"fire model", &model, 0.5}, {"persistence", &none, 0.5}};
    for (const auto& p : predictors) {
      const BinaryMetrics m = binary_metrics(*p.scores, truth, p.threshold);
      std::snprintf(line, sizeof line, "%-16s %6d c %6d %6d | %9.3f %7.3f %7.3f %7.3f", p.name, kHorizons[h], m.rows, m.positives, m.precision, m.recall,
                    m.f1, m.pr_auc);
      out << line << "\n";
    }
  }
  // Water need: the network beside the mean of the training side per fieryness level.
  std::map<int, std::pair<double, int>> by_level;
  for (const Example& e : train_rows) {
    if (e.kind != Example::Kind::kWater) continue;
    auto& [sum, n] = by_level[fieryness_level(e)];
    sum += e.water_l;
    ++n;
  }
  double net_err = 0, rule_err = 0;
  int n = 0;
  for (const Example& e : rows) {
    if (e.kind != Example::Kind::kWater) continue;
    ++n;
    net_err += std::abs(water_from_target(water.run(e.x)[0]) - e.water_l);
    const auto it = by_level.find(fieryness_level(e));
    const double guess = it == by_level.end() || it->second.second == 0 ? 0.0 : it->second.first / it->second.second;
    rule_err += std::abs(guess - e.water_l);
  }
  std::snprintf(line, sizeof line, "water need (%d burning buildings): mean absolute error network %.0f l, mean per fieryness %.0f l", n,
                n > 0 ? net_err / n : 0.0, n > 0 ? rule_err / n : 0.0);
  out << line << "\n";
}

}  // namespace fais::predict
