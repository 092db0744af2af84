// fais::sim_fire view factors (rcrs-model.md 1.8, 9): ray counts, facing squares against the
// analytical 2-D view factor of uniformly sampled rays, occlusion, shared walls, determinism, the
// grid against a brute-force caster on the bundled test map, and the on-disk cache.

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "../common/temp_dir.hpp"
#include "fais/core/config.hpp"
#include "fais/core/error.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/sim_fire/view_factors.hpp"

namespace {

namespace fs = std::filesystem;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::Point;
using fais::sim_fire::CacheOutcome;
using fais::sim_fire::compute_view_factors;
using fais::sim_fire::load_or_compute;
using fais::sim_fire::RadiationConfig;
using fais::sim_fire::ViewFactors;
using Status = CacheOutcome::Status;

constexpr std::uint64_t kSeed = 42;
constexpr std::uint64_t kOtherSeed = 43;

// ---- hand-built maps --------------------------------------------------------------------------

std::vector<Point> rect(int x0, int y0, int x1, int y1) { return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}; }

fais::Map make_map(const std::vector<std::vector<Point>>& outlines) {
  fais::Map m;
  m.name = "hand-built";
  for (std::size_t i = 0; i < outlines.size(); ++i) {
    fais::Building b;
    b.id = static_cast<fais::EntityId>(100 + i);
    b.apexes = outlines[i];
    for (std::size_t k = 0; k < b.apexes.size(); ++k) b.edges.push_back({b.apexes[k], b.apexes[(k + 1) % b.apexes.size()]});
    m.buildings.push_back(b);
  }
  m.reindex();
  return m;
}

RadiationConfig config_with(double ray_rate, bool ignore_touching = true, bool inner_face_wins = false) {
  RadiationConfig c;
  c.ray_rate = ray_rate;
  c.ignore_touching_walls = ignore_touching;
  c.inner_face_wins = inner_face_wins;
  return c;
}

/// The fraction of `source`'s rays that land on `target` (0 when it is not listed).
double fraction(const ViewFactors& vf, std::uint32_t source, std::uint32_t target) {
  for (const auto& t : vf.targets[source])
    if (t.building == target) return t.fraction;
  return 0;
}

/// Invariants every result must keep: targets ascending, never the source, shares in (0,1] with
/// a sum of at most 1, and a fraction that is a whole number of rays.
void require_well_formed(const ViewFactors& vf) {
  REQUIRE(vf.targets.size() == vf.rays.size());
  for (std::uint32_t b = 0; b < vf.targets.size(); ++b) {
    double sum = 0;
    for (std::size_t k = 0; k < vf.targets[b].size(); ++k) {
      const auto& t = vf.targets[b][k];
      REQUIRE(t.building != b);
      REQUIRE(t.building < vf.targets.size());
      if (k > 0) REQUIRE(vf.targets[b][k - 1].building < t.building);
      REQUIRE(t.fraction > 0);
      const double hits = t.fraction * vf.rays[b];
      REQUIRE(std::abs(hits - std::round(hits)) < 1e-6);
      sum += t.fraction;
    }
    REQUIRE(sum <= 1 + 1e-12);
  }
}

// ---- the reference: every ray against every wall, no index --------------------------------------

