// The station's mission assignment (issue 13, item 4): Ipopt's relaxed LP turned integral must
// be an exact optimum. The oracle is GLPK's simplex with integrality (glp_intopt) on the same
// objective, a solver that shares nothing with ours.
#include <glpk.h>

#include <catch2/catch.hpp>
#include <cmath>

#include "fais/station/assignment.hpp"
#include "fais/station/lp_assigner.hpp"

using fais::station::AssignmentProblem;
using fais::station::exact_assignment;
using fais::station::LpAssigner;

namespace {

/// GLPK's optimum of min sum (d - R) x over the same constraints, x binary.
double glpk_optimum(const AssignmentProblem& problem) {
  glp_prob* lp = glp_create_prob();
  glp_set_obj_dir(lp, GLP_MIN);
  const int brigades = problem.brigades;
  const int buildings = static_cast<int>(problem.need.size());
  glp_add_rows(lp, brigades + buildings);
  for (int i = 0; i < brigades; ++i) glp_set_row_bnds(lp, 1 + i, GLP_UP, 0, 1);
  for (int j = 0; j < buildings; ++j) glp_set_row_bnds(lp, 1 + brigades + j, GLP_UP, 0, problem.need[static_cast<std::size_t>(j)]);
  const int n = static_cast<int>(problem.pairs.size());
  glp_add_cols(lp, n);
  std::vector<int> ia(1), ja(1);
  std::vector<double> ar(1);
  const double reward = problem.reward_or_default();
  for (int k = 0; k < n; ++k) {
    const auto& p = problem.pairs[static_cast<std::size_t>(k)];
    glp_set_col_kind(lp, 1 + k, GLP_BV);
    glp_set_obj_coef(lp, 1 + k, p.distance_m - reward);
    ia.push_back(1 + p.brigade);
    ja.push_back(1 + k);
    ar.push_back(1);
    ia.push_back(1 + brigades + p.building);
    ja.push_back(1 + k);
    ar.push_back(1);
  }
  glp_load_matrix(lp, static_cast<int>(ia.size()) - 1, ia.data(), ja.data(), ar.data());
  glp_iocp parm;
  glp_init_iocp(&parm);
  parm.presolve = GLP_ON;
  parm.msg_lev = GLP_MSG_OFF;
  REQUIRE(glp_intopt(lp, &parm) == 0);
  const double best = glp_mip_obj_val(lp);
  glp_delete_prob(lp);
  return best;
}

}  // namespace

TEST_CASE("a hand-made assignment: the nearest brigade goes, a building takes its need, the rest stay free", "[station][assignment]") {
  // Two buildings (need 1 and 2), four brigades. Brigade 3 reaches only building 0, and is
  // farther than brigade 0 from it: it stays free since building 0 needs one.
  AssignmentProblem p;
  p.brigades = 4;
  p.need = {1, 2};
  p.pairs = {{0, 0, 100}, {0, 1, 500}, {1, 1, 200}, {2, 1, 300}, {2, 0, 900}, {3, 0, 400}};
  for (const bool prune : {false, true}) {
    LpAssigner lp({1e-3, false, prune});
    const auto a = lp.solve(p);
    INFO("prune " << prune << " status " << a.status);
    CHECK(a.building_of == std::vector<int>{0, 1, 1, -1});
    CHECK(a.assigned == 3);
    CHECK(a.total_distance_m == Approx(600));
    CHECK(fais::station::check_assignment(p, a).empty());
  }
  const auto exact = exact_assignment(p);
  CHECK(exact.building_of == std::vector<int>{0, 1, 1, -1});
}

TEST_CASE("pruning keeps each brigade's nearest buildings until their need covers every brigade", "[station][assignment]") {
  AssignmentProblem p;
  p.brigades = 2;
  p.need = {1, 1, 1, 1};
  p.pairs = {{0, 0, 10}, {0, 1, 20}, {0, 2, 30}, {0, 3, 40}, {1, 3, 5}};
  const auto kept = fais::station::prune_pairs(p);
  // Brigade 0 keeps buildings 0 and 1 (need 2 = brigades); brigade 1 its only pair.
  CHECK(kept == std::vector<std::size_t>{0, 1, 4});
}

TEST_CASE("on 200 random instances up to 60 brigades by 100 buildings, ties included, Ipopt's integral answer is GLPK's optimum",
          "[station][assignment]") {
  LpAssigner warm;  // one assigner over all instances: the warm start must never change an answer
  const std::vector<std::pair<int, int>> sizes = {{3, 5}, {10, 20}, {30, 60}, {60, 100}};
  int tied = 0;
  for (int instance = 0; instance < 200; ++instance) {
    const auto [brigades, buildings] = sizes[static_cast<std::size_t>(instance) % sizes.size()];
    const AssignmentProblem p = fais::station::random_assignment_problem(13 + static_cast<std::uint64_t>(instance), brigades, buildings);
    const double oracle = glpk_optimum(p);
    LpAssigner cold({1e-3, false, true});
    for (LpAssigner* assigner : {&cold, &warm}) {
      const auto a = assigner->solve(p);
      INFO("instance " << instance << " (" << brigades << "x" << buildings << ", " << p.pairs.size() << " pairs) status " << a.status
                       << (assigner == &warm ? " warm" : " cold"));
      REQUIRE(fais::station::check_assignment(p, a).empty());
      CHECK(a.objective == Approx(oracle).epsilon(1e-9).margin(1e-6));
      if (std::abs(a.lp_objective - a.objective) > 1e-3 * std::abs(a.objective)) ++tied;
    }
    CHECK(exact_assignment(p).objective == Approx(oracle).epsilon(1e-9).margin(1e-6));
  }
  // Not a pass condition: how often the LP's own point was not already the integral optimum.
  WARN("LP objective off the integral one by > 0.1% on " << tied << " of 400 solves");
}
