#include "fais/kernel/traffic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "fais/core/error.hpp"

namespace fais::kernel {
namespace {

// An agent stopped at an edge waits one traffic3 agent radius short of it (rcrs-model.md 7), so
// it stands inside its area rather than on the shared boundary.
constexpr double kStopShortMm = 500.0;
// Points this close to an outline count as on it (locations are rounded to the mm grid).
constexpr double kOnOutlineMm = 0.5;

struct XY {
  double x = 0;
  double y = 0;
};

XY xy(Point p) { return {static_cast<double>(p.x), static_cast<double>(p.y)}; }
XY mid(const AreaEdge& e) {
  return {(static_cast<double>(e.start.x) + e.end.x) / 2, (static_cast<double>(e.start.y) + e.end.y) / 2};
}
double dist(XY a, XY b) { return std::hypot(a.x - b.x, a.y - b.y); }
Point rounded(XY p) {
  return {static_cast<std::int32_t>(std::lround(p.x)), static_cast<std::int32_t>(std::lround(p.y))};
}

const AreaEdge* edge_to(const Area& from, EntityId to) {
  for (const AreaEdge& e : from.edges) {
    if (e.neighbour == to) return &e;
  }
  return nullptr;
}

double segment_distance(XY p, Point a, Point b) {
  const XY s = xy(a), e = xy(b);
  const double dx = e.x - s.x, dy = e.y - s.y, len2 = dx * dx + dy * dy;
  const double t = len2 == 0 ? 0 : std::clamp(((p.x - s.x) * dx + (p.y - s.y) * dy) / len2, 0.0, 1.0);
  return dist(p, {s.x + t * dx, s.y + t * dy});
}

/// Inside the outline or on it (even-odd rule).
bool inside(const Area& area, XY p) {
  bool in = false;
  const std::size_t n = area.apexes.size();
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point a = area.apexes[i], b = area.apexes[j];
    if (segment_distance(p, a, b) <= kOnOutlineMm) return true;
    const double ax = a.x, ay = a.y, bx = b.x, by = b.y;
    if ((ay > p.y) != (by > p.y) && p.x < (bx - ax) * (p.y - ay) / (by - ay) + ax) in = !in;
  }
  return in;
}

double cross(XY o, XY a, XY b) { return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x); }

/// Whether a straight walk from a to b stays in the area: it crosses no side of the outline
/// (touching one, as at a door, is allowed) and sample points along it are inside.
bool visible(const Area& area, XY a, XY b) {
  for (const AreaEdge& e : area.edges) {
    const XY c = xy(e.start), d = xy(e.end);
    const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
    if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) return false;
  }
  for (const double t : {0.25, 0.5, 0.75}) {
    if (!inside(area, {a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t})) return false;
  }
  return true;
}

/// The bends of a walk from `from` to `to` inside one area (neither end included). traffic3
/// heads straight for the next point and falls back to the area's centre when it has no line
/// of sight (PathElement way points, rcrs-model.md 7); a concave outline that hides the centre
/// too gets the shortest path over its corners.
std::vector<XY> route(const Area& area, XY from, XY to) {
  if (visible(area, from, to)) return {};
  const XY centre = xy(area.centroid);
  if (inside(area, centre) && visible(area, from, centre) && visible(area, centre, to)) return {centre};
  std::vector<XY> nodes{from, to};
  for (const Point& p : area.apexes) nodes.push_back(xy(p));
  const std::size_t n = nodes.size();
  std::vector<double> cost(n, std::numeric_limits<double>::infinity());
  std::vector<std::size_t> parent(n, n);
  std::vector<bool> done(n, false);
  cost[0] = 0;
  for (std::size_t round = 0; round < n; ++round) {
    std::size_t u = n;
    for (std::size_t i = 0; i < n; ++i) {
      if (!done[i] && std::isfinite(cost[i]) && (u == n || cost[i] < cost[u])) u = i;
    }
    if (u == n || u == 1) break;
    done[u] = true;
    for (std::size_t v = 1; v < n; ++v) {
      if (done[v] || cost[u] + dist(nodes[u], nodes[v]) >= cost[v] || !visible(area, nodes[u], nodes[v])) continue;
      cost[v] = cost[u] + dist(nodes[u], nodes[v]);
      parent[v] = u;
    }
  }
  std::vector<XY> bends;
  if (!std::isfinite(cost[1])) return bends;  // not a simple polygon: walk straight
  for (std::size_t v = parent[1]; v != 0; v = parent[v]) bends.push_back(nodes[v]);
  std::reverse(bends.begin(), bends.end());
  return bends;
}

