#include "bench_brigade.hpp"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <thread>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fais/agent/think_times.hpp"
#include "fais/process/process.hpp"
#include "stats.hpp"

namespace fais::bench {

namespace {
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

/// The CPU clock's own floor while the runs go: a fixed ~0.3 ms loop, timed on its thread's CPU
/// clock as the agents time their thinking. On a virtual machine the host's preemptions are
/// charged to the thread running (here: ~101 ms now and then), which no agent can be blamed for.
class ClockProbe {
public:
  ClockProbe()
      : thread_([this] {
          volatile double x = 0;
          int cycle = 0;
          while (!stop_) {
            const double t0 = agent::thread_cpu_ms();
            for (int k = 0; k < 200000; ++k) x = x + k * 0.5;
            times_.add(agent::thread_cpu_ms() - t0, ++cycle);
            std::this_thread::sleep_for(std::chrono::milliseconds(2));
          }
        }) {}
  ~ClockProbe() { finish(); }
  const agent::ThinkTimes& finish() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    return times_;
  }

private:
  std::atomic<bool> stop_{false};
  agent::ThinkTimes times_;
  std::thread thread_;
};

struct Case {
  const char* map;
  int brigades;
  int cycles;
};
}  // namespace

int bench_brigade(const std::filesystem::path& maps, bool keep) {
  std::printf("brigade: one `fais run --team fais` per map, lockstep, seed 1, 2 cores; think = a brigade's sense to its command\n");
  std::printf("%-6s %8s %6s | %9s %9s %9s %6s | %9s %9s | %8s\n", "map", "brigades", "cycles", "cpu_med", "cpu_p95m", "cpu_worst",
              "at", "wall_med", "wall_wst", "score");
  int failures = 0;
  for (const Case c : {Case{"sakae", 48, 200}, Case{"paris", 90, 100}}) {
    const auto runs = std::filesystem::temp_directory_path() / ("fais_bench_brigade_" + std::to_string(::getpid()) + "_" + c.map);
    std::filesystem::remove_all(runs);
    std::filesystem::create_directories(runs);
    const std::vector<std::string> argv = {launch::sibling_executable("fais_run").string(), "--root", FAIS_SOURCE_DIR, "--map",
                                           (maps / c.map).string(), "--agents", std::to_string(c.brigades), "--team", "fais", "--cycles",
                                           std::to_string(c.cycles), "--seed", "1", "--runs", runs.string()};
    ClockProbe probe;
    launch::Process p("fais_run", argv, runs / "fais_run.log");
    const auto exit = p.wait_until(Clock::now() + std::chrono::minutes(10));
    const agent::ThinkTimes& floor = probe.finish();
    std::filesystem::path folder;
    for (const auto& e : std::filesystem::directory_iterator(runs)) {
      if (e.is_directory()) folder = e.path();
    }
    if (!exit || !exit->ok() || folder.empty()) {
      std::printf("%-6s %8d %6d | fais run failed; see %s\n", c.map, c.brigades, c.cycles, (runs / "fais_run.log").c_str());
      ++failures;
      continue;
    }
    std::vector<double> medians;
    std::vector<double> wall_medians;
    double worst = 0;
    int worst_cycle = -1;
    double wall_worst = 0;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string name = e.path().filename();
      if (!name.starts_with("agent_") || e.path().extension() != ".json") continue;
      const json report = json::parse(std::ifstream(e.path()), nullptr, false);
      if (report.is_discarded() || !report.contains("think_cpu_ms")) continue;
      const json& cpu = report["think_cpu_ms"];
      medians.push_back(cpu["median"].get<double>());
      if (cpu["max"].get<double>() > worst) {
        worst = cpu["max"].get<double>();
        worst_cycle = cpu.value("max_cycle", -1);
      }
      wall_medians.push_back(report["think_ms"]["median"].get<double>());
      wall_worst = std::max(wall_worst, report["think_ms"]["max"].get<double>());
    }
    const json r = json::parse(std::ifstream(folder / "run.json"));
    std::printf("%-6s %8d %6d | %9.3f %9.3f %9.3f %6d | %9.3f %9.3f | %8.4f\n", c.map, c.brigades, c.cycles, median(medians),
                percentile(medians, 0.95), worst, worst_cycle, median(wall_medians), wall_worst, r["score"].value("building_damage_score", 0.0));
    std::printf("         the same clock on a fixed ~0.3 ms loop meanwhile: median %.3f, p99 %.3f, worst %.1f ms over %zu loops\n",
                agent::median_of(floor.ms), floor.p99(), floor.worst_ms, floor.ms.size());
    std::fflush(stdout);
    if (keep) {
      std::printf("         record %s\n", folder.c_str());
    } else {
      std::filesystem::remove_all(runs);
    }
  }
  std::printf("columns: cpu_med the median over brigades of each one's median think CPU time per cycle (ms, the thread's own "
              "clock); cpu_p95m the 95th percentile of those medians; cpu_worst the slowest cycle of any brigade, at its cycle; "
              "wall_med and wall_wst the same in wall time, which counts the waits of 100 processes on 2 cores\n");
  return failures == 0 ? 0 : 1;
}

}  // namespace fais::bench
