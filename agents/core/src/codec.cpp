#include "fais/agent/codec.hpp"

#include <algorithm>
#include <limits>

namespace fais::agent {
namespace {

enum Kind : std::uint8_t { kFire = 1, kRoad = 2, kAgent = 3, kMission = 4 };

// Largest values a well-formed record holds; anything above is noise or another team's bytes.
constexpr std::uint32_t kMaxCycle = 1'000'000;
constexpr std::uint32_t kMaxTemperature = 100'000;
constexpr std::uint32_t kMaxAmount = 10'000'000;  // litres, hp, damage
constexpr std::uint32_t kMaxFieryness = 8;

std::uint32_t unsigned_of(int value) { return value < 0 ? 0u : static_cast<std::uint32_t>(value); }
std::uint32_t id_field(EntityId id) { return id < 0 ? 0u : static_cast<std::uint32_t>(id) + 1u; }

std::size_t varint_size(std::uint32_t v) {
  std::size_t n = 1;
  while (v >= 0x80) {
    v >>= 7;
    ++n;
  }
  return n;
}

void put(std::vector<std::uint8_t>& out, std::uint32_t v) {
  while (v >= 0x80) {
    out.push_back(static_cast<std::uint8_t>(v | 0x80));
    v >>= 7;
  }
  out.push_back(static_cast<std::uint8_t>(v));
}

/// The fields of a record in wire order.
std::vector<std::uint32_t> fields_of(const Record& record, std::uint8_t& kind) {
  return std::visit(
      [&](const auto& r) -> std::vector<std::uint32_t> {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, FireReport>) {
          kind = kFire;
          return {id_field(r.building), unsigned_of(r.fieryness), unsigned_of(r.temperature_c), unsigned_of(r.seen_cycle)};
        } else if constexpr (std::is_same_v<T, RoadReport>) {
          kind = kRoad;
          return {id_field(r.road), static_cast<std::uint32_t>(r.state), unsigned_of(r.seen_cycle)};
        } else if constexpr (std::is_same_v<T, AgentReport>) {
          kind = kAgent;
          return {id_field(r.agent), id_field(r.position), unsigned_of(r.water_l),  unsigned_of(r.hp),
                  unsigned_of(r.damage), static_cast<std::uint32_t>(r.activity), id_field(r.target), unsigned_of(r.cycle)};
        } else {
          kind = kMission;
          return {id_field(r.brigade), id_field(r.target), id_field(r.stand), unsigned_of(r.until_cycle)};
        }
      },
      record);
}

class Reader {
public:
  explicit Reader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool done() const { return at_ >= bytes_.size(); }
  std::size_t at() const { return at_; }
  std::uint8_t byte() { return bytes_[at_++]; }
  /// A varint of at most 5 bytes that fits 32 bits, or nullopt.
  std::optional<std::uint32_t> varint() {
    std::uint64_t v = 0;
    for (int shift = 0; shift < 35; shift += 7) {
      if (done()) return std::nullopt;
      const std::uint8_t b = byte();
      v |= static_cast<std::uint64_t>(b & 0x7F) << shift;
      if ((b & 0x80) == 0) {
        if (v > std::numeric_limits<std::uint32_t>::max()) return std::nullopt;
        return static_cast<std::uint32_t>(v);
      }
    }
    return std::nullopt;
  }

private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

struct Field {
  const char* name;
  std::uint32_t max;
};

std::optional<EntityId> entity_of(std::uint32_t v) {
  if (v == 0) return kNoEntity;
  if (v - 1 > static_cast<std::uint32_t>(std::numeric_limits<EntityId>::max())) return std::nullopt;
  return static_cast<EntityId>(v - 1);
}

}  // namespace

std::size_t encoded_size(const Record& record) {
  std::uint8_t kind = 0;
  std::size_t n = 1;
  for (const std::uint32_t f : fields_of(record, kind)) n += varint_size(f);
  return n;
}

std::vector<std::uint8_t> encode(std::span<const Record> records) {
  std::vector<std::uint8_t> out{kVersion};
  for (const Record& r : records) {
    std::uint8_t kind = 0;
    const auto fields = fields_of(r, kind);
    out.push_back(kind);
    for (const std::uint32_t f : fields) put(out, f);
  }
  return out;
}

Decoded decode(std::span<const std::uint8_t> message) {
  Decoded out;
  auto fail = [&](const std::string& why) {
    out.records.clear();
    out.error = why;
    return out;
  };
  if (message.empty()) return fail("empty message");
  if (message[0] != kVersion) return fail("not a FAIS message (first byte " + std::to_string(message[0]) + ")");
  Reader in(message.subspan(1));
  while (!in.done()) {
    const std::size_t start = in.at() + 1;
    const std::uint8_t kind = in.byte();
    std::vector<Field> spec;
    switch (kind) {
      case kFire:
        spec = {{"building", 0}, {"fieryness", kMaxFieryness}, {"temperature", kMaxTemperature}, {"seen cycle", kMaxCycle}};
        break;
      case kRoad:
        spec = {{"road", 0}, {"state", kRoadStates - 1}, {"seen cycle", kMaxCycle}};
        break;
      case kAgent:
        spec = {{"agent", 0}, {"position", 0}, {"water", kMaxAmount}, {"hp", kMaxAmount},
                {"damage", kMaxAmount}, {"activity", kActivities - 1}, {"target", 0}, {"cycle", kMaxCycle}};
        break;
      case kMission:
        spec = {{"brigade", 0}, {"target", 0}, {"stand", 0}, {"until cycle", kMaxCycle}};
        break;
      default:
        return fail("unknown record kind " + std::to_string(kind) + " at byte " + std::to_string(start));
    }
    std::vector<std::uint32_t> v;
    for (const Field& f : spec) {
      const auto value = in.varint();
      if (!value) return fail(std::string("record at byte ") + std::to_string(start) + ": " + f.name + " cut short or too long");
      // max 0: an entity id (any 32-bit id, checked below).
      if (f.max != 0 && *value > f.max) {
        return fail(std::string("record at byte ") + std::to_string(start) + ": " + f.name + " " + std::to_string(*value) +
                    " out of range (max " + std::to_string(f.max) + ")");
      }
      if (f.max == 0 && !entity_of(*value)) return fail(std::string("record at byte ") + std::to_string(start) + ": " + f.name + " is no id");
      v.push_back(*value);
    }
    const auto id = [&](std::size_t i) { return *entity_of(v[i]); };
    const auto num = [&](std::size_t i) { return static_cast<int>(v[i]); };
    switch (kind) {
      case kFire:
        out.records.emplace_back(FireReport{id(0), num(1), num(2), num(3)});
        break;
      case kRoad:
        out.records.emplace_back(RoadReport{id(0), static_cast<RoadState>(v[1]), num(2)});
        break;
      case kAgent:
        out.records.emplace_back(AgentReport{id(0), id(1), num(2), num(3), num(4), static_cast<Activity>(v[5]), id(6), num(7)});
        break;
      default:
        out.records.emplace_back(Mission{id(0), id(1), id(2), num(3)});
        break;
    }
  }
  return out;
}

Packed pack(std::span<const Record> by_usefulness, const ChannelBudget& budget) {
  Packed out;
  std::vector<Record> current;
  std::size_t current_bytes = 1;  // the version byte
  std::size_t total = 0;          // bytes of the closed messages
  auto close = [&] {
    if (current.empty()) return;
    out.messages.push_back(encode(current));
    total += current_bytes;
    current.clear();
    current_bytes = 1;
  };
  for (std::size_t index = 0; index < by_usefulness.size(); ++index) {
    const Record& r = by_usefulness[index];
    const std::size_t size = encoded_size(r);
    // In the open message if it fits there and in the total; else in a new one if one is left.
    const bool fits_here = current_bytes + size <= budget.max_message_bytes && total + current_bytes + size <= budget.max_total_bytes;
    if (!fits_here) {
      const bool fits_new = !current.empty() && out.messages.size() + 1 < budget.max_messages && 1 + size <= budget.max_message_bytes &&
                            total + current_bytes + 1 + size <= budget.max_total_bytes;
      if (!fits_new) {
        ++out.records_left;
        out.unsent.push_back(index);
        continue;
      }
      close();
    }
    if (current.empty() && out.messages.size() >= budget.max_messages) {
      ++out.records_left;
      out.unsent.push_back(index);
      continue;
    }
    current.push_back(r);
    current_bytes += size;
    ++out.records_sent;
  }
  close();
  return out;
}

}  // namespace fais::agent