ViewFactors brute_force(const fais::Map& map, const RadiationConfig& c, std::uint64_t seed) {
  struct Wall {
    double ax, ay, ex, ey, inside;  // inside: +1 counter-clockwise owner, -1 clockwise
    std::uint32_t owner, rays;
  };
  std::vector<Wall> walls;
  std::vector<std::size_t> first;
  for (std::uint32_t b = 0; b < map.buildings.size(); ++b) {
    first.push_back(walls.size());
    const auto& ap = map.buildings[b].apexes;
    const double area = fais::signed_area_mm2(ap);
    for (std::size_t i = 0; i < ap.size(); ++i) {
      const Point a = ap[i];
      const Point e = ap[(i + 1) % ap.size()];
      if (a == e) continue;
      const double ex = static_cast<double>(e.x) - a.x;
      const double ey = static_cast<double>(e.y) - a.y;
      const auto rays = static_cast<std::uint32_t>(std::ceil(std::sqrt(ex * ex + ey * ey) * c.ray_rate));
      walls.push_back({static_cast<double>(a.x), static_cast<double>(a.y), ex, ey, area > 0 ? 1.0 : area < 0 ? -1.0 : 0.0, b, rays});
    }
  }
  first.push_back(walls.size());
  std::mt19937_64 rng(seed);
  auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-53; };
  ViewFactors out;
  out.targets.resize(map.buildings.size());
  out.rays.resize(map.buildings.size());
  for (std::uint32_t b = 0; b < map.buildings.size(); ++b) {
    std::vector<std::uint32_t> hits(map.buildings.size(), 0);
    std::uint32_t total = 0;
    for (std::size_t i = first[b]; i < first[b + 1]; ++i) {
      const Wall& w = walls[i];
      for (std::uint32_t r = 0; r < w.rays; ++r, ++total) {
        const double t = unit();
        const double angle = unit() * (2 * std::numbers::pi);
        const double sx = w.ax + t * w.ex, sy = w.ay + t * w.ey;
        const double dx = std::cos(angle), dy = std::sin(angle);
        double best = std::numeric_limits<double>::infinity(), best_inside = best;
        std::size_t nearest = walls.size(), nearest_inside = walls.size();
        for (std::size_t j = 0; j < walls.size(); ++j) {
          if (j == i) continue;
          const Wall& o = walls[j];
          const double denom = dx * o.ey - dy * o.ex;
          if (denom == 0) continue;
          const double wx = o.ax - sx, wy = o.ay - sy;
          const double s = (wx * o.ey - wy * o.ex) / denom;
          const double u = (wx * dy - wy * dx) / denom;
          if (!(u >= 0 && u <= 1) || !(s <= c.max_ray_distance_mm)) continue;
          if (c.ignore_touching_walls ? !(s >= 1.0) : !(s > 0)) continue;
          if (s < best) {
            best = s;
            nearest = j;
          }
          // Touching copies: the nearest wall met from its owner's inside wins within 1 mm.
          if (c.inner_face_wins && s < best_inside && denom * o.inside > 0) {
            best_inside = s;
            nearest_inside = j;
          }
        }
        if (nearest_inside < walls.size() && best_inside <= best + 1.0) nearest = nearest_inside;
        if (nearest < walls.size() && walls[nearest].owner != b) ++hits[walls[nearest].owner];
      }
    }
    out.rays[b] = total;
    for (std::uint32_t k = 0; k < hits.size(); ++k)
      if (hits[k] != 0) out.targets[b].push_back({k, static_cast<double>(hits[k]) / total});
  }
  return out;
}

fais::Map test_map() { return fais::gis::load_map_folder(fs::path(FAIS_SOURCE_DIR) / "maps/test").map; }

// ---- config -----------------------------------------------------------------------------------

TEST_CASE("RadiationConfig reads the server's ray keys and FAIS's shared-wall switch", "[unit][sim_fire][radiation]") {
  const RadiationConfig defaults;
  fais::Config config;
  config.set("resq-fire.ray_rate", "0.002");
  config.set("resq-fire.max_ray_distance", "150000");
  config.set("fais.fire.ignore-touching-walls", "true");
  config.set("fais.fire.inner-face-wins", "true");

  const RadiationConfig sut = RadiationConfig::from(config);

  REQUIRE(sut.ray_rate == 0.002);
  REQUIRE(sut.max_ray_distance_mm == 150000);
  REQUIRE(sut.ignore_touching_walls);
  REQUIRE(sut.inner_face_wins);
  const RadiationConfig from_empty = RadiationConfig::from(fais::Config{});
  REQUIRE(from_empty.ray_rate == defaults.ray_rate);
  REQUIRE(from_empty.max_ray_distance_mm == defaults.max_ray_distance_mm);
  REQUIRE_FALSE(from_empty.ignore_touching_walls);
  REQUIRE_FALSE(from_empty.inner_face_wins);
  const RadiationConfig from_map = RadiationConfig::from(fais::gis::load_map_config(fs::path(FAIS_SOURCE_DIR) / "maps/test"));
  REQUIRE(from_map.ray_rate == 0.0025);
  REQUIRE(from_map.max_ray_distance_mm == 200000);
}

