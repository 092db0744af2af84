// The FAIS brigade as a team of processes (issue 12): 48 brigade processes on sakae (7 fires) in
// lockstep, without a station. The run completes, every brigade answers every cycle, the record
// has accepted extinguish commands, refills and messages, and the team does better than the
// same scenario and seed with nobody putting out fires (B-null).
#include <catch2/catch.hpp>

#include <map>
#include <nlohmann/json.hpp>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"
#include "lockstep.hpp"
#include "run_to_end.hpp"

namespace {

using nlohmann::json;
using fais::kernel::RunRecord;

}  // namespace

TEST_CASE("48 FAIS brigades on sakae answer every cycle, spray, refill and talk, and beat nobody", "[e2e][brigade]") {
  const fais_test::ScratchDir dir("brigade_team");
  constexpr int kBrigades = 48;
  constexpr int kCycles = 150;
  const std::string sakae = fais_test::bundled_map("sakae").string();
  const auto domain = std::to_string(fais_test::private_domain());
  const auto fais = fais_test::fais_run_to_end(dir, "fais", {"--map", sakae, "--agents", std::to_string(kBrigades), "--team", "fais", "--without", "station", "--cycles",
                                                             std::to_string(kCycles), "--seed", "1", "--domain", domain});
  const auto null = fais_test::fais_run_to_end(dir, "null", {"--map", sakae, "--agents", "0", "--cycles", std::to_string(kCycles), "--seed", "1", "--domain", domain});

  const auto record = fais / "run.sqlite";
  const auto cycles = RunRecord::read_cycles(record);
  REQUIRE(cycles.size() == static_cast<std::size_t>(kCycles));
  fais_test::check_every_agent_answered(cycles, kBrigades);

  int extinguished = 0;
  for (const auto& c : RunRecord::read_commands(record)) {
    if (c.row.kind == "extinguish" && c.row.accepted) ++extinguished;
  }
  CHECK(extinguished > 100);

  // A refill: some brigade's tank grew from one cycle to the next.
  std::map<fais::EntityId, int> water;
  int refills = 0;
  for (const auto& s : RunRecord::read_agent_states(record)) {
    if (auto it = water.find(s.row.agent); it != water.end() && s.row.water_l > it->second) ++refills;
    water[s.row.agent] = s.row.water_l;
  }
  CHECK(refills > 0);
  CHECK(RunRecord::read_messages(record).size() > static_cast<std::size_t>(kBrigades));

  // Each brigade's report: every cycle sensed, nothing foreign. A brigade Fast DDS 2.9 aborted
  // while it removed the departed kernel (a warning in run.json, after the last cycle) left none.
  const json run = json::parse(fais_test::read_file(fais / "run.json"));
  CHECK(run["warnings"].size() <= 2);
  for (const int id : run["options"]["agents"].get<std::vector<int>>()) {
    INFO("brigade " << id);
    const std::string name = "agent_" + std::to_string(id);
    bool aborted = false;
    for (const auto& w : run["warnings"]) aborted |= w.get<std::string>().starts_with(name + " ");
    if (aborted) continue;
    const json report = json::parse(fais_test::read_file(fais / ("agent_" + std::to_string(id) + ".json")));
    CHECK(report["senses"].get<int>() == kCycles);
    CHECK(report["foreign_senses"].get<int>() == 0);
  }

  const double fais_score = RunRecord::read_cycles(record).back().building_damage_score;
  const double null_score = RunRecord::read_cycles(null / "run.sqlite").back().building_damage_score;
  INFO("FAIS " << fais_score << ", nobody " << null_score);
  CHECK(fais_score > null_score + 0.02);
}
