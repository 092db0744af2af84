// fais::sim_fire::IgnitionModel and the fire model's ignition step against the server's ignition
// simulator (rcrs-model.md 1.12) and its ignite rule (1.3). The Java figures below were printed by
// java.util.Random and java.util.Collections on OpenJDK 17 (the program is in the comments), so
// the shuffled order and the Poisson draws are the server's, not our reading of them.

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <vector>

#include "../common/input_error.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "fais/sim_fire/ignition.hpp"
#include "fais/sim_fire/java_random.hpp"

namespace {

using Catch::Matchers::Contains;
using fais::BuildingUse;
using fais::EntityId;
using fais::kNoEntity;
using namespace fais::sim_fire;
using fais_test::input_error_of;

constexpr int kSide = 10000;  // mm

fais::Building square(EntityId id, int x, int y, BuildingUse use = BuildingUse::kOrdinary) {
  fais::Building b;
  b.id = id, b.use = use;
  b.apexes = {{x, y}, {x + kSide, y}, {x + kSide, y + kSide}, {x, y + kSide}};
  for (std::size_t i = 0; i < 4; ++i) b.edges.push_back({b.apexes[i], b.apexes[(i + 1) % 4], kNoEntity});
  b.centroid = {x + kSide / 2, y + kSide / 2};
  b.area_m2 = 100, b.ground_area_m2 = 100;
  return b;
}

/// Ten buildings, ids 1..10, 100 m apart on a line: nothing spreads between them.
fais::World row_of_ten() {
  fais::World w;
  for (int i = 0; i < 10; ++i) w.map.buildings.push_back(square(i + 1, i * 100000, 0));
  w.map.reindex();
  return w;
}

IgnitionConfig random_only(double lambda) {
  IgnitionConfig c;
  c.random_lambda = lambda;
  return c;
}

int unburnt(std::size_t) { return 0; }

// jshell: var r = new Random(42); r.nextDouble()  and  var q = new Random(3); q.nextInt(500000003) x5
TEST_CASE("JavaRandom draws what java.util.Random draws", "[unit][sim_fire][ignition]") {
  JavaRandom doubles(42);
  REQUIRE(doubles.next_double() == 0.7275636800328681);
  JavaRandom ints(3);  // a bound that is not a power of two, so Java's rejection is in play
  std::vector<std::int32_t> drawn;
  for (int i = 0; i < 5; ++i) drawn.push_back(ints.next_int(500000003));
  REQUIRE(drawn == std::vector<std::int32_t>{69933725, 207763654, 152454210, 229262572, 144139128});
}

// Collections.shuffle(List.of(0..9) as ArrayList, new Random(42)) = [4, 6, 2, 1, 7, 9, 8, 5, 3, 0]
TEST_CASE("Random ignitions take the buildings in Collections.shuffle's order", "[unit][sim_fire][ignition]") {
  const fais::World world = row_of_ten();
  const IgnitionModel sut(world.map, world.scenario, random_only(0.5), 42);

  REQUIRE(sut.order() == std::vector<std::size_t>{4, 6, 2, 1, 7, 9, 8, 5, 3, 0});
  REQUIRE(sut.taken() == 0);
}

// PoissonGenerator(0.5, new Random(42)).nextValue() x20 = 1,0,0,1,0,0,0,2,1,0,0,0,1,0,1,0,1,0,1,2
TEST_CASE("Each cycle draws n ~ Poisson(lambda) of the next buildings, until none is left",
          "[unit][sim_fire][ignition]") {
  const fais::World world = row_of_ten();
  IgnitionModel sut(world.map, world.scenario, random_only(0.5), 42);
  const std::vector<int> kDraws{1, 0, 0, 1, 0, 0, 0, 2, 1, 0, 0, 0, 1, 0, 1, 0, 1, 0, 1, 2};

  std::vector<int> per_cycle;
  std::vector<EntityId> taken;
  for (int cycle = 1; cycle <= 20; ++cycle) {
    const auto drawn = sut.next_cycle(unburnt);
    per_cycle.push_back(static_cast<int>(drawn.size()));
    for (const Ignition& g : drawn) {
      REQUIRE(g.cause == IgnitionCause::kRandom);
      REQUIRE(g.source == kNoEntity);
      taken.push_back(g.building);
    }
  }

  // The draws sum to 11 over 20 cycles; the tenth building is the last there is.
  std::vector<int> expected = kDraws;
  expected.back() = 1;
  REQUIRE(per_cycle == expected);
  REQUIRE(taken == std::vector<EntityId>{5, 7, 3, 2, 8, 10, 9, 6, 4, 1});
  REQUIRE(sut.taken() == 10);
  REQUIRE(sut.next_cycle(unburnt).empty());
}

TEST_CASE("A lambda of zero draws nothing, ever", "[unit][sim_fire][ignition]") {
  const fais::World world = row_of_ten();
  IgnitionModel sut(world.map, world.scenario, random_only(0), 42);
  for (int cycle = 1; cycle <= 100; ++cycle) REQUIRE(sut.next_cycle(unburnt).empty());
}

/// A gas station (id 1) with its centroid at (5000, 5000) and buildings whose centroids are 49,
/// 50 and 51 m east of it.
fais::World gas_station_and_neighbours() {
  fais::World w;
  w.map.buildings = {square(1, 0, 0, BuildingUse::kGasStation), square(2, 49000, 0), square(3, 50000, 30000),
                     square(4, 51000, -30000)};
  // Move 3 and 4 back onto the station's row, keeping their outlines apart: only centroids count.
  w.map.buildings[2].centroid = {5000 + 50000, 5000};
  w.map.buildings[3].centroid = {5000 + 51000, 5000};
  w.map.reindex();
  w.scenario.gas_stations = {1};
  return w;
}

TEST_CASE("A gas station at fieryness 1 explodes once, over every building within the range",
          "[unit][sim_fire][ignition]") {
  const fais::World world = gas_station_and_neighbours();
  IgnitionConfig config;
  config.gas_station_range_mm = 50000;
  IgnitionModel sut(world.map, world.scenario, config, 42);
  int station_fieryness = 0;
  const auto fieryness = [&](std::size_t i) { return i == 0 ? station_fieryness : 0; };

  REQUIRE(sut.next_cycle(fieryness).empty());  // unburnt: nothing
  station_fieryness = 2;
  REQUIRE(sut.next_cycle(fieryness).empty());  // the server's test is fieryness == 1
  station_fieryness = 1;
  const auto explosion = sut.next_cycle(fieryness);
  std::vector<EntityId> hit;
  for (const Ignition& g : explosion) {
    REQUIRE(g.cause == IgnitionCause::kGasStation);
    REQUIRE(g.source == 1);
    hit.push_back(g.building);
  }
  REQUIRE(hit == std::vector<EntityId>{1, 2, 3});  // itself, 49 m and 50 m; not 51 m
  REQUIRE(sut.next_cycle(fieryness).empty());      // once per station
}

TEST_CASE("An ignition reaches the fire a cycle after it is drawn, and takes only where the server's rule lets it",
          "[unit][sim_fire][ignition]") {
  // Buildings 1..10 far apart; 1 burns from the scenario, 2 is a refuge (not inflammable), 3 is
  // watered cold (fieryness 4), the rest are unburnt. lambda 100 draws all ten at cycle 1.
  fais::World world = row_of_ten();
  world.map.buildings[1].use = BuildingUse::kRefuge;
  world.scenario.fires = {1};
  world.scenario.agents = {{900, fais::AgentKind::kFireBrigade, 3}};
  FireConfig config;
  config.ignition = random_only(100);
  FireModel sut(world, config, {}, 42);
  sut.add_extinguish({900, 3, 1000});

  const StepReport first = sut.step();
  REQUIRE(sut.building(3)->fieryness() == Fieryness::kWaterDamage);
  REQUIRE(sut.pending_ignitions().size() == 10);
  // Cycle 1 lists the scenario's fire (as of cycle 0) and no random one yet.
  REQUIRE(first.ignitions == std::vector<Ignition>{{0, 1, IgnitionCause::kScenario, kNoEntity}});

  const StepReport second = sut.step();
  std::vector<EntityId> random;
  for (const Ignition& g : second.ignitions) {
    REQUIRE(g.cycle == 2);
    if (g.cause == IgnitionCause::kRandom) random.push_back(g.building);
  }
  std::sort(random.begin(), random.end());
  // Not 1 (burning) nor 2 (a refuge); 3 (water-damaged) and the unburnt ones do.
  REQUIRE(random == std::vector<EntityId>{3, 4, 5, 6, 7, 8, 9, 10});
  REQUIRE(sut.building(4)->temperature_c() > 47);
  REQUIRE(sut.pending_ignitions().empty());
}

TEST_CASE("A gas station the scenario sets alight explodes at cycle 1 and ignites its neighbours at cycle 2",
          "[unit][sim_fire][ignition]") {
  fais::World world = gas_station_and_neighbours();
  world.scenario.fires = {1};
  FireConfig config;
  config.ignition.gas_station_range_mm = 50000;
  FireModel sut(world, config, {}, 42);

  sut.step();
  const StepReport second = sut.step();

  std::vector<Ignition> explosions;
  for (const Ignition& g : second.ignitions)
    if (g.cause == IgnitionCause::kGasStation) explosions.push_back(g);
  REQUIRE(explosions == std::vector<Ignition>{{2, 2, IgnitionCause::kGasStation, 1}, {2, 3, IgnitionCause::kGasStation, 1}});
  REQUIRE(sut.building(4)->fieryness() == Fieryness::kUnburnt);
}

TEST_CASE("fais.fire.ignition false leaves only the scenario's fires", "[unit][sim_fire][ignition]") {
  fais::World world = row_of_ten();
  FireConfig config;
  config.ignition = random_only(100);
  config.ignition.enabled = false;
  FireModel sut(world, config, {}, 42);
  for (int cycle = 1; cycle <= 5; ++cycle) REQUIRE(sut.step().ignitions.empty());
  REQUIRE(sut.ignition_model() == nullptr);
}

/// Every ignition of a run from cycle `from` on, by cycle.
std::vector<Ignition> ignitions_from(FireModel& model, int from, int to) {
  std::vector<Ignition> out;
  while (model.cycle() < to) {
    const StepReport r = model.step();
    if (r.cycle >= from) out.insert(out.end(), r.ignitions.begin(), r.ignitions.end());
  }
  return out;
}

TEST_CASE("A checkpoint restored mid-run gives the same ignitions after it", "[unit][sim_fire][ignition]") {
  // Fifty buildings 12 m apart in a row, so fires also spread; a gas station in the middle.
  fais::World world;
  for (int i = 0; i < 50; ++i)
    world.map.buildings.push_back(square(i + 1, i * 12000, 0, i == 25 ? BuildingUse::kGasStation : BuildingUse::kOrdinary));
  world.map.reindex();
  world.scenario.gas_stations = {26};
  world.scenario.fires = {3};
  FireConfig config;
  config.ignition.random_lambda = 0.5;
  config.ignition.gas_station_range_mm = 30000;
  FireModel straight(world, config, {}, 7);
  const std::vector<Ignition> expected = ignitions_from(straight, 9, 60);
  REQUIRE(std::count_if(expected.begin(), expected.end(), [](auto& g) { return g.cause == IgnitionCause::kRandom; }) > 3);

  FireModel before(world, config, {}, 7);
  ignitions_from(before, 1, 8);
  const std::string checkpoint = before.save();
  FireModel resumed(world, config, {}, 7);
  resumed.restore(checkpoint);

  REQUIRE(resumed.cycle() == 8);
  REQUIRE(std::vector<Ignition>(resumed.pending_ignitions().begin(), resumed.pending_ignitions().end()) ==
          std::vector<Ignition>(before.pending_ignitions().begin(), before.pending_ignitions().end()));
  REQUIRE(ignitions_from(resumed, 9, 60) == expected);

  FireConfig other = config;
  other.ignition.random_lambda = 0.25;
  FireModel elsewhere(world, other, {}, 7);
  REQUIRE_THAT(input_error_of([&] { elsewhere.restore(checkpoint); }), Contains("another map, config or seed"));
}

TEST_CASE("IgnitionConfig reads the server's keys and names a bad one", "[unit][sim_fire][ignition]") {
  fais::Config config;
  config.set("ignition.random.lambda", "0.05");
  config.set("ignition.gas_station.explosion.range", "40000");
  const IgnitionConfig read = IgnitionConfig::from(config);
  REQUIRE(read.random_lambda == 0.05);
  REQUIRE(read.gas_station_range_mm == 40000);
  REQUIRE(read.enabled);

  config.set("ignition.random.lambda", "-1");
  REQUIRE_THAT(input_error_of([&] { IgnitionConfig::from(config); }),
               Contains("ignition.random.lambda") && Contains("must be >= 0"));
}

}  // namespace