TEST_CASE("RadiationConfig rejects out-of-range values naming the file and line", "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("radiation_config");
  const auto file = dir / "resq-fire.cfg";
  const std::string value = GENERATE(as<std::string>{}, "resq-fire.ray_rate: 0", "resq-fire.ray_rate: -1",
                                     "resq-fire.ray_rate: 2", "resq-fire.ray_rate: many",
                                     "resq-fire.max_ray_distance: 0", "resq-fire.max_ray_distance: inf",
                                     "fais.fire.ignore-touching-walls: maybe", "fais.fire.inner-face-wins: 2");
  fais_test::write_text(file, "# fire\n" + value + "\n");
  const fais::Config config = fais::Config::load(file);

  REQUIRE_THROWS_AS(RadiationConfig::from(config), fais::InputError);
  REQUIRE_THROWS_WITH(RadiationConfig::from(config), StartsWith(file.string() + ":2: "));
  REQUIRE_THROWS_AS(compute_view_factors(make_map({}), config_with(0), kSeed), fais::InputError);
}

// ---- sampling on hand-built maps --------------------------------------------------------------

TEST_CASE("Rays per building are ceil(length times rate) over every wall, the closing one included",
          "[unit][sim_fire][radiation]") {
  // Edges 1000, 0 (a repeated apex: skipped), 1500, hypot(1000, 800) and the closing edge 700 mm:
  // ceil(2.5) + ceil(3.75) + ceil(3.2016) + ceil(1.75) at 1 ray per 400 mm.
  constexpr std::uint32_t kExpectedRays = 3 + 4 + 4 + 2;
  const fais::Map map = make_map({{{0, 0}, {1000, 0}, {1000, 0}, {1000, 1500}, {0, 700}}});

  const ViewFactors sut = compute_view_factors(map, RadiationConfig{}, kSeed);

  REQUIRE(sut.rays == std::vector<std::uint32_t>{kExpectedRays});
  REQUIRE(sut.targets.size() == 1);
  REQUIRE(sut.targets[0].empty());
}

TEST_CASE("A building alone gets no targets and an empty map gives empty results", "[unit][sim_fire][radiation]") {
  constexpr std::uint32_t kSquareRays = 4 * 50;  // 20 m walls at 1 ray per 400 mm
  const ViewFactors sut = compute_view_factors(make_map({rect(0, 0, 20000, 20000)}), RadiationConfig{}, kSeed);

  REQUIRE(sut.rays == std::vector<std::uint32_t>{kSquareRays});
  REQUIRE(sut.targets[0].empty());
  REQUIRE(compute_view_factors(make_map({}), RadiationConfig{}, kSeed) == ViewFactors{});
}

