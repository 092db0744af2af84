#include "fais/core/road_graph.hpp"

#include <algorithm>
#include <deque>
#include <limits>
#include <queue>

namespace fais {
namespace {
constexpr RoadGraph::Node kNone = std::numeric_limits<RoadGraph::Node>::max();

bool blocked_arc(const RoadGraph::ArcMask& mask, RoadGraph::ArcIndex i) { return i < mask.size() && mask[i]; }

/// bfs_reach's search from `start` into `reach` (all -1): hops and the BFS path's metres to each
/// node met. With `wanted`, it stops once the `left` wanted nodes are all met; a node's entries
/// are fixed when it is first met, so they are the whole search's.
void search_from(RoadGraph::Node start, const std::vector<RoadGraph::ArcIndex>& first_arc, const std::vector<RoadGraph::Arc>& arcs,
                 const RoadGraph::ArcMask& blocked, const std::vector<bool>* wanted, std::size_t left, RoadGraph::Reach& reach) {
  std::vector<RoadGraph::Node> queue{start};
  reach.hops[start] = 0;
  reach.metres[start] = 0;
  if (wanted != nullptr && (*wanted)[start]) --left;
  for (std::size_t head = 0; head < queue.size() && (wanted == nullptr || left > 0); ++head) {
    const RoadGraph::Node n = queue[head];
    for (RoadGraph::ArcIndex i = first_arc[n]; i < first_arc[n + 1]; ++i) {
      const RoadGraph::Node m = arcs[i].to;
      if (reach.hops[m] >= 0 || blocked_arc(blocked, i)) continue;
      reach.hops[m] = reach.hops[n] + 1;
      reach.metres[m] = reach.metres[n] + arcs[i].length_mm / 1000.0;
      if (wanted != nullptr && (*wanted)[m]) --left;
      queue.push_back(m);
    }
  }
}
}  // namespace

RoadGraph::RoadGraph(const Map& map) {
  // Nodes in ascending id order, buildings and roads together, so node numbering does not
  // depend on how the map was read.
  std::vector<const Area*> areas;
  areas.reserve(map.buildings.size() + map.roads.size());
  for (const Building& b : map.buildings) areas.push_back(&b);
  for (const Road& r : map.roads) areas.push_back(&r);
  std::sort(areas.begin(), areas.end(), [](const Area* a, const Area* b) { return a->id < b->id; });
  ids_.reserve(areas.size());
  is_building_.reserve(areas.size());
  for (const Area* a : areas) {
    node_of_[a->id] = static_cast<Node>(ids_.size());
    ids_.push_back(a->id);
    is_building_.push_back(map.building(a->id) != nullptr);
  }
  first_arc_.reserve(areas.size() + 1);
  for (const Area* a : areas) {
    first_arc_.push_back(static_cast<ArcIndex>(arcs_.size()));
    for (const AreaEdge& e : a->edges) {
      if (!e.passable()) continue;
      const Area* other = map.area(e.neighbour);
      if (other == nullptr) continue;  // the GIS rejects such maps; a hand-built Map may not
      const Point door = midpoint(e.start, e.end);
      arcs_.push_back({node_of_.at(e.neighbour), distance_mm(a->centroid, door) + distance_mm(door, other->centroid)});
    }
  }
  first_arc_.push_back(static_cast<ArcIndex>(arcs_.size()));
}

std::optional<RoadGraph::Node> RoadGraph::node_of(EntityId id) const {
  auto it = node_of_.find(id);
  if (it == node_of_.end()) return std::nullopt;
  return it->second;
}

std::optional<RoadGraph::ArcIndex> RoadGraph::arc_between(EntityId from, EntityId to) const {
  const auto a = node_of(from), b = node_of(to);
  if (!a || !b) return std::nullopt;
  for (ArcIndex i = first_arc_[*a]; i < first_arc_[*a + 1]; ++i) {
    if (arcs_[i].to == *b) return i;
  }
  return std::nullopt;
}

RoadGraph::Path RoadGraph::make_path(const std::vector<Node>& parent, const std::vector<double>& dist, Node from,
                                     Node to) const {
  Path p;
  for (Node n = to; n != kNone; n = n == from ? kNone : parent[n]) p.areas.push_back(ids_[n]);
  std::reverse(p.areas.begin(), p.areas.end());
  p.length_mm = dist[to];
  return p;
}

std::optional<RoadGraph::Path> RoadGraph::bfs_path(EntityId from, EntityId to, const ArcMask& blocked) const {
  const auto s = node_of(from), t = node_of(to);
  if (!s || !t) return std::nullopt;
  std::vector<Node> parent(ids_.size(), kNone);
  std::vector<double> dist(ids_.size(), 0.0);
  std::vector<bool> seen(ids_.size(), false);
  std::deque<Node> queue{*s};
  seen[*s] = true;
  while (!queue.empty()) {
    const Node n = queue.front();
    queue.pop_front();
    if (n == *t) return make_path(parent, dist, *s, *t);
    for (ArcIndex i = first_arc_[n]; i < first_arc_[n + 1]; ++i) {
      const Node m = arcs_[i].to;
      if (seen[m] || blocked_arc(blocked, i)) continue;
      seen[m] = true;
      parent[m] = n;
      dist[m] = dist[n] + arcs_[i].length_mm;
      queue.push_back(m);
    }
  }
  return std::nullopt;
}

std::vector<int> RoadGraph::bfs_hops(EntityId from, const ArcMask& blocked) const { return bfs_reach(from, blocked).hops; }

RoadGraph::Reach RoadGraph::bfs_reach(EntityId from, const ArcMask& blocked) const {
  Reach reach;
  reach.hops.assign(ids_.size(), -1);
  reach.metres.assign(ids_.size(), -1.0);
  if (const auto s = node_of(from)) search_from(*s, first_arc_, arcs_, blocked, nullptr, 0, reach);
  return reach;
}

RoadGraph::Reach RoadGraph::bfs_reach_until(EntityId from, std::span<const Node> targets, const ArcMask& blocked) const {
  Reach reach;
  reach.hops.assign(ids_.size(), -1);
  reach.metres.assign(ids_.size(), -1.0);
  const auto s = node_of(from);
  if (!s || targets.empty()) return reach;
  // Targets still unmet, each counted once however often it is listed.
  std::vector<bool> wanted(ids_.size(), false);
  std::size_t left = 0;
  for (const Node t : targets) {
    if (t < ids_.size() && !wanted[t]) {
      wanted[t] = true;
      ++left;
    }
  }
  search_from(*s, first_arc_, arcs_, blocked, &wanted, left, reach);
  return reach;
}

std::optional<RoadGraph::Path> RoadGraph::shortest_path(EntityId from, EntityId to, const ArcMask& blocked) const {
  const auto s = node_of(from), t = node_of(to);
  if (!s || !t) return std::nullopt;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> dist(ids_.size(), kInf);
  std::vector<Node> parent(ids_.size(), kNone);
  using Item = std::pair<double, Node>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  dist[*s] = 0;
  open.push({0.0, *s});
  while (!open.empty()) {
    const auto [d, n] = open.top();
    open.pop();
    if (d > dist[n]) continue;
    if (n == *t) return make_path(parent, dist, *s, *t);
    for (ArcIndex i = first_arc_[n]; i < first_arc_[n + 1]; ++i) {
      if (blocked_arc(blocked, i)) continue;
      const Node m = arcs_[i].to;
      const double nd = d + arcs_[i].length_mm;
      if (nd < dist[m]) {
        dist[m] = nd;
        parent[m] = n;
        open.push({nd, m});
      }
    }
  }
  return std::nullopt;
}

RoadGraph::Components RoadGraph::components() const {
  // Union-find over arcs in both directions: a doorway declared on one side only still joins.
  std::vector<Node> up(ids_.size());
  for (Node i = 0; i < up.size(); ++i) up[i] = i;
  auto root = [&](Node n) {
    while (up[n] != n) n = up[n] = up[up[n]];
    return n;
  };
  for (Node n = 0; n < ids_.size(); ++n) {
    for (ArcIndex i = first_arc_[n]; i < first_arc_[n + 1]; ++i) {
      const Node a = root(n), b = root(arcs_[i].to);
      if (a != b) up[std::max(a, b)] = std::min(a, b);
    }
  }
  Components c;
  c.of_node.assign(ids_.size(), -1);
  std::vector<int> label(ids_.size(), -1);
  for (Node n = 0; n < ids_.size(); ++n) {
    const Node r = root(n);
    if (label[r] < 0) label[r] = c.count++;
    c.of_node[n] = label[r];
  }
  return c;
}

}  // namespace fais
