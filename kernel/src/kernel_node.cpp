#include "fais/kernel/kernel_node.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <fstream>
#include <mutex>
#include <optional>
#include <nlohmann/json.hpp>
#include <set>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/world_subscriber.hpp"
#include "fais/kernel/kernel.hpp"
#include "fais/kernel/run_record.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/world_codec.hpp"
#include "wire.hpp"

namespace fais::kernel {

namespace {
using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;
const std::string kSender = "kernel";
/// How long the readers of a process that joined (an agent, a simulator, also one restarted
/// during the run) may take to match the kernel's writers: discovery of one participant on
/// loopback takes milliseconds; this bounds a lost one.
constexpr std::chrono::milliseconds kJoinMatchWait = 5s;

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }
}  // namespace

struct KernelNode::Impl {
  Impl(transport::Participant& p, KernelNodeOptions o, StopLatch& s, std::shared_ptr<spdlog::logger> l)
      : participant(p), options(std::move(o)), stop(s), log(std::move(l)),
        connects(p, [this] { wake(); }), commands(p, [this] { wake(); }), sim_connects(p, [this] { wake(); }),
        sim_updates(p, [this] { wake(); }), replies(p), sim_replies(p), cycles(p), sim_commands(p), deltas(p),
        scores(p) {
    participant.on_participant_lost([this](const std::string& who) {
      {
        std::lock_guard lock(mutex);
        lost.push_back(who);
      }
      wakeup.notify();
    });
  }
  ~Impl() { participant.on_participant_lost({}); }

  void wake() { wakeup.notify(); }
  /// Waits for a sample, a lost participant or the deadline, at most 50 ms so stop() is seen.
  void wait_until(Clock::time_point deadline) { wakeup.wait_until(std::min(deadline, Clock::now() + 50ms)); }

  void handle_connections(Kernel& kernel);
  /// Waits until `agent`'s sense writer has matched a reader of `controller`, the process that
  /// controls it: kernel/sense is VOLATILE, so a sense written before that never reaches it (a
  /// tool reading every partition is matched too, so a count would not do). Warns if not by `by`.
  void wait_for_sense_reader(EntityId agent, const std::string& controller, Clock::time_point by);
  /// Simulators that asked to join; returns how many did.
  int handle_sim_connects(Kernel& kernel);
  void handle_lost(Kernel& kernel);
  void take_commands(Kernel& kernel);
  bool wait_for_start(Kernel& kernel);
  SimulatorUpdates run_simulators(Kernel& kernel);
  void write_summary(const Kernel& kernel, const CycleReport* last, const std::string& status);

  transport::Participant& participant;
  KernelNodeOptions options;
  StopLatch& stop;
  std::shared_ptr<spdlog::logger> log;
  transport::Wakeup wakeup;  ///< before the readers, whose DDS threads notify it

  std::mutex mutex;  ///< guards `lost`
  std::vector<std::string> lost;

  transport::Reader<msg::AgentConnect> connects;
  transport::Reader<msg::AgentCommand> commands;
  transport::Reader<msg::SimConnect> sim_connects;
  transport::Reader<msg::SimUpdate> sim_updates;
  transport::Writer<msg::AgentConnectReply> replies;
  transport::Writer<msg::SimConnectReply> sim_replies;
  transport::Writer<msg::KernelCycle> cycles;
  /// One writer per agent, each in the agent's partition (TopicTraits<msg::AgentSense>): an
  /// agent process receives its own sense only. Made for every scenario agent as soon as the
  /// map is known, before the agents join: a writer made while 60 agents discover took seconds
  /// to match, made first 0.08 s (toolchain.md 15a).
  std::map<EntityId, std::unique_ptr<transport::Writer<msg::AgentSense>>> senses;
  transport::Writer<msg::SimCommands> sim_commands;
  transport::Writer<msg::WorldDelta> deltas;
  transport::Writer<msg::Score> scores;

  KernelConfig config;
  std::map<std::string, std::string> simulators;  ///< participant -> name, of those present
  std::set<std::string> simulator_names;          ///< every simulator that ever joined
  std::optional<msg::SimCommands> previous_sim_commands;  ///< the last cycle's, for a rejoining simulator
  bool simulator_rejoined = false;                ///< one joined again since the last run_simulators
  std::vector<msg::SimUpdate> early_updates;      ///< updates for a cycle not yet waited for
  int invalid_samples = 0;
  std::uint64_t world_digest = 0;  ///< of the world received from the gis, said in every connect reply
};

