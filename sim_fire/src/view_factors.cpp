#include "fais/sim_fire/view_factors.hpp"

#include <unistd.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <bit>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <numbers>
#include <random>
#include <system_error>
#include <thread>

#include "fais/core/error.hpp"

namespace fais::sim_fire {

namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();
/// Hits nearer than this to a ray's start are the neighbour's copy of a shared wall.
constexpr double kTouchingMm = 1.0;
/// Slack of the grid: a wall is filed in every cell it passes within this distance of, and the
/// traversal goes on until the best hit is this much nearer than the cell's exit. It only has to
/// exceed floating-point noise (1e-4 mm on a 10 km map); it makes the grid find exactly the wall
/// a brute-force scan over all walls finds.
constexpr double kMarginMm = 1.0;
/// Grid cells hold the map's area of about this many walls each (the mean wall length bounds
/// the cell from below). Measured on sakae, kobe and paris: 0.25 to 1 equal, 8 twice as slow.
constexpr double kWallsPerCell = 0.5;

// ---- walls and rays ---------------------------------------------------------------------------

struct Wall {
  double ax, ay;  ///< first apex, mm
  double ex, ey;  ///< second apex minus first
  double inside;  ///< +1 if the owner's interior is left of a -> a+e (counter-clockwise), -1 right, 0 flat
  std::uint32_t owner;
  std::uint32_t rays;
};

struct Walls {
  std::vector<Wall> all;
  std::vector<std::uint32_t> first;  ///< per building, index of its first wall; size n+1
};

Walls walls_of(const Map& map, double ray_rate) {
  Walls w;
  w.first.reserve(map.buildings.size() + 1);
  for (std::size_t b = 0; b < map.buildings.size(); ++b) {
    w.first.push_back(static_cast<std::uint32_t>(w.all.size()));
    const auto& apexes = map.buildings[b].apexes;
    const double area = signed_area_mm2(apexes);
    const double inside = area > 0 ? 1.0 : area < 0 ? -1.0 : 0.0;
    for (std::size_t i = 0; i < apexes.size(); ++i) {
      const Point a = apexes[i];
      const Point c = apexes[(i + 1) % apexes.size()];
      if (a == c) continue;  // Wall.validate: zero-length walls are dropped
      const double ex = static_cast<double>(c.x) - a.x;
      const double ey = static_cast<double>(c.y) - a.y;
      const double length_mm = std::sqrt(ex * ex + ey * ey);  // java.awt.Point.distance
      const double rays = std::ceil(length_mm * ray_rate);
      w.all.push_back({static_cast<double>(a.x), static_cast<double>(a.y), ex, ey, inside,
                       static_cast<std::uint32_t>(b), static_cast<std::uint32_t>(rays)});
    }
  }
  w.first.push_back(static_cast<std::uint32_t>(w.all.size()));
  return w;
}

/// A uniform double in [0, 1) from the top 53 bits, the same on every platform.
double unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// Distance along the ray (start s, unit direction d) to where it crosses wall w, or infinity.
/// Parallel walls never count (zero denominator).
inline double hit_distance(const Wall& w, double sx, double sy, double dx, double dy, double max_mm,
                           bool ignore_touching) {
  const double denom = dx * w.ey - dy * w.ex;
  if (denom == 0) return kInf;
  const double wx = w.ax - sx;
  const double wy = w.ay - sy;
  const double s = (wx * w.ey - wy * w.ex) / denom;
  const double t = (wx * dy - wy * dx) / denom;
  if (!(t >= 0 && t <= 1) || !(s <= max_mm)) return kInf;
  if (ignore_touching ? !(s >= kTouchingMm) : !(s > 0)) return kInf;
  return s;
}

/// Does the ray meet wall w from its owner's inside? (Its direction crosses the wall from the
/// interior side: denom has the sign of `inside`.)
inline bool from_inside(const Wall& w, double dx, double dy) { return (dx * w.ey - dy * w.ex) * w.inside > 0; }

/// The nearest hit of one ray, kept while the walls are scanned in any order. Equal distances go
/// to the lower wall index, so the scan order never matters. A ray reaching a shared wall from
/// inside one building hits both copies at distances that differ by rounding only; with
/// inner_face_wins, among hits within kTouchingMm of the nearest, one met from its own building's
/// inside wins: the ray stops at the face of the building it is in.
class Nearest {
public:
  explicit Nearest(bool inner_face_wins) : touching_(inner_face_wins) {}
  void offer(std::uint32_t i, double d, const Wall& w, double dx, double dy) {
    if (d == kInf) return;
    if (d < best_ || (d == best_ && i < wall_)) {
      best_ = d;
      wall_ = i;
    }
    if (touching_ && (d < facing_best_ || (d == facing_best_ && i < facing_wall_)) && from_inside(w, dx, dy)) {
      facing_best_ = d;
      facing_wall_ = i;
    }
  }
  /// Hits nearer than this are all known once the scan has covered the ray up to it.
  double settled() const { return touching_ ? best_ + kTouchingMm : best_; }
  std::uint32_t wall() const { return facing_wall_ != kNone && facing_best_ <= best_ + kTouchingMm ? facing_wall_ : wall_; }

private:
  bool touching_;
  double best_ = kInf, facing_best_ = kInf;
  std::uint32_t wall_ = kNone, facing_wall_ = kNone;
};

// ---- uniform grid over the walls --------------------------------------------------------------

/// Does segment a + t*e, t in [0,1], meet the box (Liang-Barsky clip)?
bool meets_box(const Wall& w, double x0, double y0, double x1, double y1) {
  double t0 = 0;
  double t1 = 1;
  const double p[4] = {-w.ex, w.ex, -w.ey, w.ey};
  const double q[4] = {w.ax - x0, x1 - w.ax, w.ay - y0, y1 - w.ay};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] < 0) return false;
      continue;
    }
    const double r = q[i] / p[i];
    if (p[i] < 0) t0 = std::max(t0, r);
    else t1 = std::min(t1, r);
    if (t0 > t1) return false;
  }
  return true;
}

