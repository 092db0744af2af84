// fais::sim_fire::FireModel: the ResQ fire model's formulas against values worked out by hand
// (rcrs-model.md 1.2-1.10), the tank and extinguish rules (1.9), properties over whole runs
// (fuel, the energy account, burnt-out buildings, water), checkpoints, and spread on sakae.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/sim_fire/fire_model.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using fais::AgentKind;
using fais::BuildingUse;
using fais::EntityId;
using fais::Material;
using fais::Point;
using namespace fais::sim_fire;
using fais_test::input_error_of;
using fais_test::line_of;
using fais_test::TempDir;
using fais_test::write_text;

constexpr std::uint64_t kSeed = 42;
constexpr EntityId kBrigade = 900;
constexpr int kSide = 10000;  // mm: a 100 m^2 building
constexpr double kFuel100 = 720000;     // 2400 x 100 m^2 x 1 floor x 3 m
constexpr double kCapacity100 = 330;    // 1.1 x 300 m^3
constexpr double kIgnitedEnergy = 47 * 330 * 1.5;
constexpr double kJavaGaussian42[3] = {1.1419053154730547, 0.9194079489827879, -0.9498666368908959};  // Random(42)

fais::Building square(EntityId id, int x, int y, int side = kSide, BuildingUse use = BuildingUse::kOrdinary,
                      Material material = Material::kWood, int floors = 1) {
  fais::Building b;
  b.id = id, b.use = use, b.material = material, b.floors = floors;
  b.apexes = {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}};
  for (std::size_t i = 0; i < 4; ++i) b.edges.push_back({b.apexes[i], b.apexes[(i + 1) % 4], fais::kNoEntity});
  b.centroid = {x + side / 2, y + side / 2};
  b.area_m2 = static_cast<double>(side) * side / 1e6;
  b.ground_area_m2 = static_cast<int>(b.area_m2);
  return b;
}

fais::Road road(EntityId id, int x, int y, bool hydrant) {
  fais::Road r;
  r.id = id, r.hydrant = hydrant, r.centroid = {x + 2000, y + 2000};
  r.apexes = {{x, y}, {x + 4000, y}, {x + 4000, y + 4000}, {x, y + 4000}};
  return r;
}

fais::World world_of(std::vector<fais::Building> buildings, std::vector<EntityId> fires = {},
                     std::vector<fais::Road> roads = {}, std::vector<fais::AgentStart> agents = {}) {
  fais::World w;
  std::sort(buildings.begin(), buildings.end(), [](auto& a, auto& b) { return a.id < b.id; });
  w.map.buildings = std::move(buildings);
  w.map.roads = std::move(roads);
  w.map.reindex();
  w.scenario.fires = std::move(fires);
  w.scenario.agents = std::move(agents);
  return w;
}

fais::AgentStart brigade_at(EntityId id, EntityId area) { return {id, AgentKind::kFireBrigade, area}; }

/// A k x k block of 10 m buildings 2 m apart (ids 1..k*k, row by row), mixed materials and floors,
/// each radiating 20 % of its rays onto each of its 4 neighbours; a brigade stands in building 1.
fais::World block(int k, std::vector<EntityId> fires) {
  std::vector<fais::Building> bs;
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x) {
      const int i = y * k + x;
      bs.push_back(square(i + 1, 1000 + x * 12000, 1000 + y * 12000, kSide, BuildingUse::kOrdinary,
                          static_cast<Material>(i % 3), 1 + i % 2));
    }
  return world_of(std::move(bs), std::move(fires), {}, {brigade_at(kBrigade, 1)});
}
ViewFactors block_factors(int k) {
  ViewFactors v;
  v.targets.resize(static_cast<std::size_t>(k * k));
  for (int y = 0; y < k; ++y)
    for (int x = 0; x < k; ++x)
      for (const auto& [dx, dy] : {std::pair{0, -1}, {-1, 0}, {1, 0}, {0, 1}})
        if (x + dx >= 0 && x + dx < k && y + dy >= 0 && y + dy < k)
          v.targets[static_cast<std::size_t>(y * k + x)].push_back(
              {static_cast<std::uint32_t>((y + dy) * k + x + dx), 0.2});
  return v;
}

