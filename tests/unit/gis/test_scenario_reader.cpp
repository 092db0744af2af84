// fais::gis::read_scenario and ensure_fire_station: every bundled scenario against the test's own
// string scan of scenario.xml (scenario_scan.hpp) and maps/README.md's table; brigade ids, the
// fire station FAIS adds, and the kinds a fire-only world leaves out.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"
#include "scenario_scan.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::AgentKind;
using fais::BuildingUse;
using fais::EntityId;
using fais_test::bundled_scenario;
using fais_test::bundled_world;
using fais_test::kBundledMaps;

fais_test::ScannedScenario scan(const std::string& map) {
  return fais_test::scan_scenario(fais_test::map_dir(map) / "map" / "scenario.xml");
}

std::vector<EntityId> as_ids(const std::vector<long>& v) { return {v.begin(), v.end()}; }

/// The largest id of any node, edge or area, from the test's own GML scan.
long scanned_max_id(const fais_test::ScannedGml& gml) {
  long max_id = 0;
  for (const auto& [id, p] : gml.nodes) max_id = std::max(max_id, id);
  for (const auto& [id, e] : gml.edges) max_id = std::max(max_id, id);
  for (const auto& a : gml.areas) max_id = std::max(max_id, a.id);
  return max_id;
}

/// The building FAIS should make a fire station: ordinary, not on fire, centroid nearest the
/// middle of the extent, lowest id on a tie. Worked out here from the map after read_scenario.
EntityId expected_station(const fais::Map& map, const std::vector<EntityId>& fires) {
  EntityId best = fais::kNoEntity;
  double best_d = INFINITY;
  for (const fais::Building& b : map.buildings) {
    if (b.use != BuildingUse::kOrdinary || std::count(fires.begin(), fires.end(), b.id) > 0) continue;
    const double d = std::hypot(b.centroid.x - map.extent.x / 2.0, b.centroid.y - map.extent.y / 2.0);
    if (d < best_d || (d == best_d && b.id < best)) {
      best = b.id;
      best_d = d;
    }
  }
  return best;
}

TEST_CASE("read_scenario counts refuges, fires, hydrants, gas stations and brigades of every bundled map",
          "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& expected : kBundledMaps) {
    INFO("map " << expected.name);
    const fais_test::ScannedScenario scanned = scan(expected.name);

    const fais::Scenario& sut = bundled_scenario(expected.name).scenario;

    REQUIRE(sut.refuges.size() == expected.refuges);
    REQUIRE(sut.fires.size() == expected.fires);
    REQUIRE(sut.hydrants.size() == expected.hydrants);
    REQUIRE(sut.gas_stations.size() == expected.gas_stations);
    REQUIRE(sut.count(AgentKind::kFireBrigade) == expected.brigades);
    REQUIRE(sut.refuges.size() == scanned.count("refuge"));
    REQUIRE(sut.fires.size() == scanned.count("fire"));
    REQUIRE(sut.hydrants.size() == scanned.count("hydrant"));
    REQUIRE(sut.gas_stations.size() == scanned.count("gasstation"));
    REQUIRE(sut.count(AgentKind::kFireBrigade) == scanned.count("firebrigade"));
    REQUIRE(sut.count(AgentKind::kFireStation) == scanned.count("firestation"));
  }
}

TEST_CASE("read_scenario lists refuges, fires, hydrants and gas stations at the scanned locations in file order",
          "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais_test::ScannedScenario scanned = scan(m.name);
    constexpr int kDefaultCapacity = 1000;  // none of the bundled refuges sets one

    const fais::Scenario& sut = bundled_scenario(m.name).scenario;

    std::vector<EntityId> refuges;
    for (const fais::Refuge& r : sut.refuges) {
      refuges.push_back(r.building);
      REQUIRE(r.bed_capacity == kDefaultCapacity);
      REQUIRE(r.refill_capacity == kDefaultCapacity);
    }
    REQUIRE(refuges == as_ids(scanned.locations("refuge")));
    REQUIRE(sut.fires == as_ids(scanned.locations("fire")));
    REQUIRE(sut.hydrants == as_ids(scanned.locations("hydrant")));
    REQUIRE(sut.gas_stations == as_ids(scanned.locations("gasstation")));
  }
}

