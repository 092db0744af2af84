#include "bench_brigade.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>

#include "fais/launch/process.hpp"
#include "stats.hpp"

namespace fais::bench {

namespace {
using json = nlohmann::json;
using Clock = std::chrono::steady_clock;

struct Case {
  const char* map;
  int brigades;
  int cycles;
};
}  // namespace

int bench_brigade(const std::filesystem::path& maps, bool keep) {
  std::printf("brigade: one `fais run --team fais` per map, lockstep, seed 1, 2 cores; think = a brigade's sense to its command\n");
  std::printf("%-6s %8s %6s | %12s %12s %12s | %8s\n", "map", "brigades", "cycles", "median_ms", "p95_med_ms", "worst_ms", "score");
  int failures = 0;
  for (const Case c : {Case{"sakae", 48, 200}, Case{"paris", 90, 100}}) {
    const auto runs = std::filesystem::temp_directory_path() / ("fais_bench_brigade_" + std::to_string(::getpid()) + "_" + c.map);
    std::filesystem::remove_all(runs);
    std::filesystem::create_directories(runs);
    const std::vector<std::string> argv = {launch::sibling_executable("fais_run").string(), "--root", FAIS_SOURCE_DIR, "--map",
                                           (maps / c.map).string(), "--agents", std::to_string(c.brigades), "--team", "fais", "--cycles",
                                           std::to_string(c.cycles), "--seed", "1", "--runs", runs.string()};
    launch::Process p("fais_run", argv, runs / "fais_run.log");
    const auto exit = p.wait_until(Clock::now() + std::chrono::minutes(10));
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
    double worst = 0;
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string name = e.path().filename();
      if (!name.starts_with("agent_") || e.path().extension() != ".json") continue;
      const json report = json::parse(std::ifstream(e.path()), nullptr, false);
      if (report.is_discarded() || !report.contains("think_ms")) continue;
      medians.push_back(report["think_ms"]["median"].get<double>());
      worst = std::max(worst, report["think_ms"]["max"].get<double>());
    }
    const json r = json::parse(std::ifstream(folder / "run.json"));
    std::printf("%-6s %8d %6d | %12.3f %12.3f %12.3f | %8.4f\n", c.map, c.brigades, c.cycles, median(medians), percentile(medians, 0.95),
                worst, r["score"].value("building_damage_score", 0.0));
    std::fflush(stdout);
    if (keep) {
      std::printf("         record %s\n", folder.c_str());
    } else {
      std::filesystem::remove_all(runs);
    }
  }
  std::printf("columns: median_ms the median over brigades of each one's median think time per cycle; p95_med_ms the 95th "
              "percentile of those medians; worst_ms the slowest cycle of any brigade\n");
  return failures == 0 ? 0 : 1;
}

}  // namespace fais::bench
