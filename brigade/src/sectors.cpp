#include "fais/brigade/sectors.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <numeric>

namespace fais::brigade {

Sectors kmeans_sectors(const Map& map, int k) {
  Sectors out;
  const auto n = static_cast<Eigen::Index>(map.buildings.size());
  if (n == 0 || k <= 0) return out;
  k = static_cast<int>(std::min<Eigen::Index>(k, n));
  Eigen::MatrixX2d points(n, 2);
  for (Eigen::Index i = 0; i < n; ++i) {
    points(i, 0) = map.buildings[static_cast<std::size_t>(i)].centroid.x;
    points(i, 1) = map.buildings[static_cast<std::size_t>(i)].centroid.y;
  }
  Eigen::MatrixX2d centres(k, 2);
  for (int c = 0; c < k; ++c) centres.row(c) = points.row(static_cast<Eigen::Index>(c) * n / k);
  std::vector<int> label(static_cast<std::size_t>(n), -1);
  for (int round = 0; round < 100; ++round) {
    bool changed = false;
    for (Eigen::Index i = 0; i < n; ++i) {
      Eigen::Index best = 0;
      (centres.rowwise() - points.row(i)).rowwise().squaredNorm().minCoeff(&best);
      if (label[static_cast<std::size_t>(i)] != best) {
        label[static_cast<std::size_t>(i)] = static_cast<int>(best);
        changed = true;
      }
    }
    if (!changed) break;
    Eigen::MatrixX2d sums = Eigen::MatrixX2d::Zero(k, 2);
    Eigen::VectorXd counts = Eigen::VectorXd::Zero(k);
    for (Eigen::Index i = 0; i < n; ++i) {
      sums.row(label[static_cast<std::size_t>(i)]) += points.row(i);
      counts(label[static_cast<std::size_t>(i)]) += 1;
    }
    for (int c = 0; c < k; ++c) {
      if (counts(c) > 0) centres.row(c) = sums.row(c) / counts(c);  // an empty sector keeps its centre
    }
  }
  // Number sectors by centre so the numbering does not depend on the start.
  std::vector<int> order(static_cast<std::size_t>(k));
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](int a, int b) {
    return std::pair(centres(a, 0), centres(a, 1)) < std::pair(centres(b, 0), centres(b, 1));
  });
  std::vector<int> rank(static_cast<std::size_t>(k));
  for (int r = 0; r < k; ++r) rank[static_cast<std::size_t>(order[static_cast<std::size_t>(r)])] = r;
  out.count = k;
  out.of_building.resize(static_cast<std::size_t>(n));
  for (Eigen::Index i = 0; i < n; ++i) out.of_building[static_cast<std::size_t>(i)] = rank[static_cast<std::size_t>(label[static_cast<std::size_t>(i)])];
  return out;
}

std::map<EntityId, int> brigade_sectors(const World& world, const Sectors& sectors) {
  std::map<EntityId, int> out;
  if (sectors.count <= 0) return out;
  std::vector<double> sx(static_cast<std::size_t>(sectors.count), 0), sy(sx), n(sx);
  for (std::size_t i = 0; i < world.map.buildings.size(); ++i) {
    const auto c = static_cast<std::size_t>(sectors.of_building[i]);
    sx[c] += world.map.buildings[i].centroid.x;
    sy[c] += world.map.buildings[i].centroid.y;
    n[c] += 1;
  }
  std::vector<std::pair<EntityId, Point>> free;  // by id
  for (const AgentStart& a : world.scenario.agents) {
    if (a.kind != AgentKind::kFireBrigade) continue;
    const Area* at = world.map.area(a.location);
    free.emplace_back(a.id, at != nullptr ? at->centroid : Point{});
  }
  std::sort(free.begin(), free.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (int turn = 0; !free.empty(); turn = (turn + 1) % sectors.count) {
    const auto c = static_cast<std::size_t>(turn);
    if (n[c] == 0) continue;  // an empty sector takes nobody (kmeans_sectors keeps none empty)
    const double cx = sx[c] / n[c], cy = sy[c] / n[c];
    auto nearest = free.begin();
    double best = 0;
    for (auto it = free.begin(); it != free.end(); ++it) {
      const double dx = it->second.x - cx, dy = it->second.y - cy;
      const double d = dx * dx + dy * dy;
      if (it == free.begin() || d < best) {
        nearest = it;
        best = d;
      }
    }
    out[nearest->first] = turn;
    free.erase(nearest);
  }
  return out;
}

BrigadeSector brigade_sector(const World& world, EntityId me) {
  std::size_t brigades = 0;
  for (const AgentStart& a : world.scenario.agents) brigades += a.kind == AgentKind::kFireBrigade ? 1 : 0;
  const Sectors sectors = kmeans_sectors(world.map, static_cast<int>(std::max<std::size_t>(1, brigades)));
  const auto taken = brigade_sectors(world, sectors);
  return BrigadeSector{sectors.of_building, taken.contains(me) ? taken.at(me) : 0};
}

}  // namespace fais::brigade
