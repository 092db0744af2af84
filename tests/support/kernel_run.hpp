#pragma once
// A fixture for the kernel's multi-process tests: gis, kernel and scripted_agent processes on
// sakae over real DDS, on the test's private domain, in a scratch folder.
//
// The scenario is sakae's own with its fire brigades replaced by exactly the brigades a test
// controls (plus the fire station FAIS adds, run as a silent station process), so every agent
// of the run is controlled: the kernel starts as soon as all have joined (not at its start
// deadline), and no uncontrolled brigade stands on a road taking room or hears a message. The
// first n brigades of sakae's scenario keep their ids and places (brigades get ids after the
// map's largest id, in file order).

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <regex>
#include <stdexcept>
#include <string>
#include <vector>

#include "e2e.hpp"
#include "fais/core/world.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/run_record.hpp"

namespace fais_test {

using Clock = std::chrono::steady_clock;

inline std::filesystem::path sakae() { return bundled_map("sakae"); }

/// The locations of the first `n` fire brigades of sakae's scenario, in file order.
inline std::vector<fais::EntityId> sakae_brigade_locations(std::size_t n) {
  const std::string text = read_file(sakae() / "map" / "scenario.xml");
  const std::regex element(R"re(<scenario:firebrigade scenario:location="(\d+)")re");
  std::vector<fais::EntityId> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), element); it != std::sregex_iterator() && out.size() < n; ++it) {
    out.push_back(std::stoi((*it)[1]));
  }
  if (out.size() != n) throw std::runtime_error("sakae has fewer than " + std::to_string(n) + " fire brigades");
  return out;
}

/// Writes `file`: sakae's scenario with its fire brigades replaced by one at each of `locations`.
inline void write_scenario(const std::filesystem::path& file, const std::vector<fais::EntityId>& locations) {
  std::string text = std::regex_replace(read_file(sakae() / "map" / "scenario.xml"),
                                        std::regex(R"([ \t]*<scenario:firebrigade [^>]*/>\r?\n?)"), "");
  std::string added;
  for (fais::EntityId at : locations) added += "  <scenario:firebrigade scenario:location=\"" + std::to_string(at) + "\"/>\n";
  const auto end = text.rfind("</scenario:scenario>");
  if (end == std::string::npos) throw std::runtime_error("sakae's scenario.xml has no </scenario:scenario>");
  text.insert(end, added);
  std::ofstream(file) << text;
}

/// Writes `file`: sakae's scenario with `n` brigades, one at an entrance of each of its first n
/// fires, so they see fires and spray from the first cycles (the fault and multi-host tests, whose
/// scores must then depend on every extinguish command). Returns the brigades' ids, ascending.
inline std::vector<fais::EntityId> write_brigades_at_fires(const std::filesystem::path& file, std::size_t n) {
  const fais::World world = fais::gis::load_map_folder(sakae());
  std::vector<fais::EntityId> at;
  for (fais::EntityId fire : world.scenario.fires) {
    const fais::Building* b = world.map.building(fire);
    if (b != nullptr && !b->entrances().empty() && at.size() < n) at.push_back(b->entrances().front());
  }
  if (at.size() != n) throw std::runtime_error("sakae has fewer than " + std::to_string(n) + " fires with an entrance");
  write_scenario(file, at);
  std::vector<fais::EntityId> ids;
  for (const auto& a : fais::gis::load_map_folder(sakae(), {}, file).scenario.agents) {
    if (a.kind == fais::AgentKind::kFireBrigade) ids.push_back(a.id);
  }
  return ids;
}

/// Writes `file`: the default loopback profile (launch/qos/localhost.xml) without the shared
/// memory transport, so a process using it talks UDP on 127.0.0.1 only. Returns `file`.
inline std::filesystem::path udp_only_profile(const std::filesystem::path& file) {
  const std::string text = read_file(std::filesystem::path(FAIS_SOURCE_DIR) / "launch" / "qos" / "localhost.xml");
  const std::regex shm_in_use(R"((<userTransports>[^<]*(?:<transport_id>fais_loopback_udp</transport_id>[^<]*)?)<transport_id>fais_shm</transport_id>\s*)");
  const std::string udp = std::regex_replace(text, shm_in_use, "$1");
  if (udp == text) throw std::runtime_error("launch/qos/localhost.xml: no fais_shm in <userTransports> to leave out");
  std::ofstream(file) << udp;
  return file;
}

/// One scripted_agent process.
struct AgentSpec {
  std::string name;                          ///< names its log (<name>.log) and report (<name>.json)
  fais::EntityId want = fais::kNoEntity;     ///< --want
  bool station = false;                      ///< --kind station
  std::uint64_t seed = 1;                    ///< --seed
  bool talk = true;                          ///< --talk
  bool forge = false;                        ///< --forge
  fais::EntityId goal = fais::kNoEntity;     ///< --goal
  std::filesystem::path qos;                 ///< --qos, when not the default profile
};