/// Length, width, axis and capacity of a road as described in traffic.hpp.
RoadRoom measure(const Road& road, const TrafficConfig& config) {
  const double area_mm2 = std::abs(signed_area_mm2(road.apexes));
  std::vector<XY> doors;
  for (const AreaEdge& e : road.edges) {
    if (e.passable()) doors.push_back(mid(e));
  }
  XY from{0, 0}, to{1, 0};
  double length = 0;
  if (doors.size() >= 2) {
    for (std::size_t i = 0; i < doors.size(); ++i) {
      for (std::size_t j = i + 1; j < doors.size(); ++j) {
        if (dist(doors[i], doors[j]) > length) {
          length = dist(doors[i], doors[j]);
          from = doors[i];
          to = doors[j];
        }
      }
    }
  } else if (doors.size() == 1) {
    from = doors[0];
    for (const Point& p : road.apexes) {
      if (dist(from, xy(p)) > length) {
        length = dist(from, xy(p));
        to = xy(p);
      }
    }
  }
  RoadRoom room;
  if (length < 1.0) {  // no entrance (unreachable) or a degenerate outline: treat it as a square
    length = std::max(1.0, std::sqrt(area_mm2));
    from = {0, 0};
    to = {1, 0};
  }
  double ax = to.x - from.x, ay = to.y - from.y;
  const double norm = std::hypot(ax, ay);
  ax /= norm;
  ay /= norm;
  room.east_west = std::abs(ax) >= std::abs(ay);
  // Forward points east (or north), so the names read the same whichever door was found first.
  if ((room.east_west && ax < 0) || (!room.east_west && ay < 0)) {
    ax = -ax;
    ay = -ay;
  }
  room.axis_x = ax;
  room.axis_y = ay;
  room.length_mm = length;
  room.width_mm = area_mm2 / length;
  const long lanes = static_cast<long>(std::floor(room.width_mm / config.lane_width_mm));
  room.lanes_per_direction = static_cast<int>(std::max(1L, lanes / 2));
  const long slots = static_cast<long>(std::floor(room.length_mm / config.agent_spacing_mm));
  room.capacity_per_direction = static_cast<int>(std::clamp(room.lanes_per_direction * slots, 1L, 1'000'000L));
  return room;
}

/// The direction along a road's axis of a walk from `from` to `to`; across the axis counts as forward.
Heading heading_towards(const RoadRoom& room, XY from, XY to) {
  const double along = (to.x - from.x) * room.axis_x + (to.y - from.y) * room.axis_y;
  return along < 0 ? Heading::kBackward : Heading::kForward;
}

int positive_key(const fais::Config& config, const std::string& key, int fallback) {
  const std::int64_t v = config.get_int(key, fallback);
  if (v <= 0 || v > std::numeric_limits<int>::max()) {
    const auto origin = config.origin(key);
    const std::string where = origin ? origin->file + ":" + std::to_string(origin->line) + ": " : "";
    throw InputError(where + key + ": expected a positive length in mm, got " + std::to_string(v));
  }
  return static_cast<int>(v);
}

}  // namespace

TrafficConfig TrafficConfig::from(const fais::Config& config) {
  TrafficConfig c;
  c.distance_per_cycle_mm = positive_key(config, "fais.traffic.distance-per-cycle", c.distance_per_cycle_mm);
  c.agent_spacing_mm = positive_key(config, "fais.traffic.agent-spacing", c.agent_spacing_mm);
  c.lane_width_mm = positive_key(config, "fais.traffic.lane-width", c.lane_width_mm);
  return c;
}

