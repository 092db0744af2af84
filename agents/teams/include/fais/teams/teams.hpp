#pragma once
// The one table of the teams a run can field (issue 25): each team's name, who plays its brigades
// (a brigade policy of the brigade process, or the scripted test agent), its station's mission
// allocator (or none), and whether its modules can be switched off (--without). fais run,
// fais node, fais eval, the brigade and the station read it; a new team is one row here and its
// policy. DDS-free and dependency-free.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fais::teams {

/// Who decides for a brigade process (brigade/): FAIS (the paper's three layers), B0
/// Sample-Nearest (strategies.md 1.1 and 1.7: the current ADF sample's fire logic, no
/// coordination), B2's brigade (B0's, going where the B2 station sends it), B3 MRL-Hull
/// (strategies.md 1.2: MRL's clusters, hulls and costs), or B-null (never extinguishes: the damage
/// a scenario does by itself).
enum class BrigadePolicy { kFais, kSampleNearest, kSampleStation, kMrlHull, kNull };

/// Who the team's fire station is: none (a scripted station joins only with --station), the FAIS
/// station (valuation, domains, the Ipopt assignment), or B2's (each reported fire to the nearest
/// free brigade).
enum class StationPolicy { kNone, kFais, kSampleStation };

struct Team {
  std::string_view name;         ///< what --team and --teams say: "fais"
  std::string_view description;  ///< one line for help and tables
  /// The brigade process's policy; nullopt: the brigades are scripted agents (agents/scripted).
  std::optional<BrigadePolicy> brigade;
  StationPolicy station = StationPolicy::kNone;
  /// Its modules can be switched off one by one (--without station|traffic|critical|prediction).
  bool has_modules = false;
  /// Not a legal team: its station also reads the true state of every building from the kernel's
  /// own topic (kernel/world_delta), to measure how much of a team's loss is knowledge (issue 27).
  bool oracle = false;

  /// The executable that plays its brigades: "brigade" or "scripted_agent".
  std::string_view brigade_executable() const { return brigade ? "brigade" : "scripted_agent"; }
};

/// Every team, in the order help texts list them.
std::span<const Team> all();
/// The team called `name`, or nullptr.
const Team* find(std::string_view name);
/// The team called `name`; fais::InputError "FLAG: 'NAME' is none of ..." otherwise.
const Team& named(std::string_view name, std::string_view flag = "--team");
/// The teams' names; `brigade_process`: only those the brigade process plays, `with_station`:
/// only those with a station of their own.
std::vector<std::string> names(bool brigade_process = false, bool with_station = false);
/// "a, b or c": the names for a message or a help text.
std::string names_text(const std::vector<std::string>& names);

/// The modules a team with has_modules can go without (--without).
std::span<const std::string_view> modules();
/// "station, traffic, critical or prediction": modules() for a message or a help text.
std::string modules_text();
/// The teams whose modules can be switched off (has_modules).
std::vector<std::string> names_with_modules();

}  // namespace fais::teams