TEST_CASE("Facing squares see each other as the analytical view factor says, and hide what is behind",
          "[unit][sim_fire][radiation]") {
  // Squares of side s in a row, gaps g. Only the facing wall of A (a quarter of its rays) can reach
  // B, and from a point at height y on it a ray hits B when its angle lies within B's angular span
  // atan(y/g) + atan((s-y)/g) out of 2 pi. Averaged over y:
  //   (2/s) [s atan(s/g) - (g/2) ln(1 + s^2/g^2)] / (2 pi) / 4.
  // C is behind B for every such ray, so A gives it nothing.
  constexpr int kSide = 20000;
  constexpr int kGap = 10000;
  constexpr double kRate = 0.5;  // 40000 rays per square: standard error 0.0012
  constexpr double kTolerance = 0.005;
  const double s = kSide, g = kGap;
  const double analytical = (2 / s) * (s * std::atan(s / g) - g / 2 * std::log(1 + s * s / (g * g))) /
                            (2 * std::numbers::pi) / 4;
  const fais::Map map = make_map({rect(0, 0, kSide, kSide), rect(kSide + kGap, 0, 2 * kSide + kGap, kSide),
                                  rect(2 * (kSide + kGap), 0, 3 * kSide + 2 * kGap, kSide)});

  const ViewFactors sut = compute_view_factors(map, config_with(kRate), kSeed);

  require_well_formed(sut);
  REQUIRE(sut.rays == std::vector<std::uint32_t>(3, 4 * 10000));
  REQUIRE(fraction(sut, 0, 1) == Approx(analytical).margin(kTolerance));
  REQUIRE(fraction(sut, 1, 0) == Approx(analytical).margin(kTolerance));
  REQUIRE(fraction(sut, 1, 2) == Approx(analytical).margin(kTolerance));
  REQUIRE(fraction(sut, 2, 1) == Approx(analytical).margin(kTolerance));
  REQUIRE(fraction(sut, 0, 2) == 0);
  REQUIRE(fraction(sut, 2, 0) == 0);
  REQUIRE(sut == brute_force(map, config_with(kRate), kSeed));  // 120000 rays: cast on several threads
}

TEST_CASE("View factors are deterministic from the seed and change with it", "[unit][sim_fire][radiation]") {
  const fais::Map map = make_map({rect(0, 0, 20000, 20000), rect(30000, 5000, 45000, 25000)});

  const ViewFactors sut = compute_view_factors(map, RadiationConfig{}, kSeed);

  REQUIRE(compute_view_factors(map, RadiationConfig{}, kSeed) == sut);
  REQUIRE(compute_view_factors(map, RadiationConfig{}, kOtherSeed) != sut);
  REQUIRE(compute_view_factors(map, RadiationConfig{}, kOtherSeed).rays == sut.rays);
}

TEST_CASE("Rays leaving a shared wall reach the neighbour when touching walls are ignored",
          "[unit][sim_fire][radiation]") {
  // Two parallelograms sharing a slanted wall, A's second edge and B's closing edge. A ray from
  // that wall into B crosses B's copy at distance ~0 and goes on to B's far walls; into A it is a
  // self hit. With the inner face winning, that is all A gives B: half its shared-wall rays.
  const fais::Map map = make_map({{{0, 0}, {20000, 0}, {27000, 13001}, {7000, 13001}},
                                  {{20000, 0}, {40000, 0}, {47000, 13001}, {27000, 13001}}});
  constexpr double kRate = 0.25;
  constexpr double kTolerance = 0.01;  // standard error 0.0023
  constexpr double kCoinFlips = 0.005;  // well below what rounding adds here (0.015 to 0.1)
  const auto shared_rays = static_cast<double>(std::ceil(std::hypot(7000.0, 13001.0) * kRate));
  const double sides = std::ceil(20000 * kRate);
  const double expected = shared_rays / 2 / (2 * shared_rays + 2 * sides);

  const ViewFactors sut = compute_view_factors(map, config_with(kRate, true, true), kSeed);
  // Rounding decides the rest: rays from inside A reaching the shared wall may end on B's copy...
  const ViewFactors nearest_wins = compute_view_factors(map, config_with(kRate, true, false), kSeed);
  // ...and, with the server's "any distance > 0", so may rays starting on it into A.
  const ViewFactors server_like = compute_view_factors(map, config_with(kRate, false, false), kSeed);

  for (const ViewFactors* vf : {&sut, &nearest_wins, &server_like}) require_well_formed(*vf);
  REQUIRE(sut.rays == std::vector<std::uint32_t>(2, static_cast<std::uint32_t>(2 * shared_rays + 2 * sides)));
  REQUIRE(fraction(sut, 0, 1) == Approx(expected).margin(kTolerance));
  REQUIRE(fraction(sut, 1, 0) == Approx(expected).margin(kTolerance));
  REQUIRE(fraction(nearest_wins, 0, 1) > fraction(sut, 0, 1) + kCoinFlips);
  REQUIRE(fraction(nearest_wins, 1, 0) > fraction(sut, 1, 0) + kCoinFlips);
  REQUIRE(fraction(server_like, 0, 1) > fraction(nearest_wins, 0, 1) + kCoinFlips);
  REQUIRE(fraction(server_like, 1, 0) > fraction(nearest_wins, 1, 0) + kCoinFlips);
}

