// fais::transport's world codec in parts (gis/world_part): every building and road of a bundled map
// in parts under the size that fits one UDP datagram, reassembled into the same world, and a
// WorldAssembler that is complete only with every part.

#include <catch2/catch.hpp>

#include <filesystem>
#include <set>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/transport/world_codec.hpp"

namespace {

const fais::World& kobe() {
  static const fais::World world = fais::gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / "kobe");
  return world;
}

}  // namespace

TEST_CASE("world_parts packs every building and road of kobe once, each part under the size limit", "[transport][world_part]") {
  const fais::World& world = kobe();
  const auto parts = fais::transport::world_parts(world, "gis");
  // kobe's 757 buildings and 1602 roads are about half a megabyte serialized: several parts.
  REQUIRE(parts.size() > 3);
  std::set<fais::EntityId> ids;
  std::size_t buildings = 0, roads = 0;
  for (std::size_t i = 0; i < parts.size(); ++i) {
    INFO("part " << i);
    CHECK(parts[i].index() == i);
    CHECK(parts[i].count() == parts.size());
    CHECK(fais::msg::WorldPart::getCdrSerializedSize(parts[i]) <= fais::transport::kWorldPartBytes);
    for (const auto& b : parts[i].buildings()) CHECK(ids.insert(b.id()).second);
    for (const auto& r : parts[i].roads()) CHECK(ids.insert(r.id()).second);
    buildings += parts[i].buildings().size();
    roads += parts[i].roads().size();
  }
  CHECK(buildings == world.map.buildings.size());
  CHECK(roads == world.map.roads.size());

  // A smaller limit makes more parts of the same areas.
  CHECK(fais::transport::world_parts(world, "gis", 8 * 1024).size() > parts.size());
}

TEST_CASE("WorldAssembler is complete with every part, in any order, and rebuilds the same world", "[transport][world_part]") {
  const fais::World& world = kobe();
  const auto parts = fais::transport::world_parts(world, "gis");
  fais::transport::WorldAssembler assembler;
  assembler.add(fais::transport::ready_status(world, parts));
  assembler.add(fais::transport::map_info_to_wire(world, "gis"));
  assembler.add(fais::transport::scenario_to_wire(world.scenario, "gis"));
  // Backwards, and one part twice (a restarted gis): still incomplete until the last one.
  for (std::size_t i = parts.size(); i-- > 1;) {
    assembler.add(parts[i]);
    CHECK_FALSE(assembler.complete());
  }
  assembler.add(parts.back());
  CHECK_FALSE(assembler.complete());
  CHECK_THAT(assembler.progress(), Catch::Matchers::Contains("parts " + std::to_string(parts.size() - 1) + "/" + std::to_string(parts.size())));
  assembler.add(parts.front());
  REQUIRE(assembler.complete());
  const fais::World got = assembler.world();
  REQUIRE(got.map.buildings.size() == world.map.buildings.size());
  REQUIRE(got.map.roads.size() == world.map.roads.size());
  for (std::size_t i = 0; i < world.map.buildings.size(); ++i) CHECK(got.map.buildings[i] == world.map.buildings[i]);
  for (std::size_t i = 0; i < world.map.roads.size(); ++i) CHECK(got.map.roads[i] == world.map.roads[i]);
}

TEST_CASE("a world part whose index is not below its count is refused naming the topic", "[transport][world_part][bad-input]") {
  auto parts = fais::transport::world_parts(kobe(), "gis");
  parts[0].index(parts[0].count());
  fais::transport::WorldAssembler assembler;
  CHECK_THROWS_AS(assembler.add(parts[0]), fais::InputError);
  try {
    assembler.add(parts[0]);
  } catch (const fais::InputError& e) {
    CHECK_THAT(e.what(), Catch::Matchers::Contains("gis/world_part"));
  }
}

TEST_CASE("world_digest is the same for the same map folder and differs when one building differs", "[transport][digest]") {
  const fais::World& world = kobe();
  const fais::World again = fais::gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / "kobe");
  const std::uint64_t digest = fais::transport::world_digest(world);
  CHECK(fais::transport::world_digest(again) == digest);
  // What the gis announces is that digest: a forked agent compares its own copy with it.
  CHECK(fais::transport::ready_status(world, fais::transport::world_parts(world, "gis")).world_digest() == digest);

  fais::World taller = world;
  taller.map.buildings[10].floors += 1;
  CHECK(fais::transport::world_digest(taller) != digest);
  fais::World moved = world;
  moved.scenario.agents.front().location = moved.scenario.agents.back().location == moved.scenario.agents.front().location
                                                ? moved.map.roads.front().id
                                                : moved.scenario.agents.back().location;
  CHECK(fais::transport::world_digest(moved) != digest);
  CHECK(fais::transport::world_digest(fais::gis::load_map_folder(std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / "sakae")) != digest);
}
