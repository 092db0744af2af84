// fais::predict (issue 14): features on the hand-made street of the station's tests, the dataset's
// split and CSV, and the FANN networks saved, reloaded and refused when corrupt.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "../station/street_map.hpp"
#include "fais/core/error.hpp"
#include "fais/predict/dataset.hpp"
#include "fais/predict/evaluation.hpp"
#include "fais/predict/features.hpp"
#include "fais/predict/network.hpp"
#include "fais/predict/radiation.hpp"

namespace {

using fais::predict::Features;
using fais::predict::Knowledge;
using fais::predict::Seen;

float feature(const Features& f, const std::string& name) {
  const auto names = fais::predict::feature_names();
  const auto it = std::find(names.begin(), names.end(), name);
  REQUIRE(it != names.end());
  return f[static_cast<std::size_t>(it - names.begin())];
}

std::filesystem::path scratch(const std::string& name) {
  const auto dir = std::filesystem::temp_directory_path() / ("fais_predict_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir / name;
}

}  // namespace

TEST_CASE("features: a building's own news and its neighbours' by band, worked out by hand on the street", "[predict][features]") {
  // 200 201 202 203 204 touch one another (shared walls): from 202, 201 and 203 are 0 m away
  // (band 0, < 5 m), 200 and 204 10 m (band 1, 5-15 m), nothing in band 2 (15-40 m).
  const fais::World world = fais_test::street::street_world();
  const fais::predict::Layout layout(world.map);
  REQUIRE(layout.near(2).size() == 4);
  CHECK(layout.near(2)[0].distance_m == Approx(0));
  CHECK(layout.near(2)[3].distance_m == Approx(10));
  CHECK(fais::predict::outline_distance_m(world.map.buildings[0], world.map.buildings[4]) == Approx(30));

  Knowledge k(5);
  k[0] = Seen{5, 8, 50};                     // 200 burnt out at cycle 5
  k[1] = Seen{8, 2, 300};                    // 201 burning, seen at 8
  k[3] = Seen{7, 0, 20}.then(9, 0, 30);      // 203 heating: 20 C at 7, 30 C at 9
  k[4] = Seen{10, 1, 100};                   // 204 burning, seen now
  const Features f = fais::predict::features(layout, k, 2, 10);  // 202: never seen
  CHECK(feature(f, "never_seen") == 1);
  CHECK(feature(f, "age") == 1);
  CHECK(feature(f, "burning") == 0);
  CHECK(feature(f, "wood") == 1);
  CHECK(feature(f, "floors") == Approx(0.1));
  CHECK(feature(f, "log_area") == Approx(std::log1p(100.0) / 10));
  CHECK(feature(f, "two_reports") == 0);
  CHECK(feature(f, "band0_burning") == Approx(0.2));       // 201
  CHECK(feature(f, "band0_hottest") == Approx(0.3));       // 201's 300 C
  CHECK(feature(f, "band0_freshest_fire_age") == Approx(2.0 / 20));
  CHECK(feature(f, "band0_count") == Approx(0.2));
  CHECK(feature(f, "band1_burning") == Approx(0.2));       // 204
  CHECK(feature(f, "band1_hottest") == Approx(0.1));       // 204's 100 C beats 200's 50
  CHECK(feature(f, "band1_freshest_fire_age") == Approx(0));
  CHECK(feature(f, "band1_done") == Approx(0.2));          // 200
  CHECK(feature(f, "band2_count") == 0);
  CHECK(feature(f, "band2_freshest_fire_age") == 1);       // no fire there: the cap
  CHECK(feature(f, "burning_area_40m") == Approx(200.0 / 2000));

  const Features g = fais::predict::features(layout, k, 3, 10);  // 203: 5 C per cycle
  CHECK(feature(g, "two_reports") == 1);
  CHECK(feature(g, "age") == Approx(1.0 / 20));
  CHECK(feature(g, "heating_rate") == Approx(5.0 / 20));
  CHECK(feature(g, "extrapolated_temperature") == Approx((30 + 5 * 1) / 100.0));
}

TEST_CASE("radiation: the fire model's view factor, wall area and heat capacity, worked out by hand on the street", "[predict][features]") {
  const fais::World world = fais_test::street::street_world();
  // 201 sends a quarter of its rays to 202. 201's walls: three 10 m edges (the server leaves the
  // closing one out) x 3 m = 90 m^2; 202: wood, 100 m^2 x 1 floor x 3 m = 300 m^3 x 1.1 = 330 per
  // degree (rcrs-model.md 1.2, 1.8). So 0.25 x 90 x 0.011 x 5.6704e-8 / 330 = 4.2528e-11 degrees
  // per cycle per kelvin^4.
  fais::sim_fire::ViewFactors factors;
  factors.targets.resize(5);
  factors.targets[1] = {{2, 0.25}};
  const fais::predict::Radiation into = fais::predict::radiation_into(world.map, fais::sim_fire::FireConfig{}, factors);
  REQUIRE(into.size() == 5);
  REQUIRE(into[2].size() == 1);
  CHECK(into[2][0].source == 1);
  CHECK(into[2][0].c_per_k4 == Approx(4.2528e-11).epsilon(1e-4));
  for (const int b : {0, 1, 3, 4}) CHECK(into[static_cast<std::size_t>(b)].empty());

  // 201 seen burning at 300 C: (573 + 20)^4 - 293^4 = 1.16287e11 K^4 above the ambient share, so
  // 202 gains 4.9454 degrees a cycle; never seen, from cold, next cycle: 4.9454 / 47 - 1.
  const fais::predict::Layout layout(world.map, into);
  Knowledge k(5);
  k[1] = Seen{8, 2, 300};
  const Features f = fais::predict::features(layout, k, 2, 10);
  CHECK(feature(f, "radiant_gain") == Approx(std::log1p(4.9454) / 4).epsilon(1e-3));
  CHECK(feature(f, "radiant_projection") == Approx(4.9454 / 47 - 1).epsilon(1e-3));
  // Seen at 40 C two cycles ago: 40 + 3 x 4.9454 by the next cycle, past the ignition point.
  k[2] = Seen{8, 0, 40};
  CHECK(feature(fais::predict::features(layout, k, 2, 10), "radiant_projection") == Approx((40 + 3 * 4.9454) / 47 - 1).epsilon(1e-3));
  // 203 receives nothing: no gain, its own temperature against the ignition point.
  k[3] = Seen{9, 0, 30};
  const Features g = fais::predict::features(layout, k, 3, 10);
  CHECK(feature(g, "radiant_gain") == 0);
  CHECK(feature(g, "radiant_projection") == Approx(30.0 / 47 - 1));
  // A table for another map is refused.
  CHECK_THROWS_WITH(fais::predict::Layout(world.map, fais::predict::Radiation(3)), Catch::Contains("radiation for 3 buildings, the map has 5"));
}

TEST_CASE("dataset: every scenario on one side of the split, and the CSV reads back what was written", "[predict][dataset]") {
  fais::predict::DatasetOptions options;
  options.maps = {std::filesystem::path(FAIS_SOURCE_DIR) / "maps/test"};
  options.scenarios_per_map = 12;
  options.cycles = 30;
  std::vector<std::pair<int, int>> progress;
  const auto rows = fais::predict::generate_dataset(options, [&](int done, int total) { progress.emplace_back(done, total); });
  // One report per scenario, counting up to all of them.
  REQUIRE(progress.size() == 12);
  for (std::size_t i = 0; i < progress.size(); ++i) CHECK(progress[i] == std::pair<int, int>(static_cast<int>(i) + 1, 12));
  REQUIRE_FALSE(rows.empty());
  for (const std::set<std::string>& holdout : {std::set<std::string>{}, std::set<std::string>{"test"}}) {
    std::map<std::string, std::set<bool>> sides;
    for (const auto& e : rows) sides[e.group()].insert(fais::predict::held_out(e, holdout));
    for (const auto& [group, s] : sides) CHECK(s.size() == 1);
  }
  // Same options, same rows: the dataset is reproducible.
  const auto again = fais::predict::generate_dataset(options, nullptr);
  REQUIRE(again.size() == rows.size());
  CHECK(again.front().x == rows.front().x);
  CHECK(again.back().group() == rows.back().group());

  const auto file = scratch("rows.csv");
  {
    std::ofstream out(file);
    fais::predict::write_csv(out, rows);
  }
  const auto back = fais::predict::read_csv(file);
  REQUIRE(back.size() == rows.size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    CHECK(back[i].group() == rows[i].group());
    CHECK(back[i].ignites == rows[i].ignites);
    CHECK(back[i].model_says == rows[i].model_says);
    for (int k = 0; k < fais::predict::kFeatures; ++k) CHECK(back[i].x[static_cast<std::size_t>(k)] == Approx(rows[i].x[static_cast<std::size_t>(k)]).margin(1e-5));
  }
  std::ofstream(scratch("bad.csv")) << "map,scenario\nkobe,1\n";
  CHECK_THROWS_WITH(fais::predict::read_csv(scratch("bad.csv")), Catch::Contains("bad.csv:1: the header"));
}

TEST_CASE("networks: a saved and reloaded network gives identical outputs, a corrupt or mismatched file is refused by name",
          "[predict][network]") {
  std::vector<Features> x;
  std::vector<float> y;
  for (int r = 0; r < 64; ++r) {
    Features f{};
    for (int k = 0; k < fais::predict::kFeatures; ++k) f[static_cast<std::size_t>(k)] = static_cast<float>(((r * 7 + k * 3) % 11) / 10.0);
    x.push_back(f);
    for (int o = 0; o < 3; ++o) y.push_back(f[static_cast<std::size_t>(o)] > 0.5f ? 1.0f : 0.0f);
  }
  fais::predict::Network net(8, 3, false, 7);
  net.train(x, y, 20);
  const auto file = scratch("ignition.net");
  net.save(file);
  const auto loaded = fais::predict::Network::load(file, 3);
  for (const Features& f : x) CHECK(loaded.run(f) == net.run(f));

  // Training is reproducible: the same seed, the same weights.
  fais::predict::Network twin(8, 3, false, 7);
  twin.train(x, y, 20);
  CHECK(twin.run(x[5]) == net.run(x[5]));

  CHECK_THROWS_WITH(fais::predict::Network::load(scratch("missing.net"), 3), Catch::Contains("missing.net: no such network file"));
  std::ofstream(scratch("garbage.net")) << "not a network\n";
  CHECK_THROWS_WITH(fais::predict::Network::load(scratch("garbage.net"), 3), Catch::Contains("garbage.net: not a FANN 2.2 float network"));
  {
    std::ifstream in(file);
    std::stringstream all;
    all << in.rdbuf();
    const std::string text = all.str();
    std::ofstream(scratch("cut.net")) << text.substr(0, text.size() / 2);
  }
  CHECK_THROWS_WITH(fais::predict::Network::load(scratch("cut.net"), 3), Catch::Contains("cut.net: FANN could not read"));
  CHECK_THROWS_WITH(fais::predict::Network::load(file, 1), Catch::Contains("this version expects"));
}

TEST_CASE("metrics: precision, recall, F1 and average precision on a ranking worked out by hand", "[predict][metrics]") {
  // Scores 0.9 (yes) 0.8 (no) 0.7 (yes) 0.1 (no); threshold 0.5: tp 2, fp 1, fn 0.
  const auto m = fais::predict::binary_metrics({0.9, 0.8, 0.7, 0.1}, {1, 0, 1, 0}, 0.5);
  CHECK(m.precision == Approx(2.0 / 3));
  CHECK(m.recall == Approx(1));
  CHECK(m.f1 == Approx(0.8));
  CHECK(m.pr_auc == Approx((1.0 + 2.0 / 3) / 2));  // positives at ranks 1 and 3
  // All tied: pessimistic, negatives first.
  CHECK(fais::predict::binary_metrics({0, 0, 0, 0}, {1, 0, 0, 0}, 0.5).pr_auc == Approx(0.25));
}
