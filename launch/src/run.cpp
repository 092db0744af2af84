#include "fais/launch/run.hpp"

#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/launch/process.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"

namespace fais::launch {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

std::string local_time(const char* format) {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  localtime_r(&now, &tm);
  std::ostringstream out;
  out << std::put_time(&tm, format);
  return out.str();
}

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// The run folder and its run.json, rewritten whole at every change (write to a temporary
/// file, then rename: a crash never leaves a half-written record).
class RunRecord {
public:
  RunRecord(const std::filesystem::path& runs_dir, const std::string& map_name) {
    const std::string stem = map_name + "-" + local_time("%Y%m%d-%H%M%S") + "-" + std::to_string(::getpid());
    dir_ = std::filesystem::absolute(runs_dir / stem);
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw InputError(dir_.string() + ": cannot create the run folder: " + ec.message());
  }
  const std::filesystem::path& dir() const { return dir_; }
  json& data() { return data_; }
  void save() {
    const auto tmp = dir_ / "run.json.tmp";
    {
      std::ofstream file(tmp);
      file << data_.dump(2) << "\n";
      if (!file) throw Error(tmp.string() + ": cannot write the run record");
    }
    std::filesystem::rename(tmp, dir_ / "run.json");
  }

private:
  std::filesystem::path dir_;
  json data_;
};

/// What a received world must equal: the one this launcher loaded from the files.
std::string first_difference(const World& expected, const World& got) {
  if (got.map.name != expected.map.name) return "map name " + got.map.name;
  if (got.map.buildings.size() != expected.map.buildings.size()) return "building count";
  if (got.map.roads.size() != expected.map.roads.size()) return "road count";
  for (std::size_t i = 0; i < expected.map.buildings.size(); ++i) {
    if (!(got.map.buildings[i] == expected.map.buildings[i])) return "building " + std::to_string(expected.map.buildings[i].id);
  }
  for (std::size_t i = 0; i < expected.map.roads.size(); ++i) {
    if (!(got.map.roads[i] == expected.map.roads[i])) return "road " + std::to_string(expected.map.roads[i].id);
  }
  if (got.scenario.agents != expected.scenario.agents) return "scenario agents";
  if (got.scenario.fires != expected.scenario.fires) return "scenario fires";
  if (got.scenario.refuges != expected.scenario.refuges) return "scenario refuges";
  if (got.seed != expected.seed) return "seed";
  return {};
}

}  // namespace

