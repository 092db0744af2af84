#pragma once
// What FAIS agents say to one another (brigades and station), in a compact binary form that fits
// the map's channels (comms.cfg: a voice message of 256 B or less, a radio budget of a few kB per
// cycle). DDS-free: agents put these bytes in the kernel's speech (agent/command say/tell) and
// decode what the kernel delivers in their senses.
//
// A message is one version byte (kVersion) and then records, each a kind byte and its fields as
// unsigned LEB128 varints (ids shifted by one so "none" is 0). A fire report is 5-9 bytes, so a
// 256-byte voice message carries ~30. Whatever arrives may be noise or another team's bytes:
// decode() checks every field and refuses the whole message with a reason, never throws.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <variant>
#include <vector>

#include "fais/core/world.hpp"

namespace fais::agent {

inline constexpr std::uint8_t kVersion = 0xF1;

/// A building seen burning (or seen put out): what the station values and predicts from.
struct FireReport {
  EntityId building = kNoEntity;
  int fieryness = 0;       ///< 0-8 (rcrs-model.md 1.10)
  int temperature_c = 0;   ///< rounded, >= 0
  int seen_cycle = 0;      ///< when the reporter saw it
  friend bool operator==(const FireReport&, const FireReport&) = default;
};

enum class RoadState : std::uint8_t { kOpen = 0, kClosed = 1, kJammed = 2 };
inline constexpr int kRoadStates = 3;

/// A road found closed (a blockade across it), jammed (agents could not pass) or open again.
struct RoadReport {
  EntityId road = kNoEntity;
  RoadState state = RoadState::kOpen;
  int seen_cycle = 0;
  friend bool operator==(const RoadReport&, const RoadReport&) = default;
};

/// What a brigade is doing, for the station's feedback module.
enum class Activity : std::uint8_t { kIdle = 0, kMoving = 1, kExtinguishing = 2, kRefilling = 3, kToRefuge = 4, kTrapped = 5 };
inline constexpr int kActivities = 6;

/// A brigade's own state (feedback to the station, paper section 4.1).
struct AgentReport {
  EntityId agent = kNoEntity;
  EntityId position = kNoEntity;
  int water_l = 0;
  int hp = 0;
  int damage = 0;
  Activity activity = Activity::kIdle;
  EntityId target = kNoEntity;  ///< the building it works on, if any
  int cycle = 0;
  friend bool operator==(const AgentReport&, const AgentReport&) = default;
};

/// The station's advice to one brigade (paper section 5): put out `target` standing at `stand`,
/// until `until_cycle`, after which the brigade drops it.
struct Mission {
  EntityId brigade = kNoEntity;
  EntityId target = kNoEntity;
  EntityId stand = kNoEntity;  ///< a road or a neighbouring building within range; none: its choice
  int until_cycle = 0;
  friend bool operator==(const Mission&, const Mission&) = default;
};

using Record = std::variant<FireReport, RoadReport, AgentReport, Mission>;

/// Bytes of `record` in a message.
std::size_t encoded_size(const Record& record);
/// One message of `records`, version byte first.
std::vector<std::uint8_t> encode(std::span<const Record> records);

struct Decoded {
  std::vector<Record> records;
  std::string error;  ///< empty when the message was whole and well formed
  bool ok() const { return error.empty(); }
};
/// The records of one message, or an error naming the first fault (and no records).
Decoded decode(std::span<const std::uint8_t> message);

/// What an agent may send on one channel in one cycle (from comms.cfg): messages of at most
/// `max_message_bytes`, at most `max_messages` of them, at most `max_total_bytes` in all.
struct ChannelBudget {
  std::size_t max_message_bytes = 0;
  std::size_t max_messages = 0;
  std::size_t max_total_bytes = 0;
};

struct Packed {
  std::vector<std::vector<std::uint8_t>> messages;
  std::size_t records_sent = 0;
  std::size_t records_left = 0;  ///< did not fit the budget
  std::vector<std::size_t> unsent;  ///< their indices in the input, in order
};
/// Packs records given most useful first into messages within `budget`: records keep their order
/// of usefulness, and a record that no longer fits is left out while smaller ones after it may
/// still fill the room. Never exceeds a size or count of the budget.
Packed pack(std::span<const Record> by_usefulness, const ChannelBudget& budget);

}  // namespace fais::agent
