#include "bench_faults.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "fais/kernel/run_record.hpp"
#include "fais/process/process.hpp"

namespace fais::bench {

namespace {

using nlohmann::json;

struct Outcome {
  json record;
  double cycles_per_s = 0;
  int late = 0;
};

/// One `fais run` on sakae with `extra` options; nullopt (and a line on stderr) if it failed.
std::optional<Outcome> run(const std::filesystem::path& maps, const std::filesystem::path& runs, const FaultBenchOptions& o,
                           const std::vector<std::string>& extra) {
  std::filesystem::remove_all(runs);
  std::vector<std::string> argv = {launch::sibling_executable("fais_run").string(), "--root", FAIS_SOURCE_DIR, "--map",
                                   (maps / "sakae").string(), "--runs", runs.string(), "--agents", std::to_string(o.agents), "--team", "scripted",
                                   "--cycles", std::to_string(o.cycles), "--seed", "7"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  launch::Process p("fais_run", argv, runs.string() + ".log");
  const auto exit = p.wait_until(std::chrono::steady_clock::now() + std::chrono::minutes(10));
  std::filesystem::path folder;
  if (std::filesystem::is_directory(runs)) {
    for (const auto& e : std::filesystem::directory_iterator(runs)) folder = e.path();
  }
  if (!exit || !exit->ok() || folder.empty()) {
    std::fprintf(stderr, "fais run failed; see %s.log\n", runs.c_str());
    return std::nullopt;
  }
  Outcome out;
  out.record = json::parse(std::ifstream(folder / "run.json"));
  // Cycles per second of the kernel's own clock: each cycle's wall time (sense to merge), so the
  // processes' start-up does not count.
  double ms = 0;
  for (const auto& c : kernel::RunRecord::read_cycles(folder / "run.sqlite")) {
    ms += c.total_ms;
    out.late += c.commands_late;
  }
  out.cycles_per_s = ms > 0 ? 1000.0 * o.cycles / ms : 0;
  return out;
}

}  // namespace

int bench_faults(const std::filesystem::path& maps, const FaultBenchOptions& options) {
  const auto runs = std::filesystem::temp_directory_path() / ("fais-bench-faults-" + std::to_string(::getpid()));
  std::printf("faults sakae, %d scripted brigades talking (voice + radio each cycle), %d lockstep cycles, seed 7\n",
              options.agents, options.cycles);
  std::printf("%-14s %8s %9s %10s %8s %8s %10s %8s %10s\n", "noise F/D", "sent", "delivered", "failure", "dropout", "receptns",
              "cycles/s", "late", "score");
  for (const char* level : {"0", "0.1", "0.2", "0.3"}) {
    const std::string spec = std::string(level) + "/" + level;
    const auto o = run(maps, runs, options, {"--noise", spec});
    if (!o) return 1;
    const json& m = o->record["messages"];
    std::printf("%-14s %8d %9d %10d %8d %8d %10.1f %8d %10.4f\n", spec.c_str(), m["sent"].get<int>(), m["delivered"].get<int>(),
                m["fates"].value("dropped_input_failure", 0), m["fates"].value("delivered_empty_input_dropout", 0),
                m["receptions"].get<int>(), o->cycles_per_s, o->late, o->record["score"]["building_damage_score"].get<double>());
    std::fflush(stdout);
  }
  std::printf("%-14s %8s %9s %10s %8s %8s %10s %8s %10s\n", "agents' drop", "sent", "delivered", "DATA", "dropped", "share",
              "cycles/s", "late", "score");
  for (int percent : {0, 10, 20, 30}) {
    // --noise 0/0: the map's own channel noise off, so "delivered" shows the transport alone.
    const auto o = run(maps, runs, options, {"--noise", "0/0", "--drop", "agents=" + std::to_string(percent)});
    if (!o) return 1;
    const json& m = o->record["messages"];
    long data = 0, dropped = 0;
    const json drops = o->record.value("transport_drops", json::object());
    for (const auto& [name, d] : drops.items()) {
      data += d["data_sent"].get<long>();
      dropped += d["dropped"].get<long>();
    }
    const double share = data > dropped ? static_cast<double>(dropped) / static_cast<double>(data - dropped) : 0.0;
    std::printf("%-14s %8d %9d %10ld %8ld %8.3f %10.1f %8d %10.4f\n", (std::to_string(percent) + "%").c_str(), m["sent"].get<int>(),
                m["delivered"].get<int>(), data, dropped, share, o->cycles_per_s, o->late,
                o->record["score"]["building_damage_score"].get<double>());
    std::fflush(stdout);
  }
  std::filesystem::remove_all(runs);
  std::filesystem::remove(runs.string() + ".log");
  return 0;
}

}  // namespace fais::bench
