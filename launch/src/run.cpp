#include "fais/launch/run.hpp"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <csignal>
#include <iomanip>
#include <list>
#include <set>
#include <nlohmann/json.hpp>
#include <ostream>
#include <sstream>
#include <vector>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/launch/faults.hpp"
#include "fais/process/fork_server.hpp"
#include "fais/process/process.hpp"
#include "fais/launch/record_folder.hpp"
#include "fais/launch/roles.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"

namespace fais::launch {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// A UDP port on 127.0.0.1 that nothing listens on now (the kernel's pick of a free one).
int free_udp_port() {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw Error("cannot open a UDP socket to find a free port");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t length = sizeof address;
  const bool ok = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0 &&
                  ::getsockname(fd, reinterpret_cast<sockaddr*>(&address), &length) == 0;
  ::close(fd);
  if (!ok) throw Error("cannot find a free UDP port on 127.0.0.1");
  return ntohs(address.sin_port);
}

/// The run's start-up deadline (RunContext::start_by_ms) on the steady clock.
Clock::time_point start_deadline(const RunContext& run) { return transport::deadline_at_unix_ms(run.start_by_ms); }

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

/// A kill of --kill as it happens: pending, killed (waiting out the delay), restarted.
struct KillState {
  Kill kill;
  std::optional<Clock::time_point> restart_at;
  bool done = false;
};

/// run.json's account of the messages of run.sqlite: sent, delivered, dropped by fate.
json message_counts(const std::filesystem::path& record) {
  json out = {{"sent", 0}, {"delivered", 0}, {"receptions", 0}, {"dropped_output", 0}, {"fates", json::object()}};
  for (const auto& m : kernel::RunRecord::read_messages(record)) {
    out["sent"] = out["sent"].get<int>() + 1;
    if (m.row.fate.starts_with("delivered")) out["delivered"] = out["delivered"].get<int>() + 1;
    out["receptions"] = out["receptions"].get<int>() + m.row.delivered;
    out["dropped_output"] = out["dropped_output"].get<int>() + m.row.dropped_output;
    out["fates"][m.row.fate] = out["fates"].value(m.row.fate, 0) + 1;
  }
  return out;
}

}  // namespace

