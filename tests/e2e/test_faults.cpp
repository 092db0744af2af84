// Fault injection of `fais run` (issue 5), end to end: the real launcher starts gis, kernel,
// firesim and scripted brigades over DDS on a private domain, with loss at the transport, noise
// in the comms model, or a killed and restarted fire simulator, and each run is compared with the
// same seed's run without the fault.
//
// The brigades stand at the entrances of sakae's scenario fires, so they see fires and spray from
// the first cycles: the score then depends on every extinguish command arriving in its cycle.

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <nlohmann/json.hpp>

#include "comms_replay.hpp"
#include "fais/core/config.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/comms_model.hpp"
#include "kernel_run.hpp"
#include "run_compare.hpp"
#include "run_to_end.hpp"

namespace {

using namespace std::chrono_literals;
using fais::EntityId;
using fais::launch::Process;
using fais_test::read_file;
using fais_test::Record;
using nlohmann::json;

constexpr int kCycles = 40;
constexpr int kAgents = 4;

/// One finished `fais run`: its output, run.json and folder.
struct Run {
  std::string output;
  json record;
  std::filesystem::path folder;
};

/// Runs fais_run with `extra` options on the lease's domain; requires a complete run.
Run fais_run(const fais_test::ScratchDir& dir, const std::string& tag, int domain, const std::vector<std::string>& extra,
             int cycles = kCycles) {
  std::vector<std::string> argv = {FAIS_RUN_EXE, "--root", FAIS_SOURCE_DIR, "--map", fais_test::sakae().string(), "--scenario",
                                   (dir / "scenario.xml").string(), "--runs", (dir / tag).string(), "--domain", std::to_string(domain),
                                   "--cycles", std::to_string(cycles), "--agents", std::to_string(kAgents), "--team", "scripted", "--seed", "7"};
  argv.insert(argv.end(), extra.begin(), extra.end());
  Run out;
  out.folder = fais_test::run_to_end(argv, dir / (tag + ".log"), dir / tag, 180s);
  out.output = read_file(dir / (tag + ".log"));
  INFO(tag << " output:\n" << out.output);
  out.record = json::parse(read_file(out.folder / "run.json"));
  REQUIRE(out.record["status"] == "complete");
  REQUIRE(out.record["score"]["cycles"] == cycles);
  return out;
}

}  // namespace

TEST_CASE("20% of every agent's DATA dropped at the transport: no command is lost and the score is the loss-free one",
          "[e2e][faults][drop]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("faults_drop");
  fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Run clean = fais_run(dir, "clean", lease.domain(), {});
  const Run lossy = fais_run(dir, "lossy", lease.domain(), {"--drop", "agents=20"});

  // The loss happened: every agent's transport dropped about a fifth of its user DATA.
  const json& drops = lossy.record["transport_drops"];
  INFO("transport_drops: " << drops.dump());
  REQUIRE(drops.size() == kAgents);
  double dropped = 0, first_sends = 0;  // data_sent counts repairs too: each drop is sent again
  for (const auto& [process, d] : drops.items()) {
    INFO(process);
    REQUIRE(d["dropped"].get<int>() > 0);
    dropped += d["dropped"].get<double>();
    first_sends += d["data_sent"].get<double>() - d["dropped"].get<double>();
  }
  CHECK(dropped / first_sends > 0.1);
  CHECK(dropped / first_sends < 0.3);
  CHECK_FALSE(clean.record.contains("transport_drops"));

  // Every command arrived in its own cycle...
  const Record a = Record::read(clean.folder / "run.sqlite");
  const Record b = Record::read(lossy.folder / "run.sqlite");
  REQUIRE(b.cycles.size() == kCycles);
  for (const auto& c : b.cycles) {
    INFO("cycle " << c.cycle);
    CHECK(c.commands_late == 0);
    if (c.cycle >= 3) CHECK(c.agents_answered == kAgents);  // commands are ignored before kernel.agents.ignoreuntil
  }
  // ...so the kernel saw the same commands, and the world went the same way.
  CHECK(fais_test::commands_of(a) == fais_test::commands_of(b));
  CHECK(a.states.size() == b.states.size());
  CHECK(a.messages.size() == b.messages.size());
  REQUIRE(fais_test::sprays_in(clean.folder) > 0);  // the brigades' extinguishing is part of the score
  CHECK(clean.record["score"]["building_damage_score"] == lossy.record["score"]["building_damage_score"]);
  CHECK(clean.record["score"]["burnt_ratio"] == lossy.record["score"]["burnt_ratio"]);
}

