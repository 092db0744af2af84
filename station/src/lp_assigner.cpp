#include "fais/station/lp_assigner.hpp"

#include <malloc.h>

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>

namespace fais::station {

namespace {

using Ipopt::Index;
using Ipopt::Number;

/// The relaxed LP as an Ipopt TNLP: one variable per kept pair, one row per brigade and per
/// building that has a pair. Linear: constant Jacobian, zero Hessian.
class AssignmentLp : public Ipopt::TNLP {
public:
  AssignmentLp(const AssignmentProblem& problem, const std::vector<std::size_t>& pairs)
      : problem_(problem), pairs_(pairs), reward_(problem.reward_or_default()) {
    row_of_brigade_.assign(static_cast<std::size_t>(problem.brigades), -1);
    row_of_building_.assign(problem.need.size(), -1);
    for (const std::size_t k : pairs_) {
      const auto& p = problem.pairs[k];
      if (row_of_brigade_[static_cast<std::size_t>(p.brigade)] < 0) {
        row_of_brigade_[static_cast<std::size_t>(p.brigade)] = static_cast<int>(rows_.size());
        rows_.push_back({true, p.brigade});
      }
      if (row_of_building_[static_cast<std::size_t>(p.building)] < 0) {
        row_of_building_[static_cast<std::size_t>(p.building)] = static_cast<int>(rows_.size());
        rows_.push_back({false, p.building});
      }
    }
  }

  struct Row {
    bool brigade;
    int index;
  };
  /// A warm start: x and its bound multipliers per pair, the constraint multipliers per row.
  void start_from(std::vector<double> x, std::vector<double> z, std::vector<double> lambda) {
    x0_ = std::move(x);
    z0_ = std::move(z);
    lambda0_ = std::move(lambda);
  }
  const std::vector<Row>& rows() const { return rows_; }
  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& z() const { return z_; }
  const std::vector<double>& lambda() const { return lambda_; }
  double objective() const { return objective_; }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& index_style) override {
    n = static_cast<Index>(pairs_.size());
    m = static_cast<Index>(rows_.size());
    nnz_jac_g = 2 * n;
    nnz_h_lag = 0;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    // x <= 1 is implied by the brigade rows: leaving it out halves the bound multipliers.
    for (Index k = 0; k < n; ++k) {
      x_l[k] = 0;
      x_u[k] = 2e19;
    }
    for (Index r = 0; r < m; ++r) {
      const Row& row = rows_[static_cast<std::size_t>(r)];
      g_l[r] = -2e19;
      g_u[r] = row.brigade ? 1.0 : static_cast<double>(problem_.need[static_cast<std::size_t>(row.index)]);
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool init_z, Number* z_l, Number* z_u, Index m, bool init_lambda,
                          Number* lambda) override {
    for (Index k = 0; k < n; ++k) {
      if (init_x) x[k] = x0_.empty() ? 0.0 : x0_[static_cast<std::size_t>(k)];
      if (init_z) {
        z_l[k] = z0_.empty() ? 1.0 : z0_[static_cast<std::size_t>(k)];
        z_u[k] = 0;
      }
    }
    if (init_lambda) {
      for (Index r = 0; r < m; ++r) lambda[r] = lambda0_.empty() ? 0.0 : lambda0_[static_cast<std::size_t>(r)];
    }
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    f = 0;
    for (Index k = 0; k < n; ++k) f += cost(k) * x[k];
    return true;
  }
  bool eval_grad_f(Index n, const Number*, bool, Number* grad) override {
    for (Index k = 0; k < n; ++k) grad[k] = cost(k);
    return true;
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    std::fill(g, g + m, 0.0);
    for (Index k = 0; k < n; ++k) {
      const auto& p = problem_.pairs[pairs_[static_cast<std::size_t>(k)]];
      g[row_of_brigade_[static_cast<std::size_t>(p.brigade)]] += x[k];
      g[row_of_building_[static_cast<std::size_t>(p.building)]] += x[k];
    }
    return true;
  }
  bool eval_jac_g(Index n, const Number*, bool, Index, Index, Index* rows, Index* cols, Number* values) override {
    if (values == nullptr) {
      for (Index k = 0; k < n; ++k) {
        const auto& p = problem_.pairs[pairs_[static_cast<std::size_t>(k)]];
        rows[2 * k] = row_of_brigade_[static_cast<std::size_t>(p.brigade)];
        cols[2 * k] = k;
        rows[2 * k + 1] = row_of_building_[static_cast<std::size_t>(p.building)];
        cols[2 * k + 1] = k;
      }
    } else {
      std::fill(values, values + 2 * n, 1.0);
    }
    return true;
  }
  bool eval_h(Index, const Number*, bool, Number, Index, const Number*, bool, Index, Index*, Index*, Number*) override { return true; }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number* z_l, const Number*, Index m, const Number*,
                         const Number* lambda, Number obj_value, const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_.assign(x, x + n);
    z_.assign(z_l, z_l + n);
    lambda_.assign(lambda, lambda + m);
    objective_ = obj_value;
  }

private:
  double cost(Index k) const { return problem_.pairs[pairs_[static_cast<std::size_t>(k)]].distance_m - reward_; }

