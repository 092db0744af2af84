// The fire simulator in a run: kernel, gis, firesim and a scripted brigade that sprays a burning
// building within range. The building ends extinguished and the brigade's tank falls by exactly
// what it sprayed. Also the standalone mode's spread curve on sakae.

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <sstream>

#include "e2e.hpp"
#include "fais/kernel/run_record.hpp"

namespace {

using namespace std::chrono_literals;
using fais::kernel::RunRecord;
using fais::launch::Process;
using fais_test::read_file;

constexpr int kCycles = 40;
constexpr int kTank = 15000;         // maps/test/config/resq-fire.cfg: resq-fire.water_capacity
constexpr fais::EntityId kFire = 248;  // maps/test/map/scenario.xml: the scenario's one fire

TEST_CASE("a scripted brigade puts out a burning building and its tank falls by what it sprayed", "[e2e][firesim]") {
  const fais_test::ScratchDir dir("firesim");
  const std::string domain = std::to_string(fais_test::private_domain());
  const std::string map = fais_test::bundled_map("test").string();
  Process gis("gis", {FAIS_GIS_EXE, "--map", map, "--domain", domain}, dir / "gis.log");
  Process firesim("firesim", {FAIS_FIRESIM_EXE, "--map", map, "--domain", domain}, dir / "firesim.log");
  Process kernel("kernel",
                 {FAIS_KERNEL_EXE, "--map", map, "--domain", domain, "--cycles", std::to_string(kCycles), "--think-time",
                  "5000", "--simulators", "1", "--expect-agents", "1", "--start-timeout", "60000", "--record",
                  (dir / "run.sqlite").string(), "--summary", (dir / "summary.json").string()},
                 dir / "kernel.log");
  Process brigade("brigade",
                  {FAIS_SCRIPTED_AGENT_EXE, "--domain", domain, "--seed", "1", "--spray", "3000", "--talk", "false",
                   "--report", (dir / "brigade.json").string()},
                  dir / "brigade.log");
  const auto exit = kernel.wait_until(std::chrono::steady_clock::now() + 120s);
  INFO("kernel log:\n" << read_file(dir / "kernel.log") << "\nfiresim log:\n" << read_file(dir / "firesim.log")
                       << "\nbrigade log:\n" << read_file(dir / "brigade.log"));
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  REQUIRE(brigade.wait_until(std::chrono::steady_clock::now() + 30s).has_value());

  const auto record = dir / "run.sqlite";
  // The fire burnt (the simulator's updates reached the kernel) and then went out: its last
  // fieryness is an extinguished state (5-7: minor, moderate or severe damage; rcrs-model 1.10).
  int last_fieryness = -1, hottest = 0;
  for (const auto& change : RunRecord::read_building_changes(record)) {
    if (change.row.building != kFire) continue;
    last_fieryness = change.row.fieryness;
    hottest = std::max(hottest, change.row.fieryness);
  }
  REQUIRE(hottest >= 1);
  REQUIRE(last_fieryness >= 5);
  REQUIRE(last_fieryness <= 7);

  // Every accepted spray was checked by the fire simulator (kind extinguish_check) ...
  std::map<int, int> sprayed;  // cycle -> litres accepted
  for (const auto& c : RunRecord::read_commands(record)) {
    if (c.row.kind != "extinguish_check") continue;
    INFO(c.row.detail << " " << c.row.reason);
    REQUIRE(c.row.accepted);
    std::istringstream in(c.row.detail);
    std::string word;
    int target = 0, water = 0;
    in >> word >> target >> word >> water;
    CHECK(target == kFire);
    sprayed[c.cycle] += water;
  }
  REQUIRE_FALSE(sprayed.empty());

  // ... and the tank fell by exactly that, cycle by cycle (the test map's brigade never stands on
  // its refuge, 255, on this seed: checked below, so a refill cannot hide a wrong count).
  const auto agents = RunRecord::read_agent_states(record);
  fais::EntityId me = fais::kNoEntity;
  for (const auto& e : RunRecord::read_events(record)) {
    if (e.row.kind == "join") me = e.row.subject;
  }
  REQUIRE(me != fais::kNoEntity);
  int water = kTank, total = 0;
  for (const auto& a : agents) {
    if (a.row.agent != me) continue;
    REQUIRE(a.row.area != 255);
    const int spent = sprayed.contains(a.cycle) ? sprayed[a.cycle] : 0;
    total += spent;
    INFO("cycle " << a.cycle);
    REQUIRE(a.row.water_l == water - spent);
    water = a.row.water_l;
  }
  REQUIRE(water == kTank - total);
}

TEST_CASE("standalone firesim spreads sakae's seven fires with a monotone burnt area", "[e2e][firesim]") {
  const fais_test::ScratchDir dir("standalone");
  Process run("firesim", {FAIS_FIRESIM_EXE, "--standalone", "--map", fais_test::bundled_map("sakae").string(), "--cycles",
                          "300", "--csv", (dir / "curve.csv").string(), "--cache", (dir / "cache").string()},
              dir / "firesim.log");
  const auto exit = run.wait_until(std::chrono::steady_clock::now() + 120s);
  INFO(read_file(dir / "firesim.log"));
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  const auto lines = fais_test::lines_of(read_file(dir / "curve.csv"));
  REQUIRE(lines.size() == 301);
  REQUIRE(lines[0].starts_with("cycle,burning,burnt_out,burnt_area_ratio,damage_score,ignited_scenario"));
  double previous = 0;
  int first_spread = 0, burning_at_10 = 0;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    int cycle = 0, burning = 0, burnt_out = 0;
    double ratio = 0, score = 0;
    REQUIRE(std::sscanf(lines[i].c_str(), "%d,%d,%d,%lf,%lf", &cycle, &burning, &burnt_out, &ratio, &score) == 5);
    REQUIRE(cycle == static_cast<int>(i));
    REQUIRE(ratio >= previous);  // burnt area never shrinks
    previous = ratio;
    if (first_spread == 0 && burning + burnt_out > 7) first_spread = cycle;
    if (cycle == 10) burning_at_10 = burning + burnt_out;
  }
  CHECK(first_spread > 0);
  CHECK(first_spread <= 20);       // the fire reaches a neighbour within the first cycles
  CHECK(burning_at_10 < 626);      // but not every building burns by cycle 10
  CHECK(previous > 0.1);           // and by cycle 300 a real share of the city has burnt
}

}  // namespace