const char* heading_name(const RoadRoom& room, Heading heading) {
  const bool fwd = heading == Heading::kForward;
  if (room.east_west) return fwd ? "eastbound" : "westbound";
  return fwd ? "northbound" : "southbound";
}

const MoveResult* MoveOutcome::find(EntityId agent) const {
  auto it = std::lower_bound(results.begin(), results.end(), agent,
                             [](const MoveResult& r, EntityId id) { return r.agent < id; });
  return it != results.end() && it->agent == agent ? &*it : nullptr;
}

/// One agent's move in progress within a step: the doors still to cross, and the bends of the
/// walk towards the next door (or the target) inside the current area.
struct Traffic::Walker {
  struct Hop {
    EntityId to;
    XY door;
  };
  std::vector<Hop> hops;
  std::size_t next = 0;
  std::vector<XY> bends;  ///< still to reach before hops[next].door (or the target), in order
  XY target;
  XY at;
  EntityId area = kNoEntity;
  double budget_mm = 0;
  bool active = false;
  MoveResult result;

  XY goal() const { return next < hops.size() ? hops[next].door : target; }
  XY goal_after() const { return next + 1 < hops.size() ? hops[next + 1].door : target; }
};

Traffic::Traffic(const Map& map, TrafficConfig config, std::vector<RoadClosure> closures)
    : map_(map), config_(config) {
  for (const Road& r : map_.roads) rooms_.emplace(r.id, measure(r, config_));
  for (const RoadClosure& c : closures) {
    if (map_.road(c.road) == nullptr) {
      throw InputError("road closure: " + std::to_string(c.road) + " is not a road of map '" + map_.name + "'");
    }
    int& open = open_at_[c.road];
    open = std::max(open, c.open_at_cycle);
  }
}

bool Traffic::closed(EntityId road, int cycle) const {
  auto it = open_at_.find(road);
  return it != open_at_.end() && cycle < it->second;
}

std::vector<EntityId> Traffic::closed_roads(int cycle) const {
  std::vector<EntityId> out;
  for (const auto& [road, open] : open_at_) {
    if (cycle < open) out.push_back(road);
  }
  std::sort(out.begin(), out.end());
  return out;
}

const RoadRoom* Traffic::room(EntityId road) const {
  auto it = rooms_.find(road);
  return it == rooms_.end() ? nullptr : &it->second;
}

int Traffic::occupancy(EntityId road, Heading heading) const {
  auto it = counts_.find(road);
  return it == counts_.end() ? 0 : it->second[static_cast<int>(heading)];
}

std::optional<std::string> Traffic::check_path(EntityId current_area, const std::vector<EntityId>& path,
                                               std::optional<Point> destination) const {
  const Area* current = map_.area(current_area);
  if (current == nullptr) return "current area " + std::to_string(current_area) + " is unknown";
  if (path.empty()) {
    if (destination) return std::string("empty path with a destination");
    return std::nullopt;  // AKMove: walk to the centroid of the current area
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (map_.area(path[i]) == nullptr) return "unknown area " + std::to_string(path[i]) + " in the path";
  }
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i] == current->id) continue;  // AKMove skips the area the chain has reached
    if (edge_to(*current, path[i]) == nullptr) {
      if (i == 0) {
        return "first area " + std::to_string(path[0]) + " is neither the current area " +
               std::to_string(current_area) + " nor adjacent to it";
      }
      return "areas " + std::to_string(current->id) + " and " + std::to_string(path[i]) + " are not adjacent";
    }
    current = map_.area(path[i]);
  }
  if (destination && !inside(*current, xy(*destination))) {
    return "destination (" + std::to_string(destination->x) + ", " + std::to_string(destination->y) +
           ") is outside the last area " + std::to_string(current->id);
  }
  return std::nullopt;
}

