// The fire simulator's defaults are the server's rules (rcrs-model.md 1.5, 1.8, 9): each FAIS
// switch is off when the config says nothing, and on a small hand-built map where the server's rule
// and the switch disagree, the default gives the server's outcome. Shared walls (ignore-touching-
// walls, inner-face-wins), the burn-rate draw (independent-burn-rates), the closing wall
// (count-closing-wall), and the retired key fais.fire.same-gaussian-for-all.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/core/world.hpp"
#include "fais/sim_fire/fire_model.hpp"
#include "fais/sim_fire/view_factors.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::EntityId;
using fais::Point;
using namespace fais::sim_fire;

constexpr std::uint64_t kSeed = 42;

fais::Building building(EntityId id, std::vector<Point> apexes) {
  fais::Building b;
  b.id = id;
  b.apexes = std::move(apexes);
  const std::size_t n = b.apexes.size();
  for (std::size_t i = 0; i < n; ++i) b.edges.push_back({b.apexes[i], b.apexes[(i + 1) % n], fais::kNoEntity});
  b.area_m2 = std::abs(fais::signed_area_mm2(b.apexes)) / 1e6;
  b.ground_area_m2 = static_cast<int>(b.area_m2);
  const fais::Centroid c = fais::centroid(b.apexes);
  b.centroid = {static_cast<std::int32_t>(std::lround(c.x)), static_cast<std::int32_t>(std::lround(c.y))};
  return b;
}

fais::Building square(EntityId id, int x, int y, int side) {
  return building(id, {{x, y}, {x + side, y}, {x + side, y + side}, {x, y + side}});
}

fais::World world_of(std::vector<fais::Building> buildings, std::vector<EntityId> fires = {}) {
  fais::World w;
  std::sort(buildings.begin(), buildings.end(), [](auto& a, auto& b) { return a.id < b.id; });
  w.map.name = "hand-built";
  w.map.buildings = std::move(buildings);
  w.map.reindex();
  w.scenario.fires = std::move(fires);
  return w;
}

fais::Config config_with(const std::string& key, const std::string& value) {
  fais::Config c;
  c.set(key, value);
  return c;
}

double fraction(const ViewFactors& vf, std::uint32_t source, std::uint32_t target) {
  for (const auto& t : vf.targets[source])
    if (t.building == target) return t.fraction;
  return 0;
}

// Two quadrilaterals sharing a slanted wall (30000,0)-(36001,17003): A's second side, B's closing
// side. Slanted so that a ray's start on one copy is not exactly on the other (rounding), which is
// where the server's rules and FAIS's switches part; a third building C stands clear of both,
// across a 10 m gap beyond B.
fais::Map shared_wall_map() {
  return world_of({building(1, {{0, 0}, {30000, 0}, {36001, 17003}, {0, 17003}}),
                   building(2, {{30000, 0}, {60000, 0}, {60000, 17003}, {36001, 17003}}),
                   square(3, 70000, 0, 17003)})
      .map;
}
constexpr double kRayRate = 0.25;  // 1 ray per 4 mm: ~30000 rays per building, well under a second
/// What the rounding adds must stand clear of the sampling noise (standard error ~0.002 here).
constexpr double kClearly = 0.005;

/// The shared-wall map's view factors under the server's radiation rules and with one switch on.
struct RadiationPair {
  RadiationConfig server, fais_switch;
  ViewFactors by_server, by_switch;
};
RadiationPair compare_radiation(const char* key) {
  const fais::Map map = shared_wall_map();
  RadiationPair p{RadiationConfig::from(fais::Config{}), RadiationConfig::from(config_with(key, "true")), {}, {}};
  p.server.ray_rate = p.fais_switch.ray_rate = kRayRate;
  p.by_server = compute_view_factors(map, p.server, kSeed);
  p.by_switch = compute_view_factors(map, p.fais_switch, kSeed);
  return p;
}

// ---- ignore-touching-walls ------------------------------------------------------------------------