TEST_CASE("read_scenario marks refuges, gas stations and hydrants on the map's areas", "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais_test::ScannedScenario scanned = scan(m.name);
    const auto refuges = scanned.locations("refuge"), gas = scanned.locations("gasstation");
    const auto hydrants = scanned.locations("hydrant");
    const std::set<long> hydrant_set(hydrants.begin(), hydrants.end());
    constexpr int kGasImportance = 5;  // GisScenario
    constexpr int kFileImportance = 1;

    const fais::Map& sut = bundled_scenario(m.name).map;

    for (const fais::Building& b : sut.buildings) {
      INFO("building " << b.id);
      const bool refuge = std::count(refuges.begin(), refuges.end(), b.id) > 0;
      const bool gas_station = std::count(gas.begin(), gas.end(), b.id) > 0;
      const BuildingUse expected = refuge ? BuildingUse::kRefuge
                                   : gas_station ? BuildingUse::kGasStation
                                                 : BuildingUse::kOrdinary;
      REQUIRE(b.use == expected);
      REQUIRE(b.importance == (gas_station ? kGasImportance : kFileImportance));
    }
    std::size_t marked = 0;
    for (const fais::Road& r : sut.roads) {
      REQUIRE(r.hydrant == (hydrant_set.count(r.id) == 1));
      marked += r.hydrant;
    }
    REQUIRE(marked == hydrant_set.size());
  }
}

TEST_CASE("read_scenario numbers brigades from the map's largest id plus one, in file order",
          "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais_test::ScannedScenario scanned = scan(m.name);
    const auto locations = scanned.locations("firebrigade");
    const long first_id = scanned_max_id(fais_test::scanned_gml(m.name)) + 1;

    const fais_test::MapWithScenario& sut = bundled_scenario(m.name);

    std::vector<fais::AgentStart> brigades;
    for (const fais::AgentStart& a : sut.scenario.agents) {
      if (a.kind == AgentKind::kFireBrigade) brigades.push_back(a);
    }
    REQUIRE(brigades.size() == locations.size());
    for (std::size_t i = 0; i < brigades.size(); ++i) {
      INFO("brigade " << i);
      REQUIRE(brigades[i].id == first_id + static_cast<long>(i));
      REQUIRE(brigades[i].location == locations[i]);
      REQUIRE(sut.map.area(brigades[i].location) != nullptr);
      REQUIRE(sut.map.area(brigades[i].id) == nullptr);
    }
  }
}

TEST_CASE("read_scenario counts the kinds it leaves out and notes each once", "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais_test::ScannedScenario scanned = scan(m.name);
    std::map<std::string, int> expected;
    for (const std::string& kind : fais_test::ignored_kinds()) {
      if (scanned.count(kind) > 0) expected[kind] = static_cast<int>(scanned.count(kind));
    }

    const fais_test::MapWithScenario& sut = bundled_scenario(m.name);

    REQUIRE(sut.scenario.ignored == expected);
    REQUIRE(sut.notes.size() == expected.size());
    for (const auto& [kind, n] : expected) {
      const auto note = std::find_if(sut.notes.begin(), sut.notes.end(), [&](const std::string& s) {
        return s.find(" " + std::to_string(n) + " " + kind + " ") != std::string::npos;
      });
      REQUIRE(note != sut.notes.end());
      REQUIRE_THAT(*note, StartsWith((fais_test::map_dir(m.name) / "map" / "scenario.xml").string()));
    }
  }
}

TEST_CASE("read_scenario leaves out the test map's commented-out agents", "[unit][gis][scenario]") {
  // The file has 3 firebrigade and 12 civilian tags; 2 and 7 of them sit in a comment.
  constexpr std::size_t kBrigades = 1;
  constexpr int kCivilians = 5;

  const fais::Scenario& sut = bundled_scenario("test").scenario;

  REQUIRE(sut.count(AgentKind::kFireBrigade) == kBrigades);
  REQUIRE(sut.ignored.at("civilian") == kCivilians);
}