double magnitude(const BuildingEnergy& e) {
  return std::abs(e.before) + e.burnt + e.water + std::abs(e.air) + e.radiation_out + e.radiation_in +
         std::abs(e.after) + 1.0;
}

// ---- Config ------------------------------------------------------------------------------

TEST_CASE("FireConfig reads sakae's resq-fire.cfg", "[unit][sim_fire]") {
  const auto config = fais::Config::load(fs::path(FAIS_SOURCE_DIR) / "maps/sakae/config/resq-fire.cfg");

  const FireConfig sut = FireConfig::from(config);

  REQUIRE(sut.tank_maximum_l == 140000);
  REQUIRE(sut.initial_water_l == 140000);
  REQUIRE(sut.refuge_refill_l == 10000);
  REQUIRE(sut.hydrant_refill_l == 7000);
  REQUIRE(sut.max_distance_mm == 60000);
  REQUIRE(sut.max_water_per_cycle_l == 12000);
  REQUIRE(sut.material(Material::kWood).energy_per_m3 == 2400.0);
  REQUIRE(sut.material(Material::kSteel).capacity_per_m3 == 1.0);
  REQUIRE(sut.material(Material::kConcrete).capacity_per_m3 == 1.5);
  REQUIRE(sut.material(Material::kConcrete).ignition_c == 47.0);
  REQUIRE(sut.cell_size_mm == 5000);
  REQUIRE(sut.air_cell_heat_capacity == 0.004);
  REQUIRE(sut.air_to_building_flow == 0.0015);
  REQUIRE(sut.energy_loss == 0.86);
  REQUIRE(sut.radiation_coefficient == 0.011);
  REQUIRE(sut.water_thermal_capacity == 20);
  REQUIRE(sut.gamma == 0.2);
  REQUIRE(sut.burn_rate_average == 0.15);
  REQUIRE(sut.burn_rate_sd == 0.02);
  REQUIRE_FALSE(sut.refuge_inflammable);
  REQUIRE_FALSE(sut.fire_station_inflammable);
  REQUIRE_FALSE(sut.count_closing_wall);
  REQUIRE_FALSE(sut.independent_burn_rates);
}

TEST_CASE("FireConfig names the file, line and key of a bad value", "[unit][sim_fire]") {
  const TempDir dir("fire_config");
  const auto file = dir / "resq-fire.cfg";
  const auto [text, fault] = GENERATE(table<std::string, std::string>({
      {"resq-fire.energy_loss: 1.5", "resq-fire.energy_loss: must be <= 1, got 1.5"},
      {"resq-fire.wooden_capacity: 0", "resq-fire.wooden_capacity: must be > 0, got 0"},
      {"resq-fire.gamma: -0.1", "resq-fire.gamma: must be >= 0, got -0.1"},
      {"resq-fire.burn-rate-variance: nan", "resq-fire.burn-rate-variance: must be a finite number"},
      {"resq-fire.water_distance: -5", "resq-fire.water_distance: must be >= 0, got -5"},
      {"resq-fire.cell_size: 5000.5", "resq-fire.cell_size: expected an integer"},
      {"resq-fire.refuge_inflammable: maybe", "resq-fire.refuge_inflammable: expected true or false"},
  }));
  write_text(file, "# fire\nresq-fire.gamma: 0.2\n" + text + "\n");
  const auto config = fais::Config::load(file);

  const std::string message = input_error_of([&] { FireConfig::from(config); });

  REQUIRE_THAT(message, Contains(file.string() + ":" + std::to_string(line_of(file, text)) + ": " + fault));
}

// ---- Formulas by hand --------------------------------------------------------------------

