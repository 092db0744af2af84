// fais::gis::place_floors_and_materials: the same seed gives the same city, the draw follows
// gis.cfg's weights (checked with a loose binomial bound that still catches a wrong draw), and
// switches, zero weights, max-floor and bad weights behave as gis.cfg's keys say.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "bundled_maps.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::Material;
using fais_test::bundled_gml;
using fais_test::kBundledMaps;

const std::string kFloorKey = "gis.map.floor-placement.random";
const std::string kCodeKey = "gis.map.building-code-placement.random";

/// Floors and material of every building, by id.
using City = std::map<fais::EntityId, std::pair<int, Material>>;
City city(const fais::Map& map) {
  City out;
  for (const fais::Building& b : map.buildings) out[b.id] = {b.floors, b.material};
  return out;
}

fais::Map placed(const std::string& name, std::uint64_t seed) {
  fais::Map map = bundled_gml(name);
  fais::gis::place_floors_and_materials(map, fais::gis::load_map_config(fais_test::map_dir(name)), seed);
  return map;
}

fais::Config weights_config(const std::vector<std::string>& floor_rates, const std::vector<std::string>& code_rates) {
  fais::Config c;
  c.set(kFloorKey, "true");
  c.set(kCodeKey, "true");
  for (std::size_t i = 0; i < floor_rates.size(); ++i) {
    c.set(kFloorKey + ".floor-rate." + std::to_string(i + 1), floor_rates[i]);
  }
  for (std::size_t i = 0; i < code_rates.size(); ++i) {
    c.set(kCodeKey + ".code-rate." + std::to_string(i), code_rates[i]);
  }
  return c;
}

/// |observed - n p| within five standard deviations of a binomial count, plus one for tiny n p.
/// Loose enough never to trip on a fair draw, tight enough that a uniform draw or one that
/// ignores a weight fails on every bundled map but the test map.
void require_binomial(std::size_t observed, std::size_t n, double p) {
  const double expected = static_cast<double>(n) * p;
  const double bound = 5.0 * std::sqrt(expected * (1.0 - p)) + 1.0;
  INFO("observed " << observed << " of " << n << ", expected " << expected << " +- " << bound);
  REQUIRE(std::abs(static_cast<double>(observed) - expected) <= bound);
}

TEST_CASE("place_floors_and_materials gives the same city for the same seed", "[unit][gis][floors]") {
  const fais::Map first = placed("sakae", 5);

  const fais::Map second = placed("sakae", 5);
  const fais::World& loaded = fais_test::bundled_world("sakae");  // random.seed 5 too

  REQUIRE(city(first) == city(second));
  REQUIRE(city(loaded.map) == city(first));
}

TEST_CASE("place_floors_and_materials gives another city for another seed", "[unit][gis][floors]") {
  const fais::Map first = placed("sakae", 5);

  const fais::Map other = placed("sakae", 6);

  const City a = city(first), b = city(other);
  std::size_t differ = 0;
  for (const auto& [id, drawn] : a) differ += b.at(id) != drawn;
  // Two independent draws agree on a building with p = (1/4+1/16+1/16)(0.75^2+0.2^2+0.05^2)
  // ~ 0.23, so about 480 of 626 differ.
  REQUIRE(differ > first.buildings.size() / 2);
}

TEST_CASE("place_floors_and_materials draws by building id, not by file order", "[unit][gis][floors]") {
  // Move the first building of the file (956) to the end of the building list.
  const fais_test::TempDir dir("floors_order");
  std::filesystem::copy(fais_test::map_dir("test"), dir.path(), std::filesystem::copy_options::recursive);
  const auto gml = dir / "map/map.gml";
  std::string text = fais_test::read_text(gml);
  const auto begin = text.find(R"(<rcr:building gml:id="956">)");
  const auto end = text.find("</rcr:building>", begin) + std::string("</rcr:building>").size();
  const std::string element = text.substr(begin, end - begin);
  text.erase(begin, end - begin);
  text.insert(text.find("</rcr:buildinglist>"), element + "\n");
  fais_test::write_text(gml, text);

  const fais::World sut = fais::gis::load_map_folder(dir.path());

  REQUIRE(city(sut.map) == city(fais_test::bundled_world("test").map));
}

