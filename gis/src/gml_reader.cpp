// map.gml -> Map (rcrs-model.md 2.1). pugixml gives each element's byte offset, which we turn
// into a line number so every fault names the place in the file.

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include <pugixml.hpp>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"

namespace fais::gis {
namespace {

class GmlFile {
public:
  explicit GmlFile(const std::filesystem::path& file) : name_(file.string()) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(name_ + ": cannot open map file");
    std::ostringstream ss;
    ss << in.rdbuf();
    text_ = ss.str();
    for (std::size_t i = 0; i < text_.size(); ++i) {
      if (text_[i] == '\n') newlines_.push_back(i);
    }
    const pugi::xml_parse_result r = doc_.load_buffer(text_.data(), text_.size());
    if (!r) fail(static_cast<std::size_t>(r.offset), std::string("XML error: ") + r.description());
  }

  const pugi::xml_document& doc() const { return doc_; }

  int line_of(std::size_t offset) const {
    return static_cast<int>(std::upper_bound(newlines_.begin(), newlines_.end(), offset) - newlines_.begin()) + 1;
  }

  [[noreturn]] void fail(std::size_t offset, const std::string& fault) const {
    throw InputError(name_ + ":" + std::to_string(line_of(offset)) + ": " + fault);
  }
  /// "<file>:<line>" of an element, for a warning.
  std::string where(const pugi::xml_node& at) const {
    return name_ + ":" + std::to_string(line_of(static_cast<std::size_t>(std::max<std::ptrdiff_t>(at.offset_debug(), 0))));
  }
  [[noreturn]] void fail(const pugi::xml_node& at, const std::string& fault) const {
    fail(static_cast<std::size_t>(std::max<std::ptrdiff_t>(at.offset_debug(), 0)), fault);
  }

private:
  std::string name_;
  std::string text_;
  std::vector<std::size_t> newlines_;
  pugi::xml_document doc_;
};

/// Element and attribute names without their namespace prefix (the test map uses other
/// prefixes than the rest; only local names matter here).
std::string_view local(const char* name) {
  std::string_view s(name);
  const auto colon = s.find(':');
  return colon == std::string_view::npos ? s : s.substr(colon + 1);
}

pugi::xml_attribute attr(const pugi::xml_node& n, std::string_view name) {
  for (pugi::xml_attribute a : n.attributes()) {
    if (local(a.name()) == name) return a;
  }
  return {};
}

pugi::xml_node child(const pugi::xml_node& n, std::string_view name) {
  for (pugi::xml_node c : n.children()) {
    if (c.type() == pugi::node_element && local(c.name()) == name) return c;
  }
  return {};
}

template <typename T>
bool parse_number(std::string_view s, T& out) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  if (!s.empty() && s.front() == '+') s.remove_prefix(1);
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && (!std::is_floating_point_v<T> || std::isfinite(out));
}

EntityId id_attr(const GmlFile& f, const pugi::xml_node& n) {
  const pugi::xml_attribute a = attr(n, "id");
  EntityId id = 0;
  if (!a) f.fail(n, std::string("<") + n.name() + "> has no gml:id");
  if (!parse_number(a.value(), id) || id < 0) f.fail(n, std::string("bad id '") + a.value() + "'");
  return id;
}

EntityId href(const GmlFile& f, const pugi::xml_node& n) {
  const pugi::xml_attribute a = attr(n, "href");
  std::string_view v = a ? a.value() : "";
  if (!v.empty() && v.front() == '#') v.remove_prefix(1);
  EntityId id = 0;
  if (!parse_number(v, id)) f.fail(n, std::string("bad reference '") + (a ? a.value() : "") + "'");
  return id;
}

struct GmlEdge {
  EntityId from, to;  // node ids, in the edge's own direction
};

