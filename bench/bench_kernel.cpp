// `fais bench kernel`: see bench_kernel.hpp. Both parts run sakae with exactly N fire brigades
// (the first N of its scenario; past its 48, at the locations of its police forces) plus the
// fire station FAIS adds, all controlled, so the kernel never waits for an uncontrolled agent.
#include "bench_kernel.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <deque>
#include <fstream>
#include <map>
#include <optional>
#include <random>
#include <regex>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "fais/core/error.hpp"
#include "fais/core/road_graph.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/kernel.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/process/process.hpp"

namespace fais::bench {
namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
using kernel::CycleRow;

constexpr int kCycles = 100;
constexpr int kWarmup = 5;  // figures are over cycles kWarmup+1..kCycles

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Pct {
  double median = 0, p95 = 0;
};
Pct pct(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&](double q) { return v[static_cast<std::size_t>(std::ceil(q * static_cast<double>(v.size()))) - 1]; };
  return {at(0.5), at(0.95)};
}
double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}

/// A scratch folder removed with everything in it.
class TempDir {
public:
  explicit TempDir(const std::string& tag)
      : path_(std::filesystem::temp_directory_path() / ("fais_bench_" + tag + "_" + std::to_string(::getpid()))) {
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    if (kept_) return;
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  /// Keeps the folder: the destructor leaves it.
  std::filesystem::path release() {
    kept_ = true;
    return path_;
  }

private:
  bool kept_ = false;
  std::filesystem::path path_;
};

std::string read_text(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// `dst`/sakae: the map folder `src` (config and map.gml linked) with a scenario of exactly
/// `brigades` fire brigades. Returns the folder; it is called sakae, so the map keeps its name.
std::filesystem::path make_map_folder(const std::filesystem::path& src, const std::filesystem::path& dst, int brigades) {
  const auto dir = dst / src.filename();
  std::filesystem::create_directories(dir / "map");
  std::filesystem::create_directory_symlink(std::filesystem::absolute(src / "config"), dir / "config");
  std::filesystem::create_symlink(std::filesystem::absolute(src / "map" / "map.gml"), dir / "map" / "map.gml");
  const std::string text = read_text(src / "map" / "scenario.xml");
  std::vector<std::string> spots;  // brigades first, then police forces, then ambulance teams
  for (const char* kind : {"firebrigade", "policeforce", "ambulanceteam"}) {
    const std::regex element(std::string("<scenario:") + kind + R"( scenario:location="(\d+)\")");
    for (auto it = std::sregex_iterator(text.begin(), text.end(), element); it != std::sregex_iterator(); ++it) spots.push_back((*it)[1]);
  }
  if (static_cast<int>(spots.size()) < brigades) throw Error(src.string() + ": only " + std::to_string(spots.size()) + " agent locations");
  std::string out = std::regex_replace(text, std::regex(R"([ \t]*<scenario:firebrigade [^>]*/>\r?\n?)"), "");
  std::string added;
  for (int i = 0; i < brigades; ++i) added += "  <scenario:firebrigade scenario:location=\"" + spots[static_cast<std::size_t>(i)] + "\"/>\n";
  const auto end = out.rfind("</scenario:scenario>");
  if (end == std::string::npos) throw Error(src.string() + "/map/scenario.xml: no </scenario:scenario>");
  out.insert(end, added);
  std::ofstream(dir / "map" / "scenario.xml") << out;
  return dir;
}

// ---------------------------------------------------------------------------------------------
// (a) In-process: the Kernel alone.

struct InProcess {
  std::vector<double> sense, submit, end, total;  ///< ms per cycle, after the warm-up
  int agents = 0, accepted = 0, rejected = 0, delivered = 0, dropped = 0;
  std::uintmax_t record_bytes = 0;
};

/// One agent's command, as scripted_agent makes it: a random legal walk of 1-4 adjacent areas,
/// one voice (channel 0, 16 B) and one radio (channel 1, 32 B) utterance, and a subscription to
/// channel 1 in the first cycles (commands before kernel.agents.ignoreuntil are dropped).
kernel::Command make_command(const kernel::AgentBody& body, int cycle, const RoadGraph& graph, std::mt19937_64& rng) {
  kernel::Command c;
  c.agent = body.id;
  c.cycle = cycle;
  c.action = kernel::Action::kRest;
  if (!body.centre()) {
    const int hops = std::uniform_int_distribution<int>(1, 4)(rng);
    std::vector<EntityId> path{body.area};
    for (int i = 0; i < hops; ++i) {
      const auto node = graph.node_of(path.back());
      if (!node) break;
      const auto [first, last] = graph.arcs_of(*node);
      if (first == last) break;
      path.push_back(graph.id_of(graph.arc(std::uniform_int_distribution<std::uint32_t>(first, last - 1)(rng)).to));
    }
    if (path.size() > 1) {
      c.action = kernel::Action::kMove;
      c.path = std::move(path);
    }
  }
  c.say.push_back({0, std::vector<std::uint8_t>(16, static_cast<std::uint8_t>(body.id))});
  c.say.push_back({1, std::vector<std::uint8_t>(32, static_cast<std::uint8_t>(cycle))});
  if (cycle <= 5) c.subscribe = std::vector<int>{1};
  return c;
}

InProcess run_in_process(const World& world, const Config& config, const std::optional<std::filesystem::path>& record_file) {
  InProcess r;
  std::optional<kernel::RunRecord> record;  // declared first: it must outlive the kernel
  if (record_file) record.emplace(kernel::RunRecord::create(*record_file));
  kernel::Kernel k(world, config, kernel::KernelConfig::from(config), world.seed, kernel::parse_closures(config),
                   record ? &*record : nullptr);
  std::vector<EntityId> ids;
  for (const AgentStart& a : world.scenario.agents) {
    const auto c = k.connect(a.kind, kNoEntity, "bench");
    if (!c.accepted) throw Error("connect: " + c.reason);
    ids.push_back(c.agent);
  }
  r.agents = static_cast<int>(ids.size());
  const RoadGraph graph(world.map);
  std::mt19937_64 rng(42);
  std::vector<kernel::Command> commands;
  for (int cycle = 1; cycle <= kCycles; ++cycle) {
    const auto t0 = Clock::now();
    const auto senses = k.begin_cycle();
    const double sense_ms = ms_since(t0);
    if (senses.size() != ids.size()) throw Error("begin_cycle gave " + std::to_string(senses.size()) + " senses for " + std::to_string(ids.size()) + " agents");
    commands.clear();  // the agents' work, not timed
    for (EntityId id : ids) commands.push_back(make_command(*k.agent(id), k.cycle(), graph, rng));
    const auto t1 = Clock::now();
    for (const kernel::Command& c : commands) {
      const kernel::Verdict v = k.submit(c, "bench");
      (v.accepted ? r.accepted : r.rejected) += 1;
    }
    const double submit_ms = ms_since(t1);
    const auto t2 = Clock::now();
    const kernel::CycleReport report = k.end_cycle({}, {});
    const double end_ms = ms_since(t2);
    r.delivered += report.messages_delivered;
    r.dropped += report.messages_dropped;
    if (cycle > kWarmup) {
      r.sense.push_back(sense_ms);
      r.submit.push_back(submit_ms);
      r.end.push_back(end_ms);
      r.total.push_back(sense_ms + submit_ms + end_ms);
    }
  }
  if (record) {
    record->close();
    r.record_bytes = std::filesystem::file_size(*record_file);
  }
  return r;
}

void print_in_process(int brigades, bool with_record, const InProcess& r) {
  const Pct s = pct(r.sense), c = pct(r.submit), e = pct(r.end), t = pct(r.total);
  std::printf("  %2d+1  %-4s %8.3f %7.3f %8.3f %7.3f %8.3f %7.3f %8.3f %7.3f %9.0f\n", brigades, with_record ? "on" : "off", s.median,
              s.p95, c.median, c.p95, e.median, e.p95, t.median, t.p95, 1000.0 * static_cast<double>(r.total.size()) / sum(r.total));
}

int bench_in_process(const std::filesystem::path& sakae, const std::filesystem::path& root, const KernelBenchOptions& options) {
  std::printf("kernel, in-process: fais::kernel::Kernel on sakae without DDS, %d cycles, figures over cycles %d..%d\n", kCycles,
              kWarmup + 1, kCycles);
  std::printf("  agents = brigades + the fire station, all connected; each cycle: begin_cycle (perception),\n"
              "  one command per agent through submit (walk of 1-4 areas + voice + radio), end_cycle (traffic,\n"
              "  damage, comms, score, record). Times in ms, median and p95; cycles/s = 1000 / mean total.\n"
              "  (issue target: kernel work under 2 ms per cycle; printed, not asserted)\n");
  std::printf("  agents rec  sense med   p95  submit med   p95     end med   p95   total med   p95  cycles/s\n");
  for (int n : options.agents) {
    const auto dir = root / ("inproc_" + std::to_string(n));
    const World world = gis::load_map_folder(make_map_folder(sakae, dir, n));
    const Config config = gis::load_map_config(dir / "sakae");
    if (world.scenario.count(AgentKind::kFireBrigade) != static_cast<std::size_t>(n) || world.scenario.count(AgentKind::kFireStation) != 1) {
      throw Error("the generated scenario does not have " + std::to_string(n) + " brigades and one station");
    }
    for (bool with_record : {false, true}) {
      std::optional<std::filesystem::path> file;
      if (with_record) file = dir / "run.sqlite";
      const InProcess r = run_in_process(world, config, file);
      print_in_process(n, with_record, r);
      if (with_record) {
        std::printf("        (record %.1f MB; %d commands accepted, %d rejected; %d messages delivered, %d dropped)\n",
                    static_cast<double>(r.record_bytes) / 1e6, r.accepted, r.rejected, r.delivered, r.dropped);
      }
    }
  }
  return 0;
}

// ---------------------------------------------------------------------------------------------
// (b) Multi-process: gis, kernel and scripted agents over DDS, in lockstep.

#ifdef FAIS_SCRIPTED_AGENT_EXE

/// A "cycle N/M: ..., X ms" line of the kernel's log: when it was written and the cycle's time.
struct LogCycle {
  double at_s = 0;  ///< seconds since midnight, from the [HH:MM:SS.mmm] stamp
  double ms = 0;    ///< the kernel's own figure: begin_cycle to after the end-of-cycle writes
};

std::map<int, LogCycle> parse_kernel_log(const std::string& text) {
  std::map<int, LogCycle> out;
  std::istringstream in(text);
  double first = -1;
  for (std::string line; std::getline(in, line);) {
    int h = 0, m = 0, s = 0, milli = 0, cycle = 0, of = 0;
    const auto at = line.find("] cycle ");
    if (at == std::string::npos || std::sscanf(line.c_str(), "[%d:%d:%d.%d]", &h, &m, &s, &milli) != 4) continue;
    if (std::sscanf(line.c_str() + at, "] cycle %d/%d", &cycle, &of) != 2) continue;
    const auto comma = line.rfind(", ");
    if (comma == std::string::npos || line.size() < 3 || line.compare(line.size() - 3, 3, " ms") != 0) continue;
    LogCycle c;
    c.at_s = h * 3600.0 + m * 60.0 + s + milli / 1000.0;
    if (first < 0) first = c.at_s;
    if (c.at_s < first) c.at_s += 86400;  // past midnight
    c.ms = std::atof(line.c_str() + comma + 2);
    out[cycle] = c;
  }
  return out;
}

std::string tail(const std::filesystem::path& file, std::size_t lines) {
  std::istringstream in(read_text(file));
  std::deque<std::string> last;
  for (std::string line; std::getline(in, line);) {
    last.push_back(line);
    if (last.size() > lines) last.pop_front();
  }
  std::string out;
  for (const auto& l : last) out += "    | " + l + "\n";
  return out;
}

struct Lockstep {
  std::string error;  ///< empty: ran to the end
  double startup_s = 0;  ///< from starting the gis to the last agent connected
  double run_s = 0;      ///< from starting the gis to the kernel's exit
  int agent_failures = 0;
  std::vector<CycleRow> rows;
  std::map<int, LogCycle> log;
};

/// Waits, in ticks of `watch` (a process that must not end meanwhile), until `done()` or the
/// deadline. Returns an error text, empty on success.
template <class Done>
std::string wait_for(launch::Process& watch, Clock::time_point deadline, const std::string& what, Done done) {
  while (!done()) {
    if (Clock::now() >= deadline) return "timed out waiting for " + what;
    if (auto s = watch.wait_until(std::min(deadline, Clock::now() + 100ms))) return watch.name() + " exited (" + s->describe() + ") while waiting for " + what;
  }
  return {};
}

bool log_has(const std::filesystem::path& file, const char* text) { return read_text(file).find(text) != std::string::npos; }

/// Start-up in stages, because a world sent to 50 agents at once takes the gis longer than an
/// agent waits for it (60 s): the gis until it serves the map; the kernel until it has the world;
/// then the agents in waves of kWave, each wave once the previous one has connected.
constexpr int kWave = 10;

Lockstep run_lockstep(const std::filesystem::path& sakae, const std::filesystem::path& dir, int brigades, int domain) {
  Lockstep r;
  const auto map = make_map_folder(sakae, dir, brigades);
  const auto record = dir / "run.sqlite";
  const std::string d = std::to_string(domain);
  const auto t0 = Clock::now();
  launch::Process gis("gis", {FAIS_GIS_EXE, "--map", map.string(), "--domain", d}, dir / "gis.log");
  r.error = wait_for(gis, t0 + 60s, "the gis to serve the map", [&] { return log_has(dir / "gis.log", "serving map"); });
  if (!r.error.empty()) return r;
  launch::Process kernel("kernel",
                         {FAIS_KERNEL_EXE, "--map", map.string(), "--cycles", std::to_string(kCycles), "--think-time", "5000",
                          "--start-timeout", "60000", "--record", record.string(), "--summary", (dir / "summary.json").string(),
                          "--domain", d},
                         dir / "kernel.log");
  r.error = wait_for(kernel, Clock::now() + 120s, "the kernel to get the world", [&] { return log_has(dir / "kernel.log", "agents to control"); });
  if (!r.error.empty()) return r;
  std::vector<launch::Process> agents;
  agents.reserve(static_cast<std::size_t>(brigades) + 1);
  const auto agent_log = [&](std::size_t i) { return dir / ("agent_" + std::to_string(i) + ".log"); };
  for (int i = 0; i <= brigades; ++i) {  // the last one is the fire station
    std::vector<std::string> argv = {FAIS_SCRIPTED_AGENT_EXE, "--domain", d, "--seed", std::to_string(i + 1)};
    if (i == brigades) argv.insert(argv.end(), {"--kind", "station"});
    agents.emplace_back("agent" + std::to_string(i), argv, agent_log(static_cast<std::size_t>(i)));
    if ((i + 1) % kWave != 0 && i != brigades) continue;
    const std::size_t wave = agents.size() - 1 - static_cast<std::size_t>(i % kWave);
    r.error = wait_for(kernel, Clock::now() + 60s, "agents " + std::to_string(wave) + ".." + std::to_string(i) + " to connect", [&] {
      for (std::size_t a = wave; a < agents.size(); ++a) {
        if (!agents[a].poll() && !log_has(agent_log(a), "controls agent")) return false;
      }
      return true;
    });
    if (!r.error.empty()) return r;
  }
  r.startup_s = ms_since(t0) / 1000;
  // Start-up is over: each cycle takes at most the think time; and a margin.
  const auto deadline = Clock::now() + kCycles * 5s + 60s;
  std::optional<launch::ExitStatus> done;
  while (!done) {
    done = kernel.wait_until(std::min(deadline, Clock::now() + 1s));
    if (done) break;
    if (Clock::now() >= deadline) {
      r.error = "the kernel did not finish in time";
      break;
    }
    if (auto g = gis.poll()) {
      r.error = "the gis exited early: " + g->describe();
      break;
    }
  }
  r.run_s = ms_since(t0) / 1000;
  if (done && !done->ok()) r.error = "the kernel exited: " + done->describe();
  // The agents end on the kernel's shutdown message; whatever is left is stopped.
  const auto agents_deadline = Clock::now() + 15s;
  for (auto& a : agents) {
    const auto s = a.wait_until(agents_deadline);
    if (!s || !s->ok()) ++r.agent_failures;
    if (!s) a.stop(1000ms);
  }
  kernel.stop(1000ms);
  gis.stop(1000ms);
  if (!r.error.empty()) return r;
  try {
    const auto run = kernel::RunRecord::read_run(record);
    if (auto it = run.find("status"); it == run.end() || it->second != "complete") {
      r.error = "the run's status is '" + (it == run.end() ? std::string("none") : it->second) + "'";
    }
    r.rows = kernel::RunRecord::read_cycles(record);
  } catch (const std::exception& e) {
    r.error = e.what();
  }
  r.log = parse_kernel_log(read_text(dir / "kernel.log"));
  return r;
}

void print_lockstep(int brigades, int domain, const Lockstep& r) {
  std::vector<double> sense, commands, merge, total, log_ms, merge_from_log;
  int answered = 0, idle = 0, in_run = 0;
  for (const CycleRow& row : r.rows) {
    if (row.cycle <= kWarmup) continue;
    sense.push_back(row.sense_ms);
    commands.push_back(row.commands_ms);
    merge.push_back(row.merge_ms);
    total.push_back(row.total_ms);
    answered += row.agents_answered;
    idle += row.agents_idle;
    in_run = std::max(in_run, row.agents_answered + row.agents_idle);
    if (auto it = r.log.find(row.cycle); it != r.log.end()) {
      log_ms.push_back(it->second.ms);
      merge_from_log.push_back(it->second.ms - row.total_ms);
    }
  }
  const auto first = r.log.find(kWarmup), last = r.log.find(kCycles);
  const double wall_s = first != r.log.end() && last != r.log.end() ? last->second.at_s - first->second.at_s : 0;
  const int counted = static_cast<int>(total.size());
  std::printf("  %d+1 agents, domain %d: %d agents in the run, %zu cycles recorded; start-up %.1f s, %.1f s from the gis's start to the kernel's exit\n",
              brigades, domain, in_run, r.rows.size(), r.startup_s, r.run_s);
  if (wall_s > 0) {
    std::printf("    cycles/s over cycles %d..%d: %.1f (wall time, kernel log: end of cycle %d to end of %d = %.2f s)\n",
                kWarmup + 1, kCycles, (kCycles - kWarmup) / wall_s, kWarmup, kCycles, wall_s);
  }
  std::printf("    cycles/s from the recorded total_ms: %.1f (sum %.1f ms over %d cycles)\n",
              1000.0 * counted / std::max(sum(total), 1e-9), sum(total), counted);
  std::printf("    median [p95] ms: sense %.2f [%.2f]  commands %.2f [%.2f]  merge (recorded) %.2f [%.2f]  total %.2f [%.2f]\n",
              pct(sense).median, pct(sense).p95, pct(commands).median, pct(commands).p95, pct(merge).median, pct(merge).p95,
              pct(total).median, pct(total).p95);
  if (!log_ms.empty()) {
    std::printf("    median [p95] ms from the kernel log: whole cycle %.2f [%.2f]  topic writes after the record (log - total_ms) %.2f [%.2f]\n",
                pct(log_ms).median, pct(log_ms).p95, pct(merge_from_log).median, pct(merge_from_log).p95);
  }
  std::printf("    agent-cycles answered %d, idle %d; agent processes that failed: %d\n", answered, idle, r.agent_failures);
}

int bench_multi_process(const std::filesystem::path& sakae, const std::filesystem::path& root, const KernelBenchOptions& options) {
  std::printf("kernel, multi-process: gis + kernel + scripted_agent processes over DDS (loopback profile), lockstep,\n"
              "  --cycles %d --think-time 5000 --start-timeout 60000 --record; agents = brigades + a station process,\n"
              "  started in waves of %d. sense_ms / commands_ms / merge_ms / total_ms are the kernel's per-cycle record.\n"
              "  (issue target: at least 50 cycles/s with 10 agents in lockstep; printed, not asserted)\n",
              kCycles, kWave);
  int rc = 0;
  int k = 0;
  for (int n : options.agents) {
    const int domain = 200 + static_cast<int>((::getpid() + k++) % 30);
    const auto dir = root / ("lockstep_" + std::to_string(n));
    std::filesystem::create_directories(dir);
    const auto t0 = Clock::now();
    const Lockstep r = run_lockstep(sakae, dir, n, domain);
    if (!r.error.empty()) {
      std::printf("  %d+1 agents, domain %d: FAILED after %.1f s: %s\n  kernel log (last lines):\n%s", n, domain, ms_since(t0) / 1000,
                  r.error.c_str(), tail(dir / "kernel.log", 20).c_str());
      rc = 1;
      continue;
    }
    print_lockstep(n, domain, r);
    std::fflush(stdout);
  }
  return rc;
}

#else

int bench_multi_process(const std::filesystem::path&, const std::filesystem::path&, const KernelBenchOptions&) {
  std::printf("kernel, multi-process: skipped, scripted_agent is not built (it is built with the tests, BUILD_TESTING=ON)\n");
  return 0;
}

#endif

std::string load_average() {
  std::string text = read_text("/proc/loadavg");
  text = text.substr(0, text.find(' ', text.find(' ', text.find(' ') + 1) + 1));
  return text.empty() ? "?" : text;
}

}  // namespace

int bench_kernel(const std::filesystem::path& maps, const KernelBenchOptions& options) {
  const auto sakae = maps / "sakae";
  if (!std::filesystem::is_directory(sakae)) {
    std::fprintf(stderr, "kernel: no map folder %s\n", sakae.c_str());
    return 1;
  }
  try {
    TempDir root("kernel");
    std::printf("kernel bench: %u cores, load average %s (1, 5, 15 min)\n", std::thread::hardware_concurrency(), load_average().c_str());
    int rc = bench_in_process(sakae, root.path(), options);
    std::fflush(stdout);
    rc |= bench_multi_process(sakae, root.path(), options);
    std::printf("kernel bench: load average %s at the end\n", load_average().c_str());
    if (options.keep) {
      std::printf("kernel bench: kept %s\n", root.release().c_str());
    }
    return rc;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "kernel: %s\n", e.what());
    return 1;
  }
}

}  // namespace fais::bench