TEST_CASE("load_map_folder adds a fire station at the ordinary unignited building nearest the centre",
          "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const fais_test::MapWithScenario& before = bundled_scenario(m.name);
    REQUIRE(before.scenario.count(AgentKind::kFireStation) == 0);  // no bundled scenario has one
    const EntityId expected = expected_station(before.map, before.scenario.fires);

    const fais::World& sut = bundled_world(m.name);

    REQUIRE(sut.scenario.fire_station_added);
    REQUIRE(sut.scenario.count(AgentKind::kFireStation) == 1);
    REQUIRE(sut.scenario.agents.front() == fais::AgentStart{expected, AgentKind::kFireStation, expected});
    REQUIRE(sut.map.building(expected)->use == BuildingUse::kFireStation);
    REQUIRE_FALSE(before.scenario.fire_station_added);
  }
}

TEST_CASE("load_map_folder lists fire stations first, then brigades by id", "[unit][gis][scenario]") {
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);

    const fais::Scenario& sut = bundled_world(m.name).scenario;

    REQUIRE(sut.agents.size() == m.brigades + 1);
    REQUIRE(sut.agents.front().kind == AgentKind::kFireStation);
    for (std::size_t i = 2; i < sut.agents.size(); ++i) {
      REQUIRE(sut.agents[i].kind == AgentKind::kFireBrigade);
      REQUIRE(sut.agents[i - 1].id < sut.agents[i].id);
    }
  }
}

/// A row of square buildings along the x axis, 10 m apart, extent from 0,0 to the last corner.
fais::Map row_of_buildings(const std::vector<EntityId>& ids, const std::vector<std::int32_t>& centre_x_mm) {
  fais::Map map;
  map.name = "row";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    fais::Building b;
    b.id = ids[i];
    b.centroid = {centre_x_mm[i], 5'000};
    map.buildings.push_back(b);
  }
  map.extent = {100'000, 10'000};  // centre (50 m, 5 m)
  map.reindex();
  return map;
}

TEST_CASE("ensure_fire_station passes over a burning building and a refuge nearest the centre",
          "[unit][gis][scenario]") {
  // 1 sits on the centre and burns, 2 is a refuge 1 m off it, 3 is 5 m off, 4 is 20 m off.
  fais::Map map = row_of_buildings({1, 2, 3, 4}, {50'000, 51'000, 45'000, 70'000});
  map.building(2)->use = BuildingUse::kRefuge;
  fais::Scenario scenario;
  scenario.fires = {1};
  scenario.agents = {{100, AgentKind::kFireBrigade, 4}};
  constexpr EntityId kExpected = 3;
  std::vector<std::string> notes;

  fais::gis::ensure_fire_station(map, scenario, [&](const std::string& n) { notes.push_back(n); });

  REQUIRE(scenario.fire_station_added);
  REQUIRE(scenario.agents.size() == 2);
  REQUIRE(scenario.agents.front() == fais::AgentStart{kExpected, AgentKind::kFireStation, kExpected});
  REQUIRE(map.building(kExpected)->use == BuildingUse::kFireStation);
  REQUIRE(notes.size() == 1);
  REQUIRE_THAT(notes.front(), StartsWith("row:") && Contains("building 3"));
}

