// An agent's world model (fais/agent/agent_world.hpp) on the hand-built grid (grid_map.hpp):
// its own senses, what it hears (newer news only), closed roads, and messages that do not decode.
#include <catch2/catch.hpp>

#include "../common/grid_map.hpp"
#include "fais/agent/agent_world.hpp"

namespace {

using namespace fais::agent;
using fais::EntityId;

constexpr EntityId kMe = 500;
constexpr EntityId kOther = 501;

fais::World grid_world() {
  fais::World w;
  w.map = fais_test::grid::grid_map();
  return w;
}

Sense sense_at(int cycle, EntityId position) {
  Sense s;
  s.cycle = cycle;
  s.self.id = kMe;
  s.self.position = position;
  s.self.water_l = 15000;
  return s;
}

HeardMessage said(EntityId from, const std::vector<Record>& records) { return HeardMessage{from, 0, encode(records)}; }

}  // namespace

TEST_CASE("what the agent sees becomes its belief and its news, what it hears replaces only older news", "[agent][world]") {
  const fais::World world = grid_world();
  AgentWorld me(world, kMe);
  Sense s = sense_at(5, 100);
  s.buildings.push_back({200, 2, 480.4});
  s.buildings.push_back({9999, 3, 900});  // not on the map: ignored
  me.update(s);
  REQUIRE(me.building(200) != nullptr);
  CHECK(me.building(200)->fieryness == 2);
  CHECK(me.building(200)->seen_by_me);
  CHECK(me.building(9999) == nullptr);
  CHECK(me.fires() == std::vector<EntityId>{200});
  REQUIRE(me.news().size() == 1);
  CHECK(std::get<FireReport>(me.news()[0]) == FireReport{200, 2, 480, 5});

  // Seen again unchanged: no news. Heard older: ignored. Heard newer: believed.
  Sense again = sense_at(6, 100);
  again.buildings.push_back({200, 2, 500});
  again.heard.push_back(said(kOther, {FireReport{200, 1, 100, 4}}));
  me.update(again);
  CHECK(me.news().empty());
  CHECK(me.building(200)->fieryness == 2);
  Sense later = sense_at(7, 100);
  later.heard.push_back(said(kOther, {FireReport{200, 5, 60, 7}, AgentReport{kOther, 104, 3000, 9000, 0, Activity::kExtinguishing, 200, 7}}));
  me.update(later);
  CHECK(me.building(200)->fieryness == 5);
  CHECK_FALSE(me.building(200)->seen_by_me);
  CHECK(me.fires().empty());
  REQUIRE(me.agents().contains(kOther));
  CHECK(me.agents().at(kOther).water_l == 3000);
  CHECK(me.messages_decoded() == 2);
}

TEST_CASE("a road seen closed is believed closed until the agent stands on it, its own voice and garbage are not news",
          "[agent][world]") {
  const fais::World world = grid_world();
  AgentWorld me(world, kMe);
  Sense s = sense_at(3, 100);
  s.blockades.push_back({7000, 101});
  s.heard.push_back(said(kMe, {FireReport{200, 3, 900, 3}}));                      // its own voice
  s.heard.push_back(HeardMessage{kOther, 1, {0x13, 0x37, 0x00}});                   // another team's bytes
  s.heard.push_back(said(kOther, {Mission{kMe, 200, 102, 20}, Mission{kOther, 200, 105, 20}}));
  me.update(s);
  CHECK(me.roads().at(101).state == RoadState::kClosed);
  CHECK(std::get<RoadReport>(me.news().at(0)) == RoadReport{101, RoadState::kClosed, 3});
  CHECK(me.building(200) == nullptr);
  CHECK(me.messages_dropped() == 1);
  REQUIRE(me.mission().has_value());
  CHECK(me.mission()->stand == 102);

  me.update(sense_at(4, 101));
  CHECK(me.roads().at(101).state == RoadState::kOpen);
  CHECK(std::get<RoadReport>(me.news().at(0)) == RoadReport{101, RoadState::kOpen, 4});
}