TEST_CASE("channel noise 0.2/0.2: the run completes and the record's drops are the seeded draws", "[e2e][faults][noise]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("faults_noise");
  fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Run noisy = fais_run(dir, "noisy", lease.domain(), {"--noise", "0.2/0.2"});
  REQUIRE(noisy.record["faults"]["noise"] == json::array({"0.2/0.2"}));

  const Record r = Record::read(noisy.folder / "run.sqlite");
  fais::Config config = fais::gis::load_map_config(fais_test::sakae());
  config.merge_file(noisy.folder / "noise.cfg");
  const auto comms = fais::kernel::CommsConfig::from(config);
  for (const auto& ch : comms.channels) {
    CHECK(ch.input.failure.use);
    CHECK(ch.input.failure.p == 0.2);
    CHECK(ch.input.dropout.p == 0.2);
    CHECK_FALSE(ch.output.dropout.use);
  }
  const fais::World world = fais::gis::load_map_folder(fais_test::sakae(), {}, dir / "scenario.xml");
  EntityId station = fais::kNoEntity;
  for (const auto& agent : world.scenario.agents) {
    if (agent.kind == fais::AgentKind::kFireStation) station = agent.id;
  }
  int replayed = 0;
  const auto faults = fais_test::replay_comms(comms, r, station, kCycles, replayed);
  INFO(fais_test::describe_faults(faults));
  CHECK(faults.empty());
  REQUIRE(replayed == static_cast<int>(r.messages.size()));

  // Both stages drew, at about their rates, and run.json counts what the record holds.
  std::map<std::string, int> fates;
  for (const auto& m : r.messages) ++fates[m.row.fate];
  const int sent = static_cast<int>(r.messages.size());
  REQUIRE(sent > 100);
  CHECK(fates["dropped_input_failure"] > sent / 10);
  CHECK(fates["dropped_input_failure"] < sent * 3 / 10);
  CHECK(fates["delivered_empty_input_dropout"] > 0);
  CHECK(noisy.record["messages"]["sent"] == sent);
  CHECK(noisy.record["messages"]["fates"]["dropped_input_failure"] == fates["dropped_input_failure"]);
}

/// The parts of a run restarted from firesim's checkpoint that must equal the uninterrupted run:
/// the kernel took the simulator back once, never went on without it, and every cycle's fire and
/// the score are the same.
void check_same_fire(const Run& whole, const Run& killed) {
  const std::string firesim_log = read_file(killed.folder / "firesim.log");
  CHECK_THAT(firesim_log, Catch::Contains("resumed from"));
  // It redid every cycle with its actions (a replay lost to an unmatched reader skipped one).
  CHECK_THAT(firesim_log, !Catch::Contains("catching up"));
  const Record r = Record::read(killed.folder / "run.sqlite");
  int rejoins = 0, timeouts = 0;
  for (const auto& e : r.events) {
    rejoins += e.row.kind == "simulator_rejoin";
    timeouts += e.row.kind == "simulator_timeout";
  }
  CHECK(rejoins == 1);
  CHECK(timeouts == 0);
  const Record w = Record::read(whole.folder / "run.sqlite");
  fais_test::check_same_fire_each_cycle(w, r);
  CHECK(whole.record["score"]["building_damage_score"] == killed.record["score"]["building_damage_score"]);
}