class Grid {
public:
  explicit Grid(const std::vector<Wall>& walls) : walls_(walls) {
    if (walls.empty()) return;
    double x1 = -kInf, y1 = -kInf, total_length = 0;
    x0_ = y0_ = kInf;
    for (const Wall& w : walls) {
      x0_ = std::min({x0_, w.ax, w.ax + w.ex});
      y0_ = std::min({y0_, w.ay, w.ay + w.ey});
      x1 = std::max({x1, w.ax, w.ax + w.ex});
      y1 = std::max({y1, w.ay, w.ay + w.ey});
      total_length += std::hypot(w.ex, w.ey);
    }
    x0_ -= 2 * kMarginMm;
    y0_ -= 2 * kMarginMm;
    x1 += 2 * kMarginMm;
    y1 += 2 * kMarginMm;
    // Cells no smaller than the mean wall, else each wall is filed many times.
    const double area = (x1 - x0_) * (y1 - y0_);
    cell_ = std::max({std::sqrt(area * kWallsPerCell / static_cast<double>(walls.size())),
                      total_length / static_cast<double>(walls.size()), 4 * kMarginMm});
    nx_ = std::max(1, static_cast<int>(std::ceil((x1 - x0_) / cell_)));
    ny_ = std::max(1, static_cast<int>(std::ceil((y1 - y0_) / cell_)));
    start_.assign(static_cast<std::size_t>(nx_) * ny_ + 1, 0);
    // Two passes (count, then fill) give a compact cell -> walls table.
    for (int pass = 0; pass < 2; ++pass) {
      std::vector<std::uint32_t> fill;
      if (pass == 1) {
        for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
        items_.resize(start_.back());
        fill.assign(start_.begin(), start_.end() - 1);
      }
      for (std::uint32_t i = 0; i < walls.size(); ++i) {
        const Wall& w = walls[i];
        const int cx0 = column(std::min(w.ax, w.ax + w.ex) - kMarginMm);
        const int cx1 = column(std::max(w.ax, w.ax + w.ex) + kMarginMm);
        const int cy0 = row(std::min(w.ay, w.ay + w.ey) - kMarginMm);
        const int cy1 = row(std::max(w.ay, w.ay + w.ey) + kMarginMm);
        for (int cy = cy0; cy <= cy1; ++cy) {
          for (int cx = cx0; cx <= cx1; ++cx) {
            const double bx = x0_ + cx * cell_;
            const double by = y0_ + cy * cell_;
            if (!meets_box(w, bx - kMarginMm, by - kMarginMm, bx + cell_ + kMarginMm, by + cell_ + kMarginMm)) continue;
            const std::size_t c = static_cast<std::size_t>(cy) * nx_ + cx;
            if (pass == 0) ++start_[c + 1];
            else items_[fill[c]++] = i;
          }
        }
      }
    }
  }

