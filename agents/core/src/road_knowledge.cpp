#include "fais/agent/road_knowledge.hpp"

#include <algorithm>

#include "fais/agent/agent_world.hpp"

namespace fais::agent {

RoadKnowledge::RoadKnowledge(const RoadGraph& graph, int closed_memory) : graph_(graph), closed_memory_(closed_memory) {}

bool RoadKnowledge::is_closed(EntityId area, int cycle) const {
  const auto it = closed_.find(area);
  return it != closed_.end() && cycle - it->second < closed_memory_;
}

void RoadKnowledge::mark_closed(EntityId area, int cycle) {
  if (graph_.node_of(area)) {
    int& seen = closed_[area];
    seen = std::max(seen, cycle);
  }
}

void RoadKnowledge::mark_open(EntityId area) { closed_.erase(area); }

void RoadKnowledge::block_edge(EntityId from, EntityId to, int until) {
  if (const auto arc = graph_.arc_between(from, to)) {
    int& back = blocked_until_[*arc];
    back = std::max(back, until);
  }
}

bool RoadKnowledge::is_blocked(EntityId from, EntityId to, int cycle) const {
  const auto arc = graph_.arc_between(from, to);
  if (!arc) return false;
  const auto it = blocked_until_.find(*arc);
  return it != blocked_until_.end() && cycle < it->second;
}

void RoadKnowledge::close_arcs_into_closed(RoadGraph::ArcMask& blocked, int cycle, std::span<const EntityId> exempt) const {
  // An arc into a closed area is closed; leaving one is allowed (the agent may stand in it).
  for (const auto& [area, seen] : closed_) {
    if (cycle - seen >= closed_memory_) continue;  // not seen closed for a while: try it again
    if (std::find(exempt.begin(), exempt.end(), area) != exempt.end()) continue;
    const auto node = graph_.node_of(area);
    const auto [first, last] = graph_.arcs_of(*node);
    for (auto a = first; a < last; ++a) {
      // The reverse arcs (neighbour -> area) are the ones that enter it.
      const EntityId neighbour = graph_.id_of(graph_.arc(a).to);
      if (const auto in = graph_.arc_between(neighbour, area)) blocked[*in] = true;
    }
  }
}

RoadGraph::ArcMask RoadKnowledge::mask(int cycle, std::span<const EntityId> exempt) const {
  RoadGraph::ArcMask blocked;
  if (closed_.empty() && blocked_until_.empty()) return blocked;  // nothing known: every arc
  blocked.assign(graph_.arc_count(), false);
  close_arcs_into_closed(blocked, cycle, exempt);
  for (const auto& [arc, until] : blocked_until_) {
    if (cycle < until) blocked[arc] = true;
  }
  return blocked;
}

RoadGraph::ArcMask RoadKnowledge::closures(int cycle) const {
  RoadGraph::ArcMask blocked;
  if (closed_.empty()) return blocked;
  blocked.assign(graph_.arc_count(), false);
  close_arcs_into_closed(blocked, cycle, {});
  return blocked;
}

std::optional<RoadGraph::Path> RoadKnowledge::plan(EntityId from, EntityId to, int cycle) const {
  const EntityId exempt[] = {from, to};
  const RoadGraph::ArcMask blocked = mask(cycle, exempt);
  return planner_ == Planner::kShortest ? graph_.shortest_path(from, to, blocked) : graph_.bfs_path(from, to, blocked);
}

std::optional<RoadGraph::Path> RoadKnowledge::plan_to_nearest(EntityId from, std::span<const EntityId> goals, int cycle) const {
  // One search for all goals: a closed goal is still worth reaching (a refuge behind a blockade
  // is still a refuge), so arcs into goals stay.
  std::vector<EntityId> exempt(goals.begin(), goals.end());
  exempt.push_back(from);
  const RoadGraph::ArcMask blocked = mask(cycle, exempt);
  const auto hops = graph_.bfs_hops(from, blocked);
  std::optional<EntityId> best;
  int best_hops = -1;
  for (const EntityId goal : goals) {
    const auto node = graph_.node_of(goal);
    if (!node || hops[*node] < 0) continue;
    if (!best || hops[*node] < best_hops || (hops[*node] == best_hops && goal < *best)) {
      best = goal;
      best_hops = hops[*node];
    }
  }
  if (!best) return std::nullopt;
  return planner_ == Planner::kShortest ? graph_.shortest_path(from, *best, blocked) : graph_.bfs_path(from, *best, blocked);
}

std::vector<int> RoadKnowledge::hops_from(EntityId from, int cycle) const {
  const EntityId exempt[] = {from};
  return graph_.bfs_hops(from, mask(cycle, exempt));
}

void RoadKnowledge::follow(const AgentWorld& beliefs) {
  for (const auto& [road, belief] : beliefs.roads()) {
    if (belief.state == RoadState::kClosed) {
      mark_closed(road, belief.seen_cycle);
    } else {
      mark_open(road);
    }
  }
}

}  // namespace fais::agent