// (No ": " late in a test name: Catch2 v2's console reporter indents a wrapped name by the colon's
// position and aborts when that passes the line width.)
TEST_CASE("the fire simulator killed at cycle 20 and restarted resumes from its checkpoint, with the same score",
          "[e2e][faults][kill]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("faults_kill");
  fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Run whole = fais_run(dir, "whole", lease.domain(), {});
  const Run killed = fais_run(dir, "killed", lease.domain(), {"--kill", "firesim@20+2s"});

  const json& events = killed.record["faults"]["events"];
  INFO("fault events: " << events.dump());
  REQUIRE(events.size() == 2);
  // The launcher kills as soon as it sees cycle 20 begin; a lockstep kernel may be a cycle or two
  // further by then (on a loaded machine it was 21), and run.json says when it really happened.
  // (The next test crashes it at an exact point while the brigades spray.)
  CHECK(events[0]["cycle"] >= 20);
  CHECK(events[0]["cycle"] <= 25);
  CHECK_THAT(events[0]["event"].get<std::string>(), Catch::StartsWith("killed firesim"));
  CHECK_THAT(events[1]["event"].get<std::string>(), Catch::StartsWith("restarted firesim"));
  check_same_fire(whole, killed);
}

TEST_CASE("the fire simulator crashing after its update and before its checkpoint redoes that cycle exactly",
          "[e2e][faults][kill]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("faults_crash");
  fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const Run whole = fais_run(dir, "whole", lease.domain(), {});
  const Run crashed = fais_run(dir, "crashed", lease.domain(), {"--kill", "firesim@8:after-update+1s"});

  const json& events = crashed.record["faults"]["events"];
  INFO("fault events: " << events.dump());
  REQUIRE(events.size() == 2);
  CHECK_THAT(events[0]["event"].get<std::string>(), Catch::StartsWith("firesim crashed (exit code 70) after sending its update of cycle 8"));
  // The kernel had cycle 8's update; the checkpoint on disk was cycle 7's, so the restarted
  // simulator redid cycle 8 from the commands the kernel replays to it. Cycle 8 is in the
  // brigades' first spraying (commands count from cycle 3; a full tank lasts about a dozen
  // cycles), so a cycle redone without its extinguish actions would change the fire.
  CHECK_THAT(read_file(crashed.folder / "firesim.log"), Catch::Contains("at cycle 7"));
  check_same_fire(whole, crashed);
}

TEST_CASE("a scripted brigade killed at cycle 10 and restarted takes its brigade back and the run goes on",
          "[e2e][faults][kill]") {
  const fais_test::DomainLease lease;
  const fais_test::ScratchDir dir("faults_kill_agent");
  fais_test::write_brigades_at_fires(dir / "scenario.xml", kAgents);
  const fais::World world = fais::gis::load_map_folder(fais_test::sakae(), {}, dir / "scenario.xml");
  EntityId victim = fais::kNoEntity;
  for (const auto& a : world.scenario.agents) {
    if (a.kind == fais::AgentKind::kFireBrigade && victim == fais::kNoEntity) victim = a.id;
  }
  const std::string name = "agent_" + std::to_string(victim);
  // Longer than the other runs: the kernel frees the brigade only when the killed process's lease
  // expires (4 s), and lockstep runs on meanwhile.
  constexpr int kLonger = 120;
  const Run run = fais_run(dir, "killed", lease.domain(), {"--kill", name + "@10+1s"}, kLonger);

  // The kernel saw the old process go, then the new one take the brigade back...
  const Record r = Record::read(run.folder / "run.sqlite");
  int left = -1, back = -1;
  for (const auto& e : r.events) {
    if (e.row.subject != victim) continue;
    if (e.row.kind == "leave") left = e.cycle;
    if (e.row.kind == "rejoin") back = e.cycle;
  }
  INFO("left at " << left << ", back at " << back);
  REQUIRE(left >= 10);
  REQUIRE(back > left);
  REQUIRE(back < kLonger);
  // ...and it acted again: the restarted process's commands were accepted after it came back.
  int accepted_after = 0;
  for (const auto& c : r.commands) accepted_after += c.row.agent == victim && c.cycle > back && c.row.accepted;
  CHECK(accepted_after > 0);
  const json report = json::parse(read_file(run.folder / (name + ".json")));
  REQUIRE_FALSE(report["senses"].empty());
  CHECK(report["senses"].back()["cycle"] == kLonger);
}
