// The station's wire side (fais/station/station_node.hpp) and the radio share every agent gets
// (fais/agent/wire.hpp): missions said by radio only, most valuable first, the station's own
// state last, and what the budget cannot carry handed back as unsent.
#include <catch2/catch.hpp>

#include "fais/agent/wire.hpp"
#include "fais/station/station_node.hpp"

namespace {

using fais::agent::AgentReport;
using fais::agent::Mission;
using fais::agent::Record;

fais::World team_of(int brigades) {
  fais::World world;
  for (int i = 0; i < brigades; ++i) world.scenario.agents.push_back({500 + i, fais::AgentKind::kFireBrigade, 100});
  world.scenario.agents.push_back({900, fais::AgentKind::kFireStation, 100});
  return world;
}

}  // namespace

TEST_CASE("the station says its missions by radio, most valuable first, its own state last, and hands back the missions that did not fit",
          "[station][node]") {
  std::vector<Mission> missions;
  for (int i = 0; i < 30; ++i) missions.push_back(Mission{500 + i, 2000 + i, fais::kNoEntity, 20});
  fais::agent::Channels channels;
  channels.radio = {1, {96, 1, 96}};
  channels.voice = {0, {256, 1, 256}};  // a centre's voice is dropped by the kernel: never used
  const auto out = fais::station::to_command(900, 7, missions, channels, true);
  CHECK(out.command.agent() == 900);
  CHECK(out.command.header().cycle() == 7);
  CHECK(out.command.action() == fais::msg::ACTION_KIND_REST);
  REQUIRE(out.command.say().size() == 1);
  CHECK(out.command.say()[0].channel() == 1);
  CHECK(out.command.say()[0].payload().size() <= 96);
  const auto said = fais::agent::decode(out.command.say()[0].payload()).records;
  REQUIRE_FALSE(said.empty());
  // Over the budget: the first missions, in order (the station's state, last, is the tail the
  // packer drops; its missions tell the brigades it is there as well); the rest handed back.
  for (std::size_t i = 0; i < said.size(); ++i) CHECK(said[i] == Record{missions[i]});
  REQUIRE(out.unsent.size() == missions.size() - said.size());
  CHECK(out.unsent.front() == missions[said.size()]);
  CHECK(out.unsent.back() == missions.back());

  // With room for everything: every mission, then the station's own state; nothing unsent.
  channels.radio = {1, {4096, 1, 4096}};
  const auto roomy = fais::station::to_command(900, 7, missions, channels, false);
  CHECK(roomy.unsent.empty());
  REQUIRE(roomy.command.say().size() == 1);
  const auto all = fais::agent::decode(roomy.command.say()[0].payload()).records;
  REQUIRE(all.size() == missions.size() + 1);
  CHECK(all[missions.size() - 1] == Record{missions.back()});
  REQUIRE(std::holds_alternative<AgentReport>(all.back()));
  CHECK(std::get<AgentReport>(all.back()).agent == 900);
}

TEST_CASE("the station's command: its new missions, then its own state, then missions said again, and what the budget cuts is handed back",
          "[station][node]") {
  std::vector<Mission> missions;
  for (int i = 0; i < 6; ++i) missions.push_back(Mission{500 + i, 2000 + i, fais::kNoEntity, 20});
  fais::agent::Channels channels;
  channels.radio = {1, {4096, 1, 4096}};
  // The first two new, four said again.
  const auto roomy = fais::station::to_command(900, 7, missions, channels, false, 2);
  CHECK(roomy.unsent.empty());
  REQUIRE(roomy.command.say().size() == 1);
  const auto all = fais::agent::decode(roomy.command.say()[0].payload()).records;
  REQUIRE(all.size() == missions.size() + 1);
  CHECK(all[0] == Record{missions[0]});
  CHECK(all[1] == Record{missions[1]});
  REQUIRE(std::holds_alternative<AgentReport>(all[2]));
  CHECK(std::get<AgentReport>(all[2]).agent == 900);
  for (std::size_t i = 2; i < missions.size(); ++i) CHECK(all[i + 1] == Record{missions[i]});
  // A budget for about three records: the new ones and the station's state go, the copies are cut.
  const std::vector<Record> first_three(all.begin(), all.begin() + 3);
  const std::size_t three = fais::agent::encode(first_three).size();
  channels.radio = {1, {three, 1, three}};
  const auto tight = fais::station::to_command(900, 7, missions, channels, false, 2);
  const auto said = fais::agent::decode(tight.command.say()[0].payload()).records;
  REQUIRE(said.size() == 3);
  CHECK(std::get<AgentReport>(said[2]).agent == 900);
  CHECK(tight.unsent == std::vector<Mission>(missions.begin() + 2, missions.end()));
}

TEST_CASE("the radio share: a running station keeps fais.station.radio-share, the brigades split the rest, and without one every agent "
          "gets the same",
          "[station][node][radio]") {
  const fais::World world = team_of(15);
  fais::Config config;
  CHECK(fais::agent::radio_share(config, world, true, true) == Approx(0.25));
  CHECK(fais::agent::radio_share(config, world, true, false) == Approx(0.75 / 15));
  CHECK(fais::agent::radio_share(config, world, false, false) == Approx(1.0 / 16));
  config.set("fais.station.radio-share", "0.4", "test");
  CHECK(fais::agent::radio_share(config, world, true, true) == Approx(0.4));
  CHECK(fais::agent::radio_share(config, world, true, false) == Approx(0.6 / 15));
  config.set("fais.station.radio-share", "1.5", "test");  // clamped to the whole channel
  CHECK(fais::agent::radio_share(config, world, true, false) == Approx(0.0));
}
