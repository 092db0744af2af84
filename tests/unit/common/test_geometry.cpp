// fais::signed_area_mm2, fais::centroid, distance_mm and midpoint on hand-worked polygons.

#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "fais/core/geometry.hpp"

namespace {

using fais::Point;

constexpr std::int32_t kMetre = 1000;  // mm

TEST_CASE("signed_area_mm2 of a counter-clockwise unit square is one square metre", "[unit][geometry]") {
  const std::vector<Point> square{{0, 0}, {kMetre, 0}, {kMetre, kMetre}, {0, kMetre}};
  constexpr double kExpectedMm2 = 1e6;

  const double sut = fais::signed_area_mm2(square);

  REQUIRE(sut == kExpectedMm2);
}

TEST_CASE("signed_area_mm2 is negative for a clockwise outline", "[unit][geometry]") {
  const std::vector<Point> clockwise{{0, 0}, {0, kMetre}, {kMetre, kMetre}, {kMetre, 0}};
  constexpr double kExpectedMm2 = -1e6;

  const double sut = fais::signed_area_mm2(clockwise);

  REQUIRE(sut == kExpectedMm2);
}

TEST_CASE("signed_area_mm2 of an offset 4 m by 2 m rectangle is 8 square metres", "[unit][geometry]") {
  const std::vector<Point> rectangle{{1000, 3000}, {5000, 3000}, {5000, 5000}, {1000, 5000}};
  constexpr double kExpectedMm2 = 8e6;

  const double sut = fais::signed_area_mm2(rectangle);

  REQUIRE(sut == kExpectedMm2);
}

TEST_CASE("signed_area_mm2 of an L-shape is the sum of its two rectangles", "[unit][geometry]") {
  // 4 m x 1 m foot plus a 1 m x 2 m upright: 4 + 2 = 6 m^2.
  const std::vector<Point> l_shape{{0, 0}, {4000, 0}, {4000, 1000}, {1000, 1000}, {1000, 3000}, {0, 3000}};
  constexpr double kExpectedMm2 = 6e6;

  const double sut = fais::signed_area_mm2(l_shape);

  REQUIRE(sut == kExpectedMm2);
}

TEST_CASE("signed_area_mm2 of fewer than three points is zero", "[unit][geometry]") {
  const std::vector<Point> segment{{0, 0}, {kMetre, kMetre}};

  const double sut = fais::signed_area_mm2(segment);

  REQUIRE(sut == 0.0);
}

TEST_CASE("signed_area_mm2 stays exact far from the origin", "[unit][geometry]") {
  // Sakae's coordinates reach 1.3e6 mm; a 1 mm x 1 mm square out there is still 1 mm^2.
  constexpr std::int32_t kFar = 1'300'000;
  const std::vector<Point> tiny{{kFar, kFar}, {kFar + 1, kFar}, {kFar + 1, kFar + 1}, {kFar, kFar + 1}};
  constexpr double kExpectedMm2 = 1.0;

  const double sut = fais::signed_area_mm2(tiny);

  REQUIRE(sut == kExpectedMm2);
}

TEST_CASE("centroid of a unit square is its middle", "[unit][geometry]") {
  const std::vector<Point> square{{0, 0}, {kMetre, 0}, {kMetre, kMetre}, {0, kMetre}};
  constexpr double kExpectedX = 500.0;
  constexpr double kExpectedY = 500.0;

  const fais::Centroid sut = fais::centroid(square);

  REQUIRE(sut.x == Approx(kExpectedX).margin(1e-9));
  REQUIRE(sut.y == Approx(kExpectedY).margin(1e-9));
}

TEST_CASE("centroid of an offset rectangle does not depend on the winding", "[unit][geometry]") {
  const std::vector<Point> ccw{{1000, 3000}, {5000, 3000}, {5000, 5000}, {1000, 5000}};
  const std::vector<Point> cw{{1000, 3000}, {1000, 5000}, {5000, 5000}, {5000, 3000}};
  constexpr double kExpectedX = 3000.0;
  constexpr double kExpectedY = 4000.0;

  const fais::Centroid sut_ccw = fais::centroid(ccw);
  const fais::Centroid sut_cw = fais::centroid(cw);

  REQUIRE(sut_ccw.x == Approx(kExpectedX).margin(1e-9));
  REQUIRE(sut_ccw.y == Approx(kExpectedY).margin(1e-9));
  REQUIRE(sut_cw.x == Approx(kExpectedX).margin(1e-9));
  REQUIRE(sut_cw.y == Approx(kExpectedY).margin(1e-9));
}

TEST_CASE("centroid of an L-shape is the area-weighted mean of its rectangles", "[unit][geometry]") {
  // Foot [0,4]x[0,1] m: area 4, centre (2, 0.5). Upright [0,1]x[1,3] m: area 2, centre (0.5, 2).
  // x = (4*2 + 2*0.5) / 6 = 1.5 m, y = (4*0.5 + 2*2) / 6 = 1.0 m. Not the vertex mean (1.667, 1.5).
  const std::vector<Point> l_shape{{0, 0}, {4000, 0}, {4000, 1000}, {1000, 1000}, {1000, 3000}, {0, 3000}};
  constexpr double kExpectedX = 1500.0;
  constexpr double kExpectedY = 1000.0;

  const fais::Centroid sut = fais::centroid(l_shape);

  REQUIRE(sut.x == Approx(kExpectedX).margin(1e-9));
  REQUIRE(sut.y == Approx(kExpectedY).margin(1e-9));
}

TEST_CASE("centroid of a triangle far from the origin is the mean of its corners", "[unit][geometry]") {
  const std::vector<Point> triangle{{1'200'000, 1'300'000}, {1'203'000, 1'300'000}, {1'200'000, 1'303'000}};
  constexpr double kExpectedX = 1'201'000.0;
  constexpr double kExpectedY = 1'301'000.0;

  const fais::Centroid sut = fais::centroid(triangle);

  REQUIRE(sut.x == Approx(kExpectedX).margin(1e-6));
  REQUIRE(sut.y == Approx(kExpectedY).margin(1e-6));
}

TEST_CASE("centroid of a zero-area sliver falls back to the vertex mean", "[unit][geometry]") {
  const std::vector<Point> collinear{{0, 0}, {3000, 0}, {6000, 0}};
  constexpr double kExpectedX = 3000.0;
  constexpr double kExpectedY = 0.0;

  const fais::Centroid sut = fais::centroid(collinear);

  REQUIRE(sut.x == kExpectedX);
  REQUIRE(sut.y == kExpectedY);
}

TEST_CASE("distance_mm of a 3-4-5 triangle's legs is its hypotenuse", "[unit][geometry]") {
  constexpr Point kA{1000, 1000};
  constexpr Point kB{4000, 5000};
  constexpr double kExpectedMm = 5000.0;

  const double sut = fais::distance_mm(kA, kB);

  REQUIRE(sut == kExpectedMm);
}

TEST_CASE("midpoint rounds half millimetres to the nearest grid point away from zero", "[unit][geometry]") {
  constexpr Point kA{1, -1};
  constexpr Point kB{2, -2};
  constexpr Point kExpected{2, -2};  // (1.5, -1.5) rounds away from zero

  const Point sut = fais::midpoint(kA, kB);

  REQUIRE(sut == kExpected);
}

}  // namespace
