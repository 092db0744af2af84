// fais::viewer::LiveState, live mode's snapshot: pairing each cycle's world delta with its score
// (in either order, with a late join and a lost sample), the fieryness-change filter, the page's
// increments (/api/live?since=C) and its first load (/api/run); and the wire-to-state conversion
// of kernel/world_delta and kernel/score (fais::view_live), without DDS.
#include <catch2/catch.hpp>

#include <cmath>

#include <nlohmann/json.hpp>

#include "fais/gis/map_loader.hpp"
#include "fais/viewer/live.hpp"
#include "fais/viewer/live_state.hpp"

namespace {
using fais::viewer::LiveAgent;
using fais::viewer::LiveBuilding;
using fais::viewer::LiveDelta;
using fais::viewer::LiveScore;
using fais::viewer::LiveState;
using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kTestMap = fs::path(FAIS_SOURCE_DIR) / "maps" / "test";

fais::World test_world() {
  return fais::gis::load_map_folder(kTestMap, fais::gis::LoadOptions{.scenario = {}, .seed = 7, .notes = {}, .warnings = {}});
}

fais::EntityId first_brigade(const fais::World& world) {
  for (const auto& a : world.scenario.agents) {
    if (a.kind == fais::AgentKind::kFireBrigade) return a.id;
  }
  return fais::kNoEntity;
}

LiveScore score(int cycle) { return {cycle, 1.0 - 0.01 * cycle, cycle}; }

}  // namespace

TEST_CASE("viewer: live mode shows a cycle once its delta and its score both came, in either order", "[viewer][live]") {
  const fais::World world = test_world();
  const fais::EntityId b0 = world.map.buildings[0].id, b1 = world.map.buildings[1].id;
  const fais::EntityId brigade = first_brigade(world);
  REQUIRE(brigade != fais::kNoEntity);
  LiveState state(world, 17);
  CHECK_FALSE(state.newest());
  CHECK(state.since(-1)["live"]["state"] == "waiting");

  state.add(LiveDelta{1, {{b0, 1}}, {{brigade, 100, 200, 7000, 10000}}});
  CHECK_FALSE(state.newest());  // no score yet
  state.add(score(1));
  CHECK(state.newest() == 1);
  state.add(score(2));  // score first this time
  CHECK(state.newest() == 1);
  state.add(LiveDelta{2, {{b0, 1}, {b1, 0}}, {{brigade, 150, 200, 6500, 10000}}});  // b0: temperature only; b1: still unburnt
  CHECK(state.newest() == 2);
  state.add(LiveDelta{3, {{b0, 3}, {b1, 2}}, {{brigade, 150, 200, 6000, 0}}});
  state.add(score(3));
  state.add(score(2));  // a repeat of a shown cycle changes nothing
  CHECK(state.cycles() == std::vector<int>{1, 2, 3});
  CHECK(state.fieryness_at(1) == std::map<fais::EntityId, int>{{b0, 1}});
  CHECK(state.fieryness_at(3) == std::map<fais::EntityId, int>{{b0, 3}, {b1, 2}});

  const json all = state.since(-1);
  CHECK(all["cycles"] == json{1, 2, 3});
  REQUIRE(all["scores"].size() == 3);
  CHECK(all["scores"][2].get<double>() == Approx(0.97));
  CHECK(all["on_fire"] == json{1, 2, 3});
  CHECK(all["fieryness"] == json{{1, b0, 1}, {3, b0, 3}, {3, b1, 2}});
  CHECK(all["states"] == json{{1, brigade, 100, 200, 7000, 10000, ""}, {2, brigade, 150, 200, 6500, 10000, ""},
                              {3, brigade, 150, 200, 6000, 0, "dead"}});
  CHECK(all["live"]["state"] == "running");
  CHECK(all["live"]["newest"] == 3);
  CHECK(all["live"]["first"] == 1);
  CHECK(all["live"]["joined_late"] == false);
  CHECK(all["live"]["last_cycle"].is_null());

  const json news = state.since(2);
  CHECK(news["cycles"] == json{3});
  CHECK(news["fieryness"] == json{{3, b0, 3}, {3, b1, 2}});
  CHECK(news["states"].size() == 1);
  CHECK(state.since(3)["cycles"].empty());

  state.set_last_cycle(40);
  state.set_controlled(brigade);
  state.set_ended();
  const json end = state.since(3);
  CHECK(end["live"]["state"] == "ended");
  CHECK(end["live"]["last_cycle"] == 40);
  CHECK(end["controlled"] == json{brigade});
}

