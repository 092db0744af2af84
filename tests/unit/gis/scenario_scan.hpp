#pragma once
// An independent, deliberately minimal reader of scenario.xml for cross-checking
// fais::gis::read_scenario: comments cut out, then plain string search for the child elements of
// the root under the root's own prefix ("rcr:" in the test map, "scenario:" elsewhere). No XML
// library.

#include <cstddef>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include "../common/temp_dir.hpp"
#include "gml_scan.hpp"

namespace fais_test {

struct ScannedElement {
  std::string kind;    // local name: refuge, fire, firebrigade, civilian, aftershock, ...
  long location = -1;  // -1 when the element has no location attribute
};

struct ScannedScenario {
  std::vector<ScannedElement> elements;  // in file order

  std::vector<long> locations(const std::string& kind) const {
    std::vector<long> out;
    for (const auto& e : elements) {
      if (e.kind == kind) out.push_back(e.location);
    }
    return out;
  }
  std::size_t count(const std::string& kind) const { return locations(kind).size(); }
};

/// The kinds a fire-only world reads and leaves out (fais::Scenario::ignored).
inline const std::vector<std::string>& ignored_kinds() {
  static const std::vector<std::string> kinds{"aftershock", "ambulancecentre", "ambulanceteam",
                                              "civilian",   "policeforce",     "policeoffice"};
  return kinds;
}

inline ScannedScenario scan_scenario(const std::filesystem::path& file) {
  std::string text = read_text(file);
  for (auto c = text.find("<!--"); c != std::string::npos; c = text.find("<!--", c)) {
    text.erase(c, text.find("-->", c) + 3 - c);
  }
  // The root is the first element that is not the XML declaration.
  auto root = text.find('<');
  while (root != std::string::npos && text[root + 1] == '?') root = text.find('<', root + 1);
  if (root == std::string::npos) throw std::runtime_error("scenario_scan: no root in " + file.string());
  const auto root_name_end = text.find_first_of(" >", root);
  const std::string root_name = text.substr(root + 1, root_name_end - root - 1);
  const auto colon = root_name.find(':');
  const std::string prefix = colon == std::string::npos ? "" : root_name.substr(0, colon + 1);

  ScannedScenario out;
  const std::string open = "<" + prefix;
  for (auto pos = text.find(open, root_name_end); pos != std::string::npos; pos = text.find(open, pos + 1)) {
    const auto name_begin = pos + open.size();
    if (text[name_begin] == '/' || text[name_begin] == '!' || text[name_begin] == '?') continue;  // closing tag
    const auto name_end = text.find_first_of(" />", name_begin);
    ScannedElement e;
    e.kind = text.substr(name_begin, name_end - name_begin);
    const auto tag_end = text.find('>', pos);
    const std::string loc = detail::attribute(text, pos, tag_end, prefix + "location");
    if (!loc.empty()) e.location = detail::to_long(loc);
    out.elements.push_back(e);
  }
  return out;
}

}  // namespace fais_test