TEST_CASE("ensure_fire_station breaks a tie of distance by the lower id", "[unit][gis][scenario]") {
  // 7 and 5 are both 10 m from the centre; 5 has the lower id although it comes later.
  fais::Map map = row_of_buildings({7, 9, 5}, {40'000, 90'000, 60'000});
  std::sort(map.buildings.begin(), map.buildings.end(), [](auto& a, auto& b) { return a.id < b.id; });
  map.reindex();
  fais::Scenario scenario;
  constexpr EntityId kExpected = 5;

  fais::gis::ensure_fire_station(map, scenario);

  REQUIRE(scenario.agents.front().id == kExpected);
}

TEST_CASE("ensure_fire_station keeps a scenario's own fire station", "[unit][gis][scenario]") {
  fais::Map map = row_of_buildings({1, 2}, {50'000, 10'000});
  map.building(2)->use = BuildingUse::kFireStation;
  fais::Scenario scenario;
  scenario.agents = {{2, AgentKind::kFireStation, 2}};
  const fais::Map map_before = map;
  const std::vector<fais::AgentStart> kAgents = scenario.agents;

  fais::gis::ensure_fire_station(map, scenario);

  REQUIRE_FALSE(scenario.fire_station_added);
  REQUIRE(scenario.agents == kAgents);
  REQUIRE(map.buildings == map_before.buildings);
}

TEST_CASE("ensure_fire_station without an ordinary unignited building is an InputError naming the map",
          "[unit][gis][scenario]") {
  fais::Map map = row_of_buildings({1, 2}, {50'000, 10'000});
  map.building(2)->use = BuildingUse::kGasStation;
  fais::Scenario scenario;
  scenario.fires = {1};

  const std::string message = fais_test::input_error_of([&] { fais::gis::ensure_fire_station(map, scenario); });

  REQUIRE_THAT(message, StartsWith("row: ") && Contains("no fire station"));
}

/// The test map in a scratch folder with its scenario.xml replaced.
struct TestMapWithScenario {
  fais_test::TempDir dir;
  explicit TestMapWithScenario(const std::string& tag, const std::string& scenario_xml) : dir(tag) {
    std::filesystem::copy(fais_test::map_dir("test"), dir.path(), std::filesystem::copy_options::recursive);
    fais_test::write_text(dir / "map/scenario.xml", scenario_xml);
  }
};

TEST_CASE("read_scenario reads capacities, centres and a fire station of its own", "[unit][gis][scenario]") {
  // 255 is a building of the test map, 927 a road; 956, 957, 958 are buildings.
  const TestMapWithScenario fixture("scen_centres", R"(<?xml version="1.0" encoding="UTF-8"?>
<rcr:scenario xmlns:rcr="urn:roborescue:map:scenario">
  <rcr:firebrigade rcr:location="927"/>
  <rcr:refuge rcr:location="255" rcr:bedCapacity="75" rcr:refillCapacity="20"/>
  <rcr:firestation rcr:location="956"/>
  <rcr:policeoffice rcr:location="957"/>
  <rcr:ambulancecentre rcr:location="958"/>
  <rcr:firebrigade rcr:location="255"/>
</rcr:scenario>
)");
  const fais::Refuge kRefuge{255, 75, 20};
  const fais::Map& gml = fais_test::bundled_gml("test");
  const EntityId first_brigade = gml.max_id + 1;
  const std::vector<fais::AgentStart> kAgents{{956, AgentKind::kFireStation, 956},
                                              {first_brigade, AgentKind::kFireBrigade, 927},
                                              {first_brigade + 1, AgentKind::kFireBrigade, 255}};
  const std::map<std::string, int> kIgnored{{"ambulancecentre", 1}, {"policeoffice", 1}};

  const fais::World sut = fais::gis::load_map_folder(fixture.dir.path());

  REQUIRE(sut.scenario.refuges == std::vector<fais::Refuge>{kRefuge});
  REQUIRE(sut.scenario.agents == kAgents);
  REQUIRE(sut.scenario.ignored == kIgnored);
  REQUIRE_FALSE(sut.scenario.fire_station_added);
  REQUIRE(sut.map.building(956)->use == BuildingUse::kFireStation);
  REQUIRE(sut.map.building(957)->use == BuildingUse::kPoliceOffice);
  REQUIRE(sut.map.building(958)->use == BuildingUse::kAmbulanceCentre);
  REQUIRE(sut.map.building(255)->use == BuildingUse::kRefuge);
}

TEST_CASE("read_scenario accepts the scenario namespace as the default namespace", "[unit][gis][scenario]") {
  const TestMapWithScenario fixture("scen_default_ns", R"(<?xml version="1.0" encoding="UTF-8"?>
<scenario xmlns="urn:roborescue:map:scenario">
  <refuge location="255"/>
  <fire location="248"/>
  <hydrant location="927"/>
  <firebrigade location="927"/>
</scenario>
)");
  fais::Map map = fais_test::bundled_gml("test");
  const std::vector<EntityId> kFires{248};
  const std::vector<EntityId> kHydrants{927};

  const fais::Scenario sut = fais::gis::read_scenario(fixture.dir / "map/scenario.xml", map);

  REQUIRE(sut.refuges.size() == 1);
  REQUIRE(sut.fires == kFires);
  REQUIRE(sut.hydrants == kHydrants);
  REQUIRE(map.road(927)->hydrant);
  REQUIRE(sut.count(AgentKind::kFireBrigade) == 1);
}

}  // namespace
