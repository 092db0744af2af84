#pragma once
// An independent, deliberately minimal reader of map.gml for cross-checking fais::gis::read_gml:
// plain string search over <gml:Node>, <gml:Edge> and the <gml:directedEdge>s of each
// <rcr:building>/<rcr:road>, no XML library, and geometry computed here in metres in double.

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/temp_dir.hpp"

namespace fais_test {

struct ScannedSide {
  long edge = 0;
  bool forward = true;   // orientation="+"
  long neighbour = -1;   // rcr:neighbour, -1 when absent
};

struct ScannedArea {
  long id = 0;
  bool building = false;
  std::vector<ScannedSide> sides;
};

struct ScannedGml {
  std::map<long, std::pair<double, double>> nodes;  // metres, as written
  std::map<long, std::pair<long, long>> edges;      // '-' node, '+' node
  std::vector<ScannedArea> areas;
  double min_x = std::numeric_limits<double>::infinity();
  double min_y = std::numeric_limits<double>::infinity();
  double max_x = -std::numeric_limits<double>::infinity();
  double max_y = -std::numeric_limits<double>::infinity();

  std::size_t building_count() const {
    std::size_t n = 0;
    for (const auto& a : areas) n += a.building;
    return n;
  }
  std::size_t passable_sides() const {
    std::size_t n = 0;
    for (const auto& a : areas) {
      for (const auto& s : a.sides) n += s.neighbour >= 0;
    }
    return n;
  }
};

namespace detail {

/// The value of attribute `name="..."` inside the tag [tag_begin, tag_end), or "" when absent.
inline std::string attribute(const std::string& text, std::size_t tag_begin, std::size_t tag_end,
                             const std::string& name) {
  const std::string key = " " + name + "=\"";
  const auto at = text.find(key, tag_begin);
  if (at == std::string::npos || at >= tag_end) return {};
  const auto value = at + key.size();
  return text.substr(value, text.find('"', value) - value);
}

inline long to_long(const std::string& s) {
  const std::string digits = !s.empty() && s.front() == '#' ? s.substr(1) : s;
  char* end = nullptr;
  const long v = std::strtol(digits.c_str(), &end, 10);
  if (digits.empty() || *end != '\0') throw std::runtime_error("gml_scan: bad integer '" + s + "'");
  return v;
}

}  // namespace detail

inline ScannedGml scan_gml(const std::filesystem::path& file) {
  const std::string text = read_text(file);
  ScannedGml out;
  std::size_t pos = 0;
  while ((pos = text.find("<gml:Node ", pos)) != std::string::npos) {
    const auto tag_end = text.find('>', pos);
    const long id = detail::to_long(detail::attribute(text, pos, tag_end, "gml:id"));
    const std::string open = "<gml:coordinates>";
    const auto c = text.find(open, tag_end) + open.size();
    const auto c_end = text.find("</gml:coordinates>", c);
    const std::string coords = text.substr(c, c_end - c);
    const auto comma = coords.find(',');
    const double x = std::stod(coords.substr(0, comma));
    const double y = std::stod(coords.substr(comma + 1));
    out.nodes[id] = {x, y};
    out.min_x = std::min(out.min_x, x);
    out.min_y = std::min(out.min_y, y);
    out.max_x = std::max(out.max_x, x);
    out.max_y = std::max(out.max_y, y);
    pos = c_end;
  }
  pos = 0;
  while ((pos = text.find("<gml:Edge ", pos)) != std::string::npos) {
    const auto tag_end = text.find('>', pos);
    const long id = detail::to_long(detail::attribute(text, pos, tag_end, "gml:id"));
    const auto close = text.find("</gml:Edge>", tag_end);
    long start = -1, end = -1;
    for (auto d = text.find("<gml:directedNode ", tag_end); d < close; d = text.find("<gml:directedNode ", d + 1)) {
      const auto d_end = text.find('>', d);
      const long node = detail::to_long(detail::attribute(text, d, d_end, "xlink:href"));
      (detail::attribute(text, d, d_end, "orientation") == "+" ? end : start) = node;
    }
    out.edges[id] = {start, end};
    pos = close;
  }
  for (const std::string kind : {"building", "road"}) {
    const std::string open = "<rcr:" + kind + " ";
    pos = 0;
    while ((pos = text.find(open, pos)) != std::string::npos) {
      const auto tag_end = text.find('>', pos);
      ScannedArea area;
      area.id = detail::to_long(detail::attribute(text, pos, tag_end, "gml:id"));
      area.building = kind == "building";
      const auto close = text.find("</gml:Face>", tag_end);
      for (auto d = text.find("<gml:directedEdge ", tag_end); d < close; d = text.find("<gml:directedEdge ", d + 1)) {
        const auto d_end = text.find('>', d);
        ScannedSide side;
        side.edge = detail::to_long(detail::attribute(text, d, d_end, "xlink:href"));
        side.forward = detail::attribute(text, d, d_end, "orientation") == "+";
        const std::string nb = detail::attribute(text, d, d_end, "rcr:neighbour");
        if (!nb.empty()) side.neighbour = detail::to_long(nb);
        area.sides.push_back(side);
      }
      out.areas.push_back(std::move(area));
      pos = close;
    }
  }
  return out;
}

/// An area's outline in metres relative to the map's minimum node, in the order of its sides.
inline std::vector<std::pair<double, double>> outline_m(const ScannedGml& gml, const ScannedArea& area) {
  std::vector<std::pair<double, double>> out;
  for (const ScannedSide& s : area.sides) {
    const auto& [minus, plus] = gml.edges.at(s.edge);
    const auto& [x, y] = gml.nodes.at(s.forward ? minus : plus);
    out.emplace_back(x - gml.min_x, y - gml.min_y);
  }
  return out;
}

struct AreaAndCentroid {
  double area_m2 = 0;  // |shoelace|
  double cx_m = 0, cy_m = 0;
};

/// Shoelace area and area centroid in double, about the first vertex; the vertex mean when the
/// area is zero.
inline AreaAndCentroid shoelace(const std::vector<std::pair<double, double>>& p) {
  const double ox = p[0].first, oy = p[0].second;
  double twice = 0, sx = 0, sy = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double ax = p[i].first - ox, ay = p[i].second - oy;
    const double bx = p[(i + 1) % p.size()].first - ox, by = p[(i + 1) % p.size()].second - oy;
    const double cross = ax * by - bx * ay;
    twice += cross;
    sx += (ax + bx) * cross;
    sy += (ay + by) * cross;
  }
  AreaAndCentroid out;
  out.area_m2 = std::abs(twice) / 2;
  if (twice == 0) {
    for (const auto& [x, y] : p) {
      out.cx_m += x / static_cast<double>(p.size());
      out.cy_m += y / static_cast<double>(p.size());
    }
  } else {
    out.cx_m = ox + sx / (3 * twice);
    out.cy_m = oy + sy / (3 * twice);
  }
  return out;
}

}  // namespace fais_test