  /// The wall the ray hits first (see Nearest), skipping wall `own`, or kNone. `stamp` (one entry
  /// per wall, all below `ray_id`) keeps a wall filed in several cells from being tested twice.
  /// Amanatides-Woo traversal from the start cell outwards.
  std::uint32_t nearest(std::uint32_t own, double sx, double sy, double dx, double dy, const RadiationConfig& config,
                        std::vector<std::uint32_t>& stamp, std::uint32_t ray_id) const {
    if (walls_.empty()) return kNone;
    int ix = column(sx);
    int iy = row(sy);
    const int step_x = dx > 0 ? 1 : -1;
    const int step_y = dy > 0 ? 1 : -1;
    double next_x = dx == 0 ? kInf : (x0_ + (ix + (dx > 0 ? 1 : 0)) * cell_ - sx) / dx;
    double next_y = dy == 0 ? kInf : (y0_ + (iy + (dy > 0 ? 1 : 0)) * cell_ - sy) / dy;
    const double delta_x = dx == 0 ? kInf : cell_ / std::abs(dx);
    const double delta_y = dy == 0 ? kInf : cell_ / std::abs(dy);
    const double max_mm = config.max_ray_distance_mm;
    Nearest best(config.inner_face_wins);
    stamp[own] = ray_id;
    for (;;) {
      const std::size_t c = static_cast<std::size_t>(iy) * nx_ + ix;
      for (std::uint32_t k = start_[c]; k < start_[c + 1]; ++k) {
        const std::uint32_t i = items_[k];
        if (stamp[i] == ray_id) continue;
        stamp[i] = ray_id;
        best.offer(i, hit_distance(walls_[i], sx, sy, dx, dy, max_mm, config.ignore_touching_walls), walls_[i], dx, dy);
      }
      const double exit = std::min(next_x, next_y);
      if (exit >= max_mm || best.settled() <= exit - kMarginMm) break;
      if (next_x < next_y) {
        ix += step_x;
        if (ix < 0 || ix >= nx_) break;
        next_x += delta_x;
      } else {
        iy += step_y;
        if (iy < 0 || iy >= ny_) break;
        next_y += delta_y;
      }
    }
    return best.wall();
  }

private:
  int column(double x) const { return std::clamp(static_cast<int>(std::floor((x - x0_) / cell_)), 0, nx_ - 1); }
  int row(double y) const { return std::clamp(static_cast<int>(std::floor((y - y0_) / cell_)), 0, ny_ - 1); }

  const std::vector<Wall>& walls_;
  double x0_ = 0, y0_ = 0, cell_ = 1;
  int nx_ = 1, ny_ = 1;
  std::vector<std::uint32_t> start_;  ///< per cell, first index into items_; size cells+1
  std::vector<std::uint32_t> items_;  ///< wall indices
};

void validate(const RadiationConfig& c) {
  if (!(c.ray_rate > 0 && c.ray_rate <= 1))
    throw InputError("RadiationConfig: ray_rate must be in (0, 1] rays per mm, got " + std::to_string(c.ray_rate));
  if (!(c.max_ray_distance_mm > 0 && std::isfinite(c.max_ray_distance_mm)))
    throw InputError("RadiationConfig: max_ray_distance_mm must be positive and finite, got " +
                     std::to_string(c.max_ray_distance_mm));
}

// ---- cache file -------------------------------------------------------------------------------

constexpr std::uint32_t kFormatVersion = 1;
constexpr char kMagic[8] = {'F', 'A', 'I', 'S', 'V', 'F', 'A', 'C'};
constexpr std::size_t kHeaderBytes = 64;
constexpr std::size_t kPerBuildingBytes = 8;  // u32 rays, u32 target count
constexpr std::size_t kPerTargetBytes = 12;   // u32 building, f64 fraction
constexpr std::size_t kChecksumBytes = 8;

class Fnv1a {
public:
  void bytes(const void* data, std::size_t n) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < n; ++i) h_ = (h_ ^ p[i]) * 0x100000001b3ULL;
  }
  template <typename T>
  void value(T v) {
    bytes(&v, sizeof v);
  }
  std::uint64_t digest() const { return h_; }

private:
  std::uint64_t h_ = 0xcbf29ce484222325ULL;
};

std::uint32_t flags(const RadiationConfig& c) {
  return (c.ignore_touching_walls ? 1U : 0U) | (c.inner_face_wins ? 2U : 0U);
}

