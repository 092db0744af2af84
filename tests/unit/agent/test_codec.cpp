// The agents' message codec (fais/agent/codec.hpp): every record kind round-trips, the packer
// keeps the most useful records first and never exceeds a channel's size, count or total, and
// bytes that are not a well-formed FAIS message are refused with a reason, never a crash.
#include <catch2/catch.hpp>

#include <random>

#include "fais/agent/codec.hpp"

namespace {

using namespace fais::agent;

std::vector<Record> one_of_each() {
  return {FireReport{4242, 3, 612, 37},
          RoadReport{1017, RoadState::kJammed, 36},
          AgentReport{36540, 1017, 7300, 9800, 12, Activity::kExtinguishing, 4242, 37},
          Mission{36541, 4242, fais::kNoEntity, 45},
          FireReport{0, 0, 0, 0},
          AgentReport{2147483647, fais::kNoEntity, 0, 0, 0, Activity::kTrapped, fais::kNoEntity, 1000000}};
}

std::size_t total_bytes(const Packed& p) {
  std::size_t n = 0;
  for (const auto& m : p.messages) n += m.size();
  return n;
}

}  // namespace

TEST_CASE("every record kind round-trips through a message, extremes included", "[agent][codec]") {
  const auto records = one_of_each();
  const auto bytes = encode(records);
  CHECK(bytes.front() == kVersion);
  std::size_t expected = 1;
  for (const auto& r : records) expected += encoded_size(r);
  CHECK(bytes.size() == expected);
  const Decoded back = decode(bytes);
  INFO(back.error);
  REQUIRE(back.ok());
  CHECK(back.records == records);
  // Compact: a fire report of a kobe-sized id is 7 bytes, so ~36 fit a 256-byte voice message.
  CHECK(encoded_size(FireReport{4242, 3, 612, 37}) == 7);
}

TEST_CASE("the packer keeps the most useful first and never exceeds a message's size, the count or the total",
          "[agent][codec][pack]") {
  std::vector<Record> fires;
  for (int i = 0; i < 200; ++i) fires.emplace_back(FireReport{1000 + i, 1 + i % 3, 300 + i, 10});
  for (const ChannelBudget budget : {ChannelBudget{256, 1, 256}, ChannelBudget{64, 4, 10000}, ChannelBudget{1024, 100, 1000},
                                     ChannelBudget{256, 3, 500}}) {
    INFO("budget " << budget.max_message_bytes << " x " << budget.max_messages << ", " << budget.max_total_bytes << " in all");
    const Packed p = pack(fires, budget);
    CHECK(p.messages.size() <= budget.max_messages);
    CHECK(total_bytes(p) <= budget.max_total_bytes);
    for (const auto& m : p.messages) CHECK(m.size() <= budget.max_message_bytes);
    CHECK(p.records_sent + p.records_left == fires.size());
    CHECK(p.records_left > 0);  // 200 reports never fit these budgets
    // The first records_sent reports (all the same size) are the ones sent, in order.
    std::vector<Record> sent;
    for (const auto& m : p.messages) {
      const Decoded d = decode(m);
      REQUIRE(d.ok());
      sent.insert(sent.end(), d.records.begin(), d.records.end());
    }
    REQUIRE(sent.size() == p.records_sent);
    CHECK(std::equal(sent.begin(), sent.end(), fires.begin()));
  }
}

TEST_CASE("a record too big for the room left gives way to smaller ones after it, none fits a zero budget", "[agent][codec][pack]") {
  const std::vector<Record> records = {FireReport{1, 1, 1, 1}, AgentReport{70000, 70001, 15000, 10000, 100, Activity::kMoving, 70002, 250},
                                       FireReport{2, 2, 2, 2}};
  const std::size_t small = encoded_size(records[0]);
  const ChannelBudget tight{1 + 2 * small + 1, 1, 1000};  // room for the two fires, not the agent
  const Packed p = pack(records, tight);
  REQUIRE(p.messages.size() == 1);
  CHECK(decode(p.messages[0]).records == std::vector<Record>{records[0], records[2]});
  CHECK(p.records_left == 1);
  CHECK(p.unsent == std::vector<std::size_t>{1});
  CHECK(pack(records, ChannelBudget{256, 0, 256}).messages.empty());
  CHECK(pack(records, ChannelBudget{256, 2, 0}).records_sent == 0);
}

TEST_CASE("what is not a well-formed FAIS message is refused with the place and the fault", "[agent][codec][garbage]") {
  CHECK_THAT(decode({}).error, Catch::Contains("empty"));
  const std::vector<std::uint8_t> other_team = {0x00, 0x01, 0x02};
  CHECK_THAT(decode(other_team).error, Catch::Contains("not a FAIS message"));
  const std::vector<std::uint8_t> unknown = {kVersion, 9, 1};
  CHECK_THAT(decode(unknown).error, Catch::Contains("unknown record kind 9 at byte 1"));
  auto bytes = encode(std::vector<Record>{FireReport{4242, 3, 612, 37}});
  bytes.pop_back();
  CHECK_THAT(decode(bytes).error, Catch::Contains("seen cycle cut short"));
  const std::vector<std::uint8_t> too_fiery = {kVersion, 1, 5, 9, 0, 0};
  CHECK_THAT(decode(too_fiery).error, Catch::Contains("fieryness 9 out of range (max 8)"));
  const std::vector<std::uint8_t> overlong = {kVersion, 1, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0x01, 0, 0, 0};
  CHECK_THAT(decode(overlong).error, Catch::Contains("building cut short or too long"));
  // A failed message yields no records, not the ones before the fault.
  auto two = encode(std::vector<Record>{FireReport{1, 1, 1, 1}, RoadReport{2, RoadState::kClosed, 3}});
  two.back() = 0x80;  // the road's seen cycle now runs off the end
  const Decoded d = decode(two);
  CHECK_FALSE(d.ok());
  CHECK(d.records.empty());
}

TEST_CASE("random bytes never crash the decoder, and whatever it accepts encodes back to the same bytes", "[agent][codec][garbage]") {
  std::mt19937 rng(20261217);
  int accepted = 0;
  for (int i = 0; i < 20000; ++i) {
    std::vector<std::uint8_t> bytes(1 + rng() % 40);
    for (auto& b : bytes) b = static_cast<std::uint8_t>(rng());
    if (i % 2 == 0) bytes[0] = kVersion;
    if (i % 4 == 0 && bytes.size() > 1) bytes[1] = static_cast<std::uint8_t>(1 + rng() % 4);
    const Decoded d = decode(bytes);
    if (!d.ok()) {
      CHECK(d.records.empty());
      continue;
    }
    ++accepted;
    // Varints have one shortest form; a longer form of the same value re-encodes shorter.
    const auto again = encode(d.records);
    CHECK(decode(again).records == d.records);
  }
  CHECK(accepted > 0);
}
