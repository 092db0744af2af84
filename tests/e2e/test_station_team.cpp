// The FAIS station with its brigades as a team of processes (issue 13): 48 brigades and the
// station on sakae in lockstep. The station is killed at cycle 40 and restarted: the brigades go
// on acting through the outage (they assign themselves while it is silent), the restarted station
// joins again, rebuilds its model from their feedback and sends missions again, and the run
// completes. The kill and the restart follow the wall clock, so how many fires the team finds
// differs from one machine to the next: the test asserts what the restart guarantees, from the
// record, not how well the team searches (issue 24).
#include <catch2/catch.hpp>

#include <map>
#include <optional>
#include <set>
#include <nlohmann/json.hpp>
#include <regex>

#include "e2e.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/kernel/run_record.hpp"
#include "run_to_end.hpp"

namespace {

using fais::kernel::RunRecord;
using nlohmann::json;

/// The fire station's agent id in a map folder's scenario (kNoEntity: none).
fais::EntityId station_of(const std::filesystem::path& map) {
  const fais::World world = fais::gis::load_map_folder(map);
  for (const auto& a : world.scenario.agents) {
    if (a.kind == fais::AgentKind::kFireStation) return a.id;
  }
  return fais::kNoEntity;
}

}  // namespace

TEST_CASE("the station killed at cycle 40 and restarted: brigades keep acting, the station joins again and sends missions",
          "[e2e][station]") {
  const fais_test::ScratchDir dir("station_team");
  constexpr int kBrigades = 48;
  constexpr int kCycles = 120;
  constexpr int kKillCycle = 40;
  const auto sakae = fais_test::bundled_map("sakae");
  const fais::EntityId station = station_of(sakae);
  REQUIRE(station != fais::kNoEntity);
  const std::string name = "agent_" + std::to_string(station);
  // Killed as cycle 40 begins and started again 1 s later; the kernel waits for the station
  // until the old process's lease ends (4 s), then the new one takes its body back.
  const auto folder = fais_test::fais_run_to_end(
      dir, "fais",
      {"--map", sakae.string(), "--agents", std::to_string(kBrigades), "--cycles", std::to_string(kCycles), "--seed", "1", "--domain",
       std::to_string(fais_test::private_domain()), "--kill", name + "@" + std::to_string(kKillCycle) + "+1s"});
  const json run = json::parse(fais_test::read_file(folder / "run.json"));
  CHECK(run["status"] == "complete");
  const json& events = run["faults"]["events"];
  REQUIRE(events.size() >= 2);

  const auto record = folder / "run.sqlite";
  REQUIRE(RunRecord::read_cycles(record).size() == static_cast<std::size_t>(kCycles));

  // The station joined, left with the kill and joined again: the kernel's events.
  std::vector<int> joins;
  std::optional<int> left;
  for (const auto& e : RunRecord::read_events(record)) {
    if (e.row.subject != station) continue;
    INFO("station event at cycle " << e.cycle << ": " << e.row.kind << " " << e.row.detail);
    if (e.row.kind == "join" || e.row.kind == "rejoin") joins.push_back(e.cycle);
    if ((e.row.kind == "leave" || e.row.kind == "missing") && e.cycle >= kKillCycle && !left) left = e.cycle;
  }
  REQUIRE(left.has_value());
  REQUIRE(joins.size() >= 2);
  const int rejoined = joins.back();
  CHECK(rejoined >= *left);
  CHECK(rejoined < kCycles);

  // The brigades kept acting through the outage: every cycle from the kill to the rejoin has
  // commands of theirs the kernel accepted.
  std::map<int, int> brigade_commands;
  for (const auto& c : RunRecord::read_commands(record)) {
    if (c.row.agent != station && c.row.accepted) ++brigade_commands[c.cycle];
  }
  for (int cycle = kKillCycle; cycle <= rejoined; ++cycle) {
    INFO("cycle " << cycle << " of the outage (cycles " << kKillCycle << "-" << rejoined << ")");
    CHECK(brigade_commands[cycle] > 0);
  }

  // The station said missions (its radio messages) before the kill, and again after it rejoined.
  int said_before = 0;
  int said_after = 0;
  for (const auto& m : RunRecord::read_messages(record)) {
    if (m.row.sender != station) continue;
    if (m.cycle < kKillCycle) ++said_before;
    if (m.cycle > rejoined) ++said_after;
  }
  CHECK(said_before > 0);
  CHECK(said_after > 0);

  // The brigades obeyed: some of their cycles followed a mission (the station's, or their own
  // while it was silent).
  int mission_cycles_total = 0;
  for (const int id : run["options"]["agents"].get<std::vector<int>>()) {
    const auto file = folder / ("agent_" + std::to_string(id) + ".json");
    if (!std::filesystem::exists(file)) continue;
    const json report = json::parse(fais_test::read_file(file));
    if (!report.contains("plans")) continue;  // the station's own report
    mission_cycles_total += report["plans"].value("mission", 0);
  }
  CHECK(mission_cycles_total > 100);
}

namespace {

/// Litres sprayed (accepted extinguish commands) in cycles 1..last of a record, and how many
/// brigades had sprayed by then.
std::pair<long, int> water_and_sprayers(const std::filesystem::path& record, int last) {
  long litres = 0;
  std::set<fais::EntityId> sprayers;
  const std::regex water(R"(water (\d+))");
  for (const auto& c : RunRecord::read_commands(record)) {
    if (c.row.kind != "extinguish" || !c.row.accepted || c.cycle > last) continue;
    std::smatch m;
    if (std::regex_search(c.row.detail, m, water)) litres += std::stol(m[1].str());
    sprayers.insert(c.row.agent);
  }
  return {litres, static_cast<int>(sprayers.size())};
}

}  // namespace

TEST_CASE("traffic control on the built alley: jammed brigades told where to stand spray more in cycles 1-20 than without it",
          "[e2e][station][traffic]") {
  // maps/alley (make_map.py): the fire at the end of a one-lane alley whose cells are the only
  // roads in range; 16 buildings in range open onto side streets outside it. The critical
  // section sends all 24 brigades to the fire and they queue in the alley's mouth (the paper's
  // figure 5). Lockstep and seeded: each run is the same every time.
  const fais_test::ScratchDir dir("station_traffic");
  auto run = [&](const std::string& tag, std::vector<std::string> extra) {
    std::vector<std::string> args = {"--map", fais_test::bundled_map("alley").string(), "--agents", "24", "--cycles", "20", "--seed", "1",
                                     "--domain", std::to_string(fais_test::private_domain())};
    args.insert(args.end(), extra.begin(), extra.end());
    return fais_test::fais_run_to_end(dir, tag, args);
  };
  const auto with = run("with", {});
  const auto without = run("without", {"--without", "traffic"});
  const auto [with_l, with_sprayers] = water_and_sprayers(with / "run.sqlite", 20);
  const auto [without_l, without_sprayers] = water_and_sprayers(without / "run.sqlite", 20);
  INFO("cycles 1-20: with traffic control " << with_l << " l by " << with_sprayers << " brigades, without " << without_l << " l by "
                                            << without_sprayers);
  const fais::EntityId station = station_of(fais_test::bundled_map("alley"));
  const json report = json::parse(fais_test::read_file(with / ("agent_" + std::to_string(station) + ".json")));
  CHECK(report["traffic_advice"].get<int>() > 0);
  CHECK(with_l > without_l);
  CHECK(with_sprayers > without_sprayers);
}
