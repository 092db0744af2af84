#include "fais/brigade/mrl_hull.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <numeric>

#include "fais/station/hull.hpp"

namespace fais::brigade {

namespace {

double outline_gap_mm(const Building& a, const Building& b) {
  double best = distance_mm(a.centroid, b.centroid);
  for (const Point& p : a.apexes) {
    for (const Point& q : b.apexes) best = std::min(best, distance_mm(p, q));
  }
  return best;
}

/// `p` inside (or on) the convex counter-clockwise polygon `hull` scaled by `k` about `c`.
bool inside_scaled(const std::vector<Point>& hull, Point c, double k, Point p) {
  if (hull.size() < 3) return false;
  auto scaled = [&](const Point& v) {
    return std::pair<double, double>{c.x + k * (v.x - c.x), c.y + k * (v.y - c.y)};
  };
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto [ax, ay] = scaled(hull[i]);
    const auto [bx, by] = scaled(hull[(i + 1) % hull.size()]);
    const double cross = (bx - ax) * (p.y - ay) - (by - ay) * (p.x - ax);
    if (cross < 0) return false;
  }
  return true;
}

/// How far the outline reaches from the centroid: two outlines are at least centroid distance
/// minus both reaches apart.
double reach_mm(const Building& b) {
  double r = 0;
  for (const Point& p : b.apexes) r = std::max(r, distance_mm(b.centroid, p));
  return r;
}

double capacity_of(const Building& b, const MrlConfig& config) {
  return config.capacity_per_m3[static_cast<std::size_t>(b.material)] * b.ground_area_m2 * b.floors * 3.0;
}

}  // namespace

std::vector<FireCluster> fire_clusters(const World& world, const agent::AgentWorld& beliefs, const MrlConfig& config) {
  const std::vector<EntityId> fires = beliefs.fires();  // by id
  std::vector<const Building*> buildings;
  std::vector<double> reach;
  for (const EntityId f : fires) {
    buildings.push_back(world.map.building(f));
    reach.push_back(reach_mm(*buildings.back()));
  }
  // Single link: union-find over pairs whose outlines come within the link distance.
  std::vector<std::size_t> parent(fires.size());
  std::iota(parent.begin(), parent.end(), 0);
  auto root = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (std::size_t i = 0; i < fires.size(); ++i) {
    for (std::size_t j = i + 1; j < fires.size(); ++j) {
      // Outlines that cannot come within the link distance: skip the apex pairs.
      if (distance_mm(buildings[i]->centroid, buildings[j]->centroid) - reach[i] - reach[j] > config.cluster_link_mm) continue;
      if (outline_gap_mm(*buildings[i], *buildings[j]) <= config.cluster_link_mm) parent[root(j)] = root(i);
    }
  }
  std::map<std::size_t, std::size_t> cluster_of_root;
  std::vector<FireCluster> clusters;
  for (std::size_t i = 0; i < fires.size(); ++i) {
    const std::size_t r = root(i);
    auto [it, added] = cluster_of_root.try_emplace(r, clusters.size());
    if (added) clusters.emplace_back();
    FireCluster& c = clusters[it->second];
    c.fires.push_back(fires[i]);
    const agent::BuildingBelief* belief = beliefs.building(fires[i]);
    c.energy += (belief ? belief->temperature_c : 0.0) * capacity_of(*buildings[i], config);
  }
  for (FireCluster& c : clusters) {
    std::vector<Point> apexes;
    for (const EntityId f : c.fires) {
      const Building* b = world.map.building(f);
      apexes.insert(apexes.end(), b->apexes.begin(), b->apexes.end());
    }
    c.hull = station::convex_hull(apexes);
    double sx = 0;
    double sy = 0;
    for (const Point& p : c.hull) {
      sx += p.x;
      sy += p.y;
    }
    const double n = static_cast<double>(std::max<std::size_t>(1, c.hull.size()));
    c.centre = Point{static_cast<std::int32_t>(std::lround(sx / n)), static_cast<std::int32_t>(std::lround(sy / n))};
    // Border ring (FireCluster.setBorderEntities): an apex inside the hull x 1.1 but outside the
    // hull x 0.9. Every apex is inside x 1.1 (the hull holds them all), so: one outside x 0.9.
    for (const EntityId f : c.fires) {
      const Building* b = world.map.building(f);
      const bool on_border = c.hull.size() < 3 || std::any_of(b->apexes.begin(), b->apexes.end(), [&](const Point& p) {
                               return inside_scaled(c.hull, c.centre, config.border_outer, p) &&
                                      !inside_scaled(c.hull, c.centre, config.border_inner, p);
                             });
      if (on_border) c.border.push_back(f);
    }
  }
  return clusters;
}

