// Line-of-sight perception after the server's LineOfSightPerception (rcrs-model.md 3.4).
//
// Where the server and FAIS differ on purpose:
// - The server intersects each ray with every edge of every entity whose bounds meet the square
//   of side 2*range around the viewer. A uniform grid gives the same candidates (any edge a ray
//   can reach lies in that square), and each edge is tried only against the rays whose bearing
//   falls inside the angle it subtends, so a query costs about (edges in range) + (hits).
// - The server drops hits at ray parameter 0, so a wall under the viewer's feet is either
//   ignored or, through rounding, hit at 1e-17; FAIS decides exactly (integer tests) and treats
//   the viewer as standing just inside its area (see crosses_at_origin).
// - The server sorts hits by distance and stops at the first wall, so of two walls at the same
//   distance (two buildings' copies of a shared wall, or a corner where two buildings meet) it
//   sees whichever its hash set listed first. FAIS sees every area met within kTieMm of the
//   first wall, which is symmetric and deterministic.
// - Blockade outlines are not modelled: FAIS's fire-only worlds have none.

#include "fais/kernel/line_of_sight.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "fais/core/error.hpp"

namespace fais::kernel {
namespace {

// Keeps every cross product of coordinate differences below 2^61, so int64 arithmetic is exact.
constexpr std::int64_t kMaxAbsCoordinate = std::int64_t{1} << 29;
// Hits this close behind the first wall count as on it. Two copies of one wall give bit-identical
// distances; walls that meet at a corner differ by rounding (~1e-11 mm at 30 m), far below this.
constexpr double kTieMm = 1e-6;
// Widens each edge's bearing interval before picking rays, so the pre-filter never drops a ray
// that the exact test would accept (atan2 and sin/cos differ from each other by ~1e-16 rad).
constexpr double kBearingSlackRad = 1e-9;
// Grid cell: a quarter of the range keeps the cells a query visits to about 9x9 while each cell
// holds few edges; the floor and the cap keep tiny ranges and huge maps sane.
constexpr std::int64_t kMinCellMm = 1000;
constexpr std::int64_t kMaxCells = std::int64_t{1} << 22;

struct Vec {
  double x;
  double y;
};

std::int64_t cross(std::int64_t ax, std::int64_t ay, std::int64_t bx, std::int64_t by) { return ax * by - ay * bx; }

bool in_bounds(Point p) {
  return std::abs(std::int64_t{p.x}) <= kMaxAbsCoordinate && std::abs(std::int64_t{p.y}) <= kMaxAbsCoordinate;
}

/// Whether o lies on the closed segment a-b, exactly.
bool on_segment(Point a, Point b, Point o) {
  return cross(std::int64_t{o.x} - a.x, std::int64_t{o.y} - a.y, std::int64_t{b.x} - a.x, std::int64_t{b.y} - a.y) ==
             0 &&
         std::min(a.x, b.x) <= o.x && o.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= o.y &&
         o.y <= std::max(a.y, b.y);
}

// A ray from o along d, where o lies on edge a-b, with o moved by an infinitesimal eps*w. The
// exact limit as eps -> 0: with f(x) = cross(E, x - a), f(o + eps w + t d) = eps*cw + t*cd, so the
// ray meets the edge's line at t = -eps*cw/cd, which is positive when cw and cd have opposite
// signs. If o is inside the edge that point is on the edge; if o is an end point, the point's
// first-order offset along E decides (>= 0 past the start, <= 0 before the end; the edge is
// closed, as it is for ordinary hits). w = 0 (no standing area) never meets: the server's rule.
bool crosses_at_origin(Point a, Point b, Point o, Vec w, Vec d) {
  const double ex = static_cast<double>(b.x) - a.x;
  const double ey = static_cast<double>(b.y) - a.y;
  const double cw = ex * w.y - ey * w.x;
  const double cd = ex * d.y - ey * d.x;
  if (cw == 0 || cd == 0 || (cw > 0) == (cd > 0)) return false;
  const bool at_start = o == a;
  const bool at_end = o == b;
  if (!at_start && !at_end) return true;
  const double k = cw / cd;
  const double along = (w.x - k * d.x) * ex + (w.y - k * d.y) * ey;
  return at_start ? along >= 0 : along <= 0;
}

double squared_distance_to_segment(double px, double py, double qx, double qy) {
  // Distance from the origin to segment P-Q.
  const double ex = qx - px;
  const double ey = qy - py;
  const double len2 = ex * ex + ey * ey;
  double s = len2 > 0 ? -(px * ex + py * ey) / len2 : 0.0;
  s = std::clamp(s, 0.0, 1.0);
  const double x = px + s * ex;
  const double y = py + s * ey;
  return x * x + y * y;
}

/// Bearing of (x, y) in the rays' convention: 0 along +y, growing towards +x, in [0, 2pi).
double bearing(double x, double y) {
  const double a = std::atan2(x, y);
  return a < 0 ? a + 2 * std::numbers::pi : a;
}

struct Hit {
  double t_mm;
  std::uint32_t ray;
  std::uint32_t area;
  bool blocking;
};

// Per-thread scratch so const queries allocate nothing in steady state and stay thread-safe.
// Marks are generation stamps: a slot is "set" when it equals the current generation, so a new
// query clears everything by bumping one counter.
struct Scratch {
  std::vector<std::uint32_t> segment_mark;
  std::vector<std::uint32_t> area_mark;
  std::uint32_t generation = 0;
  std::vector<Hit> hits;
  std::vector<double> first_wall_mm;
  std::vector<std::uint32_t> at_origin;

