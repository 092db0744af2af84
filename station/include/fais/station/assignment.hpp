#pragma once
// Mission assignment (paper, section 5; issue 13 item 4): free brigades to valuable buildings as a
// degree-limited bipartite matching. Each brigade takes at most one building, each building at
// most its need; among all such assignments the one that assigns the most brigades at the least
// total path distance. As a linear program over the pairs the domains allow:
//
//     minimise  sum_p (d_p - R) x_p
//     s.t.      sum_{p at brigade i} x_p <= 1,   sum_{p at building j} x_p <= need_j,   x_p >= 0
//
// R, the reward of one assignment, exceeds every distance, so assigning a brigade always pays.
// The constraint matrix is the incidence matrix of a bipartite graph (totally unimodular), so
// the polytope is integral; Ipopt (an interior-point method) solves the relaxation, and where ties
// leave it inside an optimal face, an exact min-cost flow on the pairs the LP kept (its support)
// picks an integral optimum of the same cost (../shared/reference/toolchain.md 16, 16a).
// This header and min_cost_flow.cpp are the exact half, DDS- and Ipopt-free (a brigade planning
// alone solves with it); the Ipopt LP is lp_assigner.hpp, the station's.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <utility>
#include <vector>

namespace fais::station {

struct AssignmentProblem {
  int brigades = 0;
  std::vector<int> need;  ///< per building, >= 1
  struct Pair {
    int brigade = 0;
    int building = 0;
    double distance_m = 0;  ///< path distance; the LP's cost
  };
  std::vector<Pair> pairs;  ///< the pairs the brigades' domains allow
  /// Keys for the warm start from the last cycle (brigade and building ids); empty: the
  /// brigade and building indices.
  std::vector<std::int64_t> brigade_keys;
  std::vector<std::int64_t> building_keys;
  /// The reward of one assignment; 0: 2 * the largest distance + 1.
  double reward = 0;
  double reward_or_default() const;
};

struct Assignment {
  std::vector<int> building_of;  ///< per brigade: its building, or -1
  int assigned = 0;
  double total_distance_m = 0;
  /// sum (d - R) x of the integral answer, and of the LP's own point.
  double objective = 0;
  double lp_objective = 0;
  int iterations = 0;          ///< Ipopt's
  std::size_t pairs_solved = 0;   ///< after pruning
  std::size_t support = 0;     ///< pairs with x > threshold, handed to the exact step
  std::string status;          ///< Ipopt's, or "exact"
};

/// Keeps, for each brigade, its nearest pairs (by distance, then building index) until their
/// buildings' total need reaches the number of brigades. Exact: if an optimum sent a brigade
/// farther, one of its kept buildings has room left (the other brigades fill fewer places than
/// the kept need), and moving it there costs no more. Returns indices into problem.pairs.
std::vector<std::size_t> prune_pairs(const AssignmentProblem& problem);

/// The exact combinatorial answer: successive shortest augmenting paths (Dijkstra with
/// potentials) on source -> brigade -> building -> sink, stopping when a path no longer lowers the
/// cost. `only`: the pairs to use (indices); empty: all.
Assignment exact_assignment(const AssignmentProblem& problem, std::span<const std::size_t> only = {});

/// A random instance for tests and the bench: brigades and buildings at random places in a 3 km
/// square, needs 1-4, each brigade reaching a random 30-100% of the buildings, distances straight
/// lines, rounded to 100 m in half the instances (ties).
AssignmentProblem random_assignment_problem(std::uint64_t seed, int brigades, int buildings);

/// Solves one assignment problem (the exact min-cost flow, or the station's LP).
using AssignmentSolver = std::function<Assignment(const AssignmentProblem&)>;

/// Every constraint holds for `a` on `problem`: for tests and the bench. Empty: it does; else the
/// first violation, named.
std::string check_assignment(const AssignmentProblem& problem, const Assignment& a);

}  // namespace fais::station
