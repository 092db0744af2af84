#pragma once
// The kernel's movement and traffic model: a simplified, deterministic stand-in for the server's
// traffic3 social-force simulator (rcrs-model.md 3.3 AKMove, 6 blockades, 7 traffic). No DDS.
//
// Movement. A move is a chain of adjacent areas (AKMove's rules: an entry equal to the area the
// chain has reached is skipped, every other entry must share a passable edge with it; an empty
// path without a destination walks to the current area's centroid). The agent
// walks through the waypoints current location -> midpoint of each shared edge -> destination
// (or the last area's centroid), as traffic3 builds its path, and covers at most
// distance_per_cycle_mm per cycle: traffic3's agents reach about 42 m per 60 s cycle (max speed
// 0.7 mm/ms, agent radius 500 mm; rcrs-model.md 7), so the default is 40 m. Within an area it
// goes straight to the next waypoint when the outline does not hide it, else by the area's
// centroid (traffic3's fallback way point), else (a concave outline hiding the centroid too)
// along the shortest path over the outline's corners. Reaching a shared edge means crossing it:
// the agent is then in the next area.
//
// Room on roads. traffic3 has no hard blocking between agents; here a road holds a bounded
// number of agents per direction so that jams happen. Each road has an axis (from the midpoint
// of one passable edge to the midpoint of the passable edge farthest from it; for a dead end,
// from its one entrance to its farthest apex; with no entrance, a square) and two directions,
// forward and backward, named by compass (eastbound/westbound when the axis is mostly along x, else
// northbound/southbound). Its length is the axis length and its width is polygon area / length.
//   lanes_per_direction    = max(1, floor(width / lane_width_mm) / 2)
//   capacity_per_direction = max(1, lanes_per_direction * floor(length / agent_spacing_mm))
// An agent entering a road takes the direction its next waypoint lies in along the axis (ties
// forward) and keeps it while it stands there; an agent that starts a move on a road takes the
// direction of its first waypoint (it may turn round), and one found on a road with no known
// direction (placed there by the scenario) takes the direction with fewer agents. Everyone
// standing on a road counts, moving or not; immobile agents do not move. Room is checked only on
// entry (so a scenario's placement or an agent turning round may overfill a lane): an agent that would
// enter a road that is full in its direction, or closed, stops 500 mm (one agent radius) short
// of the shared edge, stays in the area it was in, and waits. Buildings have no limit.
//
// Ordering. Moves run one agent at a time in ascending agent id, each to the end of its cycle's
// distance; every edge crossed updates the counts at once, so an agent leaving a road frees room
// for agents processed after it. Agents stopped by a full road are then retried, in ascending id,
// from where they stopped, until a pass moves no one, so room freed by a higher id is used in the
// same cycle. Between agents waiting at the same edge the lower id goes first.
//
// Blockades. rcrs blockades are polygons cleared by police (rcrs-model.md 6); FAIS has no police,
// so a scenario closes whole roads from the start and opens each at a given cycle. The model does
// not tell agents: the kernel reports a closed road to an agent that sees it or is stopped by it
// (MoveResult::blocking_road).
//
// Thread: not thread-safe; the kernel's step thread owns it. Units: mm, cycles. Config keys
// (FAIS's own; absent -> defaults): fais.traffic.distance-per-cycle, fais.traffic.agent-spacing,
// fais.traffic.lane-width.

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"

namespace fais::kernel {

/// Tunables of the traffic model, in mm.
struct TrafficConfig {
  int distance_per_cycle_mm = 40'000; ///< fais.traffic.distance-per-cycle
  int agent_spacing_mm = 5'000;       ///< fais.traffic.agent-spacing: road length one agent takes in a lane
  int lane_width_mm = 3'000;          ///< fais.traffic.lane-width

