#pragma once
// Radiation view factors between buildings (rcrs-model.md 1.8): from every wall of every
// building, rays are cast from random points in random directions; the nearest wall a ray hits
// decides which building receives that share of the source's radiation. Sampled once per map and
// seed, then cached on disk, because it is the expensive part of the fire simulator's set-up.
// Pure C++, no DDS.

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/world.hpp"

namespace fais::sim_fire {

/// Keys resq-fire.ray_rate (rays per mm of wall, default 0.0025 = 1 per 400 mm) and
/// resq-fire.max_ray_distance (mm, default 200000), plus FAIS's switches for shared walls.
struct RadiationConfig {
  double ray_rate = 0.0025;
  double max_ray_distance_mm = 200000;
  /// Where two buildings share a wall each has its own copy, which passes through the start of
  /// every ray leaving the other copy. false (default, the server): such a hit counts or not by
  /// floating-point rounding (rcrs-model.md 9). true (FAIS's switch): hits closer than 1 mm to the
  /// ray's start are ignored, so a ray crosses the shared wall to whatever lies beyond. Key
  /// fais.fire.ignore-touching-walls.
  bool ignore_touching_walls = false;
  /// The other end of the same problem: a ray from inside A that reaches the A|B wall hits both
  /// copies at distances that differ only by rounding, so the nearest is a coin flip between a
  /// self hit and a hit on B. true: among hits within 1 mm of
  /// the nearest, a wall the ray meets from its own building's inside wins (the ray stops at the
  /// face of the building it is in; orientation from the polygon's signed area). false (default):
  /// the nearest wins, as documented above. true changes the receiving building of about 19 % of
  /// paris's rays (kobe 0.4 %, sakae almost none). Key fais.fire.inner-face-wins.
  bool inner_face_wins = false;
  /// Reads the keys above; a value that is not a number (bool), or a ray_rate outside (0, 1] or a
  /// max_ray_distance that is not positive and finite, throws fais::InputError "<file>:<line>: ...".
  static RadiationConfig from(const Config& config);
};

/// For each building (by index into map.buildings), the share of its emitted rays that end on
/// each other building: connectedValues of the server. Shares of one source sum to <= 1; the rest
/// is self hits and misses.
struct ViewFactors {
  struct Target {
    std::uint32_t building = 0;  ///< index into map.buildings
    double fraction = 0;         ///< hits on it / all rays of the source
    friend bool operator==(const Target&, const Target&) = default;
  };
  std::vector<std::vector<Target>> targets;  ///< per source, ascending target index
  std::vector<std::uint32_t> rays;           ///< rays cast per source
  friend bool operator==(const ViewFactors&, const ViewFactors&) = default;
};

/// Samples the view factors: deterministic from `seed` (its own std::mt19937_64; rays in
/// building, wall, ray order). Uses a spatial index so a cold start on sakae takes well under 1 s.
/// Walls are the polygon edges apex i -> i+1, the closing edge included, zero-length ones skipped;
/// a wall casts ceil(length_mm * ray_rate) rays. Each ray draws its start position along the wall,
/// then its angle (start + t * (end - start), angle u * 2 pi), each as (rng() >> 11) * 2^-53.
/// A ray is a segment of max_ray_distance_mm tested against every wall of every building but the
/// one it starts on; the nearest hit wins (equal distances: the wall first in building, wall
/// order; see RadiationConfig for shared walls). Callable from any thread (no shared state); it
/// casts on up to 4 threads of its own, with results identical however many run.
/// Throws fais::InputError if the config is out of range (see RadiationConfig::from).
ViewFactors compute_view_factors(const Map& map, const RadiationConfig& config, std::uint64_t seed);

/// What load_or_compute did.
struct CacheOutcome {
  enum class Status { kHit, kMissing, kStale, kCorrupt, kDisabled } status = Status::kDisabled;
  std::filesystem::path file;  ///< the cache file used or written
  std::string detail;          ///< why stale or corrupt
  double milliseconds = 0;     ///< time to load or compute
  bool written = false;        ///< a fresh file was written (false on a hit, or if writing failed:
                               ///< then `detail` says why; the computed result is still returned)
};

/// "hit", "missing", "stale", "corrupt" or "disabled", for logs.
const char* to_string(CacheOutcome::Status status);

/// The view factors of (map geometry, config, seed), from `cache_dir` when a valid cache file
/// exists, else computed and written there (atomically). The file is keyed by a hash of every
/// building's geometry, the config above and the seed, and carries that key and a checksum: a
/// stale or corrupt file is detected, reported in `outcome` and rebuilt, never trusted.
/// An empty cache_dir disables caching. cache_dir is created if absent. Throws only what
/// compute_view_factors throws; a cache that cannot be read or written is reported, not thrown.
ViewFactors load_or_compute(const Map& map, const RadiationConfig& config, std::uint64_t seed,
                            const std::filesystem::path& cache_dir, CacheOutcome* outcome = nullptr);

}  // namespace fais::sim_fire