struct KernelFlags {
  int cycles = 50;
  int think_time_ms = 5000;
  std::string mode = "lockstep";
  int start_timeout_ms = 60000;
};

/// The last `lines` lines of a file.
inline std::string tail_of(const std::filesystem::path& file, std::size_t lines) {
  const auto all = lines_of(read_file(file));
  std::string out;
  for (std::size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += "  | " + all[i] + "\n";
  return out;
}

/// A run record read back whole, with lookups by cycle.
struct Record {
  std::map<std::string, std::string> run;
  std::vector<fais::kernel::CycleRow> cycles;
  std::vector<fais::kernel::Recorded<fais::kernel::AgentStateRow>> states;
  std::vector<fais::kernel::Recorded<fais::kernel::CommandRow>> commands;
  std::vector<fais::kernel::Recorded<fais::kernel::MessageRow>> messages;
  std::vector<fais::kernel::Recorded<fais::kernel::EventRow>> events;

  static Record read(const std::filesystem::path& file) {
    using fais::kernel::RunRecord;
    return {RunRecord::read_run(file),        RunRecord::read_cycles(file),   RunRecord::read_agent_states(file),
            RunRecord::read_commands(file),   RunRecord::read_messages(file), RunRecord::read_events(file)};
  }
  /// Where `agent` was after `cycle`, or nullptr.
  const fais::kernel::AgentStateRow* state(int cycle, fais::EntityId agent) const {
    for (const auto& s : states) {
      if (s.cycle == cycle && s.row.agent == agent) return &s.row;
    }
    return nullptr;
  }
};

/// The command table without the sender (a DDS identity, different in every run), sorted: within
/// a cycle commands are recorded in arrival order. Two runs that saw the same commands compare equal.
inline std::vector<std::string> commands_of(const Record& r) {
  std::vector<std::string> out;
  for (const auto& c : r.commands) {
    out.push_back(std::to_string(c.cycle) + " " + std::to_string(c.row.agent) + " " + c.row.kind + " " + c.row.detail + " " +
                  (c.row.accepted ? "ok" : "rejected " + c.row.reason));
  }
  std::sort(out.begin(), out.end());
  return out;
}

/// Buildings sprayed by the scripted agents of a run folder (their agent_<id>.json reports).
inline int sprays_in(const std::filesystem::path& folder) {
  int n = 0;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    const auto name = e.path().filename().string();
    if (name.starts_with("agent_") && e.path().extension() == ".json") {
      n += static_cast<int>(nlohmann::json::parse(read_file(e.path()))["sprayed"].size());
    }
  }
  return n;
}

/// Rows grouped by their cycle, in record order.
template <class Row>
std::map<int, std::vector<const Row*>> by_cycle(const std::vector<fais::kernel::Recorded<Row>>& rows) {
  std::map<int, std::vector<const Row*>> out;
  for (const auto& r : rows) out[r.cycle].push_back(&r.row);
  return out;
}

/// "a; b; c" of the first `n` faults, and how many there were.
inline std::string describe_faults(const std::vector<std::string>& faults, std::size_t n = 12) {
  std::string out = std::to_string(faults.size()) + " fault(s):";
  for (std::size_t i = 0; i < faults.size() && i < n; ++i) out += "\n  " + faults[i];
  return out;
}

/// One run: its folder, its world (as the gis serves it) and its processes. The destructor stops
/// what is still running, agents first, then the kernel, then the gis.
class KernelRun {
public:
  KernelRun(const std::string& tag, const std::vector<fais::EntityId>& brigade_locations)
      : dir_(tag), domain_(lease_.domain()) {
    write_scenario(dir_ / "scenario.xml", brigade_locations);
    world_ = fais::gis::load_map_folder(sakae(), {}, dir_ / "scenario.xml");
  }
  ~KernelRun() {
    for (auto& a : agents_) a.stop(std::chrono::milliseconds(1000));
    if (kernel_) kernel_->stop(std::chrono::milliseconds(2000));
    if (gis_) gis_->stop(std::chrono::milliseconds(1000));
  }
  KernelRun(const KernelRun&) = delete;
  KernelRun& operator=(const KernelRun&) = delete;

  const fais::World& world() const { return world_; }
  const ScratchDir& dir() const { return dir_; }
  /// Brigade ids, ascending (scenario order).
  std::vector<fais::EntityId> brigades() const {
    std::vector<fais::EntityId> out;
    for (const auto& a : world_.scenario.agents) {
      if (a.kind == fais::AgentKind::kFireBrigade) out.push_back(a.id);
    }
    return out;
  }
  fais::EntityId station() const {
    for (const auto& a : world_.scenario.agents) {
      if (a.kind == fais::AgentKind::kFireStation) return a.id;
    }
    throw std::runtime_error("no fire station in the scenario");
  }
  /// A scripted_agent for each brigade (seeds 1, 2, ...) and a silent one for the station.
  std::vector<AgentSpec> one_agent_each() const {
    std::vector<AgentSpec> out;
    std::uint64_t seed = 1;
    for (fais::EntityId id : brigades()) {
      AgentSpec a;
      a.name = "agent_" + std::to_string(id);
      a.want = id;
      a.seed = seed++;
      out.push_back(a);
    }
    AgentSpec s;
    s.name = "station";
    s.want = station();
    s.station = true;
    s.talk = false;
    out.push_back(s);
    return out;
  }