TEST_CASE("ignore-touching-walls is off by default: a ray leaving a shared wall can stop on the neighbour's copy",
          "[unit][sim_fire][server_defaults]") {
  // Server: any hit at distance > 0 counts, so a ray leaving A's copy of the shared wall back into A
  // hits B's copy at a distance of rounding noise about half the time: B receives rays that, with
  // the switch (hits nearer than 1 mm ignored), cross into A and end as A's self hits. The same holds
  // from B to A. Rays into the other building end on it either way, and C (clear of both) is
  // unaffected by where a shared wall's rays stop.
  const auto [server, fais_switch, by_server, by_switch] = compare_radiation("fais.fire.ignore-touching-walls");

  REQUIRE_FALSE(server.ignore_touching_walls);
  REQUIRE(fais_switch.ignore_touching_walls);
  REQUIRE(server.inner_face_wins == fais_switch.inner_face_wins);

  INFO("A->B server " << fraction(by_server, 0, 1) << ", switch " << fraction(by_switch, 0, 1));
  INFO("B->A server " << fraction(by_server, 1, 0) << ", switch " << fraction(by_switch, 1, 0));
  REQUIRE(by_server.rays == by_switch.rays);
  REQUIRE(fraction(by_server, 0, 1) > fraction(by_switch, 0, 1) + kClearly);
  REQUIRE(fraction(by_server, 1, 0) > fraction(by_switch, 1, 0) + kClearly);
  // What the shared wall's rays can give at most: half of them (those into A), of all of A's rays.
  const double shared_rays = std::ceil(std::hypot(6001.0, 17003.0) * kRayRate);
  REQUIRE(fraction(by_server, 0, 1) - fraction(by_switch, 0, 1) <= shared_rays / 2 / by_server.rays[0] + kClearly);
}

// ---- inner-face-wins ------------------------------------------------------------------------------

TEST_CASE("inner-face-wins is off by default: a ray from inside reaching a shared wall goes to the nearer copy",
          "[unit][sim_fire][server_defaults]") {
  // A ray crossing A towards the shared wall hits A's copy and B's copy at distances that differ by
  // rounding only. Server: the nearer wins, so B gets about half of them. Switch: A's copy, met from
  // A's inside, wins and the ray is A's self hit. So A gives B more by default.
  const auto [server, fais_switch, by_server, by_switch] = compare_radiation("fais.fire.inner-face-wins");

  REQUIRE_FALSE(server.inner_face_wins);
  REQUIRE(fais_switch.inner_face_wins);
  REQUIRE(server.ignore_touching_walls == fais_switch.ignore_touching_walls);

  INFO("A->B server " << fraction(by_server, 0, 1) << ", switch " << fraction(by_switch, 0, 1));
  INFO("B->A server " << fraction(by_server, 1, 0) << ", switch " << fraction(by_switch, 1, 0));
  REQUIRE(fraction(by_server, 0, 1) > fraction(by_switch, 0, 1) + kClearly);
  REQUIRE(fraction(by_server, 1, 0) > fraction(by_switch, 1, 0) + kClearly);
  // Only rays that reach the shared wall change: what C receives from A's far side is the same.
  REQUIRE(fraction(by_server, 2, 1) == Approx(fraction(by_switch, 2, 1)).margin(kClearly));
}

// ---- independent-burn-rates -------------------------------------------------------------------------

/// Two identical 10 m wooden squares 100 m apart, both scenario fires, with small unburnt corner
/// buildings far away so that neither burning square lies at the air grid's edge: for the first
/// steps each square sees exactly the same air, and only the burn-rate draws can tell them apart.
fais::World twin_fires() {
  return world_of({square(1, 0, 0, 1000), square(2, 50000, 100000, 10000), square(3, 150000, 100000, 10000),
                   square(4, 199000, 199000, 1000)},
                  {2, 3});
}

TEST_CASE("independent-burn-rates is off by default: two identical fires burn identically",
          "[unit][sim_fire][server_defaults]") {
  // Server: every building replays the one java.util.Random(seed) Gaussian sequence, so two
  // buildings that start burning in the same cycle draw the same g every step.
  constexpr int kSteps = 8;  // the air between them (20 cells) is not bridged this soon
  const FireConfig server = FireConfig::from(fais::Config{});
  const FireConfig fais_switch = FireConfig::from(config_with("fais.fire.independent-burn-rates", "true"));
  REQUIRE_FALSE(server.independent_burn_rates);
  REQUIRE(fais_switch.independent_burn_rates);
  const fais::World world = twin_fires();
  FireModel by_server(world, server, {}, kSeed);
  FireModel by_switch(world, fais_switch, {}, kSeed);

  std::vector<double> server_fuel[2], switch_fuel[2], server_burnt[2];
  for (int s = 0; s < kSteps; ++s) {
    const StepReport r = by_server.step();
    by_switch.step();
    for (int k = 0; k < 2; ++k) {
      server_fuel[k].push_back(by_server.buildings()[1 + k].fuel);
      switch_fuel[k].push_back(by_switch.buildings()[1 + k].fuel);
      server_burnt[k].push_back(r.energy.buildings[1 + k].burnt);
    }
  }

  for (int s = 0; s < kSteps; ++s) REQUIRE(server_burnt[0][s] > 0);  // both burn every step
  REQUIRE(server_fuel[0] == server_fuel[1]);                        // bit for bit
  REQUIRE(server_burnt[0] == server_burnt[1]);
  REQUIRE(by_server.buildings()[1].energy == by_server.buildings()[2].energy);
  // Own streams: they part from the first step.
  REQUIRE(switch_fuel[0][0] != switch_fuel[1][0]);
  REQUIRE(switch_fuel[0] != switch_fuel[1]);
  // And the server's sequence is not one of FAIS's per-building streams.
  REQUIRE(server_fuel[0][0] != switch_fuel[0][0]);
  REQUIRE(server_fuel[0][0] != switch_fuel[1][0]);
}