bool controllable(double energy, int brigades, int water_per_cycle_l, bool was_uncontrollable, const MrlConfig& config) {
  const double divisor = was_uncontrollable ? config.controllable_again_divisor : config.controllable_divisor;
  return energy / divisor < static_cast<double>(brigades) * water_per_cycle_l;
}

MrlHull::MrlHull(const World& world, int brigades, int water_per_cycle_l, int extinguish_range_mm, MrlConfig config)
    : world_(world), brigades_(brigades), water_per_cycle_l_(water_per_cycle_l), extinguish_range_mm_(extinguish_range_mm), config_(config) {
  for (const Building& b : world.map.buildings) {
    max_fuel_ = std::max(max_fuel_, config_.energy_per_m3[static_cast<std::size_t>(b.material)] * b.ground_area_m2 * b.floors * 3.0);
    mean_area_m2_ += b.total_area_m2();
  }
  mean_area_m2_ /= static_cast<double>(std::max<std::size_t>(1, world.map.buildings.size()));
}

double MrlHull::fuel_share(const Building& b) const {
  return config_.energy_per_m3[static_cast<std::size_t>(b.material)] * b.ground_area_m2 * b.floors * 3.0 / max_fuel_;
}

double MrlHull::zju_cost(const agent::AgentWorld& beliefs, EntityId building, Point me, double cluster_scale) const {
  const Building* b = world_.map.building(building);
  const agent::BuildingBelief* belief = beliefs.building(building);
  double cost = 200;
  const double t = std::max(0.0, distance_mm(me, b->centroid) - extinguish_range_mm_) / 40000.0;
  const double factor = t <= 1 ? 1.3 : t <= 2 ? 1.9 : t <= 4 ? 2.6 : 3.1;
  cost += std::min(config_.distance_cap, config_.distance_weight * t * factor * cluster_scale);
  const double fuel = fuel_share(*b);
  const int fieryness = belief ? belief->fieryness : 0;
  if (fieryness == 1) cost -= 6 + 72 * fuel;                    // just ignited: cheap to stop, much to save
  if (fieryness == 2 || fieryness == 3) cost += 25 + 55 * fuel;  // burning hard: much water for little
  if (belief) {
    cost += belief->temperature_c / 50.0;  // hotter takes more water
    if (belief->seen_by_me && belief->seen_cycle == beliefs.cycle()) cost -= 25;  // just seen
    if (!belief->seen_by_me) cost += 10;                                          // outside my view
    if (beliefs.cycle() - belief->seen_cycle > 5) cost += 22;                     // needs confirming
  }
  if (last_target_ == building) cost -= 7;
  const auto first = first_burning_.find(building);
  if (first != first_burning_.end() && beliefs.cycle() - first->second > config_.old_fire_cycles) cost += 2000;
  return cost;
}

Point MrlHull::best_region(const agent::AgentWorld& beliefs) const {
  const int n = std::max(1, config_.region_grid);
  std::vector<double> value(static_cast<std::size_t>(n * n), 0.0);
  const double w = std::max(1, world_.map.extent.x) / static_cast<double>(n);
  const double h = std::max(1, world_.map.extent.y) / static_cast<double>(n);
  auto cell = [&](Point p) {
    const int cx = std::clamp(static_cast<int>(p.x / w), 0, n - 1);
    const int cy = std::clamp(static_cast<int>(p.y / h), 0, n - 1);
    return static_cast<std::size_t>(cy * n + cx);
  };
  for (const Building& b : world_.map.buildings) {
    const agent::BuildingBelief* belief = beliefs.building(b.id);
    const int f = belief ? belief->fieryness : 0;
    if (f != 0 && f != 4) continue;  // burning or burnt: nothing left to save there
    value[cell(b.centroid)] += b.total_area_m2();
  }
  // A gas station that catches fire explodes into its neighbours: count each as ten buildings.
  for (const EntityId g : world_.scenario.gas_stations) {
    if (const Building* b = world_.map.building(g)) value[cell(b->centroid)] += 10 * mean_area_m2_;
  }
  const std::size_t best = static_cast<std::size_t>(std::max_element(value.begin(), value.end()) - value.begin());
  return Point{static_cast<std::int32_t>((static_cast<double>(best % n) + 0.5) * w),
               static_cast<std::int32_t>((static_cast<double>(best / n) + 0.5) * h)};
}