TEST_CASE("viewer: live mode drops what a late join or a lost sample leaves incomplete", "[viewer][live]") {
  const fais::World world = test_world();
  const fais::EntityId b0 = world.map.buildings[0].id;
  LiveState state(world, 3);

  SECTION("joined between cycle 5's delta and its score: cycle 6 is the first shown") {
    state.add(score(5));
    state.add(LiveDelta{6, {{b0, 2}}, {}});
    CHECK_FALSE(state.newest());
    state.add(score(6));
    CHECK(state.cycles() == std::vector<int>{6});
    const json j = state.since(-1);
    CHECK(j["live"]["joined_late"] == true);
    CHECK(j["live"]["first"] == 6);
    CHECK(j["fieryness"] == json{{6, b0, 2}});
  }
  SECTION("a score that never comes: the cycle waits, then shows with a null score") {
    state.add(LiveDelta{1, {}, {}});
    state.add(score(1));
    state.add(LiveDelta{2, {{b0, 1}}, {}});  // its score is lost
    for (int c = 3; c < 3 + LiveState::kGiveUpAfter - 1; ++c) {
      state.add(LiveDelta{c, {}, {}});
      state.add(score(c));
    }
    CHECK(state.newest() == 1);  // cycle 2 may still complete
    const int c = 2 + LiveState::kGiveUpAfter;
    state.add(LiveDelta{c, {}, {}});
    state.add(score(c));
    CHECK(state.newest() == c);
    const json j = state.since(1);
    CHECK(j["cycles"].front() == 2);
    CHECK(j["scores"].front().is_null());
    CHECK(j["fieryness"] == json{{2, b0, 1}});
    state.add(score(2));  // too late: ignored
    CHECK(state.since(1)["scores"].front().is_null());
  }
  SECTION("a delta that never comes: the cycle is left out") {
    state.add(LiveDelta{1, {}, {}});
    state.add(score(1));
    state.add(score(2));  // its delta is lost
    for (int c = 3; c < 3 + LiveState::kGiveUpAfter; ++c) {
      state.add(LiveDelta{c, {}, {}});
      state.add(score(c));
    }
    CHECK(state.cycles() == std::vector<int>{1, 3, 4, 5});
  }
}

TEST_CASE("viewer: live mode's first load has the replay's keys", "[viewer][live]") {
  const fais::World world = test_world();
  const fais::EntityId brigade = first_brigade(world);
  LiveState state(world, 9);
  state.set_controlled(brigade);
  state.add(LiveDelta{1, {{world.map.buildings[0].id, 1}}, {{brigade, 1, 2, 3, 4}, {999999, 0, 0, 0, 0}}});  // 999999: not in the scenario
  state.add(score(1));
  const json j = state.run_json();
  CHECK(j["run"]["live"] == true);
  CHECK(j["run"]["map"] == "test");
  CHECK(j["run"]["domain"] == 9);
  CHECK(j["run"]["cycles"] == 1);
  CHECK(j["extent"] == json{world.map.extent.x, world.map.extent.y});
  CHECK(j["buildings"].size() == world.map.buildings.size());
  CHECK(j["roads"].size() == world.map.roads.size());
  CHECK(j["closures"].empty());
  CHECK(j["cycles"] == json{1});
  CHECK(j["fieryness"] == json{{1, world.map.buildings[0].id, 1}});
  CHECK(j["live"]["state"] == "running");
  REQUIRE(j["agents"].size() == world.scenario.agents.size());
  bool found = false;
  for (const json& a : j["agents"]) {
    CHECK(a["targets"].empty());
    if (a["id"] != brigade) continue;
    found = true;
    CHECK(a["controlled"] == true);
    CHECK(a["states"] == json{{1, 1, 2, 3, 4, ""}});
  }
  CHECK(found);
  CHECK_NOTHROW(json::parse(j.dump()));
}

TEST_CASE("viewer: kernel/world_delta and kernel/score become live cycles", "[viewer][live]") {
  fais::msg::WorldDelta delta;
  delta.header().cycle(12);
  fais::msg::BuildingState b;
  b.id(250);
  b.fieryness(3);
  b.temperature_c(600);
  delta.buildings().push_back(b);
  fais::msg::AgentState a;
  a.id(256);
  a.location().x(1234);
  a.location().y(5678);
  a.water_l(4000);
  a.hp(9000);
  delta.agents().push_back(a);
  const LiveDelta d = fais::viewer::live_delta(delta);
  CHECK(d.cycle == 12);
  REQUIRE(d.buildings.size() == 1);
  CHECK(d.buildings[0].id == 250);
  CHECK(d.buildings[0].fieryness == 3);
  REQUIRE(d.agents.size() == 1);
  CHECK(d.agents[0].id == 256);
  CHECK(d.agents[0].x == 1234);
  CHECK(d.agents[0].y == 5678);
  CHECK(d.agents[0].water_l == 4000);
  CHECK(d.agents[0].hp == 9000);

  fais::msg::Score s;
  s.header().cycle(12);
  s.building_damage_score(0.875);
  s.buildings_on_fire(4);
  const LiveScore l = fais::viewer::live_score(s);
  CHECK(l.cycle == 12);
  CHECK(l.building_damage_score == 0.875);
  CHECK(l.buildings_on_fire == 4);
}
