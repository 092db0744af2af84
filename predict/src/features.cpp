#include "fais/predict/features.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fais/core/error.hpp"
#include "fais/sim_fire/fire_model.hpp"

namespace fais::predict {

namespace {

double point_segment_mm(Point p, Point a, Point b) {
  const double dx = static_cast<double>(b.x - a.x), dy = static_cast<double>(b.y - a.y);
  const double len2 = dx * dx + dy * dy;
  double t = len2 > 0 ? ((static_cast<double>(p.x - a.x)) * dx + (static_cast<double>(p.y - a.y)) * dy) / len2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double cx = static_cast<double>(a.x) + t * dx - static_cast<double>(p.x);
  const double cy = static_cast<double>(a.y) + t * dy - static_cast<double>(p.y);
  return std::hypot(cx, cy);
}

double one_way_mm(const Area& a, const Area& b) {
  double best = std::numeric_limits<double>::infinity();
  const std::size_t n = b.apexes.size();
  for (const Point& p : a.apexes) {
    for (std::size_t i = 0; i < n; ++i) best = std::min(best, point_segment_mm(p, b.apexes[i], b.apexes[(i + 1) % n]));
  }
  return best;
}

/// What a building at 0 degrees emits per unit of its factor: every building sends and loses it alike.
constexpr double kAmbientK4 = sim_fire::kKelvinOffset * sim_fire::kKelvinOffset * sim_fire::kKelvinOffset * sim_fire::kKelvinOffset;

float clamp01(double v) { return static_cast<float>(std::clamp(v, 0.0, 1.0)); }
float age_of(const Seen& s, int now) { return s.cycle < 0 ? 1.0f : clamp01(static_cast<double>(now - s.cycle) / kAgeCap); }

}  // namespace

double outline_distance_m(const Area& a, const Area& b) {
  if (a.apexes.empty() || b.apexes.empty()) {
    return std::hypot(static_cast<double>(a.centroid.x - b.centroid.x), static_cast<double>(a.centroid.y - b.centroid.y)) / 1000.0;
  }
  return std::min(one_way_mm(a, b), one_way_mm(b, a)) / 1000.0;
}

Layout::Layout(const Map& map, Radiation radiation) : map_(&map), near_(map.buildings.size()), radiation_(std::move(radiation)) {
  if (!radiation_.empty() && radiation_.size() != map.buildings.size()) {
    throw Error("layout: radiation for " + std::to_string(radiation_.size()) + " buildings, the map has " + std::to_string(map.buildings.size()));
  }
  const double reach_m = kBandEdges_m.back();
  const auto& bs = map.buildings;
  // Centroid distance bounds the outline distance from above only, so pairs are screened on
  // centroids with room for the buildings' own size (their farthest apex from the centroid).
  std::vector<double> radius_m(bs.size(), 0.0);
  for (std::size_t i = 0; i < bs.size(); ++i) {
    for (const Point& p : bs[i].apexes) {
      radius_m[i] = std::max(radius_m[i], std::hypot(static_cast<double>(p.x - bs[i].centroid.x), static_cast<double>(p.y - bs[i].centroid.y)) / 1000.0);
    }
  }
  for (std::size_t i = 0; i < bs.size(); ++i) {
    for (std::size_t j = i + 1; j < bs.size(); ++j) {
      const double c = std::hypot(static_cast<double>(bs[i].centroid.x - bs[j].centroid.x), static_cast<double>(bs[i].centroid.y - bs[j].centroid.y)) / 1000.0;
      if (c - radius_m[i] - radius_m[j] > reach_m) continue;
      const double d = outline_distance_m(bs[i], bs[j]);
      if (d >= reach_m) continue;
      near_[i].push_back({static_cast<int>(j), d});
      near_[j].push_back({static_cast<int>(i), d});
    }
  }
  for (auto& v : near_) {
    std::sort(v.begin(), v.end(), [](const Near& a, const Near& b) { return std::pair(a.distance_m, a.building) < std::pair(b.distance_m, b.building); });
  }
}

Features features(const Layout& layout, const Knowledge& knowledge, int b, int now) {
  Features f{};
  const Building& building = layout.map().buildings[static_cast<std::size_t>(b)];
  const Seen& own = knowledge[static_cast<std::size_t>(b)];
  int k = 0;
  f[k++] = own.cycle < 0 ? 1.0f : 0.0f;
  f[k++] = age_of(own, now);
  f[k++] = known_burning(own) ? 1.0f : 0.0f;
  f[k++] = own.cycle < 0 ? 0.0f : clamp01(own.fieryness / 8.0);
  f[k++] = own.cycle < 0 ? 0.0f : static_cast<float>(std::clamp(own.temperature_c / 1000.0, 0.0, 2.0));
  f[k++] = building.material == Material::kWood ? 1.0f : 0.0f;
  f[k++] = building.material == Material::kSteel ? 1.0f : 0.0f;
  f[k++] = building.material == Material::kConcrete ? 1.0f : 0.0f;
  f[k++] = clamp01(building.floors / 10.0);
  f[k++] = clamp01(std::log1p(static_cast<double>(building.ground_area_m2)) / 10.0);
  // Heating: degrees per cycle between its last two reports (the fire model ignites a building
  // when its temperature reaches the ignition point, rcrs-model.md 1.5), and whether there were two.
  const bool two = own.cycle >= 0 && own.previous_cycle >= 0 && own.cycle > own.previous_cycle;
  f[k++] = two ? 1.0f : 0.0f;
  const double rate = two ? static_cast<double>(own.temperature_c - own.previous_temperature_c) / (own.cycle - own.previous_cycle) : 0.0;
  f[k++] = static_cast<float>(std::clamp(rate / 20.0, -1.0, 1.0));
  // Its temperature now if it kept heating so: how near the ignition point it may be.
  f[k++] = own.cycle < 0 ? 0.0f : static_cast<float>(std::clamp((own.temperature_c + rate * (now - own.cycle)) / 100.0, -1.0, 2.0));
  // Radiant heating: what the known-hot sources send it per cycle, in degrees (rcrs-model.md 1.8:
  // emission = (T + 293)^4 x wall area x coefficient x sigma, shared by view factor; the ambient
  // share every building sends and loses alike is left out). The air grid's share is unknown to
  // the station: the bands stand in for it.
  double gain_c = 0;
  for (const Incoming& in : layout.incoming(b)) {
    const Seen& s = knowledge[static_cast<std::size_t>(in.source)];
    if (s.cycle < 0 || s.temperature_c <= 0) continue;
    const double kelvin = s.temperature_c + sim_fire::kKelvinOffset;
    gain_c += in.c_per_k4 * (kelvin * kelvin * kelvin * kelvin - kAmbientK4);
  }
  f[k++] = static_cast<float>(std::log1p(gain_c) / 4.0);
  // Its temperature next cycle if that gain had heated it since its last report (never seen: from
  // cold), against the ignition point 47 (resq-fire.*_ignition, the same for every material).
  const double from_c = own.cycle < 0 ? 0.0 : own.temperature_c;
  const int cycles = own.cycle < 0 ? 1 : now - own.cycle + 1;
  f[k++] = static_cast<float>(std::clamp((from_c + gain_c * cycles) / 47.0 - 1.0, -1.0, 2.0));
  // Per band: burning known, hottest known, freshest burning news, burnt or put out, and how many.
  std::array<int, kBandEdges_m.size()> burning{}, done{}, count{};
  std::array<double, kBandEdges_m.size()> hottest{};
  std::array<int, kBandEdges_m.size()> freshest;
  freshest.fill(kAgeCap);
  double burning_area_m2 = 0;
  for (const Layout::Near& n : layout.near(b)) {
    std::size_t band = 0;
    while (band + 1 < kBandEdges_m.size() && n.distance_m >= kBandEdges_m[band]) ++band;
    const Seen& s = knowledge[static_cast<std::size_t>(n.building)];
    ++count[band];
    if (s.cycle < 0) continue;
    hottest[band] = std::max(hottest[band], static_cast<double>(s.temperature_c));
    if (known_burning(s)) {
      ++burning[band];
      freshest[band] = std::min(freshest[band], std::min(kAgeCap, now - s.cycle));
      burning_area_m2 += layout.map().buildings[static_cast<std::size_t>(n.building)].ground_area_m2;
    } else if (s.fieryness >= 4) {
      ++done[band];
    }
  }
  for (std::size_t band = 0; band < kBandEdges_m.size(); ++band) {
    f[k++] = clamp01(burning[band] / 5.0);
    f[k++] = static_cast<float>(std::clamp(hottest[band] / 1000.0, 0.0, 2.0));
    f[k++] = static_cast<float>(freshest[band]) / kAgeCap;
    f[k++] = clamp01(done[band] / 5.0);
    f[k++] = clamp01(count[band] / 10.0);
  }
  f[k++] = clamp01(burning_area_m2 / 2000.0);
  return f;
}

std::vector<std::string> feature_names() {
  std::vector<std::string> n{"never_seen", "age", "burning", "fieryness", "temperature", "wood", "steel", "concrete", "floors", "log_area", "two_reports", "heating_rate", "extrapolated_temperature", "radiant_gain", "radiant_projection"};
  for (std::size_t band = 0; band < kBandEdges_m.size(); ++band) {
    const std::string p = "band" + std::to_string(band) + "_";
    for (const char* s : {"burning", "hottest", "freshest_fire_age", "done", "count"}) n.push_back(p + s);
  }
  n.push_back("burning_area_40m");
  return n;
}

std::size_t feature_index(const std::string& name) {
  const auto names = feature_names();
  const auto it = std::find(names.begin(), names.end(), name);
  if (it == names.end()) throw Error("no feature named '" + name + "'");
  return static_cast<std::size_t>(it - names.begin());
}

}  // namespace fais::predict