void KernelNode::Impl::handle_connections(Kernel& kernel) {
  for (auto& [request, origin] : connects.take_with_origin()) {
    const auto kind = request.kind() == msg::AGENT_KIND_FIRE_STATION ? AgentKind::kFireStation : AgentKind::kFireBrigade;
    const auto result = kernel.connect(kind, request.wanted(), origin.participant);
    msg::AgentConnectReply reply;
    reply.header(wire::header(kernel.cycle(), kSender));
    reply.request_id(request.request_id());
    reply.world_digest(world_digest);
    reply.accepted(result.accepted);
    reply.reason(result.reason);
    if (result.accepted) {
      const AgentBody* body = kernel.agent(result.agent);
      msg::AgentStart start;
      start.id(result.agent);
      start.kind(request.kind());
      start.location(body->area);
      reply.agent(start);
      log->info("{} {} controls agent {} ({})", request.header().sender(), origin.participant, result.agent,
                kind == AgentKind::kFireStation ? "fire station" : "fire brigade");
      // A process that takes its agent during the run must hear the next sense; at the start
      // the kernel waits for every agent's sense reader at once (run()).
      if (kernel.cycle() >= 1) wait_for_sense_reader(result.agent, origin.participant, Clock::now() + kJoinMatchWait);
    } else {
      log->warn("refused {}: {}", request.header().sender(), result.reason);
    }
    replies.write(reply);
  }
  handle_sim_connects(kernel);
}

void KernelNode::Impl::wait_for_sense_reader(EntityId agent, const std::string& controller, Clock::time_point by) {
  auto sense = senses.find(agent);
  if (sense != senses.end() && !sense->second->wait_for_reader_of(controller, by)) {
    log->warn("agent {}: the sense reader of {} did not match in time", agent, controller);
  }
}

int KernelNode::Impl::handle_sim_connects(Kernel& kernel) {
  int joined = 0;
  for (auto& [request, origin] : sim_connects.take_with_origin()) {
    const bool back = simulator_names.contains(request.name());
    simulator_rejoined = simulator_rejoined || back;
    simulators[origin.participant] = request.name();
    simulator_names.insert(request.name());
    // kernel/sim_commands is VOLATILE: commands written before this writer matched the newcomer's
    // reader never reach it. A restarted simulator that got this cycle's commands but not the
    // replay of the previous one would step that cycle without its actions: another fire (CI saw
    // it once). Its SimConnect only says that it hears the kernel, not that the kernel hears it.
    if (!sim_commands.wait_for_reader_of(origin.participant, Clock::now() + kJoinMatchWait)) {
      log->warn("simulator {}: its kernel/sim_commands reader did not match within {} ms; it may miss commands",
                request.name(), kJoinMatchWait.count());
    }
    // No DDS identity in the detail: runs compare.
    kernel.record_event(back ? "simulator_rejoin" : "simulator_join", kNoEntity, request.name());
    msg::SimConnectReply reply;
    reply.header(wire::header(kernel.cycle(), kSender));
    reply.request_id(request.request_id());
    reply.accepted(true);
    sim_replies.write(reply);
    log->info("simulator {} {} ({})", request.name(), back ? "joined again" : "joined", origin.participant);
    ++joined;
  }
  return joined;
}

void KernelNode::Impl::handle_lost(Kernel& kernel) {
  std::vector<std::string> gone;
  {
    std::lock_guard lock(mutex);
    gone.swap(lost);
  }
  for (const std::string& who : gone) {
    if (auto it = simulators.find(who); it != simulators.end()) {
      log->warn("simulator {} is gone", it->second);
      kernel.record_event("simulator_leave", kNoEntity, it->second);
      simulators.erase(it);
    }
    kernel.controller_lost(who);
  }
}

void KernelNode::Impl::take_commands(Kernel& kernel) {
  for (auto& [sample, origin] : commands.take_with_origin()) {
    const Command command = wire::from_wire(sample);
    // A command stamped for an earlier cycle arrived after that cycle's deadline.
    const bool late = command.cycle < kernel.cycle() && command.cycle >= 1;
    kernel.submit(command, origin.participant, late);
  }
}