/// Reads one building or road face: the outline from its directed edges and which are passable.
/// Each edge keeps its own two ends (the server's createEdges); the outline is the first edge's
/// start node, then every edge's end node but the last (which closes the ring), as the server's
/// GML reader builds it. A gap between consecutive edges therefore never stops the server: it is
/// one warning here, and the outline is the server's.
/// A face of one or two edges (a point, or a segment there and back) is no polygon: `degenerate`
/// is set and the area returned with its edges only, for the caller to judge.
template <typename AreaT>
AreaT read_face(const GmlFile& f, const pugi::xml_node& element, const std::unordered_map<EntityId, Point>& nodes,
                const std::unordered_map<EntityId, Centroid>& exact, const std::unordered_map<EntityId, GmlEdge>& edges,
                bool round_to_mm, const Notes& warnings, bool& degenerate) {
  degenerate = false;
  AreaT area;
  area.id = id_attr(f, element);
  const pugi::xml_node face = child(element, "Face");
  if (!face) f.fail(element, "area " + std::to_string(area.id) + " has no gml:Face");
  std::vector<EntityId> from_nodes, to_nodes;
  for (pugi::xml_node de : face.children()) {
    if (de.type() != pugi::node_element || local(de.name()) != "directedEdge") continue;
    const EntityId eid = href(f, de);
    auto it = edges.find(eid);
    if (it == edges.end()) f.fail(de, "area " + std::to_string(area.id) + " refers to unknown edge " + std::to_string(eid));
    const std::string_view orient = attr(de, "orientation").value();
    if (orient != "+" && orient != "-") f.fail(de, "edge " + std::to_string(eid) + " has orientation '" + std::string(orient) + "', expected + or -");
    const bool forward = orient == "+";
    const EntityId a = forward ? it->second.from : it->second.to;
    const EntityId b = forward ? it->second.to : it->second.from;
    AreaEdge edge{nodes.at(a), nodes.at(b), kNoEntity};
    if (const pugi::xml_attribute nb = attr(de, "neighbour")) {
      if (!parse_number(std::string_view(nb.value()), edge.neighbour) || edge.neighbour < 0) {
        f.fail(de, "edge " + std::to_string(eid) + " has a bad neighbour '" + nb.value() + "'");
      }
    }
    from_nodes.push_back(a);
    to_nodes.push_back(b);
    area.apexes.push_back(area.edges.empty() ? edge.start : area.edges.back().end);
    area.edges.push_back(edge);
  }
  if (area.edges.empty()) f.fail(face, "area " + std::to_string(area.id) + " has no edges; a polygon needs 3");
  if (area.edges.size() < 3) {
    degenerate = true;
    return area;
  }
  // One warning per face: the first place where an edge does not start where the previous ended.
  for (std::size_t i = 0; i < to_nodes.size(); ++i) {
    const std::size_t next = (i + 1) % to_nodes.size();
    if (to_nodes[i] != from_nodes[next] && area.edges[i].end != area.edges[next].start) {
      if (warnings) {
        warnings(f.where(face) + ": polygon of area " + std::to_string(area.id) + " does not close: edge " + std::to_string(i + 1) +
                 " ends at node " + std::to_string(to_nodes[i]) + " but edge " + std::to_string(next + 1) + " starts at node " +
                 std::to_string(from_nodes[next]) + "; outline built from the edges' end nodes, as the server does");
      }
      break;
    }
  }
  // Area and centroid from the file's coordinates, not the mm grid: the server computes both on
  // the converted doubles (GMLWorldModelCreator.convertShapeToPoints) and casts the centroid to int.
  std::vector<Centroid> outline;
  outline.reserve(from_nodes.size());
  outline.push_back(exact.at(from_nodes.front()));
  for (std::size_t i = 0; i + 1 < to_nodes.size(); ++i) outline.push_back(exact.at(to_nodes[i]));
  area.area_m2 = std::abs(signed_area_mm2(std::span<const Centroid>(outline))) / 1e6;
  const Centroid c = centroid(std::span<const Centroid>(outline));
  auto to_grid = [round_to_mm](double v) { return static_cast<std::int32_t>(round_to_mm ? std::lround(v) : static_cast<long>(v)); };
  area.centroid = {to_grid(c.x), to_grid(c.y)};
  return area;
}

int int_attr(const GmlFile& f, const pugi::xml_node& n, std::string_view name, int fallback) {
  const pugi::xml_attribute a = attr(n, name);
  if (!a) return fallback;
  int v = 0;
  if (!parse_number(std::string_view(a.value()), v)) f.fail(n, "bad number '" + std::string(a.value()) + "' in " + a.name());
  return v;
}

}  // namespace

