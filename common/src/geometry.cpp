#include "fais/core/geometry.hpp"

namespace fais {
namespace {

template <typename P>
double signed_area_of(std::span<const P> polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return 0.0;
  // Shoelace in long double: sakae's coordinates reach 1.3e6 mm, so cross products reach ~1e12
  // and exact integer sums would fit int64, but the centroid below needs fractions anyway.
  long double twice = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const P& a = polygon[i];
    const P& b = polygon[(i + 1) % n];
    twice += static_cast<long double>(a.x) * b.y - static_cast<long double>(b.x) * a.y;
  }
  return static_cast<double>(twice / 2);
}

template <typename P>
Centroid centroid_of(std::span<const P> polygon) {
  const std::size_t n = polygon.size();
  if (n == 0) return {};
  long double twice = 0, cx = 0, cy = 0;
  // Translate to the first vertex to keep the products small and the sums exact enough.
  const long double ox = polygon[0].x, oy = polygon[0].y;
  for (std::size_t i = 0; i < n; ++i) {
    const long double ax = polygon[i].x - ox, ay = polygon[i].y - oy;
    const long double bx = polygon[(i + 1) % n].x - ox, by = polygon[(i + 1) % n].y - oy;
    const long double cross = ax * by - bx * ay;
    twice += cross;
    cx += (ax + bx) * cross;
    cy += (ay + by) * cross;
  }
  if (twice == 0) {
    long double sx = 0, sy = 0;
    for (const P& p : polygon) {
      sx += p.x;
      sy += p.y;
    }
    return {static_cast<double>(sx / n), static_cast<double>(sy / n)};
  }
  return {static_cast<double>(ox + cx / (3 * twice)), static_cast<double>(oy + cy / (3 * twice))};
}

}  // namespace

double signed_area_mm2(std::span<const Point> polygon) { return signed_area_of(polygon); }
double signed_area_mm2(std::span<const Centroid> polygon) { return signed_area_of(polygon); }
Centroid centroid(std::span<const Point> polygon) { return centroid_of(polygon); }
Centroid centroid(std::span<const Centroid> polygon) { return centroid_of(polygon); }

}  // namespace fais