  /// Reads the fais.traffic.* keys. Throws fais::InputError ("<file>:<line>: <key>: ...") for a
  /// value that is not a positive integer.
  static TrafficConfig from(const fais::Config& config);
};

/// A road closed from the start of the run until `open_at_cycle` (open from that cycle on).
struct RoadClosure {
  EntityId road = kNoEntity;
  int open_at_cycle = 0;
};

/// Where an agent stands. Step takes all agents, moving or not, since all of them take room.
struct AgentPlacement {
  EntityId agent = kNoEntity;
  EntityId area = kNoEntity;
  Point location;
  bool mobile = true; ///< false while extinguishing (traffic3 sets such agents immobile)
};

/// One AKMove: areas to walk through and an optional end point in the last area.
struct MoveRequest {
  EntityId agent = kNoEntity;
  std::vector<EntityId> path;
  std::optional<Point> destination; ///< nullopt = the last area's centroid (AKMove's -1, -1)
};

/// The two directions along a road's axis.
enum class Heading : std::uint8_t { kForward = 0, kBackward = 1 };

/// Why an agent did not reach the end of its move.
enum class StopCause : std::uint8_t {
  kNone,     ///< it arrived, or it used its whole cycle's distance
  kRejected, ///< the move was invalid and nothing moved
  kImmobile, ///< the agent is immobile this cycle
  kClosed,   ///< the next road is closed
  kFull,     ///< the next road has no room in the agent's direction
};

/// What one move did.
struct MoveResult {
  EntityId agent = kNoEntity;
  EntityId area = kNoEntity;         ///< where the agent is now
  Point location;                    ///< where the agent is now, mm
  double distance_mm = 0;            ///< walked this cycle (TRAVEL_DISTANCE's increment)
  std::vector<EntityId> areas;       ///< area at the start, then every area entered, in order
  std::vector<Point> history;        ///< location at the start, each waypoint reached (edge midpoints, bends), the end
  bool arrived = false;              ///< reached the destination
  StopCause cause = StopCause::kNone;
  EntityId blocking_road = kNoEntity; ///< the closed or full road that stopped it
  std::string reason;                ///< "road 123 closed", "road 123 full (2/2 eastbound)", a rejection
};

/// The results of one step, one per move request, in ascending agent id.
struct MoveOutcome {
  std::vector<MoveResult> results;
  /// The result for an agent, or nullptr if it did not ask to move.
  const MoveResult* find(EntityId agent) const;
};

/// A road's estimated size and how many agents it holds.
struct RoadRoom {
  double length_mm = 0;
  double width_mm = 0;
  int lanes_per_direction = 1;
  int capacity_per_direction = 1;
  double axis_x = 1; ///< unit vector of the forward direction
  double axis_y = 0;
  bool east_west = true; ///< the axis is mostly along x (names the directions)
};

/// Compass name of a direction on a road: "eastbound", "westbound", "northbound", "southbound".
const char* heading_name(const RoadRoom& room, Heading heading);

/// The movement and traffic model of one run. Keeps each agent's direction on its road between
/// steps. `map` must outlive it.
class Traffic {
public:
  /// Throws fais::InputError for a closure of an id that is not a road of the map.
  Traffic(const Map& map, TrafficConfig config = {}, std::vector<RoadClosure> closures = {});

  const TrafficConfig& config() const { return config_; }

  /// Why a move from `current_area` along `path` is invalid, or nullopt if it is valid.
  std::optional<std::string> check_path(EntityId current_area, const std::vector<EntityId>& path,
                                        std::optional<Point> destination) const;

  /// Moves the agents that asked to, one cycle's worth, and updates their placements in `agents`
  /// (every agent of the run, moving or not).
  MoveOutcome step(int cycle, const std::vector<MoveRequest>& moves, std::vector<AgentPlacement>& agents);

  /// Whether a road is closed at `cycle`. Ids that are not closed roads are open.
  bool closed(EntityId road, int cycle) const;
  /// Every road closed at `cycle`, ascending.
  std::vector<EntityId> closed_roads(int cycle) const;

  /// The size and capacity of a road, or nullptr if `road` is not a road.
  const RoadRoom* room(EntityId road) const;
  /// Agents on a road in a direction at the end of the last step.
  int occupancy(EntityId road, Heading heading) const;

private:
  struct Lane {
    EntityId road = kNoEntity;
    Heading heading = Heading::kForward;
  };
  struct Walker;
  using Counts = std::unordered_map<EntityId, std::array<int, 2>>;

  Walker start_walk(const MoveRequest& move, const AgentPlacement& at) const;
  bool walk(Walker& w, int cycle, Counts& counts, std::unordered_map<EntityId, Lane>& lanes) const;

  const Map& map_;
  TrafficConfig config_;
  std::unordered_map<EntityId, int> open_at_;  ///< closed road -> first open cycle
  std::unordered_map<EntityId, RoadRoom> rooms_;
  std::unordered_map<EntityId, Lane> lanes_;   ///< agent -> its road and direction
  Counts counts_;                              ///< road -> agents per direction, after the last step
};

}  // namespace fais::kernel