int run_system(const RunOptions& options, StopLatch& stop, std::ostream& out) {
  const auto t0 = Clock::now();
  auto say = [&](const std::string& line) { out << "[fais] " << line << std::endl; };
  if (options.mode != "lockstep" && options.mode != "realtime") {
    throw InputError("--mode: '" + options.mode + "' is neither lockstep nor realtime");
  }

  // Validate everything before starting anything: a bad map or option is one line and exit 2.
  say("loading map " + options.map_dir.string());
  World world = gis::load_map_folder(options.map_dir, map_load_options(options, say));
  const Config map_config = gis::load_map_config(options.map_dir, options.seed);
  RunContext run = make_run_context(world, options);
  const std::string noise_cfg = options.noise.empty() ? std::string() : noise_config(options.noise, map_config);
  std::list<KillState> kills;
  for (const std::string& spec : options.kills) kills.push_back({parse_kill(spec), {}, false});
  const std::vector<EntityId>& brigades = run.agents;
  std::set<std::string> remote;
  for (const std::string& group : options.remote) {
    if (group != "firesim" && group != "agents") throw InputError("--remote '" + group + "': only firesim and agents can run elsewhere");
    remote.insert(group);
  }
  for (const auto& k : kills) {
    if (remote.contains(group_of(k.kill.process))) throw InputError("--kill '" + k.kill.spec + "': that process runs elsewhere (--remote)");
    if (k.kill.after_update) run.firesim_crash_after_update = k.kill.cycle;
    if (k.kill.process.starts_with("agent_") &&
        std::find(brigades.begin(), brigades.end(), std::atoi(k.kill.process.c_str() + 6)) == brigades.end()) {
      throw InputError("--kill '" + k.kill.spec + "': no scripted agent " + k.kill.process + " in this run (--agents)");
    }
  }

  RecordFolder record(options.runs_dir, world.map.name, "run.json");
  run.dir = record.dir();
  json& r = record.data();
  r["map"] = {{"name", world.map.name},
              {"dir", run.map_dir.string()},
              {"buildings", world.map.buildings.size()},
              {"roads", world.map.roads.size()},
              {"agents", world.scenario.agents.size()}};
  r["options"] = {{"seed", run.seed}, {"mode", options.mode}, {"team", run.team},       {"domain", run.domain},
                  {"qos", run.qos.string()}, {"agents", brigades}, {"remote", options.remote}};
  if (!run.discovery_server.empty()) r["options"]["discovery_server"] = run.discovery_server;
  if (run.udp_only) r["options"]["udp_only"] = true;
  if (options.scenario) r["options"]["scenario"] = run.scenario->string();
  if (options.cycles) r["options"]["cycles"] = *options.cycles;
  if (!run.without.empty()) r["options"]["without"] = run.without;
  if (has_team_station(run)) r["options"]["station_config"] = run.station_config.string();
  if (!run.brigade_config.empty()) r["options"]["brigade_config"] = run.brigade_config.string();
  r["faults"] = {{"noise", options.noise}, {"drop", run.drop_data}, {"kill", options.kills}, {"events", json::array()}};
  r["started"] = local_time("%Y-%m-%dT%H:%M:%S%z");
  r["status"] = "running";
  r["processes"] = json::array();
  r["warnings"] = json::array();
  if (!noise_cfg.empty()) {
    std::ofstream(run.dir / "noise.cfg") << noise_cfg;
    run.kernel_configs.push_back(run.dir / "noise.cfg");
  }
  if (!run.drop_data.empty()) std::filesystem::create_directories(run.dir / "drops");
  record.save();
  say("run folder " + record.dir().string() + " (DDS domain " + std::to_string(run.domain) + ")");

  std::list<Process> processes;
  auto find = [&](const std::string& name) -> Process* {
    for (Process& p : processes) {
      if (p.name() == name) return &p;
    }
    return nullptr;
  };
  // One entry in run.json and one line for every process started, forked or not.
  auto started = [&](Process& p, const std::vector<std::string>& argv, const std::filesystem::path& log, const std::string& how,
                     json extra = json::object()) -> Process& {
    apply_niceness(p.name(), p.pid());
    json entry = {{"name", p.name()}, {"argv", argv}, {"log", log.filename().string()}, {"pid", p.pid()}, {"nice", niceness_of(p.name())}};
    entry.update(extra);
    r["processes"].push_back(std::move(entry));
    if (!extra.contains("forked_by")) record.save();  // a team's forks: saved once, after the last
    say(how + " " + p.name() + " (pid " + std::to_string(p.pid()) + ", " + (extra.empty() ? "" : "forked, ") + "log " +
        log.filename().string() + ")");
    return p;
  };
  auto start = [&](const std::string& name, bool restart = false) -> Process& {
    const auto log = record.dir() / (name + ".log");
    const auto argv = process_argv(run, name, restart);
    return started(processes.emplace_back(name, argv, log), argv, log, restart ? "restarted" : "started");
  };
  // The agents' fork server (fork_server.hpp), started with the gis so it loads the map while
  // the gis does; its children become this process's when it exits.
  std::unique_ptr<ForkClient> forks;
  auto start_forked = [&](const std::string& name) {
    const auto log = record.dir() / (name + ".log");
    const auto argv = process_argv(run, name);
    const pid_t pid = forks->fork(argv, log, start_deadline(run));
    started(processes.emplace_back(Process::adopt(name, pid)), argv, log, "started", {{"forked_by", forks->pid()}});
  };
  auto note_exit = [&](const Process& p, const ExitStatus& status) {
    for (auto& entry : r["processes"]) {
      if (entry["name"] == p.name() && entry["pid"] == p.pid() && !entry.contains("exit")) entry["exit"] = status.describe();
    }
  };
  auto stop_all = [&] {
    // Reverse start order: consumers before the producers they depend on; the agents, the last
    // consumers, all at once (one by one, 60 brigades took 22 s to stop, longer than `fais eval`
    // waits for a run it stops).
    std::vector<Process*> agents;
    for (Process& p : processes) {
      if (p.name().starts_with("agent_")) agents.push_back(&p);
    }
    const std::vector<ExitStatus> ended = Process::stop_all(agents);
    for (std::size_t i = 0; i < agents.size(); ++i) note_exit(*agents[i], ended[i]);
    for (auto it = processes.rbegin(); it != processes.rend(); ++it) {
      if (!it->name().starts_with("agent_")) note_exit(*it, it->stop());
    }
    processes.clear();
  };

  int code = kExitOk;
  std::string outcome;
  try {
    transport::ParticipantOptions participant_options;
    participant_options.qos_file = run.qos;
    participant_options.domain = run.domain;
    participant_options.name = "fais_run";
    participant_options.udp_only = run.udp_only;
    if (options.discovery == "hosted" && run.discovery_server.empty()) {
      // The run's own discovery server: every process a client of this participant.
      run.discovery_server = "127.0.0.1:" + std::to_string(free_udp_port());
      participant_options.serve_discovery = run.discovery_server;
      r["options"]["discovery_server"] = run.discovery_server;
      record.save();
      say("discovery server of the run on " + run.discovery_server + " (fais spy --discovery-server " + run.discovery_server + ")");
    } else {
      participant_options.discovery_server = run.discovery_server;
    }
    if (run.discovery_server.empty()) {
      // The hubs' seats among the ids free on this host now: another program on the domain (a
      // DDS tool, another vendor's participant) may hold the low ones (issue 24).
      const transport::HubSeats seats = transport::pick_seats(participant_options);
      run.seats = transport::seats_text(seats);
      participant_options.seats = seats;
      r["options"]["seats"] = run.seats;
      record.save();
      if (seats != transport::default_seats()) say("hub seats " + run.seats + " (the lower participant ids of domain " + std::to_string(run.domain) + " are taken here)");
    }
    transport::Participant participant(participant_options);
    start("gis");
    if (options.fork_agents && !brigades.empty() && !remote.contains("agents")) {
      become_subreaper();
      const auto argv = fork_server_argv(run);
      forks = std::make_unique<ForkClient>(argv, record.dir() / "fork_server.log");
      r["fork_server"] = {{"argv", argv}, {"pid", forks->pid()}, {"log", "fork_server.log"}};
      record.save();
    }

    gis::ReceiveHooks hooks;
    hooks.progress = [&](const std::string& line) { say("map over DDS: " + line); };
    hooks.keep_going = [&] {
      if (stop.stopped()) return false;
      for (Process& p : processes) {
        if (auto status = p.poll()) throw Error(record.child_failure(p.name(), "ended early", status->describe()));
      }
      return true;
    };
    const World served = gis::receive_world(participant, start_deadline(run), hooks);
    if (const std::string diff = first_difference(world, served); !diff.empty()) {
      throw Error("the map received over DDS differs from the files at " + diff);
    }
    r["map_served_s"] = seconds_since(t0);
    say("the gis served " + world.map.name + " whole: " + std::to_string(served.map.buildings.size()) + " buildings, " +
        std::to_string(served.map.roads.size()) + " roads, " + std::to_string(served.scenario.agents.size()) + " agents");

    transport::Reader<msg::Score> scores(participant);
    transport::Reader<msg::KernelCycle> cycles(participant);
    Process& kernel = start("kernel");
    if (!remote.contains("firesim")) start("firesim");
    if (brigades.empty()) {
      say("no agents (--agents 0, or a scenario without fire brigades): the fire spreads unopposed");
    } else if (!remote.contains("agents")) {
      if (forks) {
        try {
          for (EntityId id : brigades) {
            // The fork server runs one program; an agent of another (the station) is exec'd below.
            if (agent_executable(run, id) == brigade_executable(run)) start_forked("agent_" + std::to_string(id));
          }
          record.save();
          if (const ExitStatus ended = forks->finish(start_deadline(run)); !ended.ok()) {
            throw Error("the fork server ended with " + ended.describe());
          }
        } catch (const Error& e) {
          say(std::string("warning: ") + e.what() + " (see fork_server.log); starting the other agents one by one");
          forks.reset();
        }
      }
      for (EntityId id : brigades) {
        if (!find("agent_" + std::to_string(id))) start("agent_" + std::to_string(id));
      }
    }
    for (const std::string& group : remote) say("waiting for " + group + " from elsewhere (fais node)");

    int last_cycle = options.cycles.value_or(0);
    int begun = 0;  ///< the last cycle the kernel began
    auto next_progress = Clock::now();
    int printed_tenth = 0;
    bool shutdown_seen = false;
    std::set<std::string> after_shutdown;  ///< agents that ended badly after the kernel's shutdown
    std::optional<msg::Score> latest;
    std::optional<ExitStatus> kernel_exit;
    auto fault_event = [&](const std::string& what) {
      r["faults"]["events"].push_back({{"cycle", begun}, {"t_s", seconds_since(t0)}, {"event", what}});
      record.save();
      say(what);
    };
    while (!kernel_exit) {
      if (stop.stopped()) throw Error("interrupted");
      scores.wait(Clock::now() + std::chrono::milliseconds(50));
      for (auto& score : scores.take()) latest = score;
      for (auto& c : cycles.take()) {
        last_cycle = static_cast<int>(c.last_cycle());
        if (c.phase() == msg::CYCLE_PHASE_BEGIN) {
          // Launch to the first cycle: what a full team's start costs (fais bench scale).
          if (begun == 0) {
            r["first_cycle_s"] = seconds_since(t0);
            record.save();
          }
          begun = std::max(begun, static_cast<int>(c.header().cycle()));
        }
        if (c.phase() == msg::CYCLE_PHASE_SHUTDOWN) shutdown_seen = true;
      }
      for (KillState& k : kills) {
        if (k.done || shutdown_seen) continue;
        if (!k.restart_at && k.kill.after_update) {
          // The fire simulator crashes by itself at the point (--crash-after-update).
          Process* victim = find(k.kill.process);
          if (victim == nullptr) throw Error("--kill " + k.kill.spec + ": " + k.kill.process + " is not running");
          const auto status = victim->poll();
          if (!status) continue;
          note_exit(*victim, *status);
          processes.remove_if([&](const Process& p) { return &p == victim; });
          k.restart_at = Clock::now() + k.kill.delay;
          fault_event(k.kill.process + " crashed (" + status->describe() + ") after sending its update of cycle " +
                      std::to_string(k.kill.cycle) + ", before its checkpoint");
        } else if (!k.restart_at && begun >= k.kill.cycle) {
          Process* victim = find(k.kill.process);
          if (victim == nullptr) throw Error("--kill " + k.kill.spec + ": " + k.kill.process + " is not running");
          victim->signal(SIGKILL);
          const auto status = victim->wait_until(Clock::now() + std::chrono::seconds(5));
          note_exit(*victim, status.value_or(ExitStatus{}));
          processes.remove_if([&](const Process& p) { return &p == victim; });
          k.restart_at = Clock::now() + k.kill.delay;
          fault_event("killed " + k.kill.process + " (SIGKILL) as cycle " + std::to_string(begun) + " began");
        } else if (k.restart_at && Clock::now() >= *k.restart_at) {
          start(k.kill.process, true);
          k.done = true;
          fault_event("restarted " + k.kill.process + " after " + std::to_string(k.kill.delay.count()) + " ms");
        }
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
        if (shutdown_seen && p.name().starts_with("agent_")) {
          // After the kernel ended the run, an agent's end cannot spoil the record. Fast DDS 2.9
          // can abort an agent while it removes the departed kernel (PDP.cpp:1140, the lease check
          // of a proxy being released): 1 of ~12 runs of 48 brigades here. Said, not a failure.
          if (!after_shutdown.contains(p.name())) {
            after_shutdown.insert(p.name());
            r["warnings"].push_back(p.name() + " " + status->describe() + " after the kernel ended the run; see its log");
            say("warning: " + p.name() + " " + status->describe() + " after the kernel ended the run; see its log");
          }
          continue;
        }
        // A process ends cleanly when it sees the kernel's shutdown, which may reach it before
        // it reaches us: then the kernel ends within moments too. Any other end is a failure.
        if (status->ok()) kernel_exit = kernel.wait_until(Clock::now() + std::chrono::seconds(5));
        if (!kernel_exit) {
          throw Error(record.child_failure(p.name(), "ended early", status->describe()));
        }
      }
      if (!kernel_exit) kernel_exit = kernel.poll();
    }
    note_exit(kernel, *kernel_exit);
    if (!kernel_exit->ok()) throw Error(record.child_failure("kernel", "failed", kernel_exit->describe()));
    // Agents and simulators end on the kernel's shutdown; their reports (drop counts) follow.
    for (Process& p : processes) {
      if (p.name() == "gis") continue;  // serves until stopped
      if (auto status = p.wait_until(Clock::now() + std::chrono::seconds(10))) note_exit(p, *status);
    }
    const auto summary = json::parse(std::ifstream(record.dir() / "summary.json"));
    r["score"] = summary;
    r["messages"] = message_counts(record.dir() / "run.sqlite");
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
  say(record.finish("run", outcome, code, seconds_since(t0)));
  return code;
}

}  // namespace fais::launch
