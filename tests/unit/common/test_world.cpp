// fais::Map lookups, Building helpers and Scenario::count.

#include <catch2/catch.hpp>

#include "fais/core/world.hpp"

namespace {

using fais::AgentKind;
using fais::AreaEdge;
using fais::Building;
using fais::Map;
using fais::Road;

constexpr fais::EntityId kBuildingId = 7;
constexpr fais::EntityId kRoadId = 3;
constexpr fais::EntityId kUnknownId = 99;

Map small_map() {
  Map m;
  Building b;
  b.id = kBuildingId;
  m.buildings.push_back(b);
  Road r;
  r.id = kRoadId;
  m.roads.push_back(r);
  m.reindex();
  return m;
}

TEST_CASE("Map finds buildings and roads by id and nothing else", "[unit][world]") {
  const Map sut = small_map();

  REQUIRE(sut.building(kBuildingId) != nullptr);
  REQUIRE(sut.building(kBuildingId)->id == kBuildingId);
  REQUIRE(sut.road(kRoadId) != nullptr);
  REQUIRE(sut.road(kRoadId)->id == kRoadId);
  REQUIRE(sut.building(kRoadId) == nullptr);
  REQUIRE(sut.road(kBuildingId) == nullptr);
  REQUIRE(sut.area(kBuildingId) == sut.building(kBuildingId));
  REQUIRE(sut.area(kRoadId) == sut.road(kRoadId));
  REQUIRE(sut.area(kUnknownId) == nullptr);
}

TEST_CASE("Map lookup follows reindex after the areas are reordered", "[unit][world]") {
  Map sut = small_map();
  constexpr fais::EntityId kSecondBuilding = 5;
  Building extra;
  extra.id = kSecondBuilding;
  sut.buildings.insert(sut.buildings.begin(), extra);

  sut.reindex();

  REQUIRE(sut.building(kSecondBuilding) == &sut.buildings[0]);
  REQUIRE(sut.building(kBuildingId) == &sut.buildings[1]);
}

TEST_CASE("Building entrances lists each passable neighbour once, in edge order", "[unit][world]") {
  Building sut;
  constexpr fais::EntityId kFirst = 20;
  constexpr fais::EntityId kSecond = 10;
  sut.edges = {AreaEdge{{0, 0}, {1, 0}, kFirst}, AreaEdge{{1, 0}, {1, 1}, fais::kNoEntity},
               AreaEdge{{1, 1}, {0, 1}, kSecond}, AreaEdge{{0, 1}, {0, 0}, kFirst}};
  const std::vector<fais::EntityId> kExpected{kFirst, kSecond};

  const auto entrances = sut.entrances();

  REQUIRE(entrances == kExpected);
}

TEST_CASE("Building total area is ground area times floors", "[unit][world]") {
  Building sut;
  sut.ground_area_m2 = 120;
  sut.floors = 3;
  constexpr int kExpected = 360;

  const int total = sut.total_area_m2();

  REQUIRE(total == kExpected);
}

TEST_CASE("Scenario count tells fire stations from fire brigades", "[unit][world]") {
  fais::Scenario sut;
  sut.agents = {{1, AgentKind::kFireStation, 1}, {2, AgentKind::kFireBrigade, 3}, {4, AgentKind::kFireBrigade, 3}};
  constexpr std::size_t kStations = 1;
  constexpr std::size_t kBrigades = 2;

  REQUIRE(sut.count(AgentKind::kFireStation) == kStations);
  REQUIRE(sut.count(AgentKind::kFireBrigade) == kBrigades);
}

}  // namespace
