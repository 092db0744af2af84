// fais::teams, the one table of teams: every name resolves to what plays its brigades and its
// station, and a name not in it is refused naming the flag and the teams there are.
#include <catch2/catch.hpp>

#include <set>

#include "fais/core/error.hpp"
#include "fais/teams/teams.hpp"

using Catch::Matchers::Contains;
using fais::teams::BrigadePolicy;
using fais::teams::StationPolicy;

TEST_CASE("teams: each name says who plays its brigades and its station", "[teams]") {
  CHECK(*fais::teams::named("fais").brigade == BrigadePolicy::kFais);
  CHECK(fais::teams::named("fais").station == StationPolicy::kFais);
  CHECK(fais::teams::named("fais").has_modules);
  CHECK(*fais::teams::named("b0").brigade == BrigadePolicy::kSampleNearest);
  CHECK(fais::teams::named("b0").station == StationPolicy::kNone);
  CHECK(*fais::teams::named("b2").brigade == BrigadePolicy::kSampleStation);
  CHECK(fais::teams::named("b2").station == StationPolicy::kSampleStation);
  CHECK(*fais::teams::named("b3").brigade == BrigadePolicy::kMrlHull);
  CHECK(*fais::teams::named("null").brigade == BrigadePolicy::kNull);
  CHECK_FALSE(fais::teams::named("scripted").brigade.has_value());
  CHECK(fais::teams::named("scripted").brigade_executable() == "scripted_agent");
  CHECK(fais::teams::named("b3").brigade_executable() == "brigade");
  // The oracle is FAIS with a station that reads the truth, and the only team marked so.
  CHECK(*fais::teams::named("fais-oracle").brigade == BrigadePolicy::kFais);
  CHECK(fais::teams::named("fais-oracle").station == StationPolicy::kFais);
  CHECK(fais::teams::named("fais-oracle").oracle);
  for (const auto& team : fais::teams::all()) CHECK(team.oracle == (team.name == "fais-oracle"));

  // Names are unique; the brigade process plays all but the scripted team; two have stations.
  std::set<std::string> seen;
  for (const auto& team : fais::teams::all()) CHECK(seen.insert(std::string(team.name)).second);
  CHECK(fais::teams::names(true) == std::vector<std::string>{"fais", "b0", "b2", "b3", "null", "fais-oracle"});
  CHECK(fais::teams::names(false, true) == std::vector<std::string>{"fais", "b2", "fais-oracle"});
  CHECK(fais::teams::names_text({"a", "b", "c"}) == "a, b or c");
}

TEST_CASE("teams: a name not in the table is refused naming the flag and every team", "[teams]") {
  CHECK(fais::teams::find("b4") == nullptr);
  CHECK_THROWS_AS(fais::teams::named("b4", "--strategy"), fais::InputError);
  CHECK_THROWS_WITH(fais::teams::named("b4", "--strategy"),
                    Contains("--strategy: 'b4' is none of scripted, fais, b0, b2, b3, null or fais-oracle"));
}
