// The kernel as a process over real DDS, with the gis and scripted agent processes on sakae in
// lockstep: every agent gets every sense, every move is legal and within the cycle's distance,
// every message's fate is what the seeded comms model decides, forged commands are rejected
// and counted without stopping the run, and two runs with the same seed write the same record.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <set>
#include <sstream>

#include "fais/core/road_graph.hpp"
#include "fais/kernel/comms_model.hpp"
#include "fais/kernel/traffic.hpp"
#include "comms_replay.hpp"
#include "kernel_run.hpp"

namespace {

using namespace std::chrono_literals;
using fais::EntityId;
using fais::kernel::RunRecord;
using fais_test::AgentSpec;
using fais_test::Clock;
using fais_test::describe_faults;
using fais_test::KernelRun;
using fais_test::Record;

constexpr int kCycles = 50;
constexpr int kIgnoreUntil = 3;  // sakae's kernel.agents.ignoreuntil: commands of cycles 1-2 are dropped
// Three random walkers over 48 cycles: far more than this moved and was heard (a run where
// nobody moved or nothing arrived must not pass on empty loops).
constexpr int kMinPositionChanges = 60;
constexpr int kMinDelivered = 200;

/// Starts the gis, the kernel (lockstep, kCycles) and `agents`, and requires a complete run in
/// which every agent process ended cleanly.
void run_to_end(KernelRun& run, const std::vector<AgentSpec>& agents, int think_time_ms) {
  run.start({kCycles, think_time_ms}, agents);
  const auto exit = run.finish(Clock::now() + 150s);
  INFO(run.logs());
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  REQUIRE(run.summary()["status"] == "complete");
  for (const AgentSpec& a : agents) {
    const auto agent_exit = run.agent_exit(a.name);
    INFO(a.name);
    REQUIRE(agent_exit.has_value());
    REQUIRE(agent_exit->ok());
  }
}

/// The areas of a move command's detail: "cycle N path a b c[ to x,y][; k message(s)]".
std::vector<EntityId> path_of(const std::string& detail) {
  std::istringstream in(detail);
  std::string word;
  in >> word >> word >> word;
  std::vector<EntityId> out;
  if (word != "path") return out;
  for (std::string t; in >> t && t != "to";) {
    out.push_back(std::stoi(t));
    if (t.back() == ';') break;
  }
  return out;
}

/// The channel numbers of a subscribe command's detail ("1 " or "0 1 2 ").

/// Every position change of a brigade is covered by an accepted move of that cycle whose path is
/// a chain of adjacent areas from where the brigade stood, ends in an area of that path, and is
/// no farther in a straight line than one cycle's distance. Returns the faults; counts changes.
std::vector<std::string> check_moves(const KernelRun& run, const Record& r, int& changes) {
  std::vector<std::string> faults;
  const fais::RoadGraph graph(run.world().map);
  const int reach = fais::kernel::TrafficConfig::from(fais::gis::load_map_config(fais_test::sakae())).distance_per_cycle_mm;
  std::map<std::pair<int, EntityId>, std::vector<EntityId>> moves;  // accepted, by (cycle, agent)
  for (const auto& c : r.commands) {
    if (c.row.kind == "move" && c.row.accepted) moves[{c.cycle, c.row.agent}] = path_of(c.row.detail);
  }
  for (const fais::AgentStart& start : run.world().scenario.agents) {
    if (start.kind != fais::AgentKind::kFireBrigade) continue;
    fais::kernel::AgentStateRow before;  // where the scenario puts it: the centroid of its area
    before.agent = start.id;
    before.area = start.location;
    before.x = run.world().map.area(start.location)->centroid.x;
    before.y = run.world().map.area(start.location)->centroid.y;
    for (int cycle = 1; cycle <= kCycles; ++cycle) {
      const std::string at = "agent " + std::to_string(start.id) + " cycle " + std::to_string(cycle) + ": ";
      const fais::kernel::AgentStateRow* now = r.state(cycle, start.id);
      if (now == nullptr) {
        faults.push_back(at + "no agent_state row");
        continue;
      }
      const auto move = moves.find({cycle, start.id});
      if (move != moves.end()) {
        const std::vector<EntityId>& path = move->second;
        if (path.empty() || path.front() != before.area) faults.push_back(at + "accepted path does not start at " + std::to_string(before.area));
        for (std::size_t i = 1; i < path.size(); ++i) {
          if (path[i] != path[i - 1] && !graph.arc_between(path[i - 1], path[i])) faults.push_back(at + "accepted path has a jump");
        }
      }
      if (now->area != before.area || now->x != before.x || now->y != before.y) {
        ++changes;
        const double d = fais::distance_mm({before.x, before.y}, {now->x, now->y});
        if (move == moves.end()) {
          faults.push_back(at + "moved without an accepted move");
        } else if (now->area != before.area && std::find(move->second.begin(), move->second.end(), now->area) == move->second.end()) {
          faults.push_back(at + "ended in area " + std::to_string(now->area) + ", not on its path");
        }
        if (d > reach + 2) faults.push_back(at + "moved " + std::to_string(d) + " mm in one cycle");
      }
      before = *now;
    }
  }
  return faults;
}

/// The first line where two texts differ, for a readable failure.
std::string first_difference(const std::string& a, const std::string& b) {
  const auto la = fais_test::lines_of(a), lb = fais_test::lines_of(b);
  for (std::size_t i = 0; i < std::max(la.size(), lb.size()); ++i) {
    const std::string x = i < la.size() ? la[i] : "(end)", y = i < lb.size() ? lb[i] : "(end)";
    if (x != y) return "line " + std::to_string(i + 1) + ":\n  " + x + "\n  " + y;
  }
  return "none";
}

TEST_CASE("kernel, gis and three scripted agents run 50 lockstep cycles on sakae", "[e2e][kernel]") {
  KernelRun run("kernel_run", fais_test::sakae_brigade_locations(3));
  const std::vector<EntityId> brigades = run.brigades();
  REQUIRE(brigades.size() == 3);
  std::vector<AgentSpec> agents = run.one_agent_each();
  agents[2].forge = true;
  const EntityId forger = brigades[2];
  run_to_end(run, agents, 5000);
  INFO(run.logs());
  const Record r = Record::read(run.record());
  const auto voice_max_bytes = fais::kernel::CommsConfig::from(fais::gis::load_map_config(fais_test::sakae())).channels.at(0).max_message_bytes;

  // The whole run, and every sense to every agent.
  REQUIRE(r.run.at("status") == "complete");
  REQUIRE(r.cycles.size() == kCycles);
  for (int c = 1; c <= kCycles; ++c) REQUIRE(r.cycles[static_cast<std::size_t>(c - 1)].cycle == c);
  std::map<int, int> heard_at;  // heard entries by the cycle of the sense that carried them
  for (const AgentSpec& a : agents) {
    const auto report = run.report(a.name);
    INFO(a.name);
    REQUIRE(report["agent"] == a.want);
    REQUIRE(report["senses"].size() == kCycles);
    for (int c = 1; c <= kCycles; ++c) REQUIRE(report["senses"][static_cast<std::size_t>(c - 1)]["cycle"] == c);
    int heard = 0;
    for (const auto& sense : report["senses"]) {
      heard_at[sense["cycle"].get<int>()] += sense["heard"].get<int>();
      heard += sense["heard"].get<int>();
    }
    // The report's total is in the file (it was set after the file was written, issue 25).
    REQUIRE(report.contains("heard"));
    CHECK(report["heard"].get<int>() == heard);
  }
  // From the first cycle commands count, every agent answered in time.
  for (const auto& row : r.cycles) {
    if (row.cycle >= kIgnoreUntil) REQUIRE(row.agents_answered == static_cast<int>(agents.size()));
  }

  // Movement: legal and within one cycle's distance, and there was some.
  int changes = 0;
  const auto move_faults = check_moves(run, r, changes);
  INFO(describe_faults(move_faults));
  REQUIRE(move_faults.empty());
  REQUIRE(changes >= kMinPositionChanges);

  // Messages: what the record says was delivered is what the agents heard, one cycle later.
  int delivered_total = 0, heard_total = 0;
  for (int c = 1; c < kCycles; ++c) {
    int delivered = 0;
    for (const auto& m : r.messages) delivered += m.cycle == c ? m.row.delivered : 0;
    INFO("spoken in cycle " << c);
    CHECK(delivered == heard_at[c + 1]);
    delivered_total += delivered;
    heard_total += heard_at[c + 1];
  }
  REQUIRE(delivered_total == heard_total);
  REQUIRE(delivered_total >= kMinDelivered);
  // Within the budget (one 16-byte voice message, 32 bytes of radio per agent and cycle) only
  // noise drops a message; the one over the voice size is the forgery's.
  std::set<std::string> fates;
  for (const auto& m : r.messages) {
    if (m.row.bytes > voice_max_bytes) continue;
    fates.insert(m.row.fate);
    INFO("cycle " << m.cycle << " message from " << m.row.sender << " on " << m.row.channel);
    REQUIRE((m.row.fate == "delivered" || m.row.fate == "delivered_empty_input_dropout" || m.row.fate == "dropped_input_failure"));
  }
  // Dropped and delivered counts are what the seeded noise decided.
  int replayed = 0;
  const auto comms_faults = fais_test::replay_comms(fais::kernel::CommsConfig::from(fais::gis::load_map_config(fais_test::sakae())),
                                                    r, run.station(), kCycles, replayed);
  INFO(describe_faults(comms_faults));
  REQUIRE(comms_faults.empty());
  REQUIRE(replayed == static_cast<int>(r.messages.size()));
  REQUIRE(fates.contains("dropped_input_failure"));  // the noise did drop some, so the replay mattered
  REQUIRE(fates.contains("delivered_empty_input_dropout"));

  // Forgeries: each rejected with its reason, none stopped the run.
  std::string forger_writer;
  for (const auto& c : r.commands) {
    if (c.row.agent == forger && c.row.accepted) forger_writer = c.row.sender;
  }
  REQUIRE_FALSE(forger_writer.empty());
  for (const std::string reason : {"unknown agent", "not your agent", "wrong cycle", "invalid path"}) {
    INFO("a rejected command: " << reason);
    const auto it = std::find_if(r.commands.begin(), r.commands.end(), [&](const auto& c) {
      return !c.row.accepted && c.row.reason.starts_with(reason) && c.cycle >= 4 && c.cycle <= 10;
    });
    REQUIRE(it != r.commands.end());
    CHECK(it->row.sender == forger_writer);
    if (reason == std::string("not your agent")) CHECK(it->row.agent != forger);
  }
  // The forger sends one cycle's command twice. Lockstep ends a cycle as soon as every agent has
  // answered, so the copy is rejected in the same cycle ("second command") or, when the first
  // one ended the cycle, in the next ("late"): the scripted agent cannot order it either way.
  REQUIRE(std::any_of(r.commands.begin(), r.commands.end(), [&](const auto& c) {
    return !c.row.accepted && c.row.agent == forger && c.row.sender == forger_writer &&
           (c.row.reason.starts_with("second command") || c.row.reason.starts_with("late: for cycle"));
  }));
  // Whatever came twice, one action per agent and cycle was carried out.
  std::map<std::pair<int, EntityId>, int> actions;
  for (const auto& c : r.commands) {
    if (c.row.accepted && c.row.kind != "subscribe") ++actions[{std::stoi(c.row.detail.substr(6)), c.row.agent}];
  }
  for (const auto& [key, n] : actions) {
    INFO("cycle " << key.first << ", agent " << key.second);
    REQUIRE(n == 1);
  }
  REQUIRE(std::any_of(r.commands.begin(), r.commands.end(), [&](const auto& c) {
    return c.row.kind == "subscribe" && !c.row.accepted && c.row.reason == "rejected_too_many" && c.row.agent == forger;
  }));
  std::vector<const fais::kernel::Recorded<fais::kernel::MessageRow>*> oversize;
  for (const auto& m : r.messages) {
    if (m.row.bytes > voice_max_bytes) oversize.push_back(&m);
  }
  REQUIRE(oversize.size() == 1);
  REQUIRE(oversize[0]->row.sender == forger);
  REQUIRE(oversize[0]->row.channel == 0);
  // The voice checks run count before size (rcrs ChannelCommunicationModel): after an accepted
  // voice message in the same cycle it is "too many", else "oversize".
  const bool said_before = std::any_of(r.messages.begin(), r.messages.end(), [&](const auto& m) {
    return m.cycle == oversize[0]->cycle && m.row.sender == forger && m.row.channel == 0 && &m < oversize[0] &&
           (m.row.fate == "delivered" || m.row.fate == "delivered_empty_input_dropout");
  });
  CHECK(oversize[0]->row.fate == (said_before ? "dropped_too_many" : "dropped_oversize"));

  // The summary counts every rejected command by reason.
  std::map<std::string, int> rejected;
  for (const auto& c : r.commands) {
    if (!c.row.accepted) ++rejected[c.row.reason.substr(0, c.row.reason.find(':'))];
  }
  REQUIRE(run.summary()["rejected_commands"] == nlohmann::json(rejected));
  REQUIRE(rejected["frozen"] == 4 * (kIgnoreUntil - 1));
}

TEST_CASE("two runs with the same seed write identical per-cycle tables", "[e2e][kernel][determinism]") {
  // Test 1's setup without the forgeries (whether a command sent twice is a "second command" or
  // "late" depends on arrival; see above) and with a shorter think time: the two frozen cycles
  // before kernel.agents.ignoreuntil last the whole think time.
  const auto dump = [](const std::string& tag, std::uint64_t third_seed) {
    KernelRun run(tag, fais_test::sakae_brigade_locations(3));
    std::vector<AgentSpec> agents = run.one_agent_each();
    agents[2].seed = third_seed;
    run_to_end(run, agents, 2000);
    return RunRecord::dump_cycle_tables(run.record());
  };
  const std::string first = dump("same_seed_a", 3);
  const std::string second = dump("same_seed_b", 3);
  REQUIRE(fais_test::lines_of(first).size() > kCycles * 8);
  REQUIRE(first_difference(first, second) == "none");
  REQUIRE(first == second);

  // The comparison can fail: another walk for one agent gives another record.
  const std::string other = dump("other_seed", 4);
  const std::string difference = first_difference(first, other);
  INFO("first difference, " << difference);
  REQUIRE(difference != "none");
}

}  // namespace