  std::uint32_t begin(std::size_t segments, std::size_t areas) {
    if (segment_mark.size() < segments) segment_mark.resize(segments, 0);
    if (area_mark.size() < areas) area_mark.resize(areas, 0);
    if (++generation == 0) {
      std::fill(segment_mark.begin(), segment_mark.end(), 0);
      std::fill(area_mark.begin(), area_mark.end(), 0);
      generation = 1;
    }
    hits.clear();
    at_origin.clear();
    return generation;
  }
};

Scratch& scratch() {
  thread_local Scratch s;
  return s;
}

int positive_int(const fais::Config& config, const std::string& key, int fallback) {
  const std::int64_t v = config.get_int(key, fallback);
  if (v <= 0 || v > std::numeric_limits<int>::max()) {
    const auto origin = config.origin(key);
    const std::string where = origin ? origin->file + ":" + std::to_string(origin->line) + ": " : "";
    throw fais::InputError(where + key + ": must be a positive integer, got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

}  // namespace

PerceptionConfig PerceptionConfig::from(const fais::Config& config) {
  const PerceptionConfig d;
  PerceptionConfig c;
  c.range_mm = positive_int(config, "perception.los.max-distance", d.range_mm);
  c.ray_count = positive_int(config, "perception.los.ray-count", d.ray_count);
  c.hp_precision = positive_int(config, "perception.los.precision.hp", d.hp_precision);
  c.damage_precision = positive_int(config, "perception.los.precision.damage", d.damage_precision);
  return c;
}

int round_reading(int value, int precision) {
  // The server's LineOfSightPerception.round: truncate to the precision, then add one step when
  // the remainder is at least half of it.
  if (precision <= 1) return value;
  const int remainder = value % precision;
  return value - remainder + (remainder >= precision / 2 ? precision : 0);
}

LineOfSight::LineOfSight(const fais::Map& map, PerceptionConfig config) : map_(map), config_(config) {
  if (config_.range_mm <= 0) throw fais::InputError("perception: range_mm must be positive");
  if (config_.ray_count <= 0) throw fais::InputError("perception: ray_count must be positive");

  // Same angle arithmetic as the server (i * (2pi / n)), so ray directions match bit for bit.
  const double step = std::numbers::pi * 2 / config_.ray_count;
  rays_.reserve(static_cast<std::size_t>(config_.ray_count));
  for (int i = 0; i < config_.ray_count; ++i) rays_.push_back({std::sin(i * step), std::cos(i * step)});

  auto add_area = [this](const fais::Area& area, bool is_building) {
    const auto index = static_cast<std::uint32_t>(area_ids_.size());
    area_ids_.push_back(area.id);
    for (const fais::AreaEdge& e : area.edges) {
      if (!in_bounds(e.start) || !in_bounds(e.end)) {
        throw fais::InputError("perception: area " + std::to_string(area.id) + " has a coordinate beyond +-2^29 mm");
      }
      segments_.push_back({e.start, e.end, index, is_building && !e.passable()});
    }
  };
  for (const fais::Building& b : map.buildings) add_area(b, true);
  for (const fais::Road& r : map.roads) add_area(r, false);
  if (segments_.empty()) return;

  std::int64_t x0 = kMaxAbsCoordinate, y0 = kMaxAbsCoordinate, x1 = -kMaxAbsCoordinate, y1 = -kMaxAbsCoordinate;
  for (const Segment& s : segments_) {
    x0 = std::min<std::int64_t>({x0, s.a.x, s.b.x});
    y0 = std::min<std::int64_t>({y0, s.a.y, s.b.y});
    x1 = std::max<std::int64_t>({x1, s.a.x, s.b.x});
    y1 = std::max<std::int64_t>({y1, s.a.y, s.b.y});
  }
  cell_mm_ = std::max<std::int64_t>(kMinCellMm, config_.range_mm / 4);
  while (((x1 - x0) / cell_mm_ + 1) * ((y1 - y0) / cell_mm_ + 1) > kMaxCells) cell_mm_ *= 2;
  grid_x0_ = x0;
  grid_y0_ = y0;
  columns_ = static_cast<int>((x1 - x0) / cell_mm_ + 1);
  rows_ = static_cast<int>((y1 - y0) / cell_mm_ + 1);

  // Two passes (count, then fill) build the compressed cell lists without per-cell vectors. A
  // segment goes into every cell its bounding box covers: a little over-inclusive for diagonals,
  // which the per-query marks absorb.
  const auto cells = static_cast<std::size_t>(columns_) * static_cast<std::size_t>(rows_);
  cell_start_.assign(cells + 1, 0);
  auto for_cells = [this](const Segment& s, auto&& f) {
    const CellRange r =
        cells_covering(std::min(s.a.x, s.b.x), std::min(s.a.y, s.b.y), std::max(s.a.x, s.b.x), std::max(s.a.y, s.b.y));
    for (int cy = r.y0; cy <= r.y1; ++cy) {
      for (int cx = r.x0; cx <= r.x1; ++cx) f(static_cast<std::size_t>(cy) * columns_ + cx);
    }
  };
  for (const Segment& s : segments_) for_cells(s, [this](std::size_t c) { ++cell_start_[c + 1]; });
  for (std::size_t c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
  cell_items_.resize(cell_start_[cells]);
  std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
  for (std::uint32_t i = 0; i < segments_.size(); ++i) {
    for_cells(segments_[i], [&](std::size_t c) { cell_items_[fill[c]++] = i; });
  }
}

LineOfSight::CellRange LineOfSight::cells_covering(std::int64_t x0, std::int64_t y0, std::int64_t x1,
                                                   std::int64_t y1) const {
  auto column = [this](std::int64_t x) {
    return static_cast<int>(std::clamp<std::int64_t>((x - grid_x0_) / cell_mm_, 0, columns_ - 1));
  };
  auto row = [this](std::int64_t y) {
    return static_cast<int>(std::clamp<std::int64_t>((y - grid_y0_) / cell_mm_, 0, rows_ - 1));
  };
  const std::int64_t gx1 = grid_x0_ + columns_ * cell_mm_;
  const std::int64_t gy1 = grid_y0_ + rows_ * cell_mm_;
  if (columns_ == 0 || x1 < grid_x0_ || y1 < grid_y0_ || x0 >= gx1 || y0 >= gy1) return {0, 0, -1, -1};
  return {column(x0), row(y0), column(x1), row(y1)};
}

LineOfSight::Direction LineOfSight::inward_direction(Point at, EntityId standing_in) const {
  // The direction into `standing_in` at a point of its outline: the inner normal of the edge
  // under the point, or at a corner the sum of both edges' unit inner normals (the bisector of
  // the interior angle, for convex and reflex corners alike). Zero when `at` is not on the
  // outline, or the area is unknown.
  const fais::Area* area = standing_in == kNoEntity ? nullptr : map_.area(standing_in);
  if (area == nullptr || area->edges.empty()) return {0, 0};
  double twice_signed_area = 0;
  for (const fais::AreaEdge& e : area->edges) {
    twice_signed_area += static_cast<double>(e.start.x) * e.end.y - static_cast<double>(e.end.x) * e.start.y;
  }
  // Inner normal = left normal for a counter-clockwise outline, right normal otherwise.
  const double side = twice_signed_area < 0 ? -1.0 : 1.0;
  auto inner_normal = [side](const fais::AreaEdge& e) -> Vec {
    const double ex = static_cast<double>(e.end.x) - e.start.x;
    const double ey = static_cast<double>(e.end.y) - e.start.y;
    const double len = std::hypot(ex, ey);
    return {side * -ey / len, side * ex / len};
  };
  const fais::AreaEdge* incoming = nullptr;
  const fais::AreaEdge* outgoing = nullptr;
  for (const fais::AreaEdge& e : area->edges) {
    if (e.start == e.end || !on_segment(e.start, e.end, at)) continue;
    if (at != e.start && at != e.end) {
      const Vec n = inner_normal(e);
      return {n.x, n.y};
    }
    if (at == e.end && incoming == nullptr) incoming = &e;
    if (at == e.start && outgoing == nullptr) outgoing = &e;
  }
  Vec w{0, 0};
  for (const fais::AreaEdge* e : {incoming, outgoing}) {
    if (e == nullptr) continue;
    const Vec n = inner_normal(*e);
    w.x += n.x;
    w.y += n.y;
  }
  return {w.x, w.y};
}

std::vector<EntityId> LineOfSight::visible_areas(Point from, EntityId standing_in) const {
  std::vector<EntityId> out;
  const bool standing_known = standing_in != kNoEntity && map_.area(standing_in) != nullptr;
  if (standing_known) out.push_back(standing_in);
  if (!in_bounds(from)) return out;

  Scratch& s = scratch();
  const std::uint32_t generation = s.begin(segments_.size(), area_ids_.size());
  const double range = config_.range_mm;
  const double slack_range = range + 1.0;
  const auto n = static_cast<std::int64_t>(rays_.size());
  const double step = std::numbers::pi * 2 / static_cast<double>(n);

  const CellRange cells =
      cells_covering(std::int64_t{from.x} - config_.range_mm, std::int64_t{from.y} - config_.range_mm,
                     std::int64_t{from.x} + config_.range_mm, std::int64_t{from.y} + config_.range_mm);
  for (int cy = cells.y0; cy <= cells.y1; ++cy) {
    for (int cx = cells.x0; cx <= cells.x1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * columns_ + cx;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::uint32_t index = cell_items_[k];
        if (s.segment_mark[index] == generation) continue;
        s.segment_mark[index] = generation;
        const Segment& g = segments_[index];
        const std::int64_t px = std::int64_t{g.a.x} - from.x, py = std::int64_t{g.a.y} - from.y;
        const std::int64_t qx = std::int64_t{g.b.x} - from.x, qy = std::int64_t{g.b.y} - from.y;
        // cross(P, E) with E = Q - P equals cross(P, Q): exact, and the numerator of every hit
        // distance on this edge.
        const std::int64_t num = cross(px, py, qx, qy);
        if (num == 0) {
          // The viewer is on the edge's line: on the edge itself it needs the origin rule; off
          // it, every ray either runs along the line (parallel) or leaves it at distance 0.
          if (on_segment(g.a, g.b, from)) s.at_origin.push_back(index);
          continue;
        }
        const double dpx = static_cast<double>(px), dpy = static_cast<double>(py);
        const double dqx = static_cast<double>(qx), dqy = static_cast<double>(qy);
        if (squared_distance_to_segment(dpx, dpy, dqx, dqy) > slack_range * slack_range) continue;

        // The edge subtends less than half a turn; the sign of cross(P, Q) says which way round,
        // exactly (positive: Q is counter-clockwise of P, i.e. at a smaller bearing).
        double lo = bearing(dpx, dpy);
        double hi = bearing(dqx, dqy);
        if (num > 0) std::swap(lo, hi);
        if (hi < lo) hi += 2 * std::numbers::pi;
        const auto first = static_cast<std::int64_t>(std::ceil((lo - kBearingSlackRad) / step));
        const auto last = static_cast<std::int64_t>(std::floor((hi + kBearingSlackRad) / step));

        const double ex = dqx - dpx, ey = dqy - dpy, dnum = static_cast<double>(num);
        for (std::int64_t r = first; r <= last; ++r) {
          const auto ray = static_cast<std::uint32_t>(((r % n) + n) % n);
          const Direction d = rays_[ray];
          const double denom = d.x * ey - d.y * ex;
          if (denom == 0) continue;  // parallel: the server's intersection is NaN, never a hit
          const double t = dnum / denom;
          if (!(t > 0 && t <= range)) continue;
          const double u = (dpx * d.y - dpy * d.x) / denom;
          if (u < 0 || u > 1) continue;
          s.hits.push_back({t, ray, g.area, g.blocking});
        }
      }
    }
  }

  // Edges under the viewer's feet are rare (a point exactly on an outline); only they need the
  // inward direction.
  const Direction w = s.at_origin.empty() ? Direction{0, 0} : inward_direction(from, standing_in);
  if (w.x != 0 || w.y != 0) {
    for (const std::uint32_t index : s.at_origin) {
      const Segment& g = segments_[index];
      for (std::uint32_t ray = 0; ray < rays_.size(); ++ray) {
        if (crosses_at_origin(g.a, g.b, from, {w.x, w.y}, {rays_[ray].x, rays_[ray].y})) {
          s.hits.push_back({0.0, ray, g.area, g.blocking});
        }
      }
    }
  }

  // Hits arrive in grid order, not distance order; two passes (first wall per ray, then
  // everything up to it) avoid sorting them.
  s.first_wall_mm.assign(rays_.size(), std::numeric_limits<double>::infinity());
  for (const Hit& h : s.hits) {
    if (h.blocking) s.first_wall_mm[h.ray] = std::min(s.first_wall_mm[h.ray], h.t_mm);
  }
  for (const Hit& h : s.hits) {
    if (h.t_mm > s.first_wall_mm[h.ray] + kTieMm || s.area_mark[h.area] == generation) continue;
    s.area_mark[h.area] = generation;
    out.push_back(area_ids_[h.area]);
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

bool LineOfSight::clear_line(Point from, Point to, EntityId standing_in) const {
  if (from == to) return true;
  if (!in_bounds(from) || !in_bounds(to)) return false;
  Scratch& s = scratch();
  const std::uint32_t generation = s.begin(segments_.size(), area_ids_.size());
  const std::int64_t dx = std::int64_t{to.x} - from.x, dy = std::int64_t{to.y} - from.y;
  // Computed only if some wall passes through `from`: most lines never need it.
  bool have_inward = false;
  Direction w{0, 0};

  const CellRange cells =
      cells_covering(std::min(from.x, to.x), std::min(from.y, to.y), std::max(from.x, to.x), std::max(from.y, to.y));
  for (int cy = cells.y0; cy <= cells.y1; ++cy) {
    for (int cx = cells.x0; cx <= cells.x1; ++cx) {
      const std::size_t c = static_cast<std::size_t>(cy) * columns_ + cx;
      for (std::uint32_t k = cell_start_[c]; k < cell_start_[c + 1]; ++k) {
        const std::uint32_t index = cell_items_[k];
        const Segment& g = segments_[index];
        if (!g.blocking || s.segment_mark[index] == generation) continue;
        s.segment_mark[index] = generation;
        // Both end points are integers, so the whole test is exact: with D = to - from and
        // E = b - a, the wall meets the segment at t = cross(P, E)/cross(D, E) along D and
        // u = cross(P, D)/cross(D, E) along E, P = a - from.
        const std::int64_t px = std::int64_t{g.a.x} - from.x, py = std::int64_t{g.a.y} - from.y;
        const std::int64_t ex = std::int64_t{g.b.x} - g.a.x, ey = std::int64_t{g.b.y} - g.a.y;
        std::int64_t num = cross(px, py, ex, ey);
        if (num == 0) {
          if (!on_segment(g.a, g.b, from)) continue;
          if (!have_inward) {
            w = inward_direction(from, standing_in);
            have_inward = true;
          }
          if (crosses_at_origin(g.a, g.b, from, {w.x, w.y}, {static_cast<double>(dx), static_cast<double>(dy)})) {
            return false;
          }
          continue;
        }
        std::int64_t denom = cross(dx, dy, ex, ey);
        if (denom == 0) continue;  // parallel walls never stop a line, as in the server
        std::int64_t unum = cross(px, py, dx, dy);
        if (denom < 0) {
          num = -num;
          unum = -unum;
          denom = -denom;
        }
        // Open at both ends of the line (t in (0, 1)), closed on the wall (u in [0, 1]).
        if (num > 0 && num < denom && unum >= 0 && unum <= denom) return false;
      }
    }
  }
  return true;
}

bool LineOfSight::sees_point(Point from, Point to, EntityId standing_in) const {
  return fais::distance_mm(from, to) <= config_.range_mm && clear_line(from, to, standing_in);
}

}  // namespace fais::kernel