// ---- count-closing-wall ------------------------------------------------------------------------------

TEST_CASE("count-closing-wall is off by default: the closing wall radiates nothing", "[unit][sim_fire][server_defaults]") {
  // Server: totalWallArea sums the walls apex i -> i+1 only, so a 10 m square radiates from 3 x 10 m
  // x 3 m = 90 m^2, not 120 m^2; everything else in the step is the same, so the energy radiated is
  // exactly three quarters of the switch's.
  const FireConfig server = FireConfig::from(fais::Config{});
  const FireConfig fais_switch = FireConfig::from(config_with("fais.fire.count-closing-wall", "true"));
  REQUIRE_FALSE(server.count_closing_wall);
  REQUIRE(fais_switch.count_closing_wall);
  const fais::World world = world_of({square(1, 0, 0, 10000), square(2, 30000, 0, 10000)}, {1});
  ViewFactors factors;
  factors.targets = {{{1, 0.1}}, {{0, 0.1}}};
  factors.rays = {100, 100};
  FireModel by_server(world, server, factors, kSeed);
  FireModel by_switch(world, fais_switch, factors, kSeed);

  REQUIRE(by_server.buildings()[0].total_wall_area_m2 == 90.0);
  REQUIRE(by_switch.buildings()[0].total_wall_area_m2 == 120.0);

  const StepReport a = by_server.step();
  const StepReport b = by_switch.step();

  const BuildingEnergy &ea = a.energy.buildings[0], &eb = b.energy.buildings[0];
  REQUIRE(ea.burnt == eb.burnt);
  REQUIRE(ea.radiation_out > 0);
  REQUIRE(ea.radiation_out < eb.radiation_out);
  REQUIRE(ea.radiation_out == Approx(0.75 * eb.radiation_out).epsilon(1e-12));
  REQUIRE(a.energy.buildings[1].radiation_in == Approx(0.1 * ea.radiation_out).epsilon(1e-12));
  REQUIRE(a.energy.buildings[1].radiation_in < b.energy.buildings[1].radiation_in);
  REQUIRE(by_server.buildings()[0].energy > by_switch.buildings()[0].energy);  // it kept more
}

// ---- the retired key -----------------------------------------------------------------------------------

TEST_CASE("fais.fire.same-gaussian-for-all in a cfg file is an InputError naming the file and line",
          "[unit][sim_fire][server_defaults]") {
  const fais_test::TempDir dir("server_defaults_old_key");
  const auto file = dir / "resq-fire.cfg";
  const std::string value = GENERATE(as<std::string>{}, "true", "false");
  fais_test::write_text(file, "# fire\nresq-fire.gamma: 0.2\nfais.fire.same-gaussian-for-all: " + value +
                                  "\nfais.fire.independent-burn-rates: true\n");
  const fais::Config config = fais::Config::load(file);

  const std::string message = fais_test::input_error_of([&] { FireConfig::from(config); });

  REQUIRE_THAT(message, StartsWith(file.string() + ":3: ") && Contains("fais.fire.same-gaussian-for-all") &&
                            Contains("fais.fire.independent-burn-rates"));
  REQUIRE(message.find('\n') == std::string::npos);
  // Without it the same file is fine.
  fais_test::write_text(file, "# fire\nresq-fire.gamma: 0.2\nfais.fire.independent-burn-rates: true\n");
  REQUIRE(FireConfig::from(fais::Config::load(file)).independent_burn_rates);
}

}  // namespace
