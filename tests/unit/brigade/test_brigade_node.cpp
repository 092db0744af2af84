// The brigade's wire side (fais/brigade/brigade_node.hpp): a decision becomes the agent/command the
// kernel expects, with the feedback on radio first and what the radio share cannot carry on voice.
#include <catch2/catch.hpp>

#include "fais/agent/think_times.hpp"
#include "fais/brigade/brigade_node.hpp"

namespace {

using namespace fais::brigade;
using fais::agent::FireReport;
using fais::agent::Record;

}  // namespace

TEST_CASE("a decision becomes its command, its feedback radio first and the rest by voice, within each budget", "[brigade][node]") {
  Decision d;
  d.action = Decision::Action::kExtinguish;
  d.target = 4242;
  d.water_l = 700;
  std::vector<Record> feedback;
  for (int i = 0; i < 40; ++i) feedback.emplace_back(FireReport{1000 + i, 2, 500, 9});
  Channels channels;
  channels.radio = {1, {64, 1, 64}};    // 9 reports of 7 bytes
  channels.voice = {0, {128, 1, 128}};  // 18 more
  const auto command = to_command(36540, 9, d, feedback, channels, true);
  CHECK(command.agent() == 36540);
  CHECK(command.header().cycle() == 9);
  CHECK(command.action() == fais::msg::ACTION_KIND_EXTINGUISH);
  CHECK(command.target() == 4242);
  CHECK(command.water_l() == 700);
  REQUIRE(command.say().size() == 2);
  CHECK(command.say()[0].channel() == 1);
  CHECK(command.say()[0].payload().size() <= 64);
  CHECK(command.say()[1].channel() == 0);
  CHECK(command.say()[1].payload().size() <= 128);
  const auto radio = fais::agent::decode(command.say()[0].payload()).records;
  const auto voice = fais::agent::decode(command.say()[1].payload()).records;
  REQUIRE_FALSE(radio.empty());
  CHECK(radio.front() == feedback.front());                     // the most useful by radio
  CHECK(voice.front() == feedback[radio.size()]);               // then on by voice
  CHECK(command.change_subscription());
  CHECK(command.subscribe() == std::vector<std::int16_t>{1});

  Decision move;
  move.action = Decision::Action::kMove;
  move.path = {100, 101, 102};
  const auto walk = to_command(36540, 10, move, {}, Channels{}, false);
  CHECK(walk.action() == fais::msg::ACTION_KIND_MOVE);
  CHECK(walk.path() == move.path);
  CHECK(walk.say().empty());
  CHECK_FALSE(walk.change_subscription());
}

TEST_CASE("ThinkTimes: the median, the 99th percentile by nearest rank, and the worst cycle", "[unit][brigade_node]") {
  fais::agent::ThinkTimes sut;
  REQUIRE(sut.to_json()["p99"] == 0.0);
  sut.add(3.0, 1);
  REQUIRE(sut.p99() == 3.0);  // one cycle: its own
  // Cycles of 1, 2, ..., 200 ms in a shuffled order, the slowest at cycle 27.
  fais::agent::ThinkTimes times;
  for (int c = 1; c <= 200; ++c) times.add(static_cast<double>((c * 37) % 200 + 1), c);
  const auto json = times.to_json();
  REQUIRE(json["median"] == 101.0);  // the upper median of 200
  REQUIRE(json["p99"] == 198.0);     // rank ceil(0.99 x 200) = 198
  REQUIRE(json["max"] == 200.0);
  REQUIRE(json["max_cycle"] == 27);  // 27 x 37 = 999 = 4 x 200 + 199
}