TEST_CASE("A 100 m2 one-floor wooden building has fuel 720000, capacity 330 and 90 m2 of radiating wall",
          "[unit][sim_fire]") {
  const auto world = world_of({square(1, 0, 0)});
  FireConfig closing;
  closing.count_closing_wall = true;

  const FireModel sut(world, FireConfig{}, {}, kSeed);
  const FireModel with_closing_wall(world, closing, {}, kSeed);

  const BuildingState& b = sut.buildings()[0];
  REQUIRE(b.init_fuel == kFuel100);
  REQUIRE(b.fuel == kFuel100);
  REQUIRE(b.capacity == Approx(kCapacity100).epsilon(1e-15));
  REQUIRE(b.energy == 0);
  REQUIRE(b.total_wall_area_m2 == 90.0);  // 3 walls x 10 m x 3 m: the closing wall is not counted
  REQUIRE(with_closing_wall.buildings()[0].total_wall_area_m2 == 120.0);
  REQUIRE(b.cells.size() == 4);  // a 10 m square from (0,0) covers 2 x 2 whole 5 m cells
  for (const CellCover& c : b.cells) REQUIRE(c.cover == 1.0);
  REQUIRE(b.fieryness() == Fieryness::kUnburnt);
}

TEST_CASE("Ignition sets the energy to 1.5 times the ignition point, once, and never in a refuge",
          "[unit][sim_fire]") {
  auto sut = FireModel(world_of({square(1, 0, 0), square(2, 50000, 0, kSide, BuildingUse::kRefuge)}), {}, {}, kSeed);

  REQUIRE(sut.ignite(1));

  REQUIRE(sut.building(1)->energy == Approx(kIgnitedEnergy).epsilon(1e-15));
  REQUIRE(sut.building(1)->temperature_c() == Approx(70.5).epsilon(1e-15));
  REQUIRE(sut.building(1)->fieryness() == Fieryness::kHeating);
  REQUIRE_FALSE(sut.ignite(1));  // already on fire
  REQUIRE_FALSE(sut.ignite(2));  // refuges are not inflammable
  REQUIRE_FALSE(sut.ignite(99));
}

TEST_CASE("One burn step turns init fuel x T/1000 x g of fuel into energy", "[unit][sim_fire]") {
  const double g = GENERATE(0.15, 0.2);
  auto sut = FireModel(world_of({square(1, 0, 0)}, {1}), {}, {}, kSeed);
  sut.fix_burn_rate(g);
  const double expected = kFuel100 * 0.0705 * g;  // T = 70.5, all fuel left

  const StepReport report = sut.step();

  REQUIRE(report.energy.buildings[0].burnt == Approx(expected).epsilon(1e-12));
  REQUIRE(sut.building(1)->fuel == Approx(kFuel100 - expected).epsilon(1e-12));
  REQUIRE(sut.building(1)->prev_burned == Approx(expected).epsilon(1e-12));
}

TEST_CASE("The server's burn-rate draws are java.util.Random(seed)'s Gaussians for every building",
          "[unit][sim_fire]") {
  FireConfig server;
  server.independent_burn_rates = false;
  const auto world = world_of({square(1, 0, 0), square(2, 100000, 0)}, {1, 2});
  auto sut = FireModel(world, server, {}, kSeed);

  for (const double gaussian : kJavaGaussian42) {  // the second and third come from the polar pair
    const BuildingState b = *sut.building(1);
    const StepReport report = sut.step();

    const double g = gaussian * 0.02 + 0.15;
    const double expected = b.init_fuel * std::max(b.temperature_c() / 1000 * (b.fuel / b.init_fuel) * g, 0.005);
    REQUIRE(report.energy.buildings[0].burnt == Approx(expected).epsilon(1e-12));
    REQUIRE(report.energy.buildings[1].burnt == report.energy.buildings[0].burnt);
  }
}

TEST_CASE("FAIS's burn-rate streams differ between buildings and follow the seed", "[unit][sim_fire]") {
  const auto world = world_of({square(1, 0, 0), square(2, 100000, 0)}, {1, 2});
  const FireConfig independent = [] { FireConfig c; c.independent_burn_rates = true; return c; }();
  auto sut = FireModel(world, independent, {}, kSeed);
  auto same_seed = FireModel(world, independent, {}, kSeed);
  auto other_seed = FireModel(world, independent, {}, kSeed + 1);

  const StepReport report = sut.step();

  REQUIRE(report.energy.buildings[1].burnt != report.energy.buildings[0].burnt);
  REQUIRE(same_seed.step().energy.buildings[0].burnt == report.energy.buildings[0].burnt);
  REQUIRE(other_seed.step().energy.buildings[0].burnt != report.energy.buildings[0].burnt);
}