std::optional<EntityId> MrlHull::choose_target(const agent::AgentWorld& beliefs, Point me) {
  const std::vector<FireCluster> clusters = fire_clusters(world_, beliefs, config_);
  for (const FireCluster& c : clusters) {
    for (const EntityId f : c.fires) first_burning_.try_emplace(f, beliefs.cycle());
  }
  if (clusters.empty()) {
    last_target_.reset();
    return std::nullopt;
  }
  // Each cluster's controllability, with the hysteresis carried by its fires.
  std::vector<bool> ok(clusters.size());
  std::set<EntityId> uncontrollable;
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    const bool was = std::any_of(clusters[i].fires.begin(), clusters[i].fires.end(), [&](EntityId f) { return uncontrollable_fires_.contains(f); });
    ok[i] = controllable(clusters[i].energy, brigades_, water_per_cycle_l_, was, config_);
    if (!ok[i]) uncontrollable.insert(clusters[i].fires.begin(), clusters[i].fires.end());
  }
  uncontrollable_fires_ = std::move(uncontrollable);
  // The nearest cluster: the one with the fire nearest to the brigade.
  std::size_t nearest = 0;
  double nearest_mm = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < clusters.size(); ++i) {
    for (const EntityId f : clusters[i].fires) {
      const double d = distance_mm(me, world_.map.building(f)->centroid);
      if (d < nearest_mm) {
        nearest = i;
        nearest_mm = d;
      }
    }
  }
  const FireCluster& cluster = clusters[nearest];
  std::optional<EntityId> best;
  double best_cost = 0;
  if (ok[nearest]) {
    // FullyGreedyTargetSelector: the ZJU cost over every burning building of the cluster.
    double diameter = 0;
    for (std::size_t i = 0; i < cluster.hull.size(); ++i) {
      for (std::size_t j = i + 1; j < cluster.hull.size(); ++j) diameter = std::max(diameter, distance_mm(cluster.hull[i], cluster.hull[j]));
    }
    const double scale = 1.0 + diameter / std::max(1.0, std::hypot(world_.map.extent.x, world_.map.extent.y));
    for (const EntityId f : cluster.fires) {
      const double cost = zju_cost(beliefs, f, me, scale);
      if (!best || cost < best_cost) {
        best = f;
        best_cost = cost;
      }
    }
  } else {
    // DirectionBasedTargetSelector: border buildings in a cone from the cluster's centre toward the
    // most valuable region, valued as Direction_Time_BasedTargetSelector does.
    const Point region = best_region(beliefs);
    const double ux = region.x - cluster.centre.x;
    const double uy = region.y - cluster.centre.y;
    const double norm = std::hypot(ux, uy);
    std::vector<EntityId> candidates;
    for (const EntityId f : cluster.border) {
      const Point p = world_.map.building(f)->centroid;
      const double vx = p.x - cluster.centre.x;
      const double vy = p.y - cluster.centre.y;
      const double vn = std::hypot(vx, vy);
      // A building at the centre faces no side; with no direction (the region is here) all do.
      if (norm < 1 || (vn >= 1 && (ux * vx + uy * vy) / (norm * vn) >= std::cos(config_.cone_half_deg * std::numbers::pi / 180.0))) {
        candidates.push_back(f);
      }
    }
    if (candidates.empty()) candidates = cluster.border;
    if (candidates.empty()) candidates = cluster.fires;
    const Point from = last_target_ && world_.map.building(*last_target_) ? world_.map.building(*last_target_)->centroid : me;
    for (const EntityId f : candidates) {
      const agent::BuildingBelief* belief = beliefs.building(f);
      const int fieryness = belief ? belief->fieryness : 1;
      double value = fieryness == 1 ? 50 : fieryness == 2 ? 110 : 210;
      value += distance_mm(from, world_.map.building(f)->centroid) / 40000.0;  // cycles at mean speed
      const auto first = first_burning_.find(f);
      if (first != first_burning_.end() && beliefs.cycle() - first->second > config_.old_fire_cycles) value += 2000;
      if (last_target_ == f) value *= 0.7;
      if (!best || value < best_cost) {
        best = f;
        best_cost = value;
      }
    }
  }
  last_target_ = best;
  return best;
}

}  // namespace fais::brigade
