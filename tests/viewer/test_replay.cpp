// fais::view_core on hand-made run folders over maps/test: fieryness at a cycle from the record's
// changes, the page's JSON (map, scores, fieryness, agents, missions, closures), and bad input.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <nlohmann/json.hpp>

#include "../unit/common/temp_dir.hpp"
#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/viewer/replay.hpp"

namespace {
using fais::kernel::BuildingChangeRow;
using fais::kernel::Recorded;
using fais::kernel::RunRecord;
using nlohmann::json;
namespace fs = std::filesystem;

const fs::path kTestMap = fs::path(FAIS_SOURCE_DIR) / "maps" / "test";

Recorded<BuildingChangeRow> change(int cycle, fais::EntityId building, int fieryness, double temperature_c = 100) {
  return {cycle, {building, fieryness, temperature_c}};
}

// A run folder as fais_run leaves it: run.json, run.sqlite with `cycles` cycles, one brigade report.
struct RunFolder {
  fais_test::TempDir dir{"view"};
  fais::World world = fais::gis::load_map_folder(kTestMap, fais::gis::LoadOptions{.scenario = {}, .seed = 7, .notes = {}, .warnings = {}});
  fais::EntityId brigade = fais::kNoEntity;
  fais::EntityId closed_road = fais::kNoEntity;

  explicit RunFolder(int cycles) {
    for (const auto& a : world.scenario.agents) {
      if (a.kind == fais::AgentKind::kFireBrigade) brigade = a.id;
    }
    closed_road = world.map.roads.front().id;
    fais_test::write_text(dir / "closures.cfg", "fais.traffic.closures: " + std::to_string(closed_road) + "@5\n");
    const json run = {{"map", {{"name", "test"}, {"dir", kTestMap.string()}}},
                      {"options", {{"seed", 7}, {"team", "fais"}, {"agents", {brigade}}}},
                      {"status", "complete"},
                      {"processes", {{{"name", "kernel"}, {"argv", {"kernel", "--closures", (dir / "closures.cfg").string()}}}}}};
    fais_test::write_text(dir / "run.json", run.dump());
    const json report = {{"agent", brigade},
                         {"targets", {{{"cycle", 1}, {"plan", "own fire"}, {"target", world.map.buildings[0].id}},
                                      {{"cycle", 3}, {"plan", "mission"}, {"target", world.map.buildings[1].id}}}}};
    fais_test::write_text(dir / ("agent_" + std::to_string(brigade) + ".json"), report.dump());

    RunRecord record = RunRecord::create(dir / "run.sqlite");
    const fais::EntityId b0 = world.map.buildings[0].id, b1 = world.map.buildings[1].id;
    for (int c = 1; c <= cycles; ++c) {
      record.begin_cycle(c);
      fais::kernel::CycleRow row;
      row.cycle = c;
      row.building_damage_score = 1.0 - 0.1 * c;
      row.buildings_on_fire = c;
      record.add_cycle(row);
      if (c == 1) record.add_building_change({b0, 1, 80});
      if (c == 2) record.add_building_change({b0, 1, 120});  // temperature only
      if (c == 3) record.add_building_change({b0, 3, 500});
      if (c == 3) record.add_building_change({b1, 2, 300});
      record.add_agent_state({brigade, world.map.roads.front().id, 1000 * c, 2000 * c, 10000, 0, 7000 - 1000 * c, "moving"});
      record.commit_cycle();
    }
    record.close();
  }
};

}  // namespace

TEST_CASE("viewer: fieryness at a cycle is each building's last change up to it", "[viewer]") {
  const std::vector<Recorded<BuildingChangeRow>> changes = {change(1, 10, 1), change(1, 11, 1), change(2, 10, 2),
                                                            change(4, 10, 8), change(4, 11, 5), change(5, 12, 1)};
  CHECK(fais::viewer::fieryness_at(changes, 0).empty());  // before any change everything is unburnt
  CHECK(fais::viewer::fieryness_at(changes, 1) == std::map<fais::EntityId, int>{{10, 1}, {11, 1}});
  CHECK(fais::viewer::fieryness_at(changes, 3) == std::map<fais::EntityId, int>{{10, 2}, {11, 1}});
  CHECK(fais::viewer::fieryness_at(changes, 4) == std::map<fais::EntityId, int>{{10, 8}, {11, 5}});
  CHECK(fais::viewer::fieryness_at(changes, 99) == std::map<fais::EntityId, int>{{10, 8}, {11, 5}, {12, 1}});
}

