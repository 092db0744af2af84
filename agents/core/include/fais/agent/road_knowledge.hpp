#pragma once
// The heuristic layer's path planning (paper, section 4.1): breadth-first search over every road
// that may be open. A brigade starts believing every road open; roads it finds closed leave its
// graph until it sees them open again, and a directed edge it failed to cross (collision
// detection, collision_detector.hpp) leaves for a fixed number of cycles. So plans adapt as the
// brigade explores, and a jam it drove into is not planned through again at once.

#include <map>
#include <optional>
#include <span>
#include <vector>

#include "fais/core/road_graph.hpp"

namespace fais::agent {

class AgentWorld;

class RoadKnowledge {
public:
  /// `graph` must outlive this object (the agent's graph of the static map). A closure not seen
  /// again for `closed_memory` cycles is believed gone: the scenario opens closed roads at given
  /// cycles (traffic.hpp), and a brigade that avoids a road would otherwise never learn it opened.
  explicit RoadKnowledge(const RoadGraph& graph, int closed_memory = 20);

  /// How a path to a chosen goal is found: fewest hops (BFS, the paper's heuristic layer) or
  /// shortest length (Dijkstra over the same open roads). Goals are chosen by hops either way.
  enum class Planner { kBfs, kShortest };
  void set_planner(Planner planner) { planner_ = planner; }

  /// The area was seen impassable (a blockade across it) in `cycle`: no plan enters it.
  void mark_closed(EntityId area, int cycle);
  /// The area was seen passable again (a police force cleared it).
  void mark_open(EntityId area);
  /// Believed closed at `cycle`: seen closed within the last closed_memory cycles.
  bool is_closed(EntityId area, int cycle) const;
  std::size_t closed_count() const { return closed_.size(); }

  /// The directed edge from -> to leaves the graph until cycle `until` (exclusive); the reverse
  /// direction stays. Unknown areas or non-neighbours are ignored (a message from another agent
  /// may name anything).
  void block_edge(EntityId from, EntityId to, int until);
  bool is_blocked(EntityId from, EntityId to, int cycle) const;
  /// Every removed edge back at once (the trapped rule: the jams may have cleared).
  void forget_blocked_edges() { blocked_until_.clear(); }

  /// Fewest-hops path from `from` to `to` over what may be open at `cycle`; the agent's own area
  /// and the goal are entered even when closed (it is there, or it only needs to reach it).
  std::optional<RoadGraph::Path> plan(EntityId from, EntityId to, int cycle) const;
  /// The path to the nearest of `goals` by hops (ties: the lower id), e.g. the nearest refuge or
  /// hydrant, or nullopt when none is reachable.
  std::optional<RoadGraph::Path> plan_to_nearest(EntityId from, std::span<const EntityId> goals, int cycle) const;
  /// Hops to every area over what may be open (-1: unreachable), e.g. for a brigade's domain.
  std::vector<int> hops_from(EntityId from, int cycle) const;

  /// The arcs into areas believed closed at `cycle`, without the edges this agent's collision
  /// detection took out: what every agent that heard the same news believes. The mission
  /// planner's domains are breadth-first searches over it (RoadGraph::bfs_reach; a search never
  /// re-enters its start, so a brigade standing in a closed area still leaves it), so a brigade
  /// planning alone agrees with the others and with a station on who reaches what; its own jam
  /// guesses only shape its own paths.
  RoadGraph::ArcMask closures(int cycle) const;

  /// Takes the road beliefs of `beliefs` (what the agent saw and heard): closed roads leave the
  /// graph at the cycle they were seen closed, open ones come back. Once per cycle, after the
  /// beliefs took the sense; the brigade and the station keep their roads so.
  void follow(const AgentWorld& beliefs);

  const RoadGraph& graph() const { return graph_; }

private:
  /// Arcs to leave out at `cycle`; arcs into the `exempt` areas stay (where the agent is, its goals).
  RoadGraph::ArcMask mask(int cycle, std::span<const EntityId> exempt) const;
  void close_arcs_into_closed(RoadGraph::ArcMask& blocked, int cycle, std::span<const EntityId> exempt) const;

  const RoadGraph& graph_;
  int closed_memory_;
  Planner planner_ = Planner::kBfs;
  std::map<EntityId, int> closed_;                 ///< area -> cycle seen closed
  std::map<RoadGraph::ArcIndex, int> blocked_until_;  ///< arc -> first cycle it is back
};

}  // namespace fais::agent