Traffic::Walker Traffic::start_walk(const MoveRequest& move, const AgentPlacement& at) const {
  Walker w;
  w.at = xy(at.location);
  w.area = at.area;
  w.budget_mm = config_.distance_per_cycle_mm;
  w.result.agent = move.agent;
  w.result.areas = {at.area};
  w.result.history = {at.location};
  const auto reject = [&w](StopCause cause, std::string reason) {
    w.result.cause = cause;
    w.result.reason = std::move(reason);
    return w;
  };
  if (!at.mobile) return reject(StopCause::kImmobile, "agent " + std::to_string(move.agent) + " is immobile");
  if (auto why = check_path(at.area, move.path, move.destination)) return reject(StopCause::kRejected, *why);
  const Area* current = map_.area(at.area);
  for (EntityId next : move.path) {
    if (next == current->id) continue;
    w.hops.push_back({next, mid(*edge_to(*current, next))});
    current = map_.area(next);
  }
  w.target = move.destination ? xy(*move.destination) : xy(current->centroid);
  w.bends = route(*map_.area(at.area), w.at, w.goal());
  w.active = true;
  return w;
}

bool Traffic::walk(Walker& w, int cycle, Counts& counts, std::unordered_map<EntityId, Lane>& lanes) const {
  const auto advance = [&w](XY to, double d) {
    const double seg = dist(w.at, to);
    d = std::clamp(std::min(d, w.budget_mm), 0.0, seg);
    if (d >= seg) {
      w.at = to;
    } else if (d > 0) {
      w.at = {w.at.x + (to.x - w.at.x) * d / seg, w.at.y + (to.y - w.at.y) * d / seg};
    }
    w.budget_mm = std::max(0.0, w.budget_mm - d);
    w.result.distance_mm += d;
  };
  bool crossed = false;
  w.result.cause = StopCause::kNone;
  w.result.blocking_road = kNoEntity;
  w.result.reason.clear();
  for (;;) {
    for (; !w.bends.empty(); w.bends.erase(w.bends.begin())) {
      const double seg = dist(w.at, w.bends.front());
      if (w.budget_mm < seg) {
        advance(w.bends.front(), w.budget_mm);
        return crossed;
      }
      advance(w.bends.front(), seg);
      w.result.history.push_back(rounded(w.at));
    }
    if (w.next == w.hops.size()) break;
    const Walker::Hop& hop = w.hops[w.next];
    const double seg = dist(w.at, hop.door);
    if (w.budget_mm < seg) {
      advance(hop.door, w.budget_mm);
      return crossed;
    }
    std::vector<XY> next_bends = route(*map_.area(hop.to), hop.door, w.goal_after());
    std::optional<Lane> entering;
    if (const RoadRoom* r = room(hop.to)) {
      const XY after = next_bends.empty() ? w.goal_after() : next_bends.front();
      const Heading h = heading_towards(*r, hop.door, after);
      const int on = counts[hop.to][static_cast<int>(h)];
      if (closed(hop.to, cycle)) {
        w.result.cause = StopCause::kClosed;
        w.result.reason = "road " + std::to_string(hop.to) + " closed";
      } else if (on >= r->capacity_per_direction) {
        w.result.cause = StopCause::kFull;
        w.result.reason = "road " + std::to_string(hop.to) + " full (" + std::to_string(on) + "/" +
                          std::to_string(r->capacity_per_direction) + " " + heading_name(*r, h) + ")";
      }
      if (w.result.cause != StopCause::kNone) {
        w.result.blocking_road = hop.to;
        advance(hop.door, seg - kStopShortMm);
        return crossed;
      }
      entering = Lane{hop.to, h};
    }
    advance(hop.door, seg);
    auto lane = lanes.find(w.result.agent);
    if (lane != lanes.end()) {
      --counts[lane->second.road][static_cast<int>(lane->second.heading)];
      lanes.erase(lane);
    }
    if (entering) {
      ++counts[entering->road][static_cast<int>(entering->heading)];
      lanes[w.result.agent] = *entering;
    }
    w.area = hop.to;
    w.result.areas.push_back(hop.to);
    w.result.history.push_back(rounded(hop.door));
    w.bends = std::move(next_bends);
    ++w.next;
    crossed = true;
  }
  const double rest = dist(w.at, w.target);
  w.result.arrived = w.budget_mm >= rest;
  advance(w.target, rest);
  return crossed;
}