int run_system(const RunOptions& options, StopLatch& stop, std::ostream& out) {
  const auto t0 = Clock::now();
  auto say = [&](const std::string& line) { out << "[fais] " << line << std::endl; };
  if (options.mode != "lockstep" && options.mode != "realtime") {
    throw InputError("--mode: '" + options.mode + "' is neither lockstep nor realtime");
  }

  // Validate everything before starting anything: a bad map is one line and exit 2.
  say("loading map " + options.map_dir.string());
  World world = gis::load_map_folder(options.map_dir, [&](const std::string& note) { say(note); }, options.scenario);
  // --seed drives the run's draws (comms noise, damage, later the fire); the map's floors and
  // materials stay drawn from its random.seed, as the GIS does.
  const std::uint64_t run_seed = options.seed.value_or(world.seed);
  const int domain = transport::domain_for_run(options.domain);
  const std::filesystem::path qos = options.qos_file.empty() ? transport::default_qos_file() : options.qos_file;

  RunRecord record(options.runs_dir, world.map.name);
  json& r = record.data();
  r["map"] = {{"name", world.map.name},
              {"dir", std::filesystem::absolute(options.map_dir).string()},
              {"buildings", world.map.buildings.size()},
              {"roads", world.map.roads.size()},
              {"agents", world.scenario.agents.size()}};
  r["options"] = {{"seed", run_seed}, {"mode", options.mode}, {"domain", domain}, {"qos", qos.string()}};
  if (options.scenario) r["options"]["scenario"] = std::filesystem::absolute(*options.scenario).string();
  if (options.cycles) r["options"]["cycles"] = *options.cycles;
  r["started"] = local_time("%Y-%m-%dT%H:%M:%S%z");
  r["status"] = "running";
  r["processes"] = json::array();
  record.save();
  say("run folder " + record.dir().string() + " (DDS domain " + std::to_string(domain) + ")");

  std::vector<Process> processes;
  auto start = [&](const std::string& name, std::vector<std::string> argv) {
    const auto log = record.dir() / (name + ".log");
    processes.emplace_back(name, argv, log);
    r["processes"].push_back({{"name", name}, {"argv", argv}, {"log", log.filename().string()}, {"pid", processes.back().pid()}});
    record.save();
    say("started " + name + " (pid " + std::to_string(processes.back().pid()) + ", log " + log.filename().string() + ")");
  };
  auto stop_all = [&] {
    // Reverse start order: consumers before the producers they depend on.
    for (auto it = processes.rbegin(); it != processes.rend(); ++it) {
      const ExitStatus status = it->stop();
      for (auto& p : r["processes"]) {
        if (p["name"] == it->name() && !p.contains("exit")) p["exit"] = status.describe();
      }
    }
    processes.clear();
  };

  int code = kExitOk;
  std::string outcome;
  try {
    const std::vector<std::string> common = {"--domain", std::to_string(domain), "--qos", qos.string(), "--log-level",
                                             options.log_level};
    std::vector<std::string> gis_argv = {sibling_executable("gis").string(), "--map",
                                         std::filesystem::absolute(options.map_dir).string()};
    if (options.scenario) gis_argv.insert(gis_argv.end(), {"--scenario", std::filesystem::absolute(*options.scenario).string()});
    gis_argv.insert(gis_argv.end(), common.begin(), common.end());
    start("gis", gis_argv);

    transport::ParticipantOptions participant_options;
    participant_options.qos_file = qos;
    participant_options.domain = domain;
    participant_options.name = "fais_run";
    transport::Participant participant(participant_options);

    gis::ReceiveHooks hooks;
    hooks.progress = [&](const std::string& line) { say("map over DDS: " + line); };
    hooks.keep_going = [&] {
      if (stop.stopped()) return false;
      for (Process& p : processes) {
        if (auto status = p.poll()) throw Error(p.name() + " ended early (" + status->describe() + "); see its log in " + record.dir().string());
      }
      return true;
    };
    const World served = gis::receive_world(participant, Clock::now() + std::chrono::seconds(options.map_timeout_s), hooks);
    if (const std::string diff = first_difference(world, served); !diff.empty()) {
      throw Error("the map received over DDS differs from the files at " + diff);
    }
    r["map_served_s"] = seconds_since(t0);
    say("the gis served " + world.map.name + " whole: " + std::to_string(served.map.buildings.size()) + " buildings, " +
        std::to_string(served.map.roads.size()) + " roads, " + std::to_string(served.scenario.agents.size()) + " agents");

    // The kernel, then (once they exist: issues 4 and later) the simulators and agents.
    std::vector<std::string> kernel_argv = {sibling_executable("kernel").string(), "--map",
                                            std::filesystem::absolute(options.map_dir).string(), "--mode", options.mode,
                                            "--record", (record.dir() / "run.sqlite").string(), "--summary",
                                            (record.dir() / "summary.json").string(), "--seed", std::to_string(run_seed)};
    if (options.cycles) kernel_argv.insert(kernel_argv.end(), {"--cycles", std::to_string(*options.cycles)});
    // The kernel starts once the fire simulator has joined. No agent process exists yet (the
    // brigades and the station come later), so it must not wait for agents.
    kernel_argv.insert(kernel_argv.end(), {"--simulators", "1", "--expect-agents", "0", "--start-timeout", "60000"});
    say("no brigade or station process exists yet: the fire spreads unopposed and the kernel runs the cycles with "
        "the scenario's agents uncontrolled");
    kernel_argv.insert(kernel_argv.end(), common.begin(), common.end());
    transport::Reader<msg::Score> scores(participant);
    transport::Reader<msg::KernelCycle> cycles(participant);
    start("kernel", kernel_argv);
    std::vector<std::string> firesim_argv = {sibling_executable("firesim").string(), "--map",
                                             std::filesystem::absolute(options.map_dir).string(), "--seed",
                                             std::to_string(run_seed)};
    if (!options.cache_dir.empty()) firesim_argv.insert(firesim_argv.end(), {"--cache", options.cache_dir.string()});
    firesim_argv.insert(firesim_argv.end(), common.begin(), common.end());
    start("firesim", firesim_argv);

    int last_cycle = options.cycles.value_or(0);
    auto next_progress = Clock::now();
    int printed_tenth = 0;
    bool shutdown_seen = false;
    std::optional<msg::Score> latest;
    std::optional<ExitStatus> kernel_exit;
    Process& kernel = processes[processes.size() - 2];
    while (!kernel_exit) {
      if (stop.stopped()) throw Error("interrupted");
      scores.wait(Clock::now() + std::chrono::milliseconds(200));
      for (auto& score : scores.take()) latest = score;
      for (auto& c : cycles.take()) {
        last_cycle = static_cast<int>(c.last_cycle());
        if (c.phase() == msg::CYCLE_PHASE_SHUTDOWN) shutdown_seen = true;
      }
      // A line per tenth of the run, and at least one a second on slow runs.
      const int tenth = latest && last_cycle > 0 ? static_cast<int>(10 * latest->header().cycle() / last_cycle) : 0;
      if (latest && (Clock::now() >= next_progress || tenth > printed_tenth)) {
        printed_tenth = tenth;
        say("cycle " + std::to_string(latest->header().cycle()) + (last_cycle > 0 ? "/" + std::to_string(last_cycle) : "") +
            ": building damage score " + std::to_string(latest->building_damage_score()) + ", " +
            std::to_string(latest->buildings_on_fire()) + " buildings on fire");
        next_progress = Clock::now() + std::chrono::seconds(1);
      }
      for (Process& p : processes) {
        if (&p == &kernel || kernel_exit) continue;
        auto status = p.poll();
        if (!status || (shutdown_seen && status->ok())) continue;
        // A simulator ends cleanly when it sees the kernel's shutdown, which may reach it before
        // it reaches us: then the kernel ends within moments too. Any other end is a failure.
        if (status->ok()) kernel_exit = kernel.wait_until(Clock::now() + std::chrono::seconds(5));
        if (!kernel_exit) {
          throw Error(p.name() + " ended early (" + status->describe() + "); see its log in " + record.dir().string());
        }
      }
      if (!kernel_exit) kernel_exit = kernel.poll();
    }
    for (auto& p : r["processes"]) {
      if (p["name"] == "kernel") p["exit"] = kernel_exit->describe();
    }
    if (!kernel_exit->ok()) throw Error("the kernel failed (" + kernel_exit->describe() + "); see kernel.log in " + record.dir().string());
    const auto summary = json::parse(std::ifstream(record.dir() / "summary.json"));
    r["score"] = summary;
    std::ostringstream final_line;
    final_line << std::fixed << std::setprecision(4) << "final after " << summary.value("cycles", 0)
               << " cycles: building damage score " << summary.value("building_damage_score", 1.0) << ", burnt ratio "
               << summary.value("burnt_ratio", 0.0);
    say(final_line.str());
    outcome = summary.value("status", std::string("unknown"));
  } catch (const std::exception& e) {
    code = stop.stopped() ? 130 : kExitRuntimeError;
    outcome = stop.stopped() ? "interrupted" : std::string("failed: ") + e.what();
  }
  stop_all();
  r["status"] = outcome;
  r["exit_code"] = code;
  r["duration_s"] = seconds_since(t0);
  r["finished"] = local_time("%Y-%m-%dT%H:%M:%S%z");
  record.save();

  std::ostringstream end;
  end << std::fixed << std::setprecision(1) << "run " << (code == kExitOk ? "finished" : "FAILED") << " in "
      << seconds_since(t0) << " s: " << outcome << "; record " << record.dir().string();
  say(end.str());
  return code;
}

}  // namespace fais::launch
