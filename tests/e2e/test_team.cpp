// A team of processes (issue 11): each agent process receives its own sense only, while a DDS
// tool subscribed to all of kernel/sense sees every agent's; and 60 scripted brigades on kobe run
// in lockstep, every one answering every cycle, the same commands and score in two runs of a seed.

#include <catch2/catch.hpp>

#include <chrono>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <tuple>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"
#include "lockstep.hpp"
#include "run_to_end.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;
using nlohmann::json;

/// Runs fais run with `args` (and a private domain) to the end; its run folder.
std::filesystem::path run_to_end(const fais_test::ScratchDir& dir, const std::string& tag, std::vector<std::string> args,
                                 const std::vector<std::string>& prefix = {}) {
  return fais_test::fais_run_to_end(dir, tag, args, prefix);
}

}  // namespace

TEST_CASE("an agent process receives its own sense only, and fais spy sees every agent's", "[e2e][team][sense]") {
  const fais_test::ScratchDir dir("team_sense");
  const std::string domain = std::to_string(fais_test::private_domain());
  constexpr int kBrigades = 6;
  constexpr int kCycles = 150;
  // The spy first: kernel/sense is volatile, so it must have matched the kernel's writers (made
  // when the kernel has the map, before any agent joins) by the first cycle.
  Process spy("fais_spy",
              {"/bin/sh", "-c", "exec \"$@\" 2>\"$0\"", (dir / "spy.err").string(), FAIS_SPY_EXE, "echo", "kernel/sense", "--count",
               "200", "--wait", "120", "--domain", domain},
              dir / "spy.out");
  const auto folder = run_to_end(dir, "runs",
                                 {"--map", fais_test::bundled_map("sakae").string(), "--agents", std::to_string(kBrigades), "--team", "scripted", "--station",
                                  "--cycles", std::to_string(kCycles), "--domain", domain, "--seed", "3"});
  const auto spied = spy.wait_until(std::chrono::steady_clock::now() + 60s);
  INFO("spy stderr:\n" << read_file(dir / "spy.err"));
  REQUIRE(spied.has_value());
  REQUIRE(spied->ok());

  // Every agent process: a sense each cycle at its reader, and none of another agent's.
  const json run = json::parse(read_file(folder / "run.json"));
  const auto agents = run["options"]["agents"].get<std::vector<int>>();
  REQUIRE(agents.size() == kBrigades + 1);  // sakae's first 6 brigades and its fire station
  for (int id : agents) {
    INFO("agent " << id);
    const json report = json::parse(read_file(folder / ("agent_" + std::to_string(id) + ".json")));
    CHECK(report["senses"].size() == static_cast<std::size_t>(kCycles));
    CHECK(report["foreign_senses"].get<int>() == 0);
  }

  // The tool, subscribed in every partition, got senses of every agent.
  std::map<int, int> per_agent;
  for (const std::string& line : fais_test::lines_of(read_file(dir / "spy.out"))) {
    const json sample = json::parse(line);
    ++per_agent[sample["agent"].get<int>()];
  }
  for (int id : agents) {
    INFO("agent " << id);
    CHECK(per_agent[id] > 0);
  }
  CHECK(per_agent.size() == agents.size());
}

namespace {

/// What a command was, without the DDS identity of its writer (which differs between runs).
using CommandKey = std::tuple<int, fais::EntityId, std::string, std::string, bool, std::string>;

std::vector<CommandKey> commands_of(const std::filesystem::path& record) {
  std::vector<CommandKey> out;
  for (const auto& c : fais::kernel::RunRecord::read_commands(record)) {
    out.emplace_back(c.cycle, c.row.agent, c.row.kind, c.row.detail, c.row.accepted, c.row.reason);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST_CASE("60 scripted brigades on kobe: every one joins and answers every cycle in lockstep, the same commands and score "
          "in two runs of a seed",
          "[e2e][team][lockstep]") {
  const fais_test::ScratchDir dir("team_lockstep");
  constexpr int kBrigades = 60;
  constexpr int kCycles = 30;
  auto args = [&] {
    return std::vector<std::string>{"--map",   fais_test::bundled_map("kobe").string(), "--agents", std::to_string(kBrigades),
                                    "--team", "scripted", "--cycles", std::to_string(kCycles), "--seed", "5", "--domain",
                                    std::to_string(fais_test::private_domain())};
  };
  // The same two runs; the loopback rule for a team of this size is checked under strace by
  // hand (README "Network safety"): traced, 63 processes run ten times slower than the suite allows.
  const auto first = run_to_end(dir, "first", args());
  const auto second = run_to_end(dir, "second", args());

  for (const auto& folder : {first, second}) {
    INFO(folder);
    const auto cycles = fais::kernel::RunRecord::read_cycles(folder / "run.sqlite");
    REQUIRE(cycles.size() == static_cast<std::size_t>(kCycles));
    fais_test::check_every_agent_answered(cycles, kBrigades);
    for (const auto& e : fais::kernel::RunRecord::read_events(folder / "run.sqlite")) CHECK(e.row.kind != "start_missing");
  }

  const auto a = fais::kernel::RunRecord::read_cycles(first / "run.sqlite");
  const auto b = fais::kernel::RunRecord::read_cycles(second / "run.sqlite");
  for (std::size_t i = 0; i < a.size(); ++i) {
    INFO("cycle " << a[i].cycle);
    CHECK(a[i].building_damage_score == b[i].building_damage_score);
    CHECK(a[i].buildings_on_fire == b[i].buildings_on_fire);
  }
  const auto commands_a = commands_of(first / "run.sqlite");
  CHECK(commands_a.size() >= static_cast<std::size_t>(kBrigades * (kCycles - 3)));
  CHECK(commands_a == commands_of(second / "run.sqlite"));
}
