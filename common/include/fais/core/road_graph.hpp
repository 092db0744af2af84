#pragma once
// The graph agents move on: every area (road or building) is a node and every passable edge an
// arc to its neighbour (rcrs-model.md 2.1). An arc's length is the walk centroid -> middle of the
// shared edge -> neighbour's centroid, in mm, which is the route the server's traffic simulator
// makes agents take between area centres. Kernel, brigades and station share it.

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "fais/core/world.hpp"

namespace fais {

class RoadGraph {
public:
  using Node = std::uint32_t;
  using ArcIndex = std::uint32_t;

  struct Arc {
    Node to;
    double length_mm;
  };

  /// A path from the first area to the last, and its length along the arcs.
  struct Path {
    std::vector<EntityId> areas;
    double length_mm = 0;
  };

  /// Arcs to leave out (a blocked road a brigade has learnt of), by arc index; empty = none.
  using ArcMask = std::vector<bool>;

  explicit RoadGraph(const Map& map);

  std::size_t node_count() const { return ids_.size(); }
  std::size_t arc_count() const { return arcs_.size(); }
  std::optional<Node> node_of(EntityId id) const;
  EntityId id_of(Node n) const { return ids_[n]; }
  bool is_building(Node n) const { return is_building_[n]; }

  /// Arcs leaving a node, as [first, last) indices into arc(i).
  std::pair<ArcIndex, ArcIndex> arcs_of(Node n) const { return {first_arc_[n], first_arc_[n + 1]}; }
  const Arc& arc(ArcIndex i) const { return arcs_[i]; }
  /// The arc from one area to a neighbour, if they share a passable edge.
  std::optional<ArcIndex> arc_between(EntityId from, EntityId to) const;

  /// Fewest-hops path by breadth-first search (FAIS's heuristic layer plans with BFS), or
  /// nullopt when `to` cannot be reached. Ties go to the lower arc index, so it is deterministic.
  std::optional<Path> bfs_path(EntityId from, EntityId to, const ArcMask& blocked = {}) const;
  /// Hops from `from` to every node (-1 where unreachable): the BFS the station uses for domains.
  std::vector<int> bfs_hops(EntityId from, const ArcMask& blocked = {}) const;
  /// One BFS: hops to every node (-1: unreachable) and the length in metres of the BFS path to it,
  /// the path an agent planning by BFS would take (ties as in bfs_path).
  struct Reach {
    std::vector<int> hops;
    std::vector<double> metres;
  };
  Reach bfs_reach(EntityId from, const ArcMask& blocked = {}) const;
  /// The same search, stopped once every node of `targets` is found: their entries are bfs_reach's
  /// (a node's hops and metres are fixed when the search first meets it). Other entries are
  /// bfs_reach's where the search met them before it stopped, else -1 whether reachable or not;
  /// with no targets every entry is -1. Targets outside the graph are ignored. The domains ask
  /// only for the known fires: on NY1 (107 brigades, most near the first fires) a whole-map
  /// search per free brigade was a quarter of the station. One fire it cannot reach makes it
  /// search all it can reach, as bfs_reach does.
  Reach bfs_reach_until(EntityId from, std::span<const Node> targets, const ArcMask& blocked = {}) const;
  /// Shortest path by length (Dijkstra), or nullopt when unreachable.
  std::optional<Path> shortest_path(EntityId from, EntityId to, const ArcMask& blocked = {}) const;

  /// Weakly connected components: a component id per node, and their number.
  struct Components {
    std::vector<int> of_node;
    int count = 0;
  };
  Components components() const;

private:
  std::vector<EntityId> ids_;
  std::vector<bool> is_building_;
  std::vector<ArcIndex> first_arc_;
  std::vector<Arc> arcs_;
  std::unordered_map<EntityId, Node> node_of_;
  Path make_path(const std::vector<Node>& parent, const std::vector<double>& dist, Node from, Node to) const;
};

}  // namespace fais
