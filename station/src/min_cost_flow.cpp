#include "fais/station/assignment.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <queue>
#include <random>
#include <sstream>

namespace fais::station {

double AssignmentProblem::reward_or_default() const {
  if (reward > 0) return reward;
  double longest = 0;
  for (const Pair& p : pairs) longest = std::max(longest, p.distance_m);
  return 2 * longest + 1;
}

std::vector<std::size_t> prune_pairs(const AssignmentProblem& problem) {
  std::vector<std::vector<std::size_t>> of_brigade(static_cast<std::size_t>(problem.brigades));
  for (std::size_t k = 0; k < problem.pairs.size(); ++k) of_brigade[static_cast<std::size_t>(problem.pairs[k].brigade)].push_back(k);
  std::vector<std::size_t> kept;
  for (auto& mine : of_brigade) {
    std::sort(mine.begin(), mine.end(), [&](std::size_t a, std::size_t b) {
      const auto& pa = problem.pairs[a];
      const auto& pb = problem.pairs[b];
      return std::pair(pa.distance_m, pa.building) < std::pair(pb.distance_m, pb.building);
    });
    int need = 0;
    for (const std::size_t k : mine) {
      if (need >= problem.brigades) break;
      kept.push_back(k);
      need += problem.need[static_cast<std::size_t>(problem.pairs[k].building)];
    }
  }
  std::sort(kept.begin(), kept.end());
  return kept;
}

namespace {

/// The answer's figures from building_of.
void total_up(const AssignmentProblem& problem, Assignment& a, const std::vector<std::size_t>& pair_of_brigade) {
  const double reward = problem.reward_or_default();
  a.assigned = 0;
  a.total_distance_m = 0;
  for (std::size_t i = 0; i < pair_of_brigade.size(); ++i) {
    if (pair_of_brigade[i] == std::numeric_limits<std::size_t>::max()) continue;
    ++a.assigned;
    a.total_distance_m += problem.pairs[pair_of_brigade[i]].distance_m;
  }
  a.objective = a.total_distance_m - reward * a.assigned;
}

}  // namespace

Assignment exact_assignment(const AssignmentProblem& problem, std::span<const std::size_t> only) {
  std::vector<std::size_t> all;
  if (only.empty()) {
    all.resize(problem.pairs.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    only = all;
  }
  const double reward = problem.reward_or_default();
  const int brigades = problem.brigades;
  const int buildings = static_cast<int>(problem.need.size());
  const int source = 0;
  const int sink = 1 + brigades + buildings;
  const int nodes = sink + 1;
  struct Edge {
    int to;
    int capacity;
    double cost;
    std::size_t pair;  // for brigade -> building edges, else max
  };
  std::vector<Edge> edges;
  std::vector<std::vector<int>> out(static_cast<std::size_t>(nodes));
  auto add = [&](int from, int to, int capacity, double cost, std::size_t pair) {
    out[static_cast<std::size_t>(from)].push_back(static_cast<int>(edges.size()));
    edges.push_back({to, capacity, cost, pair});
    out[static_cast<std::size_t>(to)].push_back(static_cast<int>(edges.size()));
    edges.push_back({from, 0, -cost, pair});
  };
  constexpr std::size_t kNoPair = std::numeric_limits<std::size_t>::max();
  for (int i = 0; i < brigades; ++i) add(source, 1 + i, 1, 0, kNoPair);
  for (int j = 0; j < buildings; ++j) add(1 + brigades + j, sink, problem.need[static_cast<std::size_t>(j)], 0, kNoPair);
  for (const std::size_t k : only) {
    const auto& p = problem.pairs[k];
    add(1 + p.brigade, 1 + brigades + p.building, 1, p.distance_m - reward, k);
  }
  // Potentials for Dijkstra: the graph starts acyclic (source, brigades, buildings, sink), so
  // shortest distances by layers are exact.
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> potential(static_cast<std::size_t>(nodes), kInf);
  potential[source] = 0;
  for (int i = 0; i < brigades; ++i) potential[static_cast<std::size_t>(1 + i)] = 0;
  for (const std::size_t k : only) {
    const auto& p = problem.pairs[k];
    double& pj = potential[static_cast<std::size_t>(1 + brigades + p.building)];
    pj = std::min(pj, p.distance_m - reward);
  }
  for (int j = 0; j < buildings; ++j) potential[sink] = std::min(potential[sink], potential[static_cast<std::size_t>(1 + brigades + j)]);
  for (double& p : potential) {
    if (p == kInf) p = 0;  // unreachable now, and for ever: augmenting only adds edges into reached nodes
  }

  std::vector<double> dist(static_cast<std::size_t>(nodes));
  std::vector<int> via(static_cast<std::size_t>(nodes));
  for (;;) {
    std::fill(dist.begin(), dist.end(), kInf);
    std::fill(via.begin(), via.end(), -1);
    dist[source] = 0;
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<>> queue;
    queue.emplace(0.0, source);
    while (!queue.empty()) {
      const auto [d, v] = queue.top();
      queue.pop();
      if (d > dist[static_cast<std::size_t>(v)]) continue;
      for (const int e : out[static_cast<std::size_t>(v)]) {
        const Edge& edge = edges[static_cast<std::size_t>(e)];
        if (edge.capacity <= 0) continue;
        // Reduced costs are >= 0 up to rounding; clamp so Dijkstra stays sound.
        const double reduced = std::max(0.0, edge.cost + potential[static_cast<std::size_t>(v)] - potential[static_cast<std::size_t>(edge.to)]);
        const double nd = d + reduced;
        if (nd < dist[static_cast<std::size_t>(edge.to)]) {
          dist[static_cast<std::size_t>(edge.to)] = nd;
          via[static_cast<std::size_t>(edge.to)] = e;
          queue.emplace(nd, edge.to);
        }
      }
    }
    if (dist[sink] == kInf) break;
    for (int v = 0; v < nodes; ++v) {
      if (dist[static_cast<std::size_t>(v)] < kInf) potential[static_cast<std::size_t>(v)] += dist[static_cast<std::size_t>(v)];
    }
    // The path's true cost is the sink's potential now (the source's stays 0).
    if (potential[sink] - potential[source] >= -1e-9) break;  // no longer lowers the cost
    for (int v = sink; v != source;) {
      const int e = via[static_cast<std::size_t>(v)];
      edges[static_cast<std::size_t>(e)].capacity -= 1;
      edges[static_cast<std::size_t>(e ^ 1)].capacity += 1;
      v = edges[static_cast<std::size_t>(e ^ 1)].to;
    }
  }

  Assignment a;
  a.status = "exact";
  a.building_of.assign(static_cast<std::size_t>(brigades), -1);
  std::vector<std::size_t> pair_of_brigade(static_cast<std::size_t>(brigades), kNoPair);
  for (std::size_t e = 0; e < edges.size(); e += 2) {
    const Edge& edge = edges[e];
    if (edge.pair == kNoPair || edge.capacity != 0 || edge.to == sink) continue;
    const auto& p = problem.pairs[edge.pair];
    a.building_of[static_cast<std::size_t>(p.brigade)] = p.building;
    pair_of_brigade[static_cast<std::size_t>(p.brigade)] = edge.pair;
  }
  a.pairs_solved = only.size();
  total_up(problem, a, pair_of_brigade);
  a.lp_objective = a.objective;
  return a;
}

AssignmentProblem random_assignment_problem(std::uint64_t seed, int brigades, int buildings) {
  std::mt19937_64 rng(seed);
  AssignmentProblem p;
  p.brigades = brigades;
  std::uniform_int_distribution<int> need(1, 4);
  for (int j = 0; j < buildings; ++j) p.need.push_back(need(rng));
  const bool ties = std::bernoulli_distribution(0.5)(rng);
  const double reach = std::uniform_real_distribution<double>(0.3, 1.0)(rng);
  std::uniform_real_distribution<double> where(0, 3000);
  std::vector<std::pair<double, double>> at_brigade, at_building;
  for (int i = 0; i < brigades; ++i) at_brigade.emplace_back(where(rng), where(rng));
  for (int j = 0; j < buildings; ++j) at_building.emplace_back(where(rng), where(rng));
  for (int i = 0; i < brigades; ++i) {
    for (int j = 0; j < buildings; ++j) {
      if (!std::bernoulli_distribution(reach)(rng)) continue;
      const auto& a = at_brigade[static_cast<std::size_t>(i)];
      const auto& b = at_building[static_cast<std::size_t>(j)];
      double d = std::hypot(a.first - b.first, a.second - b.second);
      if (ties) d = 100 * std::round(d / 100);
      p.pairs.push_back({i, j, d});
    }
  }
  return p;
}

std::string check_assignment(const AssignmentProblem& problem, const Assignment& a) {
  if (a.building_of.size() != static_cast<std::size_t>(problem.brigades)) return "building_of has " + std::to_string(a.building_of.size()) + " brigades";
  std::vector<int> load(problem.need.size(), 0);
  for (int i = 0; i < problem.brigades; ++i) {
    const int j = a.building_of[static_cast<std::size_t>(i)];
    if (j < 0) continue;
    if (j >= static_cast<int>(problem.need.size())) return "brigade " + std::to_string(i) + " has building " + std::to_string(j) + ", out of range";
    const bool allowed = std::any_of(problem.pairs.begin(), problem.pairs.end(), [&](const auto& p) { return p.brigade == i && p.building == j; });
    if (!allowed) return "brigade " + std::to_string(i) + " -> building " + std::to_string(j) + " is not an allowed pair";
    if (++load[static_cast<std::size_t>(j)] > problem.need[static_cast<std::size_t>(j)]) {
      return "building " + std::to_string(j) + " has more brigades than its need " + std::to_string(problem.need[static_cast<std::size_t>(j)]);
    }
  }
  return {};
}

}  // namespace fais::station
