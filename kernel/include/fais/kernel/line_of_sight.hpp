#pragma once
// The kernel's line-of-sight perception: which areas and which points an agent sees this cycle,
// after the server's LineOfSightPerception (rcrs-model.md 3.4). Geometry only, no DDS: the kernel
// node turns the answers into each agent's perception sample.

#include <cstdint>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"

namespace fais::kernel {

/// Line-of-sight settings (rcrs-model.md 3.4). The defaults are the values every bundled map's
/// perception.cfg sets (the server's code defaults differ: 720 rays, damage precision 100).
struct PerceptionConfig {
  int range_mm = 30000;       ///< perception.los.max-distance: length of every ray, in mm
  int ray_count = 72;         ///< perception.los.ray-count: rays per viewer, one every 360/n degrees
  int hp_precision = 1000;    ///< perception.los.precision.hp: other humans' HP is rounded to this
  int damage_precision = 50;  ///< perception.los.precision.damage: other humans' damage likewise

  /// Reads perception.los.{max-distance, ray-count, precision.hp, precision.damage}; absent keys
  /// keep the defaults above. Throws fais::InputError "<file>:<line>: <key>: ..." for a value
  /// that is not a positive integer.
  static PerceptionConfig from(const fais::Config& config);
};

/// Rounds a reading of another human (HP, damage) to `precision`, half up, as the server does
/// before sending it: round_reading(1499, 1000) == 1000, round_reading(1500, 1000) == 2000.
int round_reading(int value, int precision);

/// Ray-cast visibility on a static map (rcrs-model.md 3.4).
///
/// A viewer at point p casts `ray_count` rays of length `range_mm`; ray i points along
/// (sin a, cos a) with a = i * 360/n degrees, so ray 0 points to +y. A ray meets the edges of
/// buildings and roads; only building walls (building edges without a neighbour) stop it. Every
/// area with an edge the ray meets up to and including its first wall is seen, and so is the
/// area the viewer stands in. Edges parallel to a ray are never met; a ray that touches an
/// edge's end point meets it. Every edge met at the first wall's distance counts (both copies of
/// a wall two buildings share, both walls at a corner where buildings meet), so ties never
/// depend on iteration order.
///
/// A viewer exactly on an edge is taken to stand an infinitesimal step inside `standing_in`:
/// a ray leaving `standing_in` through a wall under the viewer's feet stops at once, and one
/// entering a neighbouring building through a wall under its feet stops too (that building is
/// seen: the viewer touches it). So a centre on its own wall still cannot see through it.
///
/// Units are mm. Construction indexes every edge in a uniform grid (O(edges)); a query touches
/// only the edges within range. Queries are const and may run on several threads at once (their
/// scratch space is thread-local). The map must outlive this object, be reindexed, and have its
/// coordinates within +-2^29 mm; a query point outside that range sees only its standing area.
class LineOfSight {
public:
  /// Indexes the map's edges. Throws fais::InputError if `config` has a non-positive range or
  /// ray count, or the map has coordinates beyond +-2^29 mm.
  LineOfSight(const fais::Map& map, PerceptionConfig config);

  /// The areas seen from `from` by a viewer standing in area `standing_in`, in ascending id
  /// order, without duplicates. `standing_in` is always part of the answer when it is an area
  /// of the map; kNoEntity (or an unknown id) means "not standing in a known area", in which
  /// case an edge under the viewer's feet neither blocks nor is seen (the server's rule).
  std::vector<EntityId> visible_areas(Point from, EntityId standing_in) const;

  /// True when no building wall stops the straight segment from `from` to `to` (the test the
  /// server applies to every human in range). A wall through `to` does not stop it: a human on
  /// the near face of a wall is seen. A wall through `from` follows the standing-in rule above.
  /// Range is not checked; see sees_point.
  bool clear_line(Point from, Point to, EntityId standing_in = kNoEntity) const;

  /// True when `to` is within range_mm of `from` and the line between them is clear: whether a
  /// viewer sees a human standing at `to`.
  bool sees_point(Point from, Point to, EntityId standing_in = kNoEntity) const;

  const PerceptionConfig& config() const { return config_; }
  const fais::Map& map() const { return map_; }

private:
  /// One edge of one area, copied out of the map so the hot loops read contiguous memory.
  struct Segment {
    Point a;
    Point b;
    std::uint32_t area;  ///< index into area_ids_
    bool blocking;       ///< a building wall
  };
  struct Direction {
    double x;
    double y;
  };

  struct CellRange {
    int x0, y0, x1, y1;
    bool empty() const { return x0 > x1 || y0 > y1; }
  };
  CellRange cells_covering(std::int64_t x0, std::int64_t y0, std::int64_t x1, std::int64_t y1) const;
  Direction inward_direction(Point at, EntityId standing_in) const;

  const fais::Map& map_;
  PerceptionConfig config_;
  std::vector<Direction> rays_;
  std::vector<Segment> segments_;
  std::vector<EntityId> area_ids_;
  // Uniform grid: cell c holds segment indices cell_items_[cell_start_[c] .. cell_start_[c+1]).
  std::int64_t grid_x0_ = 0;
  std::int64_t grid_y0_ = 0;
  std::int64_t cell_mm_ = 1;
  int columns_ = 0;
  int rows_ = 0;
  std::vector<std::uint32_t> cell_start_;
  std::vector<std::uint32_t> cell_items_;
};

}  // namespace fais::kernel