TEST_CASE("viewer: the page's JSON holds the map, the scores, fieryness changes, agents and missions", "[viewer]") {
  const RunFolder folder(4);
  const fais::viewer::Replay replay = fais::viewer::read_replay(folder.dir.path());
  const json j = fais::viewer::replay_json(replay);
  const fais::Map& map = folder.world.map;

  CHECK(j["run"]["map"] == "test");
  CHECK(j["run"]["cycles"] == 4);
  CHECK(j["extent"] == json{map.extent.x, map.extent.y});
  REQUIRE(j["buildings"].size() == map.buildings.size());
  REQUIRE(j["roads"].size() == map.roads.size());
  const auto& b = map.buildings[3];
  CHECK(j["buildings"][3]["id"] == b.id);
  REQUIRE(j["buildings"][3]["outline"].size() == 2 * b.apexes.size());
  CHECK(j["buildings"][3]["outline"][0] == b.apexes[0].x);
  CHECK(j["buildings"][3]["outline"][1] == b.apexes[0].y);

  CHECK(j["cycles"] == json{1, 2, 3, 4});
  REQUIRE(j["scores"].size() == 4);
  for (int i = 0; i < 4; ++i) CHECK(j["scores"][i].get<double>() == Approx(1.0 - 0.1 * (i + 1)));
  CHECK(j["on_fire"] == json{1, 2, 3, 4});

  // The temperature-only row of cycle 2 is left out.
  const fais::EntityId b0 = map.buildings[0].id, b1 = map.buildings[1].id;
  CHECK(j["fieryness"] == json{{1, b0, 1}, {3, b0, 3}, {3, b1, 2}});
  CHECK(fais::viewer::fieryness_at(replay.building_changes, 3) == std::map<fais::EntityId, int>{{b0, 3}, {b1, 2}});

  CHECK(j["closures"] == json{{{"road", folder.closed_road}, {"open_at", 5}}});

  const json* brigade = nullptr;
  for (const json& a : j["agents"]) {
    if (a["id"] == folder.brigade) brigade = &a;
  }
  REQUIRE(brigade != nullptr);
  CHECK((*brigade)["kind"] == "brigade");
  CHECK((*brigade)["controlled"] == true);
  REQUIRE((*brigade)["states"].size() == 4);
  CHECK((*brigade)["states"][1] == json{2, 2000, 4000, 5000, 10000, "moving"});
  CHECK((*brigade)["targets"] == json{{1, "own fire", b0}, {3, "mission", b1}});
  // The dump must stay valid JSON: NaN scores (SQL NULL) are written as null, not "nan".
  CHECK_NOTHROW(json::parse(j.dump()));
}

TEST_CASE("viewer: bad run folders give one line naming the place and the fault", "[viewer]") {
  fais_test::TempDir dir("view_bad");
  const auto message = [](const fs::path& folder) {
    try {
      fais::viewer::read_replay(folder);
    } catch (const fais::InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  SECTION("no such folder") {
    const auto m = message(dir / "nowhere");
    CHECK(m == (dir / "nowhere").string() + ": no such run folder");
  }
  SECTION("no run.json") {
    CHECK(message(dir.path()) == (dir / "run.json").string() + ": missing (not a run folder of fais run?)");
  }
  SECTION("no run.sqlite") {
    fais_test::write_text(dir / "run.json", "{}");
    CHECK(message(dir.path()) == (dir / "run.sqlite").string() + ": missing (the kernel recorded nothing)");
  }
  SECTION("run.json not JSON") {
    fais_test::write_text(dir / "run.json", "{not json");
    fais_test::write_text(dir / "run.sqlite", "");
    CHECK_THAT(message(dir.path()), Catch::StartsWith((dir / "run.json").string() + ": not JSON"));
  }
  SECTION("a map folder that is gone") {
    RunFolder folder(1);
    json run = json::parse(fais_test::read_text(folder.dir / "run.json"));
    run["map"]["dir"] = (dir / "no-map").string();
    fais_test::write_text(folder.dir / "run.json", run.dump());
    const auto m = message(folder.dir.path());
    CHECK_THAT(m, Catch::Contains((dir / "no-map").string()));
    CHECK_THAT(m, Catch::EndsWith("(the map of " + (folder.dir / "run.json").string() + ")"));
  }
  SECTION("run.sqlite that is not a record") {
    RunFolder folder(1);
    fs::remove(folder.dir / "run.sqlite");
    fais_test::write_text(folder.dir / "run.sqlite", "this is not a database");
    CHECK_THAT(message(folder.dir.path()), Catch::StartsWith((folder.dir / "run.sqlite").string()));
  }
}
