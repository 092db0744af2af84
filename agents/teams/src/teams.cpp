#include "fais/teams/teams.hpp"

#include <algorithm>
#include <array>

#include "fais/core/error.hpp"

namespace fais::teams {

namespace {

constexpr std::array kTeams = {
    Team{"scripted", "scripted agents: random walkers that spray what they pass (the test team)", std::nullopt, StationPolicy::kNone, false},
    Team{"fais", "FAIS: three-layer brigades and the FAIS station", BrigadePolicy::kFais, StationPolicy::kFais, true},
    Team{"b0", "B0 Sample-Nearest: K-means sectors, the nearest fire (strategies.md 1.1)", BrigadePolicy::kSampleNearest, StationPolicy::kNone,
         false},
    Team{"b2", "B2 Sample-Station: the station gives each reported fire to the nearest free brigade", BrigadePolicy::kSampleStation,
         StationPolicy::kSampleStation, false},
    Team{"b3",
         "B3 MRL-Hull: fire clusters and hulls, controllability, ZJU costs, the border toward the most valuable region (strategies.md 1.2)",
         BrigadePolicy::kMrlHull, StationPolicy::kNone, false},
    Team{"null", "B-null: brigades that never extinguish", BrigadePolicy::kNull, StationPolicy::kNone, false},
    Team{"fais-oracle",
         "FAIS-oracle, not a legal team: FAIS whose station knows every building's true fire state (the ceiling of knowledge)",
         BrigadePolicy::kFais, StationPolicy::kFais, true, true},
};

constexpr std::array<std::string_view, 4> kModules = {"station", "traffic", "critical", "prediction"};

}  // namespace

std::span<const Team> all() { return kTeams; }

const Team* find(std::string_view name) {
  const auto it = std::find_if(kTeams.begin(), kTeams.end(), [&](const Team& t) { return t.name == name; });
  return it == kTeams.end() ? nullptr : &*it;
}

const Team& named(std::string_view name, std::string_view flag) {
  if (const Team* team = find(name)) return *team;
  throw InputError(std::string(flag) + ": '" + std::string(name) + "' is none of " + names_text(names()));
}

std::vector<std::string> names(bool brigade_process, bool with_station) {
  std::vector<std::string> out;
  for (const Team& t : kTeams) {
    if (brigade_process && !t.brigade) continue;
    if (with_station && t.station == StationPolicy::kNone) continue;
    out.emplace_back(t.name);
  }
  return out;
}

std::string names_text(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

std::span<const std::string_view> modules() { return kModules; }

std::string modules_text() { return names_text(std::vector<std::string>(kModules.begin(), kModules.end())); }

std::vector<std::string> names_with_modules() {
  std::vector<std::string> out;
  for (const Team& t : all()) {
    if (t.has_modules) out.emplace_back(t.name);
  }
  return out;
}

}  // namespace fais::teams
