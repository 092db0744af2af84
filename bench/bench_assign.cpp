#include "bench_assign.hpp"

#include <chrono>
#include <cstdio>
#include <random>
#include <vector>

#include "fais/station/assignment.hpp"
#include "fais/station/lp_assigner.hpp"
#include "stats.hpp"

namespace fais::bench {

namespace {
using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

/// The next cycle's instance: every distance moved by up to 40 m (a brigade's move per cycle).
station::AssignmentProblem next_cycle(const station::AssignmentProblem& p, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> move(-40, 40);
  station::AssignmentProblem q = p;
  for (auto& pair : q.pairs) pair.distance_m = std::max(0.0, pair.distance_m + move(rng));
  return q;
}
}  // namespace

int bench_assign() {
  station::keep_solver_memory();  // as the station does
  constexpr int kInstances = 50;
  std::printf("assign: %d random instances per size (station::random_assignment_problem, seeds 1-%d), 2 cores; ms per solve, "
              "TNLP set-up and the exact step on the support included\n",
              kInstances, kInstances);
  std::printf("%-8s %7s %6s | %9s %9s %6s | %9s %9s %6s | %9s %9s | %s\n", "size", "pairs", "kept", "cold_med", "cold_p95", "iters",
              "warm_med", "warm_p95", "iters", "exact_med", "exact_p95", "wrong");
  for (const auto& [brigades, buildings] : {std::pair{10, 20}, std::pair{30, 60}, std::pair{60, 100}}) {
    std::vector<double> cold_ms, warm_ms, exact_ms, pairs, kept, cold_iters, warm_iters;
    int wrong = 0;
    for (int k = 1; k <= kInstances; ++k) {
      const auto problem = station::random_assignment_problem(static_cast<std::uint64_t>(k), brigades, buildings);
      pairs.push_back(static_cast<double>(problem.pairs.size()));
      auto t0 = Clock::now();
      const auto exact = station::exact_assignment(problem);
      exact_ms.push_back(ms_since(t0));

      station::LpAssigner assigner;
      t0 = Clock::now();
      const auto cold = assigner.solve(problem);
      cold_ms.push_back(ms_since(t0));
      cold_iters.push_back(cold.iterations);
      kept.push_back(static_cast<double>(cold.pairs_solved));
      // The next cycle, warm from this one; its exact answer checks it.
      const auto next = next_cycle(problem, static_cast<std::uint64_t>(1000 + k));
      t0 = Clock::now();
      const auto warm = assigner.solve(next);
      warm_ms.push_back(ms_since(t0));
      warm_iters.push_back(warm.iterations);
      const auto next_exact = station::exact_assignment(next);
      if (std::abs(cold.objective - exact.objective) > 1e-6 || std::abs(warm.objective - next_exact.objective) > 1e-6) ++wrong;
    }
    char size[16];
    std::snprintf(size, sizeof size, "%dx%d", brigades, buildings);
    std::printf("%-8s %7.0f %6.0f | %9.2f %9.2f %6.0f | %9.2f %9.2f %6.0f | %9.3f %9.3f | %d\n", size, median(pairs), median(kept),
                median(cold_ms), percentile(cold_ms, 0.95), median(cold_iters), median(warm_ms), percentile(warm_ms, 0.95),
                median(warm_iters), median(exact_ms), percentile(exact_ms, 0.95), wrong);
    std::fflush(stdout);
  }
  std::printf("allocator: station::keep_solver_memory() (mmap threshold 256 MB, trim threshold 1 GB)\nipopt options:");
  for (const auto& [name, value] : station::LpAssigner::ipopt_options()) std::printf(" %s=%s", name.c_str(), value.c_str());
  std::printf("\ncolumns: pairs the domains allow (median); kept after exact pruning; cold a first solve, warm the next cycle's "
              "instance (distances moved up to 40 m) from the last solve; exact the min-cost flow on every pair; wrong: solves whose "
              "total differs from the exact one\n");
  return 0;
}

}  // namespace fais::bench