TEST_CASE("The grid finds exactly what a brute-force caster finds on the bundled test map", "[unit][sim_fire][radiation]") {
  const fais::Map map = test_map();
  const auto [ignore_touching, inner_face_wins] = GENERATE(table<bool, bool>({{true, false}, {false, false}, {true, true}}));
  const RadiationConfig config = config_with(RadiationConfig{}.ray_rate, ignore_touching, inner_face_wins);

  const ViewFactors sut = compute_view_factors(map, config, kSeed);

  require_well_formed(sut);
  REQUIRE(sut.rays.size() == map.buildings.size());
  REQUIRE(sut == brute_force(map, config, kSeed));
  const auto with_targets = std::count_if(sut.targets.begin(), sut.targets.end(), [](const auto& t) { return !t.empty(); });
  REQUIRE(with_targets > static_cast<long>(map.buildings.size()) / 2);
}

// ---- cache ------------------------------------------------------------------------------------

std::vector<char> read_bytes(const fs::path& file) {
  const std::string text = fais_test::read_text(file);
  return {text.begin(), text.end()};
}

void write_bytes(const fs::path& file, const std::vector<char>& bytes) {
  fais_test::write_text(file, std::string(bytes.begin(), bytes.end()));
}

TEST_CASE("The cache misses, writes, then hits with identical results", "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("vf_cache_hit");
  const fais::Map map = test_map();
  const RadiationConfig config;
  CacheOutcome first, second;

  const ViewFactors computed = load_or_compute(map, config, kSeed, dir / "cache", &first);
  const ViewFactors sut = load_or_compute(map, config, kSeed, dir / "cache", &second);

  REQUIRE(first.status == Status::kMissing);
  REQUIRE(first.written);
  REQUIRE(fs::exists(first.file));
  REQUIRE(first.file.parent_path() == dir / "cache");
  REQUIRE(second.status == Status::kHit);
  REQUIRE_FALSE(second.written);
  REQUIRE(second.file == first.file);
  REQUIRE(sut == computed);
  REQUIRE(sut == compute_view_factors(map, config, kSeed));
  REQUIRE(std::distance(fs::directory_iterator(dir / "cache"), fs::directory_iterator()) == 1);  // no temp left
}

TEST_CASE("A truncated or damaged cache file is reported corrupt and rebuilt", "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("vf_cache_corrupt");
  const fais::Map map = test_map();
  const RadiationConfig config;
  CacheOutcome written;
  const ViewFactors expected = load_or_compute(map, config, kSeed, dir.path(), &written);
  const std::vector<char> good = read_bytes(written.file);
  std::vector<char> damaged = good;
  SECTION("truncated") { damaged.resize(good.size() - 5); }
  SECTION("cut inside the header") { damaged.resize(20); }
  SECTION("empty") { damaged.clear(); }
  SECTION("a flipped byte in the data") { damaged[good.size() / 2] ^= 0x10; }
  SECTION("a flipped byte in the header's version") { damaged[8] ^= 0x01; }
  SECTION("not a cache file") { std::fill(damaged.begin(), damaged.end(), 'x'); }
  write_bytes(written.file, damaged);
  CacheOutcome outcome, after;

  const ViewFactors sut = load_or_compute(map, config, kSeed, dir.path(), &outcome);

  REQUIRE(outcome.status == Status::kCorrupt);
  REQUIRE_FALSE(outcome.detail.empty());
  REQUIRE(outcome.written);
  REQUIRE(sut == expected);
  REQUIRE(read_bytes(written.file) == good);
  load_or_compute(map, config, kSeed, dir.path(), &after);
  REQUIRE(after.status == Status::kHit);
}