Map read_gml(const std::filesystem::path& file, const GmlOptions& options) {
  const GmlFile f(file);
  const pugi::xml_node root = f.doc().document_element();
  if (!root || local(root.name()) != "map") f.fail(0, "root element is not rcr:map");

  // Ids must be unique among nodes, among edges and among areas. The server keeps the three in
  // separate tables, and sakae's GML reuses 47 node ids as edge ids, so those may overlap.
  std::unordered_set<EntityId> node_ids, edge_ids, area_ids;
  EntityId max_id = 0;
  auto claim = [&](std::unordered_set<EntityId>& ids, const pugi::xml_node& n, EntityId id) {
    if (!ids.insert(id).second) f.fail(n, "duplicate " + std::string(local(n.name())) + " id " + std::to_string(id));
    max_id = std::max(max_id, id);
  };

  // Nodes: metres in the file; keep them as read until the minimum is known.
  struct RawNode {
    double x, y;
  };
  std::unordered_map<EntityId, RawNode> raw_nodes;
  double min_x = std::numeric_limits<double>::infinity(), min_y = min_x;
  double max_x = -min_x, max_y = -min_x;
  for (pugi::xml_node n : child(root, "nodelist").children()) {
    if (n.type() != pugi::node_element) continue;
    const EntityId id = id_attr(f, n);
    claim(node_ids, n, id);
    const pugi::xml_node coords = child(child(child(n, "pointProperty"), "Point"), "coordinates");
    if (!coords) f.fail(n, "node " + std::to_string(id) + " has no gml:coordinates");
    const std::string_view text = coords.text().get();
    const auto comma = text.find(',');
    RawNode p{};
    if (comma == std::string_view::npos || !parse_number(text.substr(0, comma), p.x) ||
        !parse_number(text.substr(comma + 1), p.y)) {
      f.fail(coords, "node " + std::to_string(id) + " has bad coordinates '" + std::string(text) + "'");
    }
    raw_nodes.emplace(id, p);
    min_x = std::min(min_x, p.x);
    min_y = std::min(min_y, p.y);
    max_x = std::max(max_x, p.x);
    max_y = std::max(max_y, p.y);
  }
  if (raw_nodes.empty()) f.fail(root, "map has no nodes");

  // Metres -> integer mm with the minimum at 0,0, as gis2's ScaleConversion(minX, minY, 1000,
  // 1000) followed by the (int) casts of GMLWorldModelCreator.createEdges: truncation (every value
  // is >= 0 here, so toward zero is down). fais.gis.round-coordinates rounds instead.
  const bool round_to_mm = options.round_to_mm;
  auto to_mm = [round_to_mm](double v, double min) {
    const double mm = (v - min) * 1000.0;
    return static_cast<std::int32_t>(round_to_mm ? std::lround(mm) : static_cast<long>(mm));
  };
  std::unordered_map<EntityId, Point> nodes;
  std::unordered_map<EntityId, Centroid> exact;  // the same in mm before the cast
  nodes.reserve(raw_nodes.size());
  exact.reserve(raw_nodes.size());
  for (const auto& [id, p] : raw_nodes) {
    nodes.emplace(id, Point{to_mm(p.x, min_x), to_mm(p.y, min_y)});
    exact.emplace(id, Centroid{(p.x - min_x) * 1000.0, (p.y - min_y) * 1000.0});
  }

  std::unordered_map<EntityId, GmlEdge> edges;
  for (pugi::xml_node e : child(root, "edgelist").children()) {
    if (e.type() != pugi::node_element) continue;
    const EntityId id = id_attr(f, e);
    claim(edge_ids, e, id);
    EntityId ends[2] = {kNoEntity, kNoEntity};
    int count = 0;
    for (pugi::xml_node dn : e.children()) {
      if (dn.type() != pugi::node_element || local(dn.name()) != "directedNode") continue;
      const EntityId nid = href(f, dn);
      if (!nodes.count(nid)) f.fail(dn, "edge " + std::to_string(id) + " refers to unknown node " + std::to_string(nid));
      if (count < 2) ends[std::string_view(attr(dn, "orientation").value()) == "+" ? 1 : 0] = nid;
      ++count;
    }
    if (count != 2 || ends[0] == kNoEntity || ends[1] == kNoEntity) {
      f.fail(e, "edge " + std::to_string(id) + " needs one '-' (start) and one '+' (end) directedNode");
    }
    edges.emplace(id, GmlEdge{ends[0], ends[1]});
  }

  Map map;
  map.name = file.parent_path().parent_path().filename().string();
  map.gml_node_count = nodes.size();
  map.gml_edge_count = edges.size();
  map.extent = {to_mm(max_x, min_x), to_mm(max_y, min_y)};
  std::unordered_map<EntityId, pugi::xml_node> area_element;
  // Degenerate faces (Montreal1's road 41271: one edge from a node to itself). The server keeps
  // them as areas nothing can reach; one that has no passable edge is left out here, with a
  // warning, since nothing can enter or touch it. One with a passable edge cannot be interpreted.
  std::unordered_map<EntityId, std::string> left_out;  // id -> where
  auto degenerate_face = [&](const Area& a, const pugi::xml_node& element) {
    const std::string what = "area " + std::to_string(a.id) + " has " + std::to_string(a.edges.size()) +
                             (a.edges.size() == 1 ? " edge (a face of one point)" : " edges (a face of two points)");
    for (const AreaEdge& e : a.edges)
      if (e.passable())
        f.fail(child(element, "Face"), what + " with a passable edge to " + std::to_string(e.neighbour) +
                                           "; a polygon needs 3 edges");
    if (options.warnings)
      options.warnings(f.where(child(element, "Face")) + ": " + what +
                       "; left out, as it has no passable edge (the server keeps it as an area nothing reaches)");
    left_out.emplace(a.id, f.where(element));
  };
  for (pugi::xml_node b : child(root, "buildinglist").children()) {
    if (b.type() != pugi::node_element) continue;
    bool degenerate = false;
    Building building = read_face<Building>(f, b, nodes, exact, edges, round_to_mm, options.warnings, degenerate);
    claim(area_ids, b, building.id);
    if (degenerate) {
      degenerate_face(building, b);
      continue;
    }
    const pugi::xml_node face = child(b, "Face");
    building.floors = int_attr(f, face, "floors", 1);
    if (building.floors < 1) f.fail(face, "building " + std::to_string(building.id) + " has " + std::to_string(building.floors) + " floors");
    const int code = int_attr(f, face, "buildingcode", 0);
    if (code < 0 || code > 2) f.fail(face, "building " + std::to_string(building.id) + " has building code " + std::to_string(code) + ", expected 0, 1 or 2");
    building.material = static_cast<Material>(code);
    building.importance = int_attr(f, face, "importance", 1);
    building.ground_area_m2 = static_cast<int>(building.area_m2);  // (int)|area|, as the GIS does
    area_element.emplace(building.id, b);
    map.buildings.push_back(std::move(building));
  }
  for (pugi::xml_node r : child(root, "roadlist").children()) {
    if (r.type() != pugi::node_element) continue;
    bool degenerate = false;
    Road road = read_face<Road>(f, r, nodes, exact, edges, round_to_mm, options.warnings, degenerate);
    claim(area_ids, r, road.id);
    if (degenerate) {
      degenerate_face(road, r);
      continue;
    }
    area_element.emplace(road.id, r);
    map.roads.push_back(std::move(road));
  }
  map.max_id = max_id;
  auto by_id = [](const Area& a, const Area& b) { return a.id < b.id; };
  std::sort(map.buildings.begin(), map.buildings.end(), by_id);
  std::sort(map.roads.begin(), map.roads.end(), by_id);
  map.reindex();

  // A neighbour must be an area; the edge refers to a node or edge id otherwise.
  auto check_neighbours = [&](const Area& a) {
    for (const AreaEdge& e : a.edges) {
      if (e.passable() && map.area(e.neighbour) == nullptr) {
        const auto gone = left_out.find(e.neighbour);
        f.fail(area_element.at(a.id), "area " + std::to_string(a.id) + " has neighbour " + std::to_string(e.neighbour) +
                                          (gone != left_out.end() ? ", a degenerate face (" + gone->second + ")"
                                                                  : ", which is not a building or road"));
      }
    }
  };
  for (const Building& b : map.buildings) check_neighbours(b);
  for (const Road& r : map.roads) check_neighbours(r);
  return map;
}

}  // namespace fais::gis