  /// The gis, the kernel and one scripted_agent per spec, all at once.
  void start(const KernelFlags& flags, const std::vector<AgentSpec>& agents) {
    const std::string d = std::to_string(domain_);
    gis_.emplace("gis", std::vector<std::string>{FAIS_GIS_EXE, "--map", sakae().string(), "--scenario",
                                                 (dir_ / "scenario.xml").string(), "--domain", d},
                 dir_ / "gis.log");
    kernel_.emplace("kernel",
                    std::vector<std::string>{FAIS_KERNEL_EXE, "--map", sakae().string(), "--cycles", std::to_string(flags.cycles),
                                             "--mode", flags.mode, "--think-time", std::to_string(flags.think_time_ms),
                                             "--start-timeout", std::to_string(flags.start_timeout_ms), "--record",
                                             record().string(), "--summary", (dir_ / "summary.json").string(), "--domain", d},
                    dir_ / "kernel.log");
    for (const AgentSpec& a : agents) start_agent(a);
  }

  /// One more scripted_agent (a restarted one, say).
  fais::launch::Process& start_agent(const AgentSpec& a) {
    std::vector<std::string> argv = {FAIS_SCRIPTED_AGENT_EXE, "--domain", std::to_string(domain_), "--seed", std::to_string(a.seed),
                                     "--report", (dir_ / (a.name + ".json")).string(), "--talk", a.talk ? "true" : "false",
                                     "--timeout", "90"};
    if (a.want != fais::kNoEntity) argv.insert(argv.end(), {"--want", std::to_string(a.want)});
    if (a.station) argv.insert(argv.end(), {"--kind", "station"});
    if (a.forge) argv.emplace_back("--forge");
    if (a.goal != fais::kNoEntity) argv.insert(argv.end(), {"--goal", std::to_string(a.goal)});
    if (!a.qos.empty()) argv.insert(argv.end(), {"--qos", a.qos.string()});
    names_.push_back(a.name);
    return agents_.emplace_back(a.name, argv, dir_ / (a.name + ".log"));
  }

  fais::launch::Process& kernel() { return *kernel_; }
  fais::launch::Process& agent(const std::string& name) {
    for (std::size_t i = 0; i < names_.size(); ++i) {
      if (names_[i] == name) return agents_[i];
    }
    throw std::runtime_error("no agent process " + name);
  }

  /// Waits for the kernel to end; then for every agent, which ends on the kernel's shutdown.
  /// Returns the kernel's exit, or nullopt at the deadline. Agents still running are stopped.
  std::optional<fais::launch::ExitStatus> finish(Clock::time_point deadline) {
    auto exit = kernel_->wait_until(deadline);
    if (!exit) return exit;
    const auto agents_deadline = Clock::now() + std::chrono::seconds(15);
    for (auto& a : agents_) {
      if (!a.wait_until(agents_deadline)) a.stop(std::chrono::milliseconds(1000));
    }
    return exit;
  }
  /// How an agent process ended (after finish()).
  std::optional<fais::launch::ExitStatus> agent_exit(const std::string& name) { return agent(name).poll(); }

  std::filesystem::path record() const { return dir_ / "run.sqlite"; }
  nlohmann::json summary() const { return nlohmann::json::parse(read_file(dir_ / "summary.json")); }
  nlohmann::json report(const std::string& name) const { return nlohmann::json::parse(read_file(dir_ / (name + ".json"))); }

  /// The tails of every log, for INFO.
  std::string logs() const {
    std::string out = "domain " + std::to_string(domain_) + ", folder " + dir_.path().string() + "\n";
    for (const std::string& name : std::vector<std::string>{"gis", "kernel"}) out += name + ".log:\n" + tail_of(dir_ / (name + ".log"), 12);
    for (const std::string& name : names_) out += name + ".log:\n" + tail_of(dir_ / (name + ".log"), 6);
    return out;
  }

private:
  DomainLease lease_;  ///< first: released after every process has been stopped
  ScratchDir dir_;
  int domain_;
  fais::World world_;
  std::optional<fais::launch::Process> gis_;
  std::optional<fais::launch::Process> kernel_;
  std::deque<fais::launch::Process> agents_;  ///< a deque: references stay valid as agents are added
  std::vector<std::string> names_;
};

}  // namespace fais_test
