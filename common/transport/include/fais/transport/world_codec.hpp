#pragma once
// The static world (fais::core, no DDS) to and from its wire types (idl/gis.idl). The GIS
// encodes; every other process decodes with WorldAssembler, which collects the gis/* samples
// and says when it holds the whole map. Decoding checks what a forged or corrupt sample could
// break (enum ranges, ids, edge counts) and throws fais::InputError naming the sample.

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include "fais/core/world.hpp"
#include "fais/msg/gis.h"

namespace fais::transport {

/// What every message carries, for every producer (kernel, simulators, gis).
msg::Point to_wire(Point p);
Point from_wire(const msg::Point& p);
msg::Header make_header(int cycle, const std::string& sender);

msg::Building to_wire(const Building& building, const std::string& sender);
msg::Road to_wire(const Road& road, const std::string& sender);
msg::MapInfo map_info_to_wire(const World& world, const std::string& sender);
msg::Scenario scenario_to_wire(const Scenario& scenario, const std::string& sender);
/// The map's buildings and roads in parts of at most `max_bytes` serialized (CDR) each, by id:
/// under a UDP datagram, so no part is fragmented. An area bigger than `max_bytes` gets a part
/// of its own.
inline constexpr std::size_t kWorldPartBytes = 56 * 1024;
std::vector<msg::WorldPart> world_parts(const World& world, const std::string& sender, std::size_t max_bytes = kWorldPartBytes);
/// The sender every gis/* sample carries (headers hold it, so the digest depends on it).
inline constexpr std::string_view kGisSender = "gis";
/// READY with the counts a reader must collect and the world's digest; `parts` are
/// world_parts(world, kGisSender), the ones served, so the digest reuses their encoding.
msg::GisStatus ready_status(const World& world, const std::vector<msg::WorldPart>& parts);
/// FNV-1a over the CDR of everything the gis serves of `world` (map info, parts, scenario, all
/// from kGisSender): equal digests, equal worlds on the wire. ~20-30 ms for kobe: once per process.
std::uint64_t world_digest(const World& world);

Building from_wire(const msg::Building& sample);
Road from_wire(const msg::Road& sample);
Scenario from_wire(const msg::Scenario& sample);

/// Collects the GIS's samples (status, map info, scenario, and the parts or every entity) in any order, with duplicates (a restarted GIS, a late join).
class WorldAssembler {
public:
  void add(const msg::GisStatus& status);
  void add(const msg::MapInfo& info);
  void add(const msg::Building& building);
  void add(const msg::Road& road);
  void add(const msg::Scenario& scenario);
  /// A part's buildings and roads; a part seen again (a restarted gis) replaces nothing new.
  void add(const msg::WorldPart& part);

  /// The GIS said READY, and every building and road it announced has arrived.
  bool complete() const;
  /// One line: what has arrived so far, for progress output and timeouts.
  std::string progress() const;
  /// The world; only when complete(). Throws fais::InputError if the samples contradict each
  /// other (a building id that is also a road id, a scenario location that is not on the map).
  World world() const;

private:
  std::optional<msg::GisStatus> status_;
  std::optional<msg::MapInfo> info_;
  std::optional<msg::Scenario> scenario_;
  std::map<EntityId, Building> buildings_;
  std::map<EntityId, Road> roads_;
  std::set<std::uint32_t> parts_;
};

}  // namespace fais::transport
