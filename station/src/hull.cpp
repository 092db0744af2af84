// The only translation unit that includes CGAL (9.5 s to compile, toolchain.md 11).
#include "fais/station/hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace fais::station {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point2 = Kernel::Point_2;
}  // namespace

double hull_value(Point at, std::span<const Point> neighbours_burning, std::span<const Point> burning, const ValuationConfig& config) {
  const double bx = static_cast<double>(at.x) / 1000.0;
  const double by = static_cast<double>(at.y) / 1000.0;
  std::vector<Point2> points{Point2(bx, by)};
  for (const Point& p : neighbours_burning) {
    if (p.x == at.x && p.y == at.y) continue;
    points.emplace_back(static_cast<double>(p.x) / 1000.0, static_cast<double>(p.y) / 1000.0);
  }
  // No burning neighbour: an isolated fire, open on every side.
  if (points.size() == 1) return config.hull_reach_m;
  std::vector<Point2> hull;
  CGAL::convex_hull_2(points.begin(), points.end(), std::back_inserter(hull));
  const Point2 b(bx, by);
  const auto corner = std::find(hull.begin(), hull.end(), b);
  if (corner == hull.end()) return 0;  // inside the fire (or on an edge between two corners)
  const std::size_t k = static_cast<std::size_t>(corner - hull.begin());
  const Point2& before = hull[(k + hull.size() - 1) % hull.size()];
  const Point2& after = hull[(k + 1) % hull.size()];
  // The bisector of the angle at b points into H: the sum of the unit vectors along its sides.
  auto unit = [](double x, double y) {
    const double n = std::hypot(x, y);
    return std::pair<double, double>{x / n, y / n};
  };
  const auto [ax, ay] = unit(before.x() - bx, before.y() - by);
  const auto [cx, cy] = unit(after.x() - bx, after.y() - by);
  double ux = -(ax + cx);
  double uy = -(ay + cy);
  const double norm = std::hypot(ux, uy);
  if (norm < 1e-9) return 0;  // a straight angle: b is on a side, not at a corner
  ux /= norm;
  uy /= norm;
  double best = config.hull_reach_m;
  for (const Point& p : burning) {
    if (p.x == at.x && p.y == at.y) continue;
    const double dx = static_cast<double>(p.x) / 1000.0 - bx;
    const double dy = static_cast<double>(p.y) / 1000.0 - by;
    const double along = dx * ux + dy * uy;
    if (along <= 0) continue;
    const double across = std::abs(dx * uy - dy * ux);
    if (across > config.hull_margin_m) continue;
    best = std::min(best, std::hypot(dx, dy));
  }
  return best;
}

std::vector<Point> convex_hull(std::span<const Point> points) {
  std::vector<Point2> in;
  in.reserve(points.size());
  for (const Point& p : points) in.emplace_back(static_cast<double>(p.x), static_cast<double>(p.y));
  std::vector<Point2> hull;
  CGAL::convex_hull_2(in.begin(), in.end(), std::back_inserter(hull));
  std::vector<Point> out;
  out.reserve(hull.size());
  for (const Point2& h : hull) out.push_back(Point{static_cast<int>(std::lround(h.x())), static_cast<int>(std::lround(h.y()))});
  return out;
}

}  // namespace fais::station