TEST_CASE("Burning never takes less than half a percent of the initial fuel, nor more than is left",
          "[unit][sim_fire]") {
  REQUIRE(burn_amount(47, kFuel100, kFuel100, 0.0) == Approx(kFuel100 * 0.005));
  REQUIRE(burn_amount(1000, 10, kFuel100, 0.15) == 10);
  REQUIRE(burn_amount(1000, 0, kFuel100, 0.15) == 0);
}

TEST_CASE("Water cooling removes 20 per litre from a burning building and a fifth of that otherwise",
          "[unit][sim_fire]") {
  constexpr double kHot = 1e6;
  REQUIRE(water_cooling(3000, kHot, 20).energy_removed == 60000);
  REQUIRE(water_cooling(3000, kHot, 20).water_used_l == 3000);
  REQUIRE(water_cooling(3000, kHot, 20 * 0.2).energy_removed == Approx(12000).epsilon(1e-15));
  const WaterCooling partial = water_cooling(3000, 30000, 20);  // needs only half the water
  REQUIRE(partial.energy_removed == 30000);
  REQUIRE(partial.water_used_l == 1500);
  REQUIRE(water_cooling(3000, 0, 20).water_used_l == 0);
}

TEST_CASE("A step cools a burning building by 60000 for 3000 l and a refuge by 12000", "[unit][sim_fire]") {
  // 1000 m^2 buildings keep far more energy than 3000 l can take; the refuge is a scenario fire,
  // which heats it although it can never burn (World.igniteGISFires).
  constexpr int kBig = 31623;  // mm: 1000 m^2
  auto sut = FireModel(world_of({square(1, 0, 0, kBig), square(2, 40000, 0, kBig, BuildingUse::kRefuge)}, {1, 2}, {},
                                {brigade_at(kBrigade, 1), brigade_at(kBrigade + 1, 2)}),
                       {}, {}, kSeed);
  sut.fix_burn_rate(0.15);
  sut.add_extinguish({kBrigade, 1, 3000});
  sut.add_extinguish({kBrigade + 1, 2, 3000});

  const StepReport report = sut.step();

  REQUIRE(report.energy.buildings[0].water == 60000);
  REQUIRE(report.energy.buildings[1].water == Approx(12000).epsilon(1e-15));
  REQUIRE(sut.building(1)->water_l == 0);
  REQUIRE(sut.building(2)->water_l == 0);
}

TEST_CASE("Fieryness follows temperature and fuel at the table's thresholds", "[unit][sim_fire]") {
  constexpr double kInit = 100, kHot = 47, kCold = 46.999;
  const auto f = [&](double t, double fuel, bool watered = false, bool inflammable = true) {
    return fieryness_of(t, 47, fuel, kInit, watered, inflammable);
  };
  REQUIRE(f(kHot, 100) == Fieryness::kHeating);
  REQUIRE(f(kHot, 66) == Fieryness::kHeating);
  REQUIRE(f(kHot, 65.99) == Fieryness::kBurning);
  REQUIRE(f(kHot, 33) == Fieryness::kBurning);
  REQUIRE(f(kHot, 32.99) == Fieryness::kInferno);
  REQUIRE(f(kHot, 0.01) == Fieryness::kInferno);
  REQUIRE(f(kHot, 0) == Fieryness::kBurntOut);
  REQUIRE(f(kCold, 100) == Fieryness::kUnburnt);
  REQUIRE(f(kCold, 100, true) == Fieryness::kWaterDamage);
  REQUIRE(f(kCold, 99.99) == Fieryness::kMinorDamage);
  REQUIRE(f(kCold, 66) == Fieryness::kMinorDamage);
  REQUIRE(f(kCold, 65.99) == Fieryness::kModerateDamage);
  REQUIRE(f(kCold, 33) == Fieryness::kModerateDamage);
  REQUIRE(f(kCold, 32.99) == Fieryness::kSevereDamage);
  REQUIRE(f(kCold, 0) == Fieryness::kBurntOut);
  REQUIRE(f(1000, 50, false, false) == Fieryness::kUnburnt);
}

