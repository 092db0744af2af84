// fais_spy list: what discovery announced, as tables or JSON lines.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <sstream>

#include "spy.hpp"

namespace fais::spy {

namespace {

using Json = nlohmann::ordered_json;
using Row = std::vector<std::string>;

void print_table(std::ostream& out, const std::string& title, const Row& header, const std::vector<Row>& rows) {
  out << title << " (" << rows.size() << ")\n";
  if (rows.empty()) return;
  std::vector<std::size_t> width(header.size(), 0);
  for (std::size_t i = 0; i < header.size(); ++i) width[i] = header[i].size();
  for (const Row& row : rows) {
    for (std::size_t i = 0; i < row.size(); ++i) width[i] = std::max(width[i], row[i].size());
  }
  auto line = [&](const Row& row) {
    std::string text = " ";
    for (std::size_t i = 0; i < row.size(); ++i) {
      text += " " + row[i];
      if (i + 1 < row.size()) text += std::string(width[i] - row[i].size() + 1, ' ');
    }
    out << text << "\n";
  };
  line(header);
  for (const Row& row : rows) line(row);
}

std::string reliability(const EndpointInfo& e) { return e.reliable ? "reliable" : "best_effort"; }

std::string ownership(const EndpointInfo& e) {
  if (!e.exclusive_ownership) return "shared";
  return e.is_writer ? "exclusive(" + std::to_string(e.ownership_strength) + ")" : "exclusive";
}

Json json_of(const ParticipantInfo& p) {
  Json j;
  j["kind"] = "participant";
  j["name"] = p.name;
  j["guid_prefix"] = p.guid_prefix;
  j["locators"] = p.locators;
  return j;
}

Json json_of(const EndpointInfo& e, const Snapshot& all) {
  Json j;
  j["kind"] = e.is_writer ? "writer" : "reader";
  j["topic"] = e.topic;
  j["type"] = e.type_name;
  j["participant"] = all.participant_name(e.participant);
  j["participant_guid_prefix"] = e.participant;
  j["guid"] = e.guid;
  j["keyed"] = e.keyed;
  j["reliability"] = reliability(e);
  j["durability"] = e.durability;
  j["ownership"] = e.exclusive_ownership ? "exclusive" : "shared";
  if (e.is_writer && e.exclusive_ownership) j["ownership_strength"] = e.ownership_strength;
  // DDS discovery carries no HISTORY policy: say so rather than leave a reader guessing.
  j["history"] = nullptr;
  j["type_information"] = e.type_information;
  j["type_object"] = e.type_object;
  return j;
}

}  // namespace

int run_list(SpyParticipant& spy, Wakeup& wakeup, const ListOptions& options, std::ostream& out) {
  const auto end = std::chrono::steady_clock::now() +
                   std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(options.duration_s));
  // Discovery has no "complete" event: listen for the whole window (or until Ctrl-C).
  wakeup.wait_until(end, [] { return false; });
  const Snapshot all = spy.snapshot();

  if (options.json) {
    for (const auto& p : all.participants) out << json_of(p).dump() << '\n';
    for (const auto& e : all.endpoints) out << json_of(e, all).dump() << '\n';
    out.flush();
    return 0;
  }

  std::ostringstream window;
  window << options.duration_s;
  out << "domain " << spy.domain() << ", " << window.str() << " s of discovery\n";
  std::vector<Row> participants;
  for (const auto& p : all.participants) {
    std::string locators;
    for (const auto& l : p.locators) locators += (locators.empty() ? "" : " ") + l;
    participants.push_back({p.name, p.guid_prefix, locators});
  }
  print_table(out, "participants", {"NAME", "GUID PREFIX", "UNICAST LOCATORS"}, participants);
  for (const bool writers : {true, false}) {
    std::vector<Row> rows;
    for (const auto& e : all.endpoints) {
      if (e.is_writer != writers) continue;
      rows.push_back({e.topic, e.type_name, e.keyed ? "yes" : "no", reliability(e), e.durability, ownership(e),
                      all.participant_name(e.participant) + " " + e.participant,
                      e.type_information ? "YES" : "no"});
    }
    print_table(out, writers ? "writers" : "readers",
                {"TOPIC", "TYPE", "KEYED", "RELIABILITY", "DURABILITY", "OWNERSHIP", "PARTICIPANT", "TYPEINFO"}, rows);
  }
  out << "(history kind and depth are not part of DDS discovery data, so no spy can show them)\n";
  out.flush();
  return 0;
}

}  // namespace fais::spy