TEST_CASE("place_floors_and_materials follows gis.cfg's weights on every bundled map", "[unit][gis][floors]") {
  // Floors: 2:1:1 everywhere but paris, 100:3:6 on paris (its .4 and .5 rates are past the default
  // max-floor 3). Materials: 75:20:5 wood, steel, concrete.
  for (const fais_test::BundledMapFacts& m : kBundledMaps) {
    INFO("map " << m.name);
    const bool paris = std::string(m.name) == "paris";
    const std::vector<double> floor_p = paris ? std::vector<double>{100 / 109.0, 3 / 109.0, 6 / 109.0}
                                              : std::vector<double>{0.5, 0.25, 0.25};
    const std::vector<double> code_p{0.75, 0.20, 0.05};

    const fais::Map& sut = fais_test::bundled_world(m.name).map;

    std::vector<std::size_t> floors(4, 0), codes(3, 0);
    for (const fais::Building& b : sut.buildings) {
      REQUIRE(b.floors >= 1);
      REQUIRE(b.floors <= 3);
      ++floors[static_cast<std::size_t>(b.floors)];
      ++codes[static_cast<std::size_t>(b.material)];
      REQUIRE(b.total_area_m2() == b.ground_area_m2 * b.floors);
    }
    const std::size_t n = sut.buildings.size();
    for (std::size_t f = 1; f <= 3; ++f) {
      INFO(f << " floor(s)");
      require_binomial(floors[f], n, floor_p[f - 1]);
    }
    for (std::size_t c = 0; c < 3; ++c) {
      INFO("code " << c);
      require_binomial(codes[c], n, code_p[c]);
    }
  }
}

TEST_CASE("place_floors_and_materials draws mt19937_64(seed) % total, floors then code, by id",
          "[unit][gis][floors]") {
  // Pins the draw so the same random.seed gives the same city on every standard library: the
  // engine is fully specified by the standard, std::discrete_distribution is not.
  constexpr std::uint64_t kSeed = 1023;
  const std::vector<std::int64_t> floor_w{2, 1, 1}, code_w{75, 20, 5};
  auto draw = [](std::mt19937_64& rng, const std::vector<std::int64_t>& w) {
    std::int64_t total = 0;
    for (std::int64_t x : w) total += x;
    std::int64_t r = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(total));
    std::size_t i = 0;
    while (r >= w[i]) r -= w[i++];
    return i;
  };
  std::vector<fais::EntityId> ids;
  for (const auto& a : fais_test::scanned_gml("test").areas) {
    if (a.building) ids.push_back(static_cast<fais::EntityId>(a.id));
  }
  std::sort(ids.begin(), ids.end());
  std::mt19937_64 rng(kSeed);
  City expected;
  for (const fais::EntityId id : ids) {
    const int floors = static_cast<int>(draw(rng, floor_w)) + 1;
    expected[id] = {floors, static_cast<Material>(draw(rng, code_w))};
  }

  const fais::Map sut = placed("test", kSeed);

  REQUIRE(city(sut) == expected);
}

TEST_CASE("place_floors_and_materials draws only what its switch turns on", "[unit][gis][floors]") {
  const fais::Map& file = bundled_gml("sakae");  // 1 floor, wood everywhere
  fais::Config floors_only = weights_config({"0", "1"}, {"0", "0", "1"});
  floors_only.set(kCodeKey, "false");
  fais::Config codes_only = weights_config({"0", "1"}, {"0", "0", "1"});
  codes_only.set(kFloorKey, "no");
  fais::Config neither = weights_config({"0", "1"}, {"0", "0", "1"});
  neither.set(kFloorKey, "0");
  neither.set(kCodeKey, "false");
  fais::Map a = file, b = file, c = file;

  fais::gis::place_floors_and_materials(a, floors_only, 1);
  fais::gis::place_floors_and_materials(b, codes_only, 1);
  fais::gis::place_floors_and_materials(c, neither, 1);

  for (std::size_t i = 0; i < file.buildings.size(); ++i) {
    REQUIRE(a.buildings[i].floors == 2);
    REQUIRE(a.buildings[i].material == Material::kWood);
    REQUIRE(b.buildings[i].floors == 1);
    REQUIRE(b.buildings[i].material == Material::kConcrete);
  }
  REQUIRE(c.buildings == file.buildings);
}