TEST_CASE("Radiation emitted is (T+293)^4 x wall area x 0.011 x 5.6704e-8, capped at the energy",
          "[unit][sim_fire]") {
  constexpr double kAt500 = 395451064801.0 * 90 * 0.011 * 5.6704e-8;  // 793^4 = 395451064801

  REQUIRE(radiation_energy(500, 90, 0.011, 1e9) == Approx(kAt500).epsilon(1e-14));
  REQUIRE(radiation_energy(500, 90, 0.011, 1000) == 1000);
}

TEST_CASE("Radiation reaches another building by its view factor", "[unit][sim_fire]") {
  ViewFactors v;
  v.targets = {{{1, 0.25}}, {}};
  auto sut = FireModel(world_of({square(1, 0, 0), square(2, 100000, 0)}, {1}), {}, v, kSeed);

  const StepReport report = sut.step();

  const auto& e = report.energy.buildings;
  REQUIRE(e[0].radiation_out > 0);
  REQUIRE(e[1].radiation_in == Approx(0.25 * e[0].radiation_out).epsilon(1e-15));
  REQUIRE(e[0].radiation_in == 0);
}

// ---- Tanks and extinguish rules ----------------------------------------------------------

TEST_CASE("An extinguish request is rejected for each rule and counted by its reason", "[unit][sim_fire]") {
  FireConfig config;
  config.initial_water_l = 2000;
  const auto world = world_of({square(1, 0, 0), square(2, 200000, 0)}, {}, {road(20, 0, 20000, false)},
                              {brigade_at(kBrigade, 1)});
  auto sut = FireModel(world, config, {}, kSeed);
  const Point centroid = world.map.buildings[0].centroid;
  const auto [request, verdict] = GENERATE_COPY(table<ExtinguishRequest, ExtinguishVerdict>({
      {{kBrigade + 1, 1, 100}, ExtinguishVerdict::kUnknownBrigade},
      {{kBrigade, 20, 100}, ExtinguishVerdict::kNotABuilding},
      {{kBrigade, 1, 3001}, ExtinguishVerdict::kOverCycleSum},
      {{kBrigade, 1, 2500}, ExtinguishVerdict::kTankShort},
      {{kBrigade, 2, 100}, ExtinguishVerdict::kOutOfRange},
      {{kBrigade, 1, -10}, ExtinguishVerdict::kNegativeWater},
      {{kBrigade, 1, 2000}, ExtinguishVerdict::kAccepted},
  }));
  REQUIRE(sut.set_brigade_position(kBrigade, 1, centroid));
  REQUIRE_FALSE(sut.set_brigade_position(kBrigade + 1, 1, centroid));
  sut.add_extinguish(request);

  const StepReport report = sut.step();

  REQUIRE(report.extinguish.size() == 1);
  REQUIRE(report.extinguish[0].verdict == verdict);
  REQUIRE(sut.verdict_counts()[static_cast<std::size_t>(verdict)] == 1);
  const bool accepted = verdict == ExtinguishVerdict::kAccepted;
  REQUIRE(sut.brigade(kBrigade)->water_l == (accepted ? 0 : 2000));
  REQUIRE(sut.building(1)->water_l == (accepted ? 2000 : 0));  // cold: the water stays
  REQUIRE(sut.building(1)->fieryness() == (accepted ? Fieryness::kWaterDamage : Fieryness::kUnburnt));
  REQUIRE(report.brigades.size() == (accepted ? 1u : 0u));
}

TEST_CASE("The extinguish distance is measured from the brigade to the centroid, 50 m inclusive",
          "[unit][sim_fire]") {
  const auto world = world_of({square(1, 0, 0)}, {}, {}, {brigade_at(kBrigade, 1)});
  auto sut = FireModel(world, {}, {}, kSeed);
  const Point c = world.map.buildings[0].centroid;
  const int offset = GENERATE(50000, 50001);
  sut.set_brigade_position(kBrigade, 1, {c.x, c.y + offset});
  sut.add_extinguish({kBrigade, 1, 100});

  const StepReport report = sut.step();

  REQUIRE(report.extinguish[0].verdict ==
          (offset == 50000 ? ExtinguishVerdict::kAccepted : ExtinguishVerdict::kOutOfRange));
}

