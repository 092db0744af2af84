// `./fais scenario`'s traffic case: --fire-at-jam-site names the building whose in-range roads
// hold the fewest brigades in the kernel's traffic model, and the scenario it writes starts there.
#include <catch2/catch.hpp>

#include <chrono>
#include <regex>

#include "e2e.hpp"
#include "fais/gis/map_loader.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;

}  // namespace

TEST_CASE("fais scenario --fire-at-jam-site: the tightest fire site of sakae, written as the first fire", "[e2e][scenario]") {
  const fais_test::ScratchDir dir("scenario");
  const auto xml = dir / "jam.xml";
  Process tool("fais_scenario",
               {FAIS_SCENARIO_EXE, "--map", fais_test::bundled_map("sakae").string(), "--seed", "1", "--fire-at-jam-site", "--fires", "2",
                "--fire-cluster", "30", "--brigades", "10", "--out", xml.string()},
               dir / "scenario.log");
  const auto exit = tool.wait_until(std::chrono::steady_clock::now() + 60s);
  const std::string log = read_file(dir / "scenario.log");
  INFO(log);
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  // Sakae's tightest site (measured): its in-range roads hold 36 brigades (60 m extinguishing
  // range), and 3 buildings in range open onto roads outside it.
  std::smatch m;
  REQUIRE(std::regex_search(log, m, std::regex("jam site (\\d+): its in-range roads hold 36 brigades, 3 buildings in range open onto other roads")));
  const fais::EntityId site = std::stoll(m[1].str());
  fais::gis::LoadOptions load;
  load.scenario = xml;
  const fais::World w = fais::gis::load_map_folder(fais_test::bundled_map("sakae"), load);
  REQUIRE(w.scenario.fires.size() == 2);
  CHECK(w.scenario.fires.front() == site);
}
