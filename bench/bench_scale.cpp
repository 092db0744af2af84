#include "bench_scale.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <thread>

#include "fais/kernel/run_record.hpp"
#include "fais/process/process.hpp"
#include "stats.hpp"

namespace fais::bench {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

/// Loopback's received bytes and packets (/proc/net/dev "lo"): every datagram of a run on this
/// machine, and of anything else that talks over loopback meanwhile.
struct Loopback {
  long long bytes = 0, packets = 0;
};
Loopback loopback() {
  std::ifstream in("/proc/net/dev");
  for (std::string line; std::getline(in, line);) {
    const auto colon = line.find(':');
    if (colon == std::string::npos || line.substr(0, colon).find("lo") == std::string::npos) continue;
    std::istringstream fields(line.substr(colon + 1));
    Loopback l;
    fields >> l.bytes >> l.packets;
    return l;
  }
  return {};
}

/// A field of /proc/PID/status in kB or a count ("VmRSS", "Threads"); -1 if gone.
long status_field(int pid, const std::string& key) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind(key + ":", 0) == 0) return std::stol(line.substr(key.size() + 1));
  }
  return -1;
}

/// The agents among the children of `parent`, by pid: exec'd ones are called scripted_agent,
/// brigade or station, forked ones agent_<id> (fork_server.hpp); the fork server is not an agent.
std::vector<int> agent_children(int parent) {
  struct Entry {
    int pid;
    int ppid;
    bool server;
  };
  std::vector<Entry> candidates;
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    const std::string name = e.path().filename();
    if (name.empty() || !std::isdigit(static_cast<unsigned char>(name[0]))) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    if (!std::getline(stat, line)) continue;
    const auto close = line.rfind(')');
    const auto open = line.find('(');
    if (close == std::string::npos || open == std::string::npos) continue;
    const std::string comm = line.substr(open + 1, close - open - 1);
    if (comm != "scripted_agent" && comm != "brigade" && comm != "station" && !comm.starts_with("agent_")) continue;
    std::ifstream cmdline(e.path() / "cmdline");
    const std::string args((std::istreambuf_iterator<char>(cmdline)), std::istreambuf_iterator<char>());
    std::istringstream rest(line.substr(close + 2));
    char state = 0;
    int ppid = 0;
    rest >> state >> ppid;
    candidates.push_back({std::stoi(name), ppid, args.find("--fork-server") != std::string::npos});
  }
  // Forked agents are the server's children until it exits, then the launcher's.
  std::set<int> parents = {parent};
  for (const Entry& c : candidates) {
    if (c.server && c.ppid == parent) parents.insert(c.pid);
  }
  std::vector<int> out;
  for (const Entry& c : candidates) {
    if (!c.server && parents.contains(c.ppid)) out.push_back(c.pid);
  }
  return out;
}


/// CPU ms per cycle of one agent, from its log: "first sense ... (cpu A ms, F page faults)" and "done at ... (cpu B ms, ...)".
std::optional<double> agent_cpu_per_cycle(const std::filesystem::path& log, int cycles) {
  std::ifstream in(log);
  static const std::regex cpu(R"(\(cpu (\d+) ms[,)])");
  std::optional<double> first, last;
  for (std::string line; std::getline(in, line);) {
    std::smatch m;
    if (!std::regex_search(line, m, cpu)) continue;
    if (line.find("first sense") != std::string::npos) first = std::stod(m[1]);
    if (line.find("done at") != std::string::npos) last = std::stod(m[1]);
  }
  if (!first || !last || cycles <= 1) return std::nullopt;
  return (*last - *first) / (cycles - 1);
}

}  // namespace