TEST_CASE("A changed ray rate, seed or shared-wall rule uses another file and never the old data",
          "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("vf_cache_key");
  const fais::Map map = test_map();
  CacheOutcome base, changed;
  const ViewFactors old = load_or_compute(map, RadiationConfig{}, kSeed, dir.path(), &base);
  const int change = GENERATE(0, 1, 2);
  const RadiationConfig config = change == 0   ? config_with(0.002)
                                 : change == 1 ? RadiationConfig{}
                                               : config_with(RadiationConfig{}.ray_rate, true);
  const std::uint64_t seed = change == 1 ? kOtherSeed : kSeed;

  const ViewFactors sut = load_or_compute(map, config, seed, dir.path(), &changed);

  REQUIRE(changed.status == Status::kMissing);
  REQUIRE(changed.file != base.file);
  REQUIRE(sut != old);
  REQUIRE(sut == compute_view_factors(map, config, seed));
}

TEST_CASE("A cache file of another key or format version is stale and rebuilt", "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("vf_cache_stale");
  const fais::Map map = test_map();
  const RadiationConfig config;
  CacheOutcome other, mine, outcome;
  load_or_compute(map, config, kOtherSeed, dir.path(), &other);
  const ViewFactors expected = load_or_compute(map, config, kSeed, dir.path(), &mine);
  SECTION("another key under this file's name") { fs::copy_file(other.file, mine.file, fs::copy_options::overwrite_existing); }
  SECTION("an older format version with a valid checksum") {
    // White-box: u32 version at byte 8, FNV-1a 64 of everything before the last 8 bytes at the end.
    std::vector<char> bytes = read_bytes(mine.file);
    constexpr std::uint32_t kOldVersion = 0;
    std::memcpy(bytes.data() + 8, &kOldVersion, sizeof kOldVersion);
    std::uint64_t h = 0xcbf29ce484222325ULL;
    for (std::size_t i = 0; i + 8 < bytes.size(); ++i) h = (h ^ static_cast<unsigned char>(bytes[i])) * 0x100000001b3ULL;
    std::memcpy(bytes.data() + bytes.size() - 8, &h, sizeof h);
    write_bytes(mine.file, bytes);
  }

  const ViewFactors sut = load_or_compute(map, config, kSeed, dir.path(), &outcome);

  REQUIRE(outcome.status == Status::kStale);
  REQUIRE_FALSE(outcome.detail.empty());
  REQUIRE(outcome.written);
  REQUIRE(sut == expected);
  REQUIRE(sut != compute_view_factors(map, config, kOtherSeed));
}

TEST_CASE("No cache directory disables the cache and an unusable one still gives results", "[unit][sim_fire][radiation]") {
  const fais_test::TempDir dir("vf_cache_off");
  const fais::Map map = test_map();
  const ViewFactors expected = compute_view_factors(map, RadiationConfig{}, kSeed);
  fais_test::write_text(dir / "plain_file", "not a directory");
  CacheOutcome disabled, unusable;

  const ViewFactors sut = load_or_compute(map, RadiationConfig{}, kSeed, {}, &disabled);
  const ViewFactors fallback = load_or_compute(map, RadiationConfig{}, kSeed, dir / "plain_file", &unusable);

  REQUIRE(disabled.status == Status::kDisabled);
  REQUIRE(disabled.file.empty());
  REQUIRE(sut == expected);
  REQUIRE_FALSE(unusable.written);
  REQUIRE_THAT(unusable.detail, Contains("cannot"));
  REQUIRE(fallback == expected);
  REQUIRE(std::string(fais::sim_fire::to_string(Status::kCorrupt)) == "corrupt");
}

}  // namespace