TEST_CASE("The per-cycle water sum applies per brigade and resets every cycle", "[unit][sim_fire]") {
  auto sut = FireModel(world_of({square(1, 0, 0)}, {}, {}, {brigade_at(kBrigade, 1)}), {}, {}, kSeed);
  sut.add_extinguish({kBrigade, 1, 2000});
  sut.add_extinguish({kBrigade, 1, 2000});

  const StepReport first = sut.step();
  sut.add_extinguish({kBrigade, 1, 2000});
  const StepReport second = sut.step();

  REQUIRE(first.extinguish[0].verdict == ExtinguishVerdict::kAccepted);
  REQUIRE(first.extinguish[1].verdict == ExtinguishVerdict::kOverCycleSum);
  REQUIRE(second.extinguish[0].verdict == ExtinguishVerdict::kAccepted);
  REQUIRE(sut.brigade(kBrigade)->water_l == 15000 - 4000);
}

TEST_CASE("Tanks refill up to the maximum at a hydrant for its lowest-id brigade and at a refuge not burning badly",
          "[unit][sim_fire]") {
  FireConfig config;
  config.initial_water_l = 10000;
  config.tank_maximum_l = 10600;
  config.refuge_refill_l = 500;
  config.refuge_inflammable = true;  // so the refuge can reach fieryness 3
  const auto world = world_of({square(1, 0, 0), square(2, 50000, 0, kSide, BuildingUse::kRefuge)}, {2},
                              {road(30, 0, 30000, true)},
                              {brigade_at(kBrigade + 1, 30), brigade_at(kBrigade, 30), brigade_at(kBrigade + 2, 2)});
  auto sut = FireModel(world, config, {}, kSeed);
  sut.fix_burn_rate(10);  // burns 70.5 % of the refuge's fuel in the first step

  const StepReport first = sut.step();
  // The heat of that is then all radiated (the emission exceeds the energy): severe damage.
  REQUIRE(sut.building(2)->fieryness() == Fieryness::kSevereDamage);
  const StepReport second = sut.step();

  REQUIRE(first.brigades.size() == 2);
  REQUIRE(sut.brigade(kBrigade)->water_l == 10600);  // 10000 + 400, then capped
  REQUIRE(sut.brigade(kBrigade + 1)->water_l == 10000);
  REQUIRE(sut.brigade(kBrigade + 2)->water_l == 10000 + 500);  // only in the first step
  REQUIRE(second.brigades.size() == 1);
}

// ---- Output API --------------------------------------------------------------------------

TEST_CASE("A step reports the buildings whose int temperature or fieryness changed", "[unit][sim_fire]") {
  auto sut = FireModel(world_of({square(1, 0, 0), square(2, 200000, 0)}, {1}), {}, {}, kSeed);

  const StepReport first = sut.step();
  const StepReport second = sut.step();

  REQUIRE(first.cycle == 1);
  REQUIRE(second.cycle == 2);
  REQUIRE(first.buildings.size() == 1);
  const BuildingChange& c = first.buildings[0];
  const BuildingState& b = *sut.building(1);
  REQUIRE(c.id == 1);
  REQUIRE(c.fieryness == Fieryness::kHeating);
  REQUIRE(second.buildings.size() == 1);
  REQUIRE(second.buildings[0].temperature_c == static_cast<int>(b.temperature_c()));
  REQUIRE(second.buildings[0].fuel_share == Approx(b.fuel / b.init_fuel));
  REQUIRE(c.fuel_share < 1.0);
}

TEST_CASE("summarise scores fieryness by floor area and importance", "[unit][sim_fire]") {
  auto big = square(2, 100000, 0, 17321);  // 300 m^2
  const auto world = world_of({square(1, 0, 0), big}, {1});
  const FireModel sut(world, {}, {}, kSeed);

  const CycleRow row = summarise(sut, world.map);

  REQUIRE(row.cycle == 0);
  REQUIRE(row.burning == 1);
  REQUIRE(row.burnt_out == 0);
  REQUIRE(row.damage_score == Approx((100 * 0.66 + 300 * 1.0) / 400));
  REQUIRE(row.burnt_area_ratio == Approx(0.25));
}

