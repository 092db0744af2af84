// `fais bench [map|graph|kernel|firesim|all] [--maps DIR] [--agents 10,50] [--keep]`: speed figures,
// printed, never asserted. --agents and --keep are the kernel bench's (bench_kernel.hpp).
//   map    load + validate + summarise each bundled map folder (what `fais map` does)
//   graph  road-graph construction, BFS and Dijkstra between random area pairs
//   kernel the kernel on sakae with 10 and 50 agents: in-process phases, and lockstep cycles/s
//   firesim view factors cold and cached, model set-up and time per step on every bundled map
//          of the real processes over DDS (bench_kernel.hpp)
//   faults `fais run` on sakae with talking scripted brigades at noise 0/0.1/0.2/0.3 and
//          transport loss 0/10/20/30% (not part of all: about a minute)
//   brigade the FAIS brigade's think time: `fais run --team fais` on sakae (48) and paris (90)
//          (bench_brigade.hpp; not part of all)
//   assign the station's mission assignment: Ipopt cold and warm beside the exact min-cost flow
//          (bench_assign.hpp; not part of all)
//   predict the station's prediction per cycle for 1000 buildings (bench_predict.hpp; not part of all)
//   scale  a full team: `fais run` on kobe with 10, 30, 60 scripted brigades and paris with 90
//          (bench_scale.hpp; not part of all: a few minutes)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "bench_assign.hpp"
#include "bench_predict.hpp"
#include "bench_kernel.hpp"
#include "bench_brigade.hpp"
#include "bench_faults.hpp"
#include "bench_scale.hpp"
#include "bench_firesim.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/gis/map_loader.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Stats {
  double min, median, max;
};
Stats stats(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return {v.front(), v[v.size() / 2], v.back()};
}

void bench_map(const std::filesystem::path& dir, int repeats) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto t0 = Clock::now();
    const fais::World w = fais::gis::load_map_folder(dir);
    (void)fais::gis::summarise(w);
    t.push_back(ms_since(t0));
  }
  const Stats s = stats(t);
  std::printf("map   %-6s load+validate+summary  min %7.1f ms  median %7.1f ms  max %7.1f ms  (%d runs)\n",
              dir.filename().c_str(), s.min, s.median, s.max, repeats);
}

void bench_graph(const std::filesystem::path& dir, int queries) {
  const fais::World w = fais::gis::load_map_folder(dir);
  auto t0 = Clock::now();
  const fais::RoadGraph g(w.map);
  const double build_ms = ms_since(t0);
  std::mt19937 rng(42);  // fixed seed: the same pairs every run
  std::uniform_int_distribution<std::size_t> pick(0, g.node_count() - 1);
  std::vector<std::pair<fais::EntityId, fais::EntityId>> pairs;
  for (int i = 0; i < queries; ++i) pairs.emplace_back(g.id_of(static_cast<fais::RoadGraph::Node>(pick(rng))), g.id_of(static_cast<fais::RoadGraph::Node>(pick(rng))));
  std::size_t hops = 0;
  t0 = Clock::now();
  for (auto [a, b] : pairs) hops += g.bfs_path(a, b).value_or(fais::RoadGraph::Path{}).areas.size();
  const double bfs_us = ms_since(t0) * 1000 / queries;
  t0 = Clock::now();
  for (auto [a, b] : pairs) hops += g.shortest_path(a, b).value_or(fais::RoadGraph::Path{}).areas.size();
  const double dij_us = ms_since(t0) * 1000 / queries;
  std::printf("graph %-6s %zu nodes %zu arcs  build %.2f ms  bfs_path %.1f us  shortest_path %.1f us  (%d pairs, %zu hops)\n",
              dir.filename().c_str(), g.node_count(), g.arc_count(), build_ms, bfs_us, dij_us, queries, hops);
}

}  // namespace

int main(int argc, char** argv) {
  std::string what = argc > 1 ? argv[1] : "all";
  std::filesystem::path maps = std::filesystem::path(FAIS_SOURCE_DIR) / "maps";
  fais::bench::KernelBenchOptions kernel_options;
  bool ok = what == "all" || what == "map" || what == "graph" || what == "kernel" || what == "firesim" || what == "faults" || what == "scale" ||
            what == "brigade" || what == "assign" || what == "predict";
  for (int i = 2; i < argc && ok; ++i) {
    const std::string arg = argv[i];
    if (arg == "--keep") {
      kernel_options.keep = true;
    } else if (arg == "--maps" && i + 1 < argc) {
      maps = argv[++i];
    } else if (arg == "--agents" && i + 1 < argc) {
      kernel_options.agents.clear();
      std::istringstream list(argv[++i]);
      for (std::string n; std::getline(list, n, ',');) {
        char* end = nullptr;
        const long v = std::strtol(n.c_str(), &end, 10);
        ok = ok && end != n.c_str() && *end == '\0' && v >= 1 && v <= 200;
        kernel_options.agents.push_back(static_cast<int>(v));
      }
      ok = ok && !kernel_options.agents.empty();
    } else {
      ok = false;
    }
  }
  if (!ok) {
    std::fprintf(stderr, "usage: fais bench [map|graph|kernel|firesim|faults|scale|brigade|assign|all] [--maps DIR] [--agents N,N...] [--keep]\n");
    return 2;
  }
  if (what == "scale") {
    fais::bench::ScaleBenchOptions scale_options;
    scale_options.keep = kernel_options.keep;
    if (kernel_options.agents.size() > 0 && kernel_options.agents != fais::bench::KernelBenchOptions{}.agents) {
      scale_options.cases.clear();
      for (int n : kernel_options.agents) scale_options.cases.push_back({n > 60 ? "paris" : "kobe", n, n > 60 ? 100 : 250});
    }
    return fais::bench::bench_scale(maps, scale_options);
  }
  if (what == "assign") return fais::bench::bench_assign();
  if (what == "predict") return fais::bench::bench_predict();
  if (what == "brigade") return fais::bench::bench_brigade(maps, kernel_options.keep);
  if (what == "faults") {
    fais::bench::FaultBenchOptions fault_options;
    if (kernel_options.agents.size() == 1) fault_options.agents = kernel_options.agents.front();
    return fais::bench::bench_faults(maps, fault_options);
  }
  const std::vector<std::string> names = {"test", "sakae", "kobe", "paris"};
  for (const auto& n : names) {
    if (!std::filesystem::exists(maps / n)) continue;
    if (what == "all" || what == "map") bench_map(maps / n, 5);
    if (what == "all" || what == "graph") bench_graph(maps / n, 200);
  }
  std::fflush(stdout);
  if (what == "all" || what == "firesim") fais::bench::bench_firesim(maps);
  std::fflush(stdout);
  if (what == "all" || what == "kernel") return fais::bench::bench_kernel(maps, kernel_options);
  return 0;
}
