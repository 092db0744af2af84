#pragma once
// Plane geometry on the world's integer millimetre grid (rcrs-model.md 2.1: GML metres become
// integer mm with the map's minimum at 0,0).

#include <cmath>
#include <cstdint>
#include <span>

namespace fais {

/// A point of the world in millimetres.
struct Point {
  std::int32_t x = 0;
  std::int32_t y = 0;
  friend bool operator==(const Point&, const Point&) = default;
};

/// Euclidean distance in mm.
inline double distance_mm(Point a, Point b) {
  return std::hypot(static_cast<double>(a.x) - b.x, static_cast<double>(a.y) - b.y);
}

/// Midpoint of a segment, rounded to the mm grid.
inline Point midpoint(Point a, Point b) {
  return {static_cast<std::int32_t>(std::lround((static_cast<double>(a.x) + b.x) / 2.0)),
          static_cast<std::int32_t>(std::lround((static_cast<double>(a.y) + b.y) / 2.0))};
}

/// A point in mm off the grid: a centroid, or a GML coordinate before it is cast to the grid.
struct Centroid {
  double x = 0;
  double y = 0;
};

/// Signed area of a simple polygon (shoelace) in mm^2; positive when counter-clockwise.
double signed_area_mm2(std::span<const Point> polygon);
double signed_area_mm2(std::span<const Centroid> polygon);

/// Area centroid of a simple polygon, in mm (not rounded). Falls back to the vertex mean for a
/// polygon of zero area, so degenerate slivers still get a position.
Centroid centroid(std::span<const Point> polygon);
Centroid centroid(std::span<const Centroid> polygon);

}  // namespace fais