bool KernelNode::Impl::wait_for_start(Kernel& kernel) {
  const auto deadline = options.start_by.value_or(Clock::now() + std::chrono::milliseconds(config.start_deadline_ms));
  auto next_note = Clock::now();
  for (;;) {
    handle_connections(kernel);
    handle_lost(kernel);
    const auto missing = kernel.uncontrolled();
    const int controlled = static_cast<int>(kernel.agents().size() - missing.size());
    const bool agents_ready = options.expected_agents ? controlled >= *options.expected_agents : missing.empty();
    const bool sims_ready = static_cast<int>(simulators.size()) >= options.simulators;
    if (agents_ready && sims_ready) return true;
    if (stop.stopped()) return false;
    if (Clock::now() >= deadline) {
      std::string names;
      for (EntityId id : missing) names += (names.empty() ? "" : " ") + std::to_string(id);
      if (!sims_ready) names += (names.empty() ? "" : "; ") + std::to_string(options.simulators - static_cast<int>(simulators.size())) + " simulator(s)";
      log->warn("start deadline ({}) passed; starting without: {}",
                options.start_by ? std::string("--start-by") : std::to_string(config.start_deadline_ms) + " ms", names.empty() ? "-" : names);
      kernel.record_event("start_missing", kNoEntity, names);
      return true;
    }
    if (Clock::now() >= next_note) {
      log->info("waiting for {} agent(s) and {} simulator(s) to join", missing.size(),
                std::max(0, options.simulators - static_cast<int>(simulators.size())));
      next_note = Clock::now() + 5s;
    }
    wait_until(deadline);
  }
}

SimulatorUpdates KernelNode::Impl::run_simulators(Kernel& kernel) {
  SimulatorUpdates merged;
  if (simulator_names.empty()) return merged;
  const msg::SimCommands commands_of_cycle = wire::to_wire(kernel.simulator_commands(), kernel.cycle(), kSender);
  // A simulator restarted from its checkpoint may be a cycle behind: it sends its update before
  // it writes its checkpoint. The previous cycle's commands let it redo that cycle exactly (it
  // ignores commands of cycles it has already simulated).
  auto send_commands = [&] {
    if (simulator_rejoined && previous_sim_commands) sim_commands.write(*previous_sim_commands);
    simulator_rejoined = false;
    sim_commands.write(commands_of_cycle);
  };
  send_commands();
  // Waited for by name: a simulator restarted from its checkpoint is a new participant that must
  // answer for the one that was killed (issue 5).
  std::set<std::string> waiting = simulator_names;
  const auto deadline = Clock::now() + std::chrono::milliseconds(config.simulator_deadline_ms);
  bool gone = false;  // a waited-for simulator is not present
  Clock::time_point gone_since{};
  auto present = [&](const std::string& name) {
    return std::any_of(simulators.begin(), simulators.end(), [&](const auto& s) { return s.second == name; });
  };
  while (!waiting.empty() && !stop.stopped()) {
    for (auto& [update, origin] : sim_updates.take_with_origin()) {
      auto who = simulators.find(origin.participant);
      if (static_cast<int>(update.header().cycle()) != kernel.cycle() || who == simulators.end() || !waiting.contains(who->second)) continue;
      wire::merge(update, merged);
      waiting.erase(who->second);
    }
    if (waiting.empty()) break;
    // A (re)joined simulator's reader missed this cycle's commands: VOLATILE topic.
    if (handle_sim_connects(kernel) > 0) send_commands();
    handle_lost(kernel);
    const bool all_present = std::all_of(waiting.begin(), waiting.end(), present);
    const auto now = Clock::now();
    if (all_present) {
      gone = false;
      if (now >= deadline) break;
    } else {
      if (!gone) {
        gone = true;
        gone_since = now;
        if (config.mode == TimingMode::kLockstep) {
          log->warn("cycle {}: a simulator is gone; waiting up to {} ms for it to join again", kernel.cycle(), options.simulator_rejoin_ms);
        }
      }
      // Realtime goes on without it; lockstep keeps the cycle for a restart from its checkpoint.
      if (config.mode != TimingMode::kLockstep || now >= gone_since + std::chrono::milliseconds(options.simulator_rejoin_ms)) break;
    }
    wait_until(all_present ? deadline : now + 200ms);
  }
  for (const std::string& name : waiting) {
    log->warn("cycle {}: no update from simulator {}", kernel.cycle(), name);
    kernel.record_event("simulator_timeout", kNoEntity, name);
  }
  previous_sim_commands = commands_of_cycle;
  return merged;
}