MoveOutcome Traffic::step(int cycle, const std::vector<MoveRequest>& moves, std::vector<AgentPlacement>& agents) {
  std::vector<AgentPlacement*> placed;
  placed.reserve(agents.size());
  for (AgentPlacement& a : agents) placed.push_back(&a);
  const auto by_agent = [](const auto* a, const auto* b) { return a->agent < b->agent; };
  std::sort(placed.begin(), placed.end(), by_agent);
  const auto placement = [&placed](EntityId agent) -> AgentPlacement* {
    auto it = std::lower_bound(placed.begin(), placed.end(), agent,
                               [](const AgentPlacement* p, EntityId id) { return p->agent < id; });
    return it != placed.end() && (*it)->agent == agent ? *it : nullptr;
  };

  // Who stands where: remembered directions first, then agents new to their road (in id order)
  // take the emptier direction, so the counts do not depend on the order of `agents`.
  std::unordered_map<EntityId, Lane> lanes;
  Counts counts;
  for (const AgentPlacement* a : placed) {
    auto it = lanes_.find(a->agent);
    if (it != lanes_.end() && it->second.road == a->area && room(a->area) != nullptr) {
      lanes[a->agent] = it->second;
      ++counts[a->area][static_cast<int>(it->second.heading)];
    }
  }
  for (const AgentPlacement* a : placed) {
    if (room(a->area) == nullptr || lanes.count(a->agent) != 0) continue;
    auto& c = counts[a->area];
    const Heading h = c[1] < c[0] ? Heading::kBackward : Heading::kForward;
    lanes[a->agent] = Lane{a->area, h};
    ++c[static_cast<int>(h)];
  }

  // One move per agent, ascending id; a later duplicate is ignored.
  std::vector<const MoveRequest*> requests;
  for (const MoveRequest& m : moves) requests.push_back(&m);
  std::stable_sort(requests.begin(), requests.end(), by_agent);
  requests.erase(std::unique(requests.begin(), requests.end(),
                             [](const MoveRequest* a, const MoveRequest* b) { return a->agent == b->agent; }),
                 requests.end());

  std::vector<Walker> walkers;
  walkers.reserve(requests.size());
  for (const MoveRequest* m : requests) {
    const AgentPlacement* at = placement(m->agent);
    if (at == nullptr) {
      Walker w;
      w.result.agent = m->agent;
      w.result.cause = StopCause::kRejected;
      w.result.reason = "agent " + std::to_string(m->agent) + " is not placed";
      walkers.push_back(std::move(w));
      continue;
    }
    walkers.push_back(start_walk(*m, *at));
    Walker& w = walkers.back();
    // Turning round: a moving agent on a road faces its first waypoint.
    auto lane = lanes.find(m->agent);
    if (w.active && lane != lanes.end()) {
      const XY first = w.bends.empty() ? w.goal() : w.bends.front();
      if (dist(w.at, first) > 0) {
        const Heading h = heading_towards(*room(lane->second.road), w.at, first);
        auto& c = counts[lane->second.road];
        --c[static_cast<int>(lane->second.heading)];
        ++c[static_cast<int>(h)];
        lane->second.heading = h;
      }
    }
  }

  for (Walker& w : walkers) {
    if (w.active) walk(w, cycle, counts, lanes);
  }
  for (bool progress = true; progress;) {
    progress = false;
    for (Walker& w : walkers) {
      if (w.active && w.result.cause == StopCause::kFull && walk(w, cycle, counts, lanes)) progress = true;
    }
  }

  MoveOutcome out;
  out.results.reserve(walkers.size());
  for (Walker& w : walkers) {
    if (w.active) {
      AgentPlacement* at = placement(w.result.agent);
      at->area = w.area;
      at->location = rounded(w.at);
      if (w.result.history.back() != at->location) w.result.history.push_back(at->location);
    }
    if (AgentPlacement* at = placement(w.result.agent)) {
      w.result.area = at->area;
      w.result.location = at->location;
    }
    out.results.push_back(std::move(w.result));
  }
  lanes_ = std::move(lanes);
  counts_ = std::move(counts);
  return out;
}

}  // namespace fais::kernel