TEST_CASE("write_csv writes a header and one line per cycle", "[unit][sim_fire]") {
  const std::vector<CycleRow> rows = {{1, 2, 0, 0.25, 0.915, {7, 0, 0, 1}}, {2, 3, 1, 0.5, 0.5, {0, 1, 2, 3}}};
  std::ostringstream out;

  write_csv(out, rows);

  REQUIRE(out.str() ==
          "cycle,burning,burnt_out,burnt_area_ratio,damage_score,ignited_scenario,ignited_random,ignited_gas_station,"
          "ignited_spread\n1,2,0,0.250000,0.915000,7,0,0,1\n2,3,1,0.500000,0.500000,0,1,2,3\n");
}

// ---- Properties over whole runs ----------------------------------------------------------

TEST_CASE("Fuel never rises and the energy account balances every step", "[unit][sim_fire]") {
  const bool server_draws = GENERATE(false, true);
  FireConfig config;
  config.independent_burn_rates = !server_draws;
  auto sut = FireModel(block(5, {7, 19}), config, block_factors(5), kSeed);
  std::vector<double> fuel(25);

  for (int cycle = 1; cycle <= 150; ++cycle) {
    for (std::size_t i = 0; i < 25; ++i) fuel[i] = sut.buildings()[i].fuel;
    if (cycle % 10 == 0) sut.add_extinguish({kBrigade, 7, 1500});
    const StepReport report = sut.step();

    double scale = std::abs(report.energy.air_before) + std::abs(report.energy.air_after) + 1.0;
    for (std::size_t i = 0; i < 25; ++i) {
      const BuildingEnergy& e = report.energy.buildings[i];
      REQUIRE(sut.buildings()[i].fuel <= fuel[i]);
      REQUIRE(std::abs(e.residual()) <= 1e-12 * magnitude(e));
      REQUIRE(e.after == sut.buildings()[i].energy);
      scale += magnitude(e);
    }
    REQUIRE(std::abs(report.energy.total_residual()) <= 1e-12 * scale);
  }
  REQUIRE(sut.building(13)->fuel < sut.building(13)->init_fuel);  // the fire spread
}

TEST_CASE("A building with no fuel never ignites again", "[unit][sim_fire]") {
  auto sut = FireModel(block(3, {5}), {}, block_factors(3), kSeed);
  sut.fix_burn_rate(50);  // the centre burns out in its first step
  sut.step();
  REQUIRE(sut.building(5)->fuel == 0);
  sut.fix_burn_rate(std::nullopt);
  for (const EntityId neighbour : {2, 4, 6, 8}) REQUIRE(sut.ignite(neighbour));  // they keep heating it
  double hottest = 0;

  for (int cycle = 0; cycle < 100; ++cycle) {
    REQUIRE_FALSE(sut.ignite(5));
    sut.step();

    REQUIRE(sut.building(5)->fuel == 0);
    REQUIRE(sut.building(5)->prev_burned == 0);
    REQUIRE(sut.building(5)->fieryness() == Fieryness::kBurntOut);
    hottest = std::max(hottest, sut.building(5)->temperature_c());
  }
  REQUIRE(hottest >= 47);  // hot enough to burn, had it any fuel
}

TEST_CASE("More water never leaves a building hotter than less water", "[unit][sim_fire]") {
  auto base = FireModel(block(3, {1}), {}, block_factors(3), kSeed);

  for (int cycle = 0; cycle < 60; ++cycle) {
    double hotter = std::numeric_limits<double>::infinity();
    for (int water = 0; water <= 3000; water += 250) {
      FireModel sut = base;
      sut.add_extinguish({kBrigade, 1, water});
      sut.step();

      const double t = sut.building(1)->temperature_c();
      REQUIRE(t <= hotter);
      hotter = t;
    }
    base.step();
  }
}

// ---- Checkpoints -------------------------------------------------------------------------