TEST_CASE("place_floors_and_materials never draws a zero weight", "[unit][gis][floors]") {
  const fais::Config config = weights_config({"0", "0", "7"}, {"0", "3", "0"});
  fais::Map sut = bundled_gml("sakae");

  fais::gis::place_floors_and_materials(sut, config, 42);

  for (const fais::Building& b : sut.buildings) {
    REQUIRE(b.floors == 3);
    REQUIRE(b.material == Material::kSteel);
  }
}

TEST_CASE("place_floors_and_materials uses rates past 3 floors only up to gis.map.max-floor",
          "[unit][gis][floors]") {
  fais::Config up_to_five = weights_config({"1", "0", "0", "0", "1"}, {"1"});
  up_to_five.set("gis.map.max-floor", "5");
  const fais::Config default_max = weights_config({"1", "0", "0", "0", "1"}, {"1"});
  fais::Map five = bundled_gml("sakae"), three = bundled_gml("sakae");

  fais::gis::place_floors_and_materials(five, up_to_five, 9);
  fais::gis::place_floors_and_materials(three, default_max, 9);

  std::size_t fifth_floors = 0;
  for (const fais::Building& b : five.buildings) {
    REQUIRE((b.floors == 1 || b.floors == 5));
    fifth_floors += b.floors == 5;
  }
  require_binomial(fifth_floors, five.buildings.size(), 0.5);
  for (const fais::Building& b : three.buildings) REQUIRE(b.floors == 1);
}

TEST_CASE("place_floors_and_materials bad weight is an InputError naming gis.cfg's line", "[unit][gis][floors]") {
  const fais_test::TempDir dir("floors_bad");
  fais_test::write_text(dir / "gis.cfg", kFloorKey + ": true\n" + kFloorKey + ".floor-rate.1: 2\n" + kFloorKey +
                                             ".floor-rate.2: -1\n" + kFloorKey + ".floor-rate.3: x\n");
  const fais::Config negative = fais::Config::load(dir / "gis.cfg");
  fais::Config not_a_number = negative;
  not_a_number.set(kFloorKey + ".floor-rate.2", "1");
  const std::string kFile = (dir / "gis.cfg").string();
  fais::Map map = bundled_gml("test");

  const std::string message_negative =
      fais_test::input_error_of([&] { fais::gis::place_floors_and_materials(map, negative, 1); });
  const std::string message_type =
      fais_test::input_error_of([&] { fais::gis::place_floors_and_materials(map, not_a_number, 1); });

  REQUIRE_THAT(message_negative, StartsWith(kFile + ":3: ") && Contains("floor-rate.2") && Contains("negative"));
  REQUIRE_THAT(message_type, StartsWith(kFile + ":4: ") && Contains("floor-rate.3") &&
                                 Contains("expected an integer") && Contains("'x'"));
}

TEST_CASE("place_floors_and_materials bad switch or max-floor is an InputError naming the key",
          "[unit][gis][floors]") {
  const fais_test::TempDir dir("floors_switch");
  fais_test::write_text(dir / "gis.cfg", "# gis\n" + kCodeKey + " = sometimes\n");
  const fais::Config bad_switch = fais::Config::load(dir / "gis.cfg");
  fais::Config zero_floors = weights_config({"1"}, {"1"});
  zero_floors.set("gis.map.max-floor", "0");
  fais::Map map = bundled_gml("test");

  const std::string message_switch =
      fais_test::input_error_of([&] { fais::gis::place_floors_and_materials(map, bad_switch, 1); });
  const std::string message_max =
      fais_test::input_error_of([&] { fais::gis::place_floors_and_materials(map, zero_floors, 1); });

  REQUIRE_THAT(message_switch, StartsWith((dir / "gis.cfg").string() + ":2: ") && Contains(kCodeKey) &&
                                   Contains("'sometimes'"));
  REQUIRE_THAT(message_max, Contains("gis.map.max-floor"));
}

}  // namespace