int bench_scale(const std::filesystem::path& maps, const ScaleBenchOptions& options) {
  const auto base = std::filesystem::temp_directory_path() / ("fais-bench-scale-" + std::to_string(::getpid()));
  std::printf("scale: one `fais run --station` per case, lockstep, the team's brigades and the fire station talking each cycle, seed 7, "
              "%u cores\n",
              std::thread::hardware_concurrency());
  std::printf("%-8s %-6s %6s %6s | %8s %8s %8s | %9s %9s %9s | %8s %7s %9s | %6s %6s %6s %6s %6s %6s\n", "team", "map", "agents", "cycles",
              "first_s", "run_s", "cyc/s", "dgram/cyc", "kB/cyc", "samp/cyc", "rss_MB", "threads", "cpu_ms/c", "sense", "cmds",
              "sims", "merge", "total", "p95");
  int failures = 0;
  for (const ScaleCase& c : options.cases) {
    const auto runs = base / (c.map + "-" + std::to_string(c.agents));
    std::filesystem::remove_all(runs);
    const std::vector<std::string> argv = {launch::sibling_executable("fais_run").string(), "--root", FAIS_SOURCE_DIR, "--map",
                                           (maps / c.map).string(), "--runs", runs.string(), "--agents", std::to_string(c.agents),
                                           "--cycles", std::to_string(c.cycles), "--seed", "7", "--station", "--team", c.team};
    std::filesystem::create_directories(runs);
    const auto t0 = Clock::now();
    launch::Process p("fais_run", argv, runs / "fais_run.log");
    std::map<int, std::pair<long, long>> peak;  // agent pid -> max RSS kB, max threads
    std::optional<Loopback> at_first_cycle;
    const Loopback at_launch = loopback();
    std::filesystem::path folder;
    std::optional<launch::ExitStatus> exit;
    while (!(exit = p.wait_until(Clock::now() + std::chrono::milliseconds(250)))) {
      if (Clock::now() - t0 > std::chrono::minutes(15)) {
        p.stop();
        break;
      }
      for (int pid : agent_children(p.pid())) {
        const long rss = status_field(pid, "VmRSS");
        const long threads = status_field(pid, "Threads");
        auto& [r, t] = peak[pid];
        r = std::max(r, rss);
        t = std::max(t, threads);
      }
      if (!at_first_cycle) {
        if (folder.empty() && std::filesystem::is_directory(runs)) {
          for (const auto& e : std::filesystem::directory_iterator(runs)) {
            if (e.is_directory()) folder = e.path();
          }
        }
        if (!folder.empty()) {
          std::ifstream in(folder / "run.json");
          const json r = json::parse(in, nullptr, false);
          if (!r.is_discarded() && r.contains("first_cycle_s")) at_first_cycle = loopback();
        }
      }
    }
    const Loopback at_end = loopback();
    if (!exit || !exit->ok() || folder.empty()) {
      std::printf("%-8s %-6s %6d %6d | fais run failed; see %s\n", c.team.c_str(), c.map.c_str(), c.agents, c.cycles, (runs / "fais_run.log").c_str());
      ++failures;
      continue;
    }
    const json r = json::parse(std::ifstream(folder / "run.json"));
    const auto rows = kernel::RunRecord::read_cycles(folder / "run.sqlite");
    std::vector<double> sense, commands, sims, merge, total;
    double written = 0, taken = 0;
    for (const auto& row : rows) {
      sense.push_back(row.sense_ms);
      commands.push_back(row.commands_ms);
      sims.push_back(row.simulators_ms);
      merge.push_back(row.merge_ms);
      total.push_back(row.total_ms);
      // The kernel writes a sense per controlled agent, BEGIN and END on kernel/cycle, the
      // score, the world delta and the simulators' commands; it takes every command and the
      // fire simulator's update.
      written += row.agents_answered + row.agents_idle + 5;
      taken += row.agents_answered + row.commands_late + 1;
    }
    const double n = rows.empty() ? 1.0 : static_cast<double>(rows.size());
    // What the comms model delivers (rcrs-model.md 4): each message once per receiver that got
    // it, inside its sense. It grows with the square of the team until the channels' bandwidth
    // caps what one agent hears; the rest of the traffic is what DDS costs per agent.
    double heard_bytes = 0;
    for (const auto& m : kernel::RunRecord::read_messages(folder / "run.sqlite")) {
      heard_bytes += static_cast<double>(m.row.bytes) * m.row.delivered;
    }
    double kernel_ms = 0;
    for (double t : total) kernel_ms += t;
    const Loopback first = at_first_cycle.value_or(at_launch);
    const double cycles_done = static_cast<double>(rows.size());
    std::vector<double> rss, threads, cpu;
    for (const auto& [pid, pt] : peak) {
      rss.push_back(static_cast<double>(pt.first) / 1024.0);
      threads.push_back(static_cast<double>(pt.second));
    }
    // The kernel's log: when the first, the median and the last agent answered, per cycle.
    std::vector<double> first_answer, median_answer, last_answer;
    {
      std::ifstream log(folder / "kernel.log");
      static const std::regex answers(R"(answers after ([0-9.]+)/([0-9.]+)/([0-9.]+) ms)");
      for (std::string line; std::getline(log, line);) {
        std::smatch m;
        if (!std::regex_search(line, m, answers)) continue;
        first_answer.push_back(std::stod(m[1]));
        median_answer.push_back(std::stod(m[2]));
        last_answer.push_back(std::stod(m[3]));
      }
    }
    for (const auto& e : std::filesystem::directory_iterator(folder)) {
      const std::string name = e.path().filename();
      if (name.rfind("agent_", 0) == 0 && e.path().extension() == ".log") {
        if (auto v = agent_cpu_per_cycle(e.path(), static_cast<int>(rows.size()))) cpu.push_back(*v);
      }
      // A thinking team's agents report their think time's CPU (agent/think_times.hpp).
      if (name.rfind("agent_", 0) == 0 && e.path().extension() == ".json") {
        const json report = json::parse(std::ifstream(e.path()), nullptr, false);
        if (!report.is_discarded() && report.contains("think_cpu_ms")) cpu.push_back(report["think_cpu_ms"].value("median", 0.0));
      }
    }
    std::printf("%-8s %-6s %6d %6d | %8.2f %8.2f %8.1f | %9.0f %9.1f %9.0f | %8.1f %7.0f %9.2f | %6.1f %6.1f %6.1f %6.1f %6.1f %6.1f\n",
                c.team.c_str(), c.map.c_str(), c.agents, c.cycles, r.value("first_cycle_s", 0.0), r.value("duration_s", 0.0),
                kernel_ms > 0 ? 1000.0 * cycles_done / kernel_ms : 0.0,
                static_cast<double>(at_end.packets - first.packets) / n, static_cast<double>(at_end.bytes - first.bytes) / n / 1024.0,
                (written + taken) / n, median(rss), median(threads), median(cpu), median(sense), median(commands), median(sims),
                median(merge), median(total), percentile(total, 0.95));
    std::printf("         answers after (medians over cycles, from the cycle's start): first %.1f ms, median agent %.1f ms, "
                "last %.1f ms (p95 of last %.1f ms)\n",
                median(first_answer), median(median_answer), median(last_answer), percentile(last_answer, 0.95));
    const double kb_per_cycle = static_cast<double>(at_end.bytes - first.bytes) / n / 1024.0;
    const double heard_kb = heard_bytes / n / 1024.0;
    std::printf("         traffic per cycle: %.1f kB heard messages (payload x receivers), the rest %.1f kB = %.2f kB per agent\n",
                heard_kb, kb_per_cycle - heard_kb, (kb_per_cycle - heard_kb) / (c.agents + 1));
    std::printf("         start: %lld datagrams, %.1f MB before the first cycle; agents: rss max %.1f MB, threads max %.0f, "
                "cpu/cycle max %.2f ms; record %s\n",
                first.packets - at_launch.packets, static_cast<double>(first.bytes - at_launch.bytes) / 1e6,
                rss.empty() ? 0.0 : *std::max_element(rss.begin(), rss.end()),
                threads.empty() ? 0.0 : *std::max_element(threads.begin(), threads.end()),
                cpu.empty() ? 0.0 : *std::max_element(cpu.begin(), cpu.end()), options.keep ? folder.c_str() : "(removed; --keep)");
    std::fflush(stdout);
    if (!options.keep) std::filesystem::remove_all(runs);
  }
  std::printf("columns: first_s launch to cycle 1 and run_s the whole fais run (wall); cyc/s over the kernel's cycle times; "
              "dgram/cyc and kB/cyc loopback traffic per cycle after cycle 1 (the whole machine's); samp/cyc DDS samples the "
              "kernel writes and takes per cycle; rss_MB, threads per agent process (median of each agent's peak); cpu_ms/c an "
              "agent's CPU per cycle (median; a thinking team's: its think time's median CPU from its report); kernel phase medians in ms (sense, commands = the wait for the last agent, "
              "simulators, merge, total) and the 95th percentile of total\n");
  if (!options.keep) std::filesystem::remove_all(base);
  return failures == 0 ? 0 : 1;
}

}  // namespace fais::bench
