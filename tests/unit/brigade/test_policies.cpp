// The baseline teams' decision layers (policy.hpp) on the grid of grid_map.hpp, through the
// brigade that runs them, with building 200 (door to 102) the refuge and road 108 a hydrant:
//
//   106 107 108(H)
//   103 104 105  200 (refuge)
//   100 101 102
//
// B0 Sample-Nearest's water and injury rules (strategies.md 1.1) and B3 MRL-Hull's water rules
// (strategies.md 1.2), with 1000 L a cycle and a 15 000 L tank.
#include <catch2/catch.hpp>

#include "grid_sense.hpp"
#include "fais/brigade/brigade.hpp"

namespace {

using namespace fais::brigade;
using fais::EntityId;
using Action = Decision::Action;

constexpr EntityId kMe = 500;


struct Fixture {
  explicit Fixture(fais::teams::BrigadePolicy policy, EntityId station = fais::kNoEntity) : world(fais_test::grid::grid_world(kMe, station)) {
    BrigadeConfig c;
    c.team = policy;
    c.extinguish_range_mm = 20'000;
    brigade = std::make_unique<Brigade>(world, graph, kMe, c);
  }
  fais::World world;
  fais::RoadGraph graph{world.map};
  std::unique_ptr<Brigade> brigade;

  Decision at(int cycle, EntityId position, int water, int damage = 0) {
    return brigade->think(fais_test::grid::sense_at(world, kMe, cycle, position, water, damage));
  }
};

}  // namespace

TEST_CASE("B0 refills from one shot or less, at the refuge before the hydrant, and stays to a full tank", "[brigade][b0]") {
  Fixture f(fais::teams::BrigadePolicy::kSampleNearest);
  CHECK(f.at(1, 104, 1001).plan == Plan::kWander);  // more than a shot: not yet
  Decision d = f.at(2, 104, 1000);
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.action == Action::kMove);
  CHECK(d.path.back() == 200);  // a refuge first, hydrants only when no refuge can be reached
  d = f.at(3, 200, 8000);
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.action == Action::kRest);
  d = f.at(4, 200, 14'999);
  CHECK(d.plan == Plan::kRefill);
  CHECK(f.at(5, 200, 15'000).plan != Plan::kRefill);  // full: back to work
}

TEST_CASE("B0 walks past a hydrant to the refuge (ADF's calcRefill): it does not fill at a hydrant a refuge beyond it outfills",
          "[brigade][b0]") {
  Fixture f(fais::teams::BrigadePolicy::kSampleNearest);
  const Decision d = f.at(1, 108, 500);  // empty, standing on the hydrant
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.action == Action::kMove);
  REQUIRE_FALSE(d.path.empty());
  CHECK(d.path.back() == 200);
}

TEST_CASE("B2's brigade obeys a mission to a building it has no news of (ADF's CommandExecutorFire)", "[brigade][b2]") {
  constexpr EntityId kStation = 900;
  Fixture f(fais::teams::BrigadePolicy::kSampleStation, kStation);
  fais::agent::Sense s = fais_test::grid::sense_at(f.world, kMe, 3, 104, 15'000);
  s.heard.push_back({kStation, 1, fais::agent::encode(std::vector<fais::agent::Record>{fais::agent::Mission{kMe, 200, fais::kNoEntity, 10}})});
  const Decision d = f.brigade->think(s);
  CHECK(d.target == 200);
  CHECK(d.plan == Plan::kOwnFire);
}

TEST_CASE("B0 goes to the refuge from damage 100, not before", "[brigade][b0]") {
  Fixture f(fais::teams::BrigadePolicy::kSampleNearest);
  CHECK(f.at(1, 104, 15'000, 99).plan != Plan::kRefuge);
  const Decision d = f.at(2, 104, 15'000, 100);
  CHECK(d.plan == Plan::kRefuge);
  CHECK(d.path.back() == 200);
}

TEST_CASE("B3 refills only when empty, and leaves a hydrant with three shots", "[brigade][b3]") {
  Fixture f(fais::teams::BrigadePolicy::kMrlHull);
  CHECK(f.at(1, 104, 500).plan != Plan::kRefill);  // any water left: it works on
  Decision d = f.at(2, 104, 0);
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.path.back() == 200);  // the refuge first
  // At the hydrant: min(3 shots, 2/3 of the tank) = 3000 L is enough.
  d = f.at(3, 108, 2000);
  CHECK(d.plan == Plan::kRefill);
  CHECK(d.action == Action::kRest);
  CHECK(f.at(4, 108, 3000).plan != Plan::kRefill);
}

TEST_CASE("B3 at the refuge alone fills to the whole tank, its refill rate learned from the tank", "[brigade][b3]") {
  Fixture f(fais::teams::BrigadePolicy::kMrlHull);
  CHECK(f.at(1, 200, 0).plan == Plan::kRefill);
  // 2/3 of the tank is not enough at a refuge it has to itself: max(10 000, 15 000 + r - 0 r).
  CHECK(f.at(2, 200, 4000).plan == Plan::kRefill);
  CHECK(f.at(3, 200, 10'000).plan == Plan::kRefill);
  CHECK(f.at(4, 200, 15'000).plan != Plan::kRefill);
}

TEST_CASE("B-null never extinguishes: it rests", "[brigade][null]") {
  Fixture f(fais::teams::BrigadePolicy::kNull);
  const Decision d = f.at(1, 102, 15'000);
  CHECK(d.action == Action::kRest);
  CHECK(d.plan == Plan::kRest);
}