TEST_CASE("A restored checkpoint continues exactly as the saved model", "[unit][sim_fire]") {
  const bool server_draws = GENERATE(false, true);
  FireConfig config;
  config.independent_burn_rates = !server_draws;
  const auto world = block(4, {6});
  auto sut = FireModel(world, config, block_factors(4), kSeed);
  for (int c = 0; c < 25; ++c) sut.step();
  sut.add_extinguish({kBrigade, 6, 500});  // queued requests are part of the state
  const TempDir dir("fire_checkpoint");
  sut.save_file(dir / "fire.ckpt");
  auto restored = FireModel(world, config, block_factors(4), kSeed);

  restored.restore_file(dir / "fire.ckpt");

  REQUIRE(restored.cycle() == 25);
  for (int c = 0; c < 40; ++c) {
    const StepReport a = sut.step();
    const StepReport b = restored.step();
    REQUIRE(a.buildings.size() == b.buildings.size());
    REQUIRE(a.extinguish.size() == b.extinguish.size());
  }
  for (std::size_t i = 0; i < 16; ++i) {
    REQUIRE(restored.buildings()[i].fuel == sut.buildings()[i].fuel);
    REQUIRE(restored.buildings()[i].energy == sut.buildings()[i].energy);
    REQUIRE(restored.buildings()[i].water_l == sut.buildings()[i].water_l);
  }
  REQUIRE(restored.save() == sut.save());
}

TEST_CASE("A corrupt, truncated or foreign checkpoint is refused and changes nothing", "[unit][sim_fire]") {
  const auto world = block(3, {1});
  auto source = FireModel(world, {}, block_factors(3), kSeed);
  source.step();
  std::string bytes = source.save();
  auto sut = FireModel(world, {}, block_factors(3), kSeed);
  const std::string before = sut.save();
  std::string flipped = bytes;
  flipped[flipped.size() / 2] ^= 0x10;
  const FireModel other_seed(world, {}, block_factors(3), kSeed + 1);

  REQUIRE_THAT(input_error_of([&] { sut.restore(flipped); }), Contains("checksum"));
  REQUIRE_THAT(input_error_of([&] { sut.restore(bytes.substr(0, bytes.size() - 9)); }), Contains("checkpoint"));
  REQUIRE_THAT(input_error_of([&] { sut.restore("nonsense"); }), Contains("not a FAIS fire checkpoint"));
  REQUIRE_THAT(input_error_of([&] { FireModel(other_seed).restore(bytes); }), Contains("another map"));
  REQUIRE(sut.save() == before);
}

// ---- Spread on sakae (needs the real view factors) -----------------------------------------

TEST_CASE("On sakae the scenario fires spread within 20 cycles and the burnt area only grows",
          "[unit][sim_fire]") {
  const fs::path dir = fs::path(FAIS_SOURCE_DIR) / "maps/sakae";
  const fais::World world = fais::gis::load_map_folder(dir);
  const fais::Config config = fais::gis::load_map_config(dir);
  const ViewFactors factors = load_or_compute(world.map, RadiationConfig::from(config), world.seed, {});
  REQUIRE(world.scenario.fires.size() == 7);
  auto sut = FireModel(world, FireConfig::from(config), factors, world.seed);  // its brigades stay idle
  const std::set<EntityId> fires(world.scenario.fires.begin(), world.scenario.fires.end());

  int first_spread = 0;
  std::vector<CycleRow> rows;
  for (int cycle = 1; cycle <= 300; ++cycle) {
    sut.step();
    rows.push_back(summarise(sut, world.map));
    for (const BuildingState& b : sut.buildings())
      if (!first_spread && !fires.count(b.id) && b.fieryness() >= Fieryness::kHeating) first_spread = cycle;
  }

  REQUIRE(first_spread >= 1);
  REQUIRE(first_spread <= 20);
  REQUIRE(rows[9].burnt_area_ratio < 0.1);
  for (std::size_t i = 1; i < rows.size(); ++i) REQUIRE(rows[i].burnt_area_ratio >= rows[i - 1].burnt_area_ratio);
  REQUIRE(rows.back().burnt_area_ratio > 0.3);
  REQUIRE(run_standalone(world, config, world.seed, 30, factors).back().burnt_area_ratio ==
          rows[29].burnt_area_ratio);
}

}  // namespace
