// scenario.xml -> Scenario (rcrs-model.md 2.2, gis2/GisScenario.java), for a fire-only world.

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>

#include <pugixml.hpp>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"

namespace fais::gis {
namespace {

constexpr const char* kScenarioNamespace = "urn:roborescue:map:scenario";

std::string_view local(const char* name) {
  std::string_view s(name);
  const auto colon = s.find(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

std::string_view prefix(const char* name) {
  std::string_view s(name);
  const auto colon = s.find(':');
  return colon == std::string_view::npos ? std::string_view{} : s.substr(0, colon);
}

struct ScenarioFile {
  std::string name;
  std::string text;
  std::vector<std::size_t> newlines;

  int line_of(const pugi::xml_node& n) const {
    const auto off = static_cast<std::size_t>(std::max<std::ptrdiff_t>(n.offset_debug(), 0));
    return static_cast<int>(std::upper_bound(newlines.begin(), newlines.end(), off) - newlines.begin()) + 1;
  }
  [[noreturn]] void fail(const pugi::xml_node& n, const std::string& fault) const {
    throw InputError(name + ":" + std::to_string(line_of(n)) + ": " + fault);
  }
};

pugi::xml_attribute attr(const pugi::xml_node& n, std::string_view name) {
  for (pugi::xml_attribute a : n.attributes()) {
    if (local(a.name()) == name) return a;
  }
  return {};
}

int int_attr(const ScenarioFile& f, const pugi::xml_node& n, std::string_view name, int fallback) {
  const pugi::xml_attribute a = attr(n, name);
  if (!a) return fallback;
  const std::string_view v = a.value();
  int out = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), out);
  if (ec != std::errc() || end != v.data() + v.size()) {
    f.fail(n, std::string(local(n.name())) + ": bad number '" + std::string(v) + "' in " + a.name());
  }
  return out;
}

const char* use_name(BuildingUse u) {
  switch (u) {
    case BuildingUse::kOrdinary: return "an ordinary building";
    case BuildingUse::kRefuge: return "a refuge";
    case BuildingUse::kGasStation: return "a gas station";
    case BuildingUse::kFireStation: return "a fire station";
    case BuildingUse::kPoliceOffice: return "a police office";
    case BuildingUse::kAmbulanceCentre: return "an ambulance centre";
  }
  return "?";
}

}  // namespace

Scenario read_scenario(const std::filesystem::path& file, Map& map, const Notes& notes, const Notes& warnings) {
  ScenarioFile f{file.string(), {}, {}};
  {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(f.name + ": cannot open scenario file");
    std::ostringstream ss;
    ss << in.rdbuf();
    f.text = ss.str();
  }
  for (std::size_t i = 0; i < f.text.size(); ++i) {
    if (f.text[i] == '\n') f.newlines.push_back(i);
  }
  pugi::xml_document doc;
  if (const pugi::xml_parse_result r = doc.load_buffer(f.text.data(), f.text.size()); !r) {
    const auto off = static_cast<std::size_t>(r.offset);
    const int line = static_cast<int>(std::upper_bound(f.newlines.begin(), f.newlines.end(), off) - f.newlines.begin()) + 1;
    throw InputError(f.name + ":" + std::to_string(line) + ": XML error: " + r.description());
  }
  const pugi::xml_node root = doc.document_element();
  if (!root || local(root.name()) != "scenario") f.fail(root, "root element is not scenario:scenario");
  // Only the namespace matters, not the prefix (the test map uses rcr:, the others scenario:).
  const std::string ns_attr = prefix(root.name()).empty() ? "xmlns" : "xmlns:" + std::string(prefix(root.name()));
  if (std::string_view(root.attribute(ns_attr.c_str()).value()) != kScenarioNamespace) {
    f.fail(root, std::string("root element is not in namespace ") + kScenarioNamespace);
  }

  Scenario s;
  std::vector<EntityId> brigade_locations;
  for (pugi::xml_node e : root.children()) {
    if (e.type() != pugi::node_element) continue;
    const std::string kind(local(e.name()));
    if (kind == "aftershock") {
      s.ignored[kind] += 1;
      continue;
    }
    const pugi::xml_attribute loc_attr = attr(e, "location");
    if (!loc_attr) f.fail(e, kind + " has no location");
    const EntityId loc = int_attr(f, e, "location", kNoEntity);
    const Area* area = map.area(loc);
    if (area == nullptr) f.fail(e, kind + " at " + std::to_string(loc) + ": no building or road has that id");
    Building* building = map.building(loc);
    auto need_building = [&]() -> Building& {
      if (building == nullptr) f.fail(e, kind + " at " + std::to_string(loc) + ": location is a road, expected a building");
      return *building;
    };
    // The server's scenario keeps a set of ids per kind (gis2/GisScenario), so the same entry
    // twice is the same entry: it counts once, with a warning. Two different uses of one building
    // (a refuge that is also a fire station) cannot be both, and stay an error.
    auto repeated = [&] {
      if (warnings) {
        warnings(f.name + ":" + std::to_string(f.line_of(e)) + ": " + kind + " at " + std::to_string(loc) +
                 " is listed again; counted once, as the server does");
      }
    };
    auto make = [&](BuildingUse use) {
      Building& b = need_building();
      if (b.use == use) {
        repeated();
        return false;
      }
      if (b.use != BuildingUse::kOrdinary) {
        f.fail(e, kind + " at " + std::to_string(loc) + ": building is already " + use_name(b.use));
      }
      b.use = use;
      return true;
    };
    if (kind == "refuge") {
      if (make(BuildingUse::kRefuge)) {
        s.refuges.push_back({loc, int_attr(f, e, "bedCapacity", 1000), int_attr(f, e, "refillCapacity", 1000)});
      }
    } else if (kind == "fire") {
      need_building();
      if (std::find(s.fires.begin(), s.fires.end(), loc) != s.fires.end()) {
        repeated();
      } else {
        s.fires.push_back(loc);
      }
    } else if (kind == "hydrant") {
      Road* road = map.road(loc);
      if (road == nullptr) f.fail(e, "hydrant at " + std::to_string(loc) + ": location is a building, expected a road");
      if (road->hydrant) {
        repeated();
      } else {
        road->hydrant = true;
        s.hydrants.push_back(loc);
      }
    } else if (kind == "gasstation") {
      if (make(BuildingUse::kGasStation)) {
        building->importance = 5;  // GisScenario: a gas station's importance is 5
        s.gas_stations.push_back(loc);
      }
    } else if (kind == "firestation") {
      if (make(BuildingUse::kFireStation)) s.agents.push_back({loc, AgentKind::kFireStation, loc});
    } else if (kind == "policeoffice") {
      if (make(BuildingUse::kPoliceOffice)) s.ignored[kind] += 1;  // a centre building, but not an agent of ours
    } else if (kind == "ambulancecentre") {
      if (make(BuildingUse::kAmbulanceCentre)) s.ignored[kind] += 1;
    } else if (kind == "firebrigade") {
      brigade_locations.push_back(loc);
    } else if (kind == "policeforce" || kind == "ambulanceteam" || kind == "civilian") {
      s.ignored[kind] += 1;
    } else {
      f.fail(e, "unknown scenario element '" + kind + "'");
    }
  }
  // Brigades get ids after every map id, in file order: the server draws random ids, which
  // would make runs differ for no gain (senario.human.random-id, rcrs-model.md 2.2).
  EntityId next = map.max_id + 1;
  for (EntityId loc : brigade_locations) s.agents.push_back({next++, AgentKind::kFireBrigade, loc});
  if (notes) {
    for (const auto& [kind, n] : s.ignored) {
      notes(f.name + ": " + std::to_string(n) + " " + kind + " element(s) read and ignored (not part of a fire-only world)");
    }
  }
  return s;
}

}  // namespace fais::gis