std::uint64_t cache_key(const Map& map, const RadiationConfig& config, std::uint64_t seed) {
  Fnv1a h;
  h.bytes(kMagic, sizeof kMagic);
  h.value(kFormatVersion);
  h.value(static_cast<std::uint64_t>(map.buildings.size()));
  for (const Building& b : map.buildings) {
    h.value(b.id);
    h.value(static_cast<std::uint64_t>(b.apexes.size()));
    for (const Point& p : b.apexes) h.value(std::array{p.x, p.y});
  }
  h.value(std::bit_cast<std::uint64_t>(config.ray_rate));
  h.value(std::bit_cast<std::uint64_t>(config.max_ray_distance_mm));
  h.value(flags(config));
  h.value(seed);
  return h.digest();
}

template <typename T>
void put(std::vector<char>& out, T v) {
  const auto* p = reinterpret_cast<const char*>(&v);
  out.insert(out.end(), p, p + sizeof v);
}

template <typename T>
T get(const std::vector<char>& in, std::size_t at) {
  T v;
  std::memcpy(&v, in.data() + at, sizeof v);
  return v;
}

std::vector<char> serialise(const ViewFactors& vf, const RadiationConfig& config, std::uint64_t key,
                            std::uint64_t seed) {
  std::size_t targets = 0;
  for (const auto& t : vf.targets) targets += t.size();
  std::vector<char> w(kMagic, kMagic + sizeof kMagic);
  put(w, kFormatVersion);
  put(w, flags(config));
  put(w, key);
  put(w, seed);
  put(w, config.ray_rate);
  put(w, config.max_ray_distance_mm);
  put(w, static_cast<std::uint64_t>(vf.targets.size()));
  put(w, static_cast<std::uint64_t>(targets));
  for (std::size_t b = 0; b < vf.targets.size(); ++b) {
    put(w, vf.rays[b]);
    put(w, static_cast<std::uint32_t>(vf.targets[b].size()));
  }
  for (const auto& list : vf.targets) {
    for (const auto& t : list) {
      put(w, t.building);
      put(w, t.fraction);
    }
  }
  Fnv1a sum;
  sum.bytes(w.data(), w.size());
  put(w, sum.digest());
  return w;
}

struct Parsed {
  CacheOutcome::Status status = CacheOutcome::Status::kCorrupt;
  std::string detail;
  ViewFactors vf;
};

Parsed parse(const std::vector<char>& in, std::size_t buildings, std::uint64_t key, std::uint64_t seed) {
  using S = CacheOutcome::Status;
  Parsed r;
  auto fail = [&r](S s, std::string why) {
    r.status = s;
    r.detail = std::move(why);
    return std::move(r);
  };
  if (in.size() < kHeaderBytes + kChecksumBytes)
    return fail(S::kCorrupt, "truncated: " + std::to_string(in.size()) + " bytes");
  if (std::memcmp(in.data(), kMagic, sizeof kMagic) != 0) return fail(S::kCorrupt, "not a FAIS view-factor file");
  // The checksum first: a flipped byte anywhere, the header included, is corruption.
  Fnv1a sum;
  sum.bytes(in.data(), in.size() - kChecksumBytes);
  if (sum.digest() != get<std::uint64_t>(in, in.size() - kChecksumBytes))
    return fail(S::kCorrupt, "checksum mismatch (truncated or damaged)");
  const auto version = get<std::uint32_t>(in, 8);
  if (version != kFormatVersion)
    return fail(S::kStale, "format version " + std::to_string(version) + ", expected " + std::to_string(kFormatVersion));
  if (get<std::uint64_t>(in, 16) != key)
    return fail(S::kStale, "written for another map or config: seed " + std::to_string(get<std::uint64_t>(in, 24)) +
                               ", ray_rate " + std::to_string(get<double>(in, 32)) + ", flags " +
                               std::to_string(get<std::uint32_t>(in, 12)) + " (expected seed " + std::to_string(seed) + ")");
  const auto n = get<std::uint64_t>(in, 48);
  const auto targets = get<std::uint64_t>(in, 56);
  if (n != buildings) return fail(S::kStale, "written for " + std::to_string(n) + " buildings");
  if (targets > in.size() || kHeaderBytes + n * kPerBuildingBytes + targets * kPerTargetBytes + kChecksumBytes != in.size())
    return fail(S::kCorrupt, "size " + std::to_string(in.size()) + " does not match its counts");
  r.vf.rays.resize(n);
  r.vf.targets.resize(n);
  std::size_t at = kHeaderBytes;
  std::size_t at_target = kHeaderBytes + n * kPerBuildingBytes;
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < n; ++b, at += kPerBuildingBytes) {
    r.vf.rays[b] = get<std::uint32_t>(in, at);
    const auto count = get<std::uint32_t>(in, at + 4);
    seen += count;
    if (seen > targets) return fail(S::kCorrupt, "target counts exceed the total");
    auto& list = r.vf.targets[b];
    list.reserve(count);
    double total = 0;
    for (std::uint32_t k = 0; k < count; ++k, at_target += kPerTargetBytes) {
      const ViewFactors::Target t{get<std::uint32_t>(in, at_target), get<double>(in, at_target + 4)};
      if (t.building >= n || t.building == b || (!list.empty() && t.building <= list.back().building) ||
          !(t.fraction > 0 && t.fraction <= 1))
        return fail(S::kCorrupt, "invalid target for building index " + std::to_string(b));
      total += t.fraction;
      list.push_back(t);
    }
    if (total > 1 + 1e-9) return fail(S::kCorrupt, "fractions above 1 for building index " + std::to_string(b));
  }
  if (seen != targets) return fail(S::kCorrupt, "target counts do not add up");
  r.status = S::kHit;
  return r;
}