void KernelNode::Impl::write_summary(const Kernel& kernel, const CycleReport* last, const std::string& status) {
  if (options.summary_file.empty()) return;
  nlohmann::json s;
  s["status"] = status;
  s["map"] = kernel.world().map.name;
  s["cycles"] = kernel.cycle();
  s["mode"] = to_string(config.mode);
  if (last != nullptr) {
    s["building_damage_score"] = last->score.building_damage_score;
    s["burnt_ratio"] = last->score.burnt_ratio;
    s["buildings_on_fire"] = last->score.buildings_on_fire;
    s["buildings_burnt_out"] = last->score.buildings_burnt_out;
  }
  s["rejected_commands"] = kernel.rejections();
  s["uncontrolled_agents"] = kernel.uncontrolled();
  s["invalid_samples"] = invalid_samples;
  const auto tmp = options.summary_file.string() + ".tmp";
  std::ofstream(tmp) << s.dump(2) << "\n";
  std::filesystem::rename(tmp, options.summary_file);
}

KernelNode::KernelNode(transport::Participant& participant, KernelNodeOptions options, StopLatch& stop,
                       std::shared_ptr<spdlog::logger> log)
    : impl_(std::make_unique<Impl>(participant, std::move(options), stop, std::move(log))) {}
KernelNode::~KernelNode() = default;

