#pragma once
// What every agent process measures and asks alike: its think times (wall and CPU, the median
// and the worst with its cycle, for its report) and the cycles in which it asks for its radio
// subscription. Header-only; for the agents' mains and nodes.

#include <time.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <vector>

namespace fais::agent {

/// Radio subscriptions count from kernel.agents.ignoreuntil (3: every command before it is
/// dropped), so an agent asks in each of its first cycles up to this one.
inline constexpr int kSubscribeUntilCycle = 5;

/// This thread's CPU time in ms: think time without the waits of a preempted process (100
/// agents share 2 cores, so wall time measures the scheduler as much as the agent).
inline double thread_cpu_ms() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) * 1e3 + static_cast<double>(t.tv_nsec) / 1e6;
}

/// The upper median (the middle value; of an even count the higher of the two); 0 for none.
inline double median_of(std::vector<double> values) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  return values[values.size() / 2];
}

/// Median and worst of one agent's think times, with the cycle of the worst.
struct ThinkTimes {
  std::vector<double> ms;
  double worst_ms = 0;
  int worst_cycle = -1;
  void add(double t, int cycle) {
    ms.push_back(t);
    if (t > worst_ms) {
      worst_ms = t;
      worst_cycle = cycle;
    }
  }
  /// The value 99% of the cycles stay within (nearest rank); 0 for none. On this project's
  /// 2-core virtual machines a fixed 0.3 ms loop now and then reads ~101 ms on the thread's CPU
  /// clock (the host's preemptions are charged to the thread: /work/notes, issue 27's note), so
  /// the worst cycle alone overstates a think time; this figure does not hang on one cycle.
  double p99() const {
    if (ms.empty()) return 0;
    std::vector<double> sorted = ms;
    std::sort(sorted.begin(), sorted.end());
    const std::size_t rank = (sorted.size() * 99 + 99) / 100;  // ceil(0.99 n), 1-based
    return sorted[std::min(sorted.size(), rank) - 1];
  }
  /// {"median", "p99", "max", "max_cycle"}, for the report.
  nlohmann::json to_json() const {
    return {{"median", median_of(ms)}, {"p99", p99()}, {"max", worst_ms}, {"max_cycle", worst_cycle}};
  }
};

}  // namespace fais::agent
