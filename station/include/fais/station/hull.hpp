#pragma once
// HV(b), the hull value of a burning building (paper, section 5.1; issue 13, item 2). H is the
// convex hull of b and its burning neighbours (CGAL). If b is not a corner of H it lies inside the
// fire: HV = 0. Else u is the unit vector at b along the bisector of H's angle at b, pointing out
// of H, and HV is the distance from b to the nearest burning building within hull_margin_m of the
// half-line from b along u, up to hull_reach_m (nothing burning ahead: hull_reach_m). A large HV
// marks a front that faces unburnt city; a small one, a corner with fire just ahead.

#include <span>
#include <vector>

#include "fais/core/geometry.hpp"
#include "fais/station/valuation.hpp"

namespace fais::station {

/// `b` burning at `at`; `neighbours_burning` the centroids of its burning neighbours; `burning`
/// the centroids of every building believed burning (b's own may be among them: ignored).
double hull_value(Point at, std::span<const Point> neighbours_burning, std::span<const Point> burning, const ValuationConfig& config);

/// The convex hull of `points` (CGAL's convex_hull_2), counter-clockwise, without collinear
/// points; fewer than three distinct points come back as they are (distinct). Also for B3's fire
/// clusters (brigade/mrl_hull.hpp), so CGAL stays in one translation unit.
std::vector<Point> convex_hull(std::span<const Point> points);

}  // namespace fais::station