int KernelNode::run() {
  Impl& n = *impl_;
  Config config = gis::load_map_config(n.options.map_dir, n.options.seed);
  if (!n.options.closures_file.empty()) config.merge_file(n.options.closures_file);
  for (const auto& file : n.options.config_files) config.merge_file(file);
  n.config = KernelConfig::from(config);
  n.config.mode = n.options.mode;
  if (n.options.cycles) n.config.timesteps = *n.options.cycles;
  if (n.options.think_time_ms) n.config.think_time_ms = *n.options.think_time_ms;
  if (n.options.start_timeout_ms) n.config.start_deadline_ms = *n.options.start_timeout_ms;
  const auto closures = parse_closures(config);

  n.log->info("waiting for the map from the gis");
  gis::ReceiveHooks hooks;
  hooks.keep_going = [&] { return !n.stop.stopped(); };
  World world = gis::receive_world(n.participant, n.options.start_by.value_or(Clock::now() + 120s), hooks);
  n.world_digest = transport::world_digest(world);
  const std::uint64_t seed = n.options.seed.value_or(world.seed);

  std::optional<RunRecord> record;
  if (!n.options.record_file.empty()) {
    record.emplace(RunRecord::create(n.options.record_file));
    record->set_run("map", world.map.name);
    record->set_run("seed", std::to_string(seed));
    record->set_run("cycles", std::to_string(n.config.timesteps));
    record->set_run("mode", to_string(n.config.mode));
    record->set_run("think_time_ms", std::to_string(n.config.think_time_ms));
    record->set_run("status", "starting");
  }
  Kernel kernel(world, config, n.config, seed, closures, record ? &*record : nullptr);
  for (const AgentBody& agent : kernel.agents()) {
    n.senses.emplace(agent.id, std::make_unique<transport::Writer<msg::AgentSense>>(
                                   n.participant, transport::Partition{transport::agent_partition(agent.id)}));
  }
  n.log->info("map {}: {} agents to control, {} cycles, {} mode, seed {}", world.map.name, kernel.uncontrolled().size(),
              n.config.timesteps, to_string(n.config.mode), seed);
  if (!n.wait_for_start(kernel)) {
    if (record) record->set_run("status", "interrupted before start");
    n.write_summary(kernel, nullptr, "interrupted");
    return kExitOk;
  }
  // kernel/sense and kernel/cycle are VOLATILE: give the agents' readers a bounded moment to
  // match, or the first senses would be lost. (Agents create their readers before connecting.)
  if (kernel.uncontrolled().size() < kernel.agents().size()) {
    const auto matched_by = Clock::now() + kJoinMatchWait;
    for (const AgentBody& agent : kernel.agents()) {
      if (const std::string* controller = kernel.controller_of(agent.id)) n.wait_for_sense_reader(agent.id, *controller, matched_by);
    }
    n.cycles.wait_for_readers(1, matched_by);
  } else if (n.cycles.matched_readers() == 0) {
    // No agent, but a launcher may follow the run (fais run's progress lines and --kill read
    // kernel/cycle and kernel/score): a short bounded wait, as a lone kernel has no reader.
    n.cycles.wait_for_readers(1, Clock::now() + 2s);
  }

  std::optional<CycleReport> last;
  std::string status = "complete";
  while (!kernel.finished()) {
    if (n.stop.stopped()) {
      status = "interrupted";
      break;
    }
    const auto t0 = Clock::now();
    PhaseTimes times;
    const auto cycle_senses = kernel.begin_cycle();
    const double perceive_ms = ms_since(t0);
    n.cycles.write(wire::cycle_message(kernel.cycle(), msg::CYCLE_PHASE_BEGIN, n.config, kSender));
    for (const Sense& sense : cycle_senses) n.senses.at(sense.self.id)->write(wire::to_wire(sense, kernel.world(), kSender));
    times.sense_ms = ms_since(t0);
    n.log->debug("cycle {}: perceive {:.1f} ms, send {:.1f} ms", kernel.cycle(), perceive_ms, times.sense_ms - perceive_ms);

    const auto t1 = Clock::now();
    const auto deadline = t1 + std::chrono::milliseconds(n.config.think_time_ms);
    // When each answer arrived, from the cycle's start (before perception): how long lockstep
    // waits for whom. An answer that came while senses were still being written counts when
    // the kernel first looks.
    std::vector<double> answer_ms;
    for (;;) {
      n.handle_connections(kernel);
      n.handle_lost(kernel);
      const std::size_t before = kernel.answers();
      n.take_commands(kernel);
      answer_ms.insert(answer_ms.end(), kernel.answers() - before, ms_since(t0));
      if (n.config.mode == TimingMode::kLockstep && kernel.all_answered()) break;
      if (Clock::now() >= deadline || n.stop.stopped()) break;
      n.wait_until(deadline);
    }
    times.commands_ms = ms_since(t1);

    const auto t2 = Clock::now();
    const SimulatorUpdates updates = n.run_simulators(kernel);
    times.simulators_ms = ms_since(t2);

    const auto t3 = Clock::now();
    times.total_ms = ms_since(t0);
    CycleReport report = kernel.end_cycle(updates, times);
    n.deltas.write(wire::delta(report, kSender));
    n.scores.write(wire::score(report, kSender));
    n.cycles.write(wire::cycle_message(kernel.cycle(), msg::CYCLE_PHASE_END, n.config, kSender));
    times.merge_ms = ms_since(t3);
    n.log->info("cycle {}/{}: score {:.4f}, burnt {:.1f}%, {} on fire, answered {}/{}, {:.1f} ms; answers after {:.1f}/{:.1f}/{:.1f} ms "
                "(first/median/last)",
                report.cycle, n.config.timesteps, report.score.building_damage_score, 100 * report.score.burnt_ratio,
                report.score.buildings_on_fire, report.answered, report.answered + report.idle, ms_since(t0),
                answer_ms.empty() ? 0.0 : answer_ms.front(), answer_ms.empty() ? 0.0 : answer_ms[answer_ms.size() / 2],
                answer_ms.empty() ? 0.0 : answer_ms.back());
    last = std::move(report);
  }
  n.cycles.write(wire::cycle_message(kernel.cycle(), msg::CYCLE_PHASE_SHUTDOWN, n.config, kSender));
  n.cycles.wait_for_acknowledgments(Clock::now() + 2s);
  if (last) {
    n.log->info("final: building damage score {:.4f}, burnt ratio {:.4f} after {} cycles", last->score.building_damage_score,
                last->score.burnt_ratio, last->cycle);
  }
  if (record) {
    record->set_run("status", status);
    record->close();
  }
  n.write_summary(kernel, last ? &*last : nullptr, status);
  return kExitOk;
}

}  // namespace fais::kernel