std::string hex(std::uint64_t v) {
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
  return text;
}

/// Writes to a temporary name in the same directory, then renames: readers see the old file or
/// the whole new one, never a partial write. Returns an empty string or why it failed.
std::string write_atomically(const fs::path& file, const std::vector<char>& bytes) {
  static std::atomic<unsigned> counter{0};
  std::error_code ec;
  fs::create_directories(file.parent_path(), ec);
  if (ec) return "cannot create " + file.parent_path().string() + ": " + ec.message();
  const fs::path temp = file.string() + ".tmp." + std::to_string(::getpid()) + "." + std::to_string(counter++);
  std::ofstream out(temp, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  out.close();
  std::string failure = out ? std::string() : "cannot write " + temp.string();
  if (failure.empty()) fs::rename(temp, file, ec);
  if (ec) failure = "cannot rename to " + file.string() + ": " + ec.message();
  if (!failure.empty()) fs::remove(temp, ec);
  return failure;
}

double number_in(const Config& config, const std::string& key, double fallback, bool ok(double), const char* rule) {
  const double v = config.get_double(key, fallback);
  if (!ok(v)) {
    const auto at = config.origin(key);
    const std::string where = at ? at->file + ":" + std::to_string(at->line) + ": " : std::string();
    throw InputError(where + key + ": " + rule + ", got '" + config.get_string(key, "") + "'");
  }
  return v;
}

}  // namespace

RadiationConfig RadiationConfig::from(const Config& config) {
  RadiationConfig c;
  c.ray_rate = number_in(config, "resq-fire.ray_rate", c.ray_rate, [](double v) { return v > 0 && v <= 1; },
                         "must be in (0, 1] rays per mm of wall");
  c.max_ray_distance_mm =
      number_in(config, "resq-fire.max_ray_distance", c.max_ray_distance_mm,
                [](double v) { return v > 0 && std::isfinite(v); }, "must be a positive finite distance in mm");
  c.ignore_touching_walls = config.get_bool("fais.fire.ignore-touching-walls", c.ignore_touching_walls);
  c.inner_face_wins = config.get_bool("fais.fire.inner-face-wins", c.inner_face_wins);
  return c;
}

