#pragma once
// The relaxed assignment LP solved with Ipopt (assignment.hpp gives the program): the station's
// solver. Only the station process links Ipopt; a brigade planning alone uses the exact
// min-cost flow, which reaches the same optimum (toolchain.md 16a).

#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fais/station/assignment.hpp"

namespace fais::station {

struct LpOptions {
  double support_threshold = 1e-3;  ///< x above this is in the support
  bool warm_start = true;
  bool prune = true;
};

/// Tunes this process's allocator for repeated solves (LpAssigner's MUMPS work arrays): large
/// blocks stay in the heap instead of being mapped and unmapped each factorization. A process
/// that solves every cycle (the station, the bench) calls it once at start.
void keep_solver_memory();

/// The relaxed LP solved with Ipopt, warm-started from the previous solve's primal and dual
/// values of the pairs, brigades and buildings that are still there (by key).
class LpAssigner {
public:
  explicit LpAssigner(LpOptions options = {});
  ~LpAssigner();
  LpAssigner(LpAssigner&&) noexcept;
  LpAssigner& operator=(LpAssigner&&) noexcept;
  Assignment solve(const AssignmentProblem& problem);
  /// The Ipopt options set on every solve, for logs and the bench.
  static std::vector<std::pair<std::string, std::string>> ipopt_options();

private:
  struct Application;  // Ipopt's, made and initialised once
  LpOptions options_;
  std::unique_ptr<Application> application_;
  std::map<std::pair<std::int64_t, std::int64_t>, std::pair<double, double>> pair_start_;  ///< x, z
  std::map<std::int64_t, double> brigade_start_;   ///< constraint multipliers
  std::map<std::int64_t, double> building_start_;
};

}  // namespace fais::station
