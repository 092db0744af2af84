#include "fais/launch/node.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <iomanip>
#include <list>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/launch/faults.hpp"
#include "fais/process/process.hpp"
#include "fais/launch/record_folder.hpp"
#include "fais/launch/roles.hpp"
#include "fais/transport/participant.hpp"

namespace fais::launch {

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Where this node runs: a host name alone cannot tell network namespaces apart (the test's hosts
/// share one kernel), the namespace's inode can.
json host_of() {
  char name[256] = {};
  ::gethostname(name, sizeof name - 1);
  std::error_code ec;
  const auto ns = std::filesystem::read_symlink("/proc/self/ns/net", ec);
  return {{"hostname", name}, {"net_namespace", ec ? std::string() : ns.string()}};
}

/// The process names to start, in the order given, "agents" expanded. InputError on a name that
/// cannot run here or is not part of the run.
std::vector<std::string> expand_processes(const std::vector<std::string>& requested, const std::vector<EntityId>& brigades) {
  if (requested.empty()) throw InputError("name the processes to start here: firesim, agents or agent_<id>");
  std::vector<std::string> out;
  auto add = [&](const std::string& name) {
    if (std::find(out.begin(), out.end(), name) != out.end()) throw InputError(name + " is named twice");
    out.push_back(name);
  };
  for (const std::string& name : requested) {
    if (name == "firesim") {
      add(name);
    } else if (name == "agents") {
      if (brigades.empty()) throw InputError("agents: the run has no scripted brigades (give the run's --agents N)");
      for (EntityId id : brigades) add("agent_" + std::to_string(id));
    } else if (name.starts_with("agent_")) {
      const std::string id = name.substr(6);
      const bool digits = !id.empty() && id.size() < 10 && std::all_of(id.begin(), id.end(), [](char c) { return c >= '0' && c <= '9'; });
      if (!digits || std::find(brigades.begin(), brigades.end(), std::stoi(id)) == brigades.end()) {
        throw InputError(name + ": not one of the run's scripted brigades (--agents " + std::to_string(brigades.size()) + ")");
      }
      add(name);
    } else if (name == "gis" || name == "kernel") {
      throw InputError(name + " runs on the run's own host (fais run); a node starts firesim and agents");
    } else {
      throw InputError("no process called '" + name + "' (firesim, agents, agent_<id>)");
    }
  }
  return out;
}

}  // namespace

int run_node(const NodeOptions& options, StopLatch& stop, std::ostream& out) {
  const auto t0 = Clock::now();
  auto say = [&](const std::string& line) { out << "[fais node] " << line << std::endl; };
  // A node's own pid says nothing about the run's domain, unlike fais run's default.
  if (!options.domain && std::getenv("FAIS_DOMAIN") == nullptr) {
    throw InputError("--domain: give the run's DDS domain (fais run prints it: \"run folder ... (DDS domain N)\")");
  }

  // The run's context as fais run makes it (make_run_context), but `dir` is this host's
  // node folder, where its processes keep their logs, reports and checkpoints.
  say("loading map " + options.map_dir.string());
  const World world = gis::load_map_folder(options.map_dir, map_load_options(options, say));
  RunContext run = make_run_context(world, options);
  const std::vector<EntityId>& brigades = run.agents;
  const std::vector<std::string> names = expand_processes(options.processes, brigades);

  RecordFolder record(options.runs_dir, world.map.name + "-node", "node.json");
  run.dir = record.dir();
  json& r = record.data();
  r["map"] = {{"name", world.map.name}, {"dir", run.map_dir.string()}};
  r["options"] = {{"seed", run.seed}, {"mode", run.mode}, {"domain", run.domain}, {"qos", run.qos.string()},
                  {"agents", brigades}, {"drop", run.drop_data}, {"requested", options.processes}};
  if (!run.discovery_server.empty()) r["options"]["discovery_server"] = run.discovery_server;
  if (run.udp_only) r["options"]["udp_only"] = true;
  if (!run.seats.empty()) r["options"]["seats"] = run.seats;
  if (run.scenario) r["options"]["scenario"] = run.scenario->string();
  if (run.cycles) r["options"]["cycles"] = *run.cycles;
  r["host"] = host_of();
  r["started"] = local_time("%Y-%m-%dT%H:%M:%S%z");
  r["status"] = "running";
  r["processes"] = json::array();
  if (!run.drop_data.empty()) std::filesystem::create_directories(run.dir / "drops");
  record.save();
  say("node folder " + record.dir().string() + " (DDS domain " + std::to_string(run.domain) + ", seed " + std::to_string(run.seed) +
      (run.discovery_server.empty() ? "" : ", discovery server " + run.discovery_server) + ")");

  std::list<Process> processes;  // a list: Process neither moves into place nor copies
  std::set<pid_t> noted;
  auto note_exit = [&](const Process& p, const ExitStatus& status) {
    if (!noted.insert(p.pid()).second) return;
    for (auto& entry : r["processes"]) {
      if (entry["pid"] == p.pid()) entry["exit"] = status.describe();
    }
    record.save();
    say(p.name() + " ended (" + status.describe() + ")");
  };

  int code = kExitOk;
  std::string outcome = "complete";
  try {
    for (const std::string& name : names) {
      const auto log = record.dir() / (name + ".log");
      const auto argv = process_argv(run, name);
      Process& p = processes.emplace_back(name, argv, log);
      apply_niceness(name, p.pid());
      r["processes"].push_back({{"name", name}, {"argv", argv}, {"log", log.filename().string()}, {"pid", p.pid()}, {"nice", niceness_of(name)}});
      record.save();
      say("started " + name + " (pid " + std::to_string(p.pid()) + ", log " + log.filename().string() + ")");
    }
    say("waiting for the run's kernel to end the run");
    // Every process ends by itself when the kernel shuts the run down; one that fails makes this
    // host's share of the run something other than the run itself, so the rest are stopped.
    for (;;) {
      bool running = false;
      for (Process& p : processes) {
        const auto status = p.poll();
        if (!status) {
          running = true;
          continue;
        }
        note_exit(p, *status);
        if (!status->ok()) throw Error(record.child_failure(p.name(), "failed", status->describe()));
      }
      if (!running) break;
      if (stop.wait_until(Clock::now() + std::chrono::milliseconds(100))) throw Error("interrupted");
    }
  } catch (const std::exception& e) {
    code = stop.stopped() ? 130 : kExitRuntimeError;
    outcome = stop.stopped() ? "interrupted" : std::string("failed: ") + e.what();
  }
  // Reverse start order, as fais run stops its processes.
  for (auto it = processes.rbegin(); it != processes.rend(); ++it) note_exit(*it, it->stop());

  say(record.finish("node", outcome, code, seconds_since(t0)));
  return code;
}

}  // namespace fais::launch
