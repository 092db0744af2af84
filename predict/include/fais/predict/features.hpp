#pragma once
// What the station can know of a building and its neighbours, as the prediction network's inputs
// (issue 14; the paper's section 5: the station's "compact set of previously known scenarios").
// Only knowledge: each building's last report (fieryness, temperature, when), and the map's fixed
// facts (material, floors, area, outline distances). Never ground truth. DDS-free.
#include <array>
#include <span>
#include <string>
#include <vector>

#include "fais/core/world.hpp"

namespace fais::predict {

/// The last report of a building the station has (a brigade's fire report or its own sight).
struct Seen {
  int cycle = -1;  ///< -1: never heard of
  int fieryness = 0;
  int temperature_c = 0;
  int previous_cycle = -1;  ///< the report before it (-1: none): how fast it heats
  int previous_temperature_c = 0;
  /// The next report: the last one becomes the previous.
  Seen then(int at_cycle, int new_fieryness, int new_temperature_c) const {
    return Seen{at_cycle, new_fieryness, new_temperature_c, cycle, temperature_c};
  }
};
/// Indexed like map.buildings.
using Knowledge = std::vector<Seen>;

/// Distance bands between outlines (m): a shared wall is 0. The server's fire model spreads by
/// radiation along view factors that fall off with distance (rcrs-model.md 1.7) and by the air
/// grid's 5 m cells, so the bands separate touching, near and farther buildings.
inline constexpr std::array<double, 3> kBandEdges_m{5.0, 15.0, 40.0};

/// Radiation between buildings, a fixed fact of the map (rcrs-model.md 1.8): for each receiving
/// building, every source whose rays reach it, with how many degrees per cycle one kelvin^4 of the
/// source's temperature adds to it (view factor x the source's wall area x radiation coefficient x
/// Stefan-Boltzmann / the receiver's heat capacity). Built by radiation_into (radiation.hpp).
struct Incoming {
  int source;  ///< map index
  double c_per_k4;
};
using Radiation = std::vector<std::vector<Incoming>>;

/// The map's fixed neighbourhoods: for each building, every other within the last band's edge,
/// with the distance between their outlines, nearest first; and the radiation it receives (empty:
/// none known, the radiant features are 0).
class Layout {
public:
  explicit Layout(const Map& map, Radiation radiation = {});
  struct Near {
    int building;  ///< map index
    double distance_m;
  };
  const Map& map() const { return *map_; }
  const std::vector<Near>& near(int building_index) const { return near_[static_cast<std::size_t>(building_index)]; }
  std::span<const Incoming> incoming(int building_index) const {
    return radiation_.empty() ? std::span<const Incoming>{} : std::span<const Incoming>(radiation_[static_cast<std::size_t>(building_index)]);
  }

private:
  const Map* map_;
  std::vector<std::vector<Near>> near_;
  Radiation radiation_;
};

/// The smallest distance between two outlines (m; 0 where they touch or overlap at a vertex).
double outline_distance_m(const Area& a, const Area& b);

inline constexpr int kOwnFeatures = 15;
inline constexpr int kBandFeatures = 5;
inline constexpr int kFeatures = kOwnFeatures + kBandFeatures * static_cast<int>(kBandEdges_m.size()) + 1;
using Features = std::array<float, kFeatures>;

/// Info older than this counts as this old (cycles): ages are inputs scaled by it.
inline constexpr int kAgeCap = 20;

/// The inputs for building `b` (map index) at cycle `now`, every one scaled to about 0..1.
Features features(const Layout& layout, const Knowledge& knowledge, int b, int now);
/// Their names, for the dataset's header and the network file's check.
std::vector<std::string> feature_names();
/// The index of the feature called `name`; Error if there is none.
std::size_t feature_index(const std::string& name);

/// Believed burning: last report fieryness 1-3.
inline bool known_burning(const Seen& s) { return s.cycle >= 0 && is_burning(s.fieryness); }

}  // namespace fais::predict