  const AssignmentProblem& problem_;
  const std::vector<std::size_t>& pairs_;
  std::vector<double> x0_, z0_, lambda0_;  // empty: a cold start
  double reward_;
  std::vector<Row> rows_;
  std::vector<int> row_of_brigade_;
  std::vector<int> row_of_building_;
  std::vector<double> x_, z_, lambda_;
  double objective_ = 0;
};

std::int64_t key_of(const std::vector<std::int64_t>& keys, int index) {
  return keys.empty() ? index : keys[static_cast<std::size_t>(index)];
}

}  // namespace

std::vector<std::pair<std::string, std::string>> LpAssigner::ipopt_options() {
  // toolchain.md 16a: an LP wants Mehrotra's predictor-corrector; compl_inf_tol (absolute, in
  // metres of dual) is what binds, and the support step below makes a loose tolerance safe.
  // The last four measured with `./fais bench assign` (30x60 cold median, same hour, issue 13's
  // note): MUMPS's default mem_percent 1000 allocates ten times its estimated workspace on every
  // factorization, and each fresh page is a fault this machine makes dear (about a third of a
  // solve); its scaling and Ipopt's second-order corrections do nothing for a 0/1 LP; a smaller
  // first barrier parameter suits bounds pushed to 0.1. Ipopt raises mem_percent itself and
  // factorizes again if MUMPS runs short. The acceptable_* four end the solve at the first
  // iterate whose rows hold to 0.001 brigade and whose complementarity meets compl_inf_tol: 7
  // iterations instead of 8 at 30x60 (cold median 9.6-10.4 ms -> 8.8); the LP's objective is
  // then within 0.1% of the integral optimum on 383 of the tests' 400 solves (400 of 400 before;
  // looser stops, 6 iterations, 7.9 ms, left it off on 202-275), and the exact step on the
  // support keeps every answer optimal.
  return {{"print_level", "0"},          {"sb", "yes"},
          {"mehrotra_algorithm", "yes"}, {"fast_step_computation", "yes"},
          {"mumps_pivot_order", "6"},    {"bound_push", "0.1"},
          {"bound_frac", "0.1"},         {"least_square_init_primal", "no"},
          {"tol", "1e-3"},               {"compl_inf_tol", "10"},
          {"jac_c_constant", "yes"},     {"jac_d_constant", "yes"},
          {"hessian_constant", "yes"},   {"warm_start_bound_push", "0.1"},
          {"warm_start_mult_bound_push", "0.1"},
          {"mumps_mem_percent", "5"},    {"mumps_scaling", "0"},
          {"max_soc", "0"},              {"mu_init", "0.01"},
          {"acceptable_iter", "1"},      {"acceptable_tol", "0.1"},
          {"acceptable_compl_inf_tol", "10"}, {"acceptable_constr_viol_tol", "0.001"}};
}

struct LpAssigner::Application {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  bool ready = false;
  Application() {
    // Read as an options file is, so each value takes the type Ipopt registered for its name.
    std::stringstream options;
    for (const auto& [name, value] : ipopt_options()) options << name << " " << value << "\n";
    const bool read = app->Options()->ReadFromStream(*app->Jnlst(), options);
    // No options file: a stray ipopt.opt in the working directory must not change the answer.
    ready = read && app->Initialize("") == Ipopt::Solve_Succeeded;
  }
};

void keep_solver_memory() {
  // MUMPS allocates and frees its work arrays in every factorization; above glibc's mmap
  // threshold each is a fresh mapping whose every page faults again. Kept in the heap (never
  // trimmed below 1 GB), a cycle's solve reuses pages the last one touched.
  ::mallopt(M_MMAP_THRESHOLD, 256 << 20);
  ::mallopt(M_TRIM_THRESHOLD, 1 << 30);
}

