// Scenarios made for a map (fais/gis/scenario_maker.hpp): counts, no place used twice, the fire
// cluster and brigade-distance constraints, determinism, and a round trip through the reader.
#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <set>

#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/scenario_maker.hpp"

namespace {

const std::filesystem::path kSakae = std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / "sakae";

const fais::World& sakae() {
  static const fais::World w = fais::gis::load_map_folder(kSakae);
  return w;
}

}  // namespace

TEST_CASE("a made scenario has the shipped counts by default, each building used once", "[gis][scenario]") {
  const fais::World& w = sakae();
  fais::gis::ScenarioSpec spec;
  spec.seed = 4;
  const fais::Scenario s = fais::gis::make_scenario(w.map, w.scenario, spec);
  CHECK(s.fires.size() == w.scenario.fires.size());
  CHECK(s.refuges.size() == w.scenario.refuges.size());
  CHECK(s.hydrants.size() == w.scenario.hydrants.size());
  CHECK(s.count(fais::AgentKind::kFireBrigade) == w.scenario.count(fais::AgentKind::kFireBrigade));
  CHECK(s.count(fais::AgentKind::kFireStation) == 1);
  std::set<fais::EntityId> used;
  for (const auto& r : s.refuges) CHECK(used.insert(r.building).second);
  for (const auto g : s.gas_stations) CHECK(used.insert(g).second);
  for (const auto f : s.fires) {
    CHECK(w.map.building(f) != nullptr);
    CHECK(used.insert(f).second);
  }
  for (const auto& a : s.agents) {
    if (a.kind == fais::AgentKind::kFireStation) CHECK(used.insert(a.location).second);
    if (a.kind == fais::AgentKind::kFireBrigade) CHECK(w.map.road(a.location) != nullptr);
  }
  for (const auto h : s.hydrants) CHECK(w.map.road(h) != nullptr);
  // The same seed, the same scenario; another seed, other fires.
  CHECK(fais::gis::scenario_xml(fais::gis::make_scenario(w.map, w.scenario, spec)) == fais::gis::scenario_xml(s));
  spec.seed = 5;
  CHECK(fais::gis::make_scenario(w.map, w.scenario, spec).fires != s.fires);
}

TEST_CASE("a made scenario keeps its fires together and its brigades at the distance asked", "[gis][scenario]") {
  const fais::World& w = sakae();
  fais::gis::ScenarioSpec spec;
  spec.fires = 4;
  spec.fire_cluster_m = 60;
  spec.brigades = 20;
  spec.brigades_from_fire_m = std::pair{150.0, 300.0};
  const fais::Scenario s = fais::gis::make_scenario(w.map, w.scenario, spec);
  REQUIRE(s.fires.size() == 4);
  const fais::Point first = w.map.building(s.fires[0])->centroid;
  for (const auto f : s.fires) CHECK(fais::distance_mm(w.map.building(f)->centroid, first) <= 60000);
  REQUIRE(s.count(fais::AgentKind::kFireBrigade) == 20);
  for (const auto& a : s.agents) {
    if (a.kind != fais::AgentKind::kFireBrigade) continue;
    double nearest = 1e18;
    for (const auto f : s.fires) nearest = std::min(nearest, fais::distance_mm(w.map.road(a.location)->centroid, w.map.building(f)->centroid));
    CHECK(nearest >= 150000);
    CHECK(nearest <= 300000);
  }
}

TEST_CASE("a made scenario reads back as the gis reads it", "[gis][scenario]") {
  const fais::World& w = sakae();
  fais::gis::ScenarioSpec spec;
  spec.seed = 9;
  spec.gas_stations = 2;
  const fais::Scenario made = fais::gis::make_scenario(w.map, w.scenario, spec);
  const auto file = std::filesystem::temp_directory_path() / ("fais-made-scenario-" + std::to_string(::getpid()) + ".xml");
  std::ofstream(file) << fais::gis::scenario_xml(made);
  fais::gis::LoadOptions load;
  load.scenario = file;
  const fais::World back = fais::gis::load_map_folder(kSakae, load);
  std::filesystem::remove(file);
  CHECK(back.scenario.fires == made.fires);
  CHECK(back.scenario.hydrants == made.hydrants);
  CHECK(back.scenario.gas_stations == made.gas_stations);
  REQUIRE(back.scenario.refuges.size() == made.refuges.size());
  for (std::size_t i = 0; i < made.refuges.size(); ++i) CHECK(back.scenario.refuges[i].building == made.refuges[i].building);
  CHECK(back.scenario.agents == made.agents);  // brigade ids numbered as the reader numbers them
  CHECK_FALSE(back.scenario.fire_station_added);
}

TEST_CASE("asking a made scenario for more than the map holds names what is short", "[gis][scenario]") {
  const fais::World& w = sakae();
  fais::gis::ScenarioSpec spec;
  spec.refuges = 100000;
  CHECK_THROWS_WITH(fais::gis::make_scenario(w.map, w.scenario, spec), Catch::Contains("--refuges 100000"));
  spec.refuges = 1;
  spec.brigades_from_fire_m = std::pair{1e7, 2e7};
  CHECK_THROWS_WITH(fais::gis::make_scenario(w.map, w.scenario, spec), Catch::Contains("no road lies within"));
}

TEST_CASE("a made scenario starts its fires where it is told, and refuses a place that is no ordinary building", "[gis][scenario]") {
  const fais::World& w = sakae();
  fais::gis::ScenarioSpec spec;
  spec.fires = 3;
  spec.fire_cluster_m = 60;
  spec.refuges = 0;
  spec.gas_stations = 0;
  spec.fire_station = false;
  const fais::EntityId first = w.map.buildings[100].id;
  spec.fires_at = {first};
  const fais::Scenario s = fais::gis::make_scenario(w.map, w.scenario, spec);
  REQUIRE(s.fires.size() == 3);
  CHECK(s.fires[0] == first);
  const fais::Point at = w.map.building(first)->centroid;
  for (const auto f : s.fires) CHECK(fais::distance_mm(w.map.building(f)->centroid, at) <= 60'000);
  spec.fires_at = {w.map.roads[0].id};
  CHECK_THROWS_WITH(fais::gis::make_scenario(w.map, w.scenario, spec),
                    Catch::Contains("--fire-at " + std::to_string(w.map.roads[0].id)) && Catch::Contains("not an ordinary building"));
  spec.fires_at = {w.map.buildings[1].id, w.map.buildings[2].id, w.map.buildings[3].id, w.map.buildings[4].id};
  CHECK_THROWS_WITH(fais::gis::make_scenario(w.map, w.scenario, spec), Catch::Contains("4 buildings named, but --fires is 3"));
}
