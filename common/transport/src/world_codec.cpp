// World <-> wire. Field for field; the only logic is validation of what arrives.
#include "fais/transport/world_codec.hpp"

#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>

#include <algorithm>
#include <sstream>

#include "fais/core/error.hpp"

namespace fais::transport {

msg::Point to_wire(Point p) {
  msg::Point out;
  out.x(p.x);
  out.y(p.y);
  return out;
}

Point from_wire(const msg::Point& p) { return Point{p.x(), p.y()}; }

msg::Header make_header(int cycle, const std::string& sender) {
  msg::Header h;
  h.cycle(static_cast<std::uint32_t>(cycle));
  h.sender(sender);
  return h;
}

namespace {

/// The static world belongs to no cycle: 0.
msg::Header header(const std::string& sender) { return make_header(0, sender); }

template <class Wire>
void area_to_wire(const Area& area, Wire& out) {
  out.id(area.id);
  for (Point p : area.apexes) out.apexes().push_back(to_wire(p));
  for (const AreaEdge& e : area.edges) {
    msg::Edge edge;
    edge.start(to_wire(e.start));
    edge.end(to_wire(e.end));
    edge.neighbour(e.neighbour);
    out.edges().push_back(edge);
  }
  out.centroid(to_wire(area.centroid));
  out.area_m2(area.area_m2);
}

template <class Wire>
void area_from_wire(const Wire& in, const char* topic, Area& area) {
  auto fault = [&](const std::string& what) {
    return InputError(std::string(topic) + ": area " + std::to_string(in.id()) + ": " + what);
  };
  if (in.id() < 0) throw fault("negative id");
  if (in.apexes().size() < 3) throw fault("an outline needs 3 apexes, got " + std::to_string(in.apexes().size()));
  if (in.edges().size() != in.apexes().size()) {
    throw fault(std::to_string(in.edges().size()) + " edges for " + std::to_string(in.apexes().size()) + " apexes");
  }
  area.id = in.id();
  for (const msg::Point& p : in.apexes()) area.apexes.push_back(from_wire(p));
  for (const msg::Edge& e : in.edges()) {
    area.edges.push_back(AreaEdge{from_wire(e.start()), from_wire(e.end()), e.neighbour()});
  }
  area.centroid = from_wire(in.centroid());
  area.area_m2 = in.area_m2();
}

template <class Enum>
Enum checked_enum(std::uint32_t value, std::uint32_t count, const std::string& where) {
  if (value >= count) throw InputError(where + ": enum value " + std::to_string(value) + " out of range");
  return static_cast<Enum>(value);
}

msg::AgentKind to_wire(AgentKind kind) {
  return kind == AgentKind::kFireStation ? msg::AGENT_KIND_FIRE_STATION : msg::AGENT_KIND_FIRE_BRIGADE;
}

}  // namespace

msg::Building to_wire(const Building& building, const std::string& sender) {
  msg::Building out;
  out.header(header(sender));
  area_to_wire(building, out);
  out.floors(building.floors);
  out.material(static_cast<msg::Material>(building.material));
  out.importance(building.importance);
  out.ground_area_m2(building.ground_area_m2);
  out.use(static_cast<msg::BuildingUse>(building.use));
  out.entrances(building.entrances());
  return out;
}

msg::Road to_wire(const Road& road, const std::string& sender) {
  msg::Road out;
  out.header(header(sender));
  area_to_wire(road, out);
  out.hydrant(road.hydrant);
  return out;
}

msg::MapInfo map_info_to_wire(const World& world, const std::string& sender) {
  msg::MapInfo out;
  out.header(header(sender));
  out.name(world.map.name);
  out.extent(to_wire(world.map.extent));
  out.gml_node_count(static_cast<std::uint32_t>(world.map.gml_node_count));
  out.gml_edge_count(static_cast<std::uint32_t>(world.map.gml_edge_count));
  out.max_id(world.map.max_id);
  out.seed(world.seed);
  return out;
}

msg::Scenario scenario_to_wire(const Scenario& scenario, const std::string& sender) {
  msg::Scenario out;
  out.header(header(sender));
  for (const AgentStart& a : scenario.agents) {
    msg::AgentStart s;
    s.id(a.id);
    s.kind(to_wire(a.kind));
    s.location(a.location);
    out.agents().push_back(s);
  }
  out.fires(scenario.fires);
  for (const Refuge& r : scenario.refuges) {
    msg::Refuge w;
    w.building(r.building);
    w.bed_capacity(r.bed_capacity);
    w.refill_capacity(r.refill_capacity);
    out.refuges().push_back(w);
  }
  out.hydrants(scenario.hydrants);
  out.gas_stations(scenario.gas_stations);
  for (const auto& [element, count] : scenario.ignored) {
    msg::IgnoredKind k;
    k.element(element);
    k.count(count);
    out.ignored().push_back(k);
  }
  out.fire_station_added(scenario.fire_station_added);
  return out;
}

std::vector<msg::WorldPart> world_parts(const World& world, const std::string& sender, std::size_t max_bytes) {
  std::vector<msg::WorldPart> parts;
  std::size_t bytes = 0;
  auto room_for = [&](std::size_t more) {
    if (parts.empty() || bytes + more > max_bytes) {
      parts.emplace_back();
      parts.back().header(header(sender));
      parts.back().index(static_cast<std::uint32_t>(parts.size() - 1));
      bytes = msg::WorldPart::getCdrSerializedSize(parts.back());
    }
    bytes += more;
  };
  for (const Building& b : world.map.buildings) {
    msg::Building wire = to_wire(b, sender);
    room_for(msg::Building::getCdrSerializedSize(wire) + 8);  // + alignment slack
    parts.back().buildings().push_back(std::move(wire));
  }
  for (const Road& r : world.map.roads) {
    msg::Road wire = to_wire(r, sender);
    room_for(msg::Road::getCdrSerializedSize(wire) + 8);
    parts.back().roads().push_back(std::move(wire));
  }
  for (auto& p : parts) p.count(static_cast<std::uint32_t>(parts.size()));
  return parts;
}

namespace {

/// FNV-1a, 64 bit: stable across builds and hosts, and enough to tell two maps apart (a check
/// of sameness, not a defence against forgery).
class Fnv1a {
public:
  template <class Sample>
  void add(const Sample& sample) {
    std::vector<char> buffer(Sample::getCdrSerializedSize(sample) + 16);
    eprosima::fastcdr::FastBuffer fast(buffer.data(), buffer.size());
    eprosima::fastcdr::Cdr cdr(fast, eprosima::fastcdr::Cdr::LITTLE_ENDIANNESS, eprosima::fastcdr::Cdr::DDS_CDR);
    sample.serialize(cdr);
    for (std::size_t i = 0; i < cdr.getSerializedDataLength(); ++i) hash_ = (hash_ ^ static_cast<unsigned char>(buffer[i])) * 1099511628211ull;
  }
  std::uint64_t value() const { return hash_; }

private:
  std::uint64_t hash_ = 1469598103934665603ull;
};

/// The digest of `world` served as `parts` (world_parts(world, kGisSender)).
std::uint64_t digest_of(const World& world, const std::vector<msg::WorldPart>& parts) {
  const std::string sender(kGisSender);
  Fnv1a h;
  h.add(map_info_to_wire(world, sender));
  for (const msg::WorldPart& part : parts) h.add(part);
  h.add(scenario_to_wire(world.scenario, sender));
  return h.value();
}

}  // namespace

std::uint64_t world_digest(const World& world) { return digest_of(world, world_parts(world, std::string(kGisSender))); }

msg::GisStatus ready_status(const World& world, const std::vector<msg::WorldPart>& parts) {
  const std::string sender(kGisSender);
  msg::GisStatus out;
  out.header(header(sender));
  out.state(msg::GIS_STATE_READY);
  out.map_name(world.map.name);
  out.building_count(static_cast<std::uint32_t>(world.map.buildings.size()));
  out.road_count(static_cast<std::uint32_t>(world.map.roads.size()));
  out.part_count(static_cast<std::uint32_t>(parts.size()));
  out.world_digest(digest_of(world, parts));
  return out;
}

Building from_wire(const msg::Building& sample) {
  Building b;
  area_from_wire(sample, "gis/building", b);
  const std::string where = "gis/building: area " + std::to_string(sample.id());
  if (sample.floors() < 1) throw InputError(where + ": floors " + std::to_string(sample.floors()) + " < 1");
  b.floors = sample.floors();
  b.material = checked_enum<Material>(sample.material(), 3, where + ": material");
  b.importance = sample.importance();
  b.ground_area_m2 = sample.ground_area_m2();
  b.use = checked_enum<BuildingUse>(sample.use(), 6, where + ": use");
  return b;
}

Road from_wire(const msg::Road& sample) {
  Road r;
  area_from_wire(sample, "gis/road", r);
  r.hydrant = sample.hydrant();
  return r;
}

Scenario from_wire(const msg::Scenario& sample) {
  Scenario s;
  for (const msg::AgentStart& a : sample.agents()) {
    const auto kind = checked_enum<msg::AgentKind>(a.kind(), 2, "gis/scenario: agent " + std::to_string(a.id()) + ": kind");
    s.agents.push_back(AgentStart{a.id(), kind == msg::AGENT_KIND_FIRE_STATION ? AgentKind::kFireStation : AgentKind::kFireBrigade,
                                  a.location()});
  }
  s.fires = sample.fires();
  for (const msg::Refuge& r : sample.refuges()) s.refuges.push_back(Refuge{r.building(), r.bed_capacity(), r.refill_capacity()});
  s.hydrants = sample.hydrants();
  s.gas_stations = sample.gas_stations();
  for (const msg::IgnoredKind& k : sample.ignored()) s.ignored[k.element()] = k.count();
  s.fire_station_added = sample.fire_station_added();
  return s;
}

void WorldAssembler::add(const msg::GisStatus& status) { status_ = status; }
void WorldAssembler::add(const msg::MapInfo& info) { info_ = info; }
void WorldAssembler::add(const msg::Scenario& scenario) { scenario_ = scenario; }
void WorldAssembler::add(const msg::Building& building) { buildings_.insert_or_assign(building.id(), from_wire(building)); }
void WorldAssembler::add(const msg::Road& road) { roads_.insert_or_assign(road.id(), from_wire(road)); }
void WorldAssembler::add(const msg::WorldPart& part) {
  if (part.count() == 0 || part.index() >= part.count()) {
    throw InputError("gis/world_part: part " + std::to_string(part.index()) + " of " + std::to_string(part.count()));
  }
  for (const msg::Building& b : part.buildings()) add(b);
  for (const msg::Road& r : part.roads()) add(r);
  parts_.insert(part.index());
}

bool WorldAssembler::complete() const {
  // Either every part (processes) or every entity (a tool reading gis/building and gis/road).
  return status_ && status_->state() == msg::GIS_STATE_READY && info_ && scenario_ &&
         buildings_.size() == status_->building_count() && roads_.size() == status_->road_count() &&
         (parts_.empty() || parts_.size() == status_->part_count());
}

std::string WorldAssembler::progress() const {
  std::ostringstream out;
  out << "buildings " << buildings_.size() << '/' << (status_ ? std::to_string(status_->building_count()) : "?")
      << ", roads " << roads_.size() << '/' << (status_ ? std::to_string(status_->road_count()) : "?")
      << ", parts " << parts_.size() << '/' << (status_ ? std::to_string(status_->part_count()) : "?")
      << ", map info " << (info_ ? "yes" : "no") << ", scenario " << (scenario_ ? "yes" : "no")
      << ", gis " << (!status_ ? "not seen" : status_->state() == msg::GIS_STATE_READY ? "ready" : "loading");
  return out.str();
}

World WorldAssembler::world() const {
  if (!complete()) throw Error("WorldAssembler::world() before the map is complete: " + progress());
  World w;
  w.map.name = info_->name();
  w.map.extent = Point{info_->extent().x(), info_->extent().y()};
  w.map.gml_node_count = info_->gml_node_count();
  w.map.gml_edge_count = info_->gml_edge_count();
  w.map.max_id = info_->max_id();
  w.seed = info_->seed();
  for (const auto& [id, b] : buildings_) w.map.buildings.push_back(b);
  for (const auto& [id, r] : roads_) {
    if (buildings_.contains(id)) throw InputError("gis/road: area " + std::to_string(id) + ": also a building");
    w.map.roads.push_back(r);
  }
  w.map.reindex();
  w.scenario = from_wire(*scenario_);
  for (const AgentStart& a : w.scenario.agents) {
    if (w.map.area(a.location) == nullptr) {
      throw InputError("gis/scenario: agent " + std::to_string(a.id) + ": location " + std::to_string(a.location) + " is not on the map");
    }
  }
  return w;
}

}  // namespace fais::transport