LpAssigner::LpAssigner(LpOptions options) : options_(options), application_(std::make_unique<Application>()) {}
LpAssigner::~LpAssigner() = default;
LpAssigner::LpAssigner(LpAssigner&&) noexcept = default;
LpAssigner& LpAssigner::operator=(LpAssigner&&) noexcept = default;

Assignment LpAssigner::solve(const AssignmentProblem& problem) {
  std::vector<std::size_t> pairs;
  if (options_.prune) {
    pairs = prune_pairs(problem);
  } else {
    pairs.resize(problem.pairs.size());
    std::iota(pairs.begin(), pairs.end(), std::size_t{0});
  }
  Assignment none;
  none.building_of.assign(static_cast<std::size_t>(problem.brigades), -1);
  none.status = "no pairs";
  if (pairs.empty()) return none;

  // The warm start: last solve's values for the pairs and rows still here.
  bool warm = options_.warm_start && !pair_start_.empty();
  std::vector<double> x0(pairs.size(), 0.0), z0(pairs.size(), 1.0);
  std::size_t known = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    const auto& p = problem.pairs[pairs[k]];
    const auto it = pair_start_.find({key_of(problem.brigade_keys, p.brigade), key_of(problem.building_keys, p.building)});
    if (it != pair_start_.end()) {
      x0[k] = it->second.first;
      z0[k] = it->second.second;
      ++known;
    }
  }
  warm = warm && known > 0;
  Ipopt::SmartPtr<AssignmentLp> lp = new AssignmentLp(problem, pairs);
  std::vector<double> lambda0(lp->rows().size(), 0.0);
  for (std::size_t r = 0; r < lp->rows().size(); ++r) {
    const auto& row = lp->rows()[r];
    const auto& starts = row.brigade ? brigade_start_ : building_start_;
    const auto it = starts.find(key_of(row.brigade ? problem.brigade_keys : problem.building_keys, row.index));
    if (it != starts.end()) lambda0[r] = it->second;
  }
  if (warm) lp->start_from(std::move(x0), std::move(z0), std::move(lambda0));

  Ipopt::IpoptApplication& app = *application_->app;
  if (!application_->ready) {
    none.status = "ipopt did not initialise";
    return none;
  }
  app.Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");
  const Ipopt::ApplicationReturnStatus status = app.OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(lp));
  Assignment a;
  if (Ipopt::IsValid(app.Statistics())) a.iterations = app.Statistics()->IterationCount();
  const bool solved = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  // The support: every pair of the optimal face has x > 0 at the point Ipopt ends in (the
  // analytic centre of that face when ties leave several optima), so an exact answer on the
  // support is an optimum of the whole LP. If Ipopt failed, the exact step takes every kept pair.
  std::vector<std::size_t> support;
  if (solved) {
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      if (lp->x()[k] > options_.support_threshold) support.push_back(pairs[k]);
    }
  } else {
    support = pairs;
  }
  const Assignment exact = exact_assignment(problem, support.empty() ? std::span<const std::size_t>(pairs) : support);
  a.building_of = exact.building_of;
  a.assigned = exact.assigned;
  a.total_distance_m = exact.total_distance_m;
  a.objective = exact.objective;
  a.lp_objective = solved ? lp->objective() : exact.objective;
  a.pairs_solved = pairs.size();
  a.support = support.size();
  a.status = solved ? (status == Ipopt::Solve_Succeeded ? "solved" : "acceptable") : "ipopt status " + std::to_string(static_cast<int>(status));

  if (solved) {
    pair_start_.clear();
    brigade_start_.clear();
    building_start_.clear();
    for (std::size_t k = 0; k < pairs.size(); ++k) {
      const auto& p = problem.pairs[pairs[k]];
      pair_start_[{key_of(problem.brigade_keys, p.brigade), key_of(problem.building_keys, p.building)}] = {lp->x()[k], lp->z()[k]};
    }
    for (std::size_t r = 0; r < lp->rows().size(); ++r) {
      const auto& row = lp->rows()[r];
      auto& starts = row.brigade ? brigade_start_ : building_start_;
      starts[key_of(row.brigade ? problem.brigade_keys : problem.building_keys, row.index)] = lp->lambda()[r];
    }
  }
  return a;
}

}  // namespace fais::station