ViewFactors compute_view_factors(const Map& map, const RadiationConfig& config, std::uint64_t seed) {
  validate(config);
  const Walls walls = walls_of(map, config.ray_rate);
  const Grid grid(walls.all);
  const std::size_t n = map.buildings.size();

  // The draws are sequential by definition (building, wall, ray order), so they are made first;
  // the casting then splits over threads by building with identical results.
  std::vector<std::uint64_t> first_ray(n + 1, 0);
  for (std::size_t b = 0; b < n; ++b) {
    std::uint64_t rays = 0;
    for (std::uint32_t i = walls.first[b]; i < walls.first[b + 1]; ++i) rays += walls.all[i].rays;
    first_ray[b + 1] = first_ray[b] + rays;
  }
  struct Draw {
    double position, angle;
  };
  std::vector<Draw> draws(first_ray[n]);
  std::mt19937_64 rng(seed);
  for (Draw& d : draws) {
    d.position = unit(rng);
    d.angle = unit(rng) * (2 * std::numbers::pi);
  }

  ViewFactors out;
  out.targets.resize(n);
  out.rays.resize(n);
  auto cast = [&](std::size_t from, std::size_t to) {
    std::vector<std::uint32_t> stamp(walls.all.size(), 0);
    std::uint32_t ray_id = 0;
    std::vector<std::uint32_t> hits(n, 0);
    std::vector<std::uint32_t> seen;
    for (std::size_t b = from; b < to; ++b) {
      const Draw* d = draws.data() + first_ray[b];
      for (std::uint32_t i = walls.first[b]; i < walls.first[b + 1]; ++i) {
        const Wall& w = walls.all[i];
        for (std::uint32_t r = 0; r < w.rays; ++r, ++d) {
          if (++ray_id == 0) {  // wrapped: old stamps could collide
            std::fill(stamp.begin(), stamp.end(), 0);
            ray_id = 1;
          }
          const double sx = w.ax + d->position * w.ex;
          const double sy = w.ay + d->position * w.ey;
          const std::uint32_t hit = grid.nearest(i, sx, sy, std::cos(d->angle), std::sin(d->angle), config, stamp, ray_id);
          if (hit == kNone) continue;
          const std::uint32_t owner = walls.all[hit].owner;
          if (owner != b && hits[owner]++ == 0) seen.push_back(owner);
        }
      }
      const auto rays = first_ray[b + 1] - first_ray[b];
      out.rays[b] = static_cast<std::uint32_t>(rays);
      std::sort(seen.begin(), seen.end());
      out.targets[b].reserve(seen.size());
      for (std::uint32_t t : seen) {
        out.targets[b].push_back({t, static_cast<double>(hits[t]) / static_cast<double>(rays)});
        hits[t] = 0;
      }
      seen.clear();
    }
  };

  // Buildings are cut into chunks of similar ray counts, one per core (up to 4; CI has 2).
  const std::size_t threads = first_ray[n] < 20000 ? 1 : std::clamp<std::size_t>(std::thread::hardware_concurrency(), 1, 4);
  std::vector<std::size_t> cut{0};
  for (std::size_t t = 1; t < threads; ++t) {
    const std::uint64_t goal = first_ray[n] * t / threads;
    cut.push_back(static_cast<std::size_t>(std::lower_bound(first_ray.begin(), first_ray.end(), goal) - first_ray.begin()));
  }
  cut.push_back(n);
  {
    std::vector<std::jthread> pool;
    for (std::size_t t = 1; t + 1 < cut.size(); ++t) pool.emplace_back(cast, cut[t], cut[t + 1]);
    cast(cut[0], cut[1]);
  }  // joins the pool
  return out;
}

const char* to_string(CacheOutcome::Status status) {
  static constexpr const char* kNames[] = {"hit", "missing", "stale", "corrupt", "disabled"};  // enum order
  return kNames[static_cast<std::size_t>(status)];
}

ViewFactors load_or_compute(const Map& map, const RadiationConfig& config, std::uint64_t seed,
                            const std::filesystem::path& cache_dir, CacheOutcome* outcome) {
  using S = CacheOutcome::Status;
  const auto started = std::chrono::steady_clock::now();
  CacheOutcome local;
  CacheOutcome& result = outcome ? *outcome : local;
  result = CacheOutcome{};
  auto elapsed = [&] {
    result.milliseconds = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  };
  if (cache_dir.empty()) {
    result.status = S::kDisabled;
    ViewFactors vf = compute_view_factors(map, config, seed);
    elapsed();
    return vf;
  }
  validate(config);
  const std::uint64_t key = cache_key(map, config, seed);
  result.file = cache_dir / ("view_factors_" + hex(key) + ".bin");
  std::error_code ec;
  if (!fs::exists(result.file, ec)) {
    result.status = S::kMissing;
  } else {
    std::ifstream in(result.file, std::ios::binary);
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    if (!in.good() && !in.eof()) {
      result.status = S::kCorrupt;
      result.detail = "cannot read " + result.file.string();
    } else {
      Parsed p = parse(bytes, map.buildings.size(), key, seed);
      if (p.status == S::kHit) {
        result.status = S::kHit;
        elapsed();
        return std::move(p.vf);
      }
      result.status = p.status;
      result.detail = std::move(p.detail);
    }
  }
  ViewFactors vf = compute_view_factors(map, config, seed);
  const std::string failure = write_atomically(result.file, serialise(vf, config, key, seed));
  result.written = failure.empty();
  if (!failure.empty()) result.detail += (result.detail.empty() ? "" : "; ") + failure;
  elapsed();
  return vf;
}

}  // namespace fais::sim_fire
