// fais::kernel::CommsModel: the server's channel communication model (rcrs-model.md 4) on the
// bundled maps' comms profiles, every drop reason, and seeded noise that a replay reproduces.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "../common/input_error.hpp"
#include "../common/temp_dir.hpp"
#include "fais/core/config.hpp"
#include "fais/kernel/comms_model.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::Config;
using fais::EntityId;
using fais::kernel::ChannelConfig;
using fais::kernel::ChannelType;
using fais::kernel::CommsConfig;
using fais::kernel::CommsModel;
using fais::kernel::CycleOutcome;
using fais::kernel::MessageFate;
using fais::kernel::NoiseConfig;
using fais::kernel::NoiseStage;
using fais::kernel::OutputFate;
using fais::kernel::Speaker;
using fais::kernel::SubscribeFate;
using fais::kernel::Utterance;
using fais_test::input_error_of;
using fais_test::line_of;
using fais_test::TempDir;
using fais_test::write_text;
using Bytes = std::vector<std::uint8_t>;

constexpr std::uint64_t kSeed = 20240601;
constexpr int kCycle = 7;

std::filesystem::path comms_cfg(const std::string& map) {
  return std::filesystem::path(FAIS_SOURCE_DIR) / "maps" / map / "config" / "comms.cfg";
}

ChannelConfig voice(std::int64_t range_mm, std::int64_t size, std::int64_t max, NoiseConfig input = {},
                    NoiseConfig output = {}) {
  ChannelConfig c;
  c.type = ChannelType::kVoice;
  c.range_mm = range_mm;
  c.max_message_bytes = size;
  c.max_messages = max;
  c.input = input;
  c.output = output;
  return c;
}

ChannelConfig radio(std::int64_t bandwidth, NoiseConfig input = {}, NoiseConfig output = {}) {
  ChannelConfig c;
  c.type = ChannelType::kRadio;
  c.bandwidth_bytes = bandwidth;
  c.input = input;
  c.output = output;
  return c;
}

NoiseConfig failure(double p) { return {{true, p}, {}, {}}; }
NoiseConfig dropout(double p) { return {{}, {true, p}, {}}; }
NoiseConfig flip(double p) { return {{}, {}, {true, p}}; }

CommsConfig comms(std::vector<ChannelConfig> channels, std::int64_t platoon = 1, std::int64_t centre = 2) {
  return {std::move(channels), platoon, centre};
}

Speaker platoon(EntityId id, std::int32_t x = 0, std::int32_t y = 0) { return {id, false, {x, y}}; }
Speaker centre(EntityId id, std::int32_t x = 0, std::int32_t y = 0) { return {id, true, {x, y}}; }
Bytes bytes(std::size_t n, std::uint8_t v = 0xA5) { return Bytes(n, v); }

std::vector<EntityId> receivers_of(const CycleOutcome& out) {
  std::vector<EntityId> ids;
  for (const auto& d : out.deliveries) ids.push_back(d.receiver);
  return ids;
}

std::vector<MessageFate> fates_of(const CycleOutcome& out) {
  std::vector<MessageFate> fates;
  for (const auto& m : out.messages) fates.push_back(m.fate);
  return fates;
}

// The bundled maps' active profiles (maps/<m>/config/comms.cfg includes one of comms/*.cfg).
const ChannelConfig kVoice30k = voice(30000, 256, 1, dropout(0.1));

TEST_CASE("CommsConfig reads the test map's active profile 05-medium", "[unit][kernel][comms]") {
  const ChannelConfig kRadio = radio(1024, failure(0.1), dropout(0.05));
  const CommsConfig kExpected = comms({kVoice30k, kRadio, kRadio, kRadio}, 1, 2);

  const CommsConfig sut = CommsConfig::from(Config::load(comms_cfg("test")));

  REQUIRE(sut.channels.size() == 4);
  REQUIRE(sut == kExpected);
}

TEST_CASE("CommsConfig reads sakae's active profile 03-midle", "[unit][kernel][comms]") {
  const CommsConfig kExpected = comms({kVoice30k, radio(4000, failure(0.2), dropout(0.1))}, 1, 2);

  const CommsConfig sut = CommsConfig::from(Config::load(comms_cfg("sakae")));

  REQUIRE(sut.channels.size() == 2);
  REQUIRE(sut.channels[1].bandwidth_bytes == 4000);
  REQUIRE(sut.channels[1].input.failure == NoiseStage{true, 0.2});
  REQUIRE(sut.channels[1].output.dropout == NoiseStage{true, 0.1});
  REQUIRE(sut == kExpected);
}

TEST_CASE("CommsConfig reads kobe's active profile 02-high", "[unit][kernel][comms]") {
  const CommsConfig kExpected = comms({kVoice30k, radio(4000, failure(0.1), dropout(0.05))}, 2, 2);

  const CommsConfig sut = CommsConfig::from(Config::load(comms_cfg("kobe")));

  REQUIRE(sut == kExpected);
}

TEST_CASE("CommsConfig reads paris's active profile 06-none as voice only", "[unit][kernel][comms]") {
  const CommsConfig kExpected = comms({voice(50000, 256, 1, {}, dropout(0.05))}, 0, 0);

  const CommsConfig sut = CommsConfig::from(Config::load(comms_cfg("paris")));

  REQUIRE(sut.channels.size() == 1);
  REQUIRE(sut == kExpected);
}

TEST_CASE("CommsConfig errors name the file, the line and the key", "[unit][kernel][comms]") {
  const TempDir dir("comms_bad");
  const auto main_cfg = dir / "comms.cfg";
  const auto profile = dir / "comms" / "profile.cfg";
  write_text(main_cfg, "# active profile\n!include comms/profile.cfg\n");
  const auto error_with = [&](const std::string& text) {
    write_text(profile, text);
    return input_error_of([&] { CommsConfig::from(Config::load(main_cfg)); });
  };
  const auto at = [&](const std::string& needle) {
    return profile.string() + ":" + std::to_string(line_of(profile, needle));
  };

  SECTION("an unknown channel type") {
    const std::string what = error_with("comms.channels.count: 1\ncomms.channels.0.type: laser\n");
    REQUIRE_THAT(what, StartsWith(at("laser")));
    REQUIRE_THAT(what, Contains("comms.channels.0.type") && Contains("laser"));
  }
  SECTION("a radio channel without bandwidth, reported at its type line") {
    const std::string what = error_with("comms.channels.count: 1\n\ncomms.channels.0.type: radio\n");
    REQUIRE_THAT(what, StartsWith(at("type: radio")));
    REQUIRE_THAT(what, Contains("comms.channels.0.bandwidth") && Contains("missing"));
  }
  SECTION("a probability above 1") {
    const std::string what = error_with("comms.channels.count: 1\ncomms.channels.0.type: radio\n"
                                        "comms.channels.0.bandwidth: 10\n"
                                        "comms.channels.0.noise.input.failure.use: yes\n"
                                        "comms.channels.0.noise.input.failure.p: 1.5\n");
    REQUIRE_THAT(what, StartsWith(at("failure.p")));
    REQUIRE_THAT(what, Contains("comms.channels.0.noise.input.failure.p") && Contains("1.5"));
  }
  SECTION("a used noise stage without p, reported at its use line") {
    const std::string what = error_with("comms.channels.count: 1\ncomms.channels.0.type: radio\n"
                                        "comms.channels.0.bandwidth: 10\n"
                                        "comms.channels.0.noise.output.static.use: yes\n");
    REQUIRE_THAT(what, StartsWith(at("static.use")));
    REQUIRE_THAT(what, Contains("comms.channels.0.noise.output.static.p"));
  }
  SECTION("a channel the count promises but nobody declares") {
    const std::string what = error_with("comms.channels.count: 2\ncomms.channels.0.type: radio\n"
                                        "comms.channels.0.bandwidth: 10\n");
    REQUIRE_THAT(what, StartsWith(at("count")));
    REQUIRE_THAT(what, Contains("comms.channels.1.type"));
  }
  SECTION("a negative voice range") {
    const std::string what = error_with("comms.channels.count: 1\ncomms.channels.0.type: voice\n"
                                        "comms.channels.0.range: -5\ncomms.channels.0.messages.size: 9\n"
                                        "comms.channels.0.messages.max: 1\n");
    REQUIRE_THAT(what, StartsWith(at("range")));
    REQUIRE_THAT(what, Contains("comms.channels.0.range"));
  }
  SECTION("a bandwidth that is not an integer") {
    const std::string what = error_with("comms.channels.count: 1\ncomms.channels.0.type: radio\n"
                                        "comms.channels.0.bandwidth: lots\n");
    REQUIRE_THAT(what, StartsWith(at("lots")));
    REQUIRE_THAT(what, Contains("comms.channels.0.bandwidth"));
  }
}

TEST_CASE("Voice reaches every platoon within range, the sender too, but no centre", "[unit][kernel][comms]") {
  constexpr std::int64_t kRangeMm = 30000;
  CommsModel sut(comms({voice(kRangeMm, 256, 1)}), kSeed);
  // 2 sits exactly on the range, 3 one mm beyond, 4 is a centre right next to the sender.
  const std::vector<Speaker> agents{platoon(1), platoon(2, 30000), platoon(3, 30001), centre(4, 10)};
  const std::vector<EntityId> kHearers{1, 2};

  const CycleOutcome out = sut.process(kCycle, {{1, 0, bytes(8)}}, agents);

  REQUIRE(out.deliver_cycle == kCycle + 1);
  REQUIRE(receivers_of(out) == kHearers);
  REQUIRE(out.messages.size() == 1);
  REQUIRE(out.messages[0].fate == MessageFate::kDelivered);
  REQUIRE(out.messages[0].receivers == 2);
  REQUIRE(out.deliveries[0].payload == bytes(8));
}

TEST_CASE("A centre cannot speak on voice", "[unit][kernel][comms]") {
  CommsModel sut(comms({voice(30000, 256, 1)}), kSeed);
  const std::vector<Speaker> agents{platoon(1), centre(4, 10)};

  const CycleOutcome out = sut.process(kCycle, {{4, 0, bytes(8)}}, agents);

  REQUIRE(out.deliveries.empty());
  REQUIRE(out.messages[0].fate == MessageFate::kDroppedCentreVoice);
  REQUIRE(out.count(MessageFate::kDroppedCentreVoice) == 1);
}

TEST_CASE("Voice drops an oversize message and the utterances over messages.max", "[unit][kernel][comms]") {
  constexpr std::int64_t kMaxBytes = 256;
  CommsModel sut(comms({voice(30000, kMaxBytes, 1)}), kSeed);
  // The server checks the count before the size, and an oversize message does not count.
  const std::vector<Utterance> said{{1, 0, bytes(kMaxBytes + 1)}, {1, 0, bytes(kMaxBytes)}, {1, 0, bytes(1)}};
  const std::vector<MessageFate> kFates{MessageFate::kDroppedOversize, MessageFate::kDelivered,
                                        MessageFate::kDroppedTooMany};

  const CycleOutcome out = sut.process(kCycle, said, {platoon(1), platoon(2, 100)});

  REQUIRE(fates_of(out) == kFates);
  REQUIRE(out.deliveries.size() == 2);
  REQUIRE(out.deliveries[0].payload.size() == kMaxBytes);
  SECTION("and the count restarts next cycle") {
    const CycleOutcome next = sut.process(kCycle + 1, {{1, 0, bytes(1)}}, {platoon(1)});
    REQUIRE(next.messages[0].fate == MessageFate::kDelivered);
  }
}

TEST_CASE("Radio delivers to subscribers only, the sender too when subscribed", "[unit][kernel][comms]") {
  CommsModel sut(comms({radio(1000), radio(1000)}), kSeed);
  sut.subscribe(1, false, {0});
  sut.subscribe(2, false, {1});
  sut.subscribe(9, true, {0, 1});
  const std::vector<Speaker> agents{platoon(1), platoon(2), centre(9, 999999)};
  const std::vector<EntityId> kReceivers{1, 1, 2, 9, 9, 9};

  const CycleOutcome out = sut.process(kCycle, {{2, 1, bytes(3)}, {1, 0, bytes(4)}, {9, 0, bytes(5)}}, agents);

  REQUIRE(receivers_of(out) == kReceivers);
  REQUIRE(out.deliveries[0].sender == 1);  // sorted by receiver, then sender
  REQUIRE(out.deliveries[1].sender == 9);
  REQUIRE(out.count(MessageFate::kDelivered) == 3);
  REQUIRE(out.count(OutputFate::kDelivered) == 6);
}

TEST_CASE("Radio discards every message once its bandwidth is used up", "[unit][kernel][comms]") {
  constexpr std::int64_t kBandwidth = 12;
  CommsModel sut(comms({radio(kBandwidth)}), kSeed);
  sut.subscribe(1, false, {0});
  // 3 x 4 bytes fill it exactly; the 4th goes over and so does the 1-byte 5th after it.
  const std::vector<Utterance> said{
      {1, 0, bytes(4)}, {1, 0, bytes(4)}, {1, 0, bytes(4)}, {1, 0, bytes(4)}, {1, 0, bytes(1)}};
  const std::vector<MessageFate> kFates{MessageFate::kDelivered, MessageFate::kDelivered, MessageFate::kDelivered,
                                        MessageFate::kDroppedBandwidth, MessageFate::kDroppedBandwidth};

  const CycleOutcome out = sut.process(kCycle, said, {platoon(1)});

  REQUIRE(fates_of(out) == kFates);
  REQUIRE(out.count(MessageFate::kDroppedBandwidth) == 2);
  REQUIRE(out.deliveries.size() == 3);
}

TEST_CASE("Radio bandwidth counts messages that input failure removed", "[unit][kernel][comms]") {
  constexpr double kP = 0.5;
  constexpr std::int64_t kBandwidth = 12;
  // Find a seed whose first four draws remove the first message only, by replaying draw_unit.
  std::uint64_t seed = 0;
  for (std::uint64_t s = 1; s < 1000 && seed == 0; ++s) {
    std::mt19937_64 rng(s);
    const bool removed[] = {fais::kernel::draw_unit(rng) < kP, fais::kernel::draw_unit(rng) < kP,
                            fais::kernel::draw_unit(rng) < kP, fais::kernel::draw_unit(rng) < kP};
    if (removed[0] && !removed[1] && !removed[2] && !removed[3]) seed = s;
  }
  REQUIRE(seed != 0);
  CommsModel sut(comms({radio(kBandwidth, failure(kP))}), seed);
  sut.subscribe(1, false, {0});
  const std::vector<Utterance> said{{1, 0, bytes(4)}, {1, 0, bytes(4)}, {1, 0, bytes(4)}, {1, 0, bytes(4)}};
  // Were the removed message free, the fourth would fit.
  const std::vector<MessageFate> kFates{MessageFate::kDroppedInputFailure, MessageFate::kDelivered,
                                        MessageFate::kDelivered, MessageFate::kDroppedBandwidth};

  const CycleOutcome out = sut.process(kCycle, said, {platoon(1)});

  REQUIRE(fates_of(out) == kFates);
  REQUIRE(out.draws == 4);
}

TEST_CASE("A subscription over the limit is ignored and the old channels kept", "[unit][kernel][comms]") {
  CommsModel sut(comms({radio(100), radio(100), radio(100)}, 1, 2), kSeed);
  const std::vector<int> kOld{2};
  const std::vector<int> kCentre{0, 1};
  sut.subscribe(1, false, kOld);

  const auto platoon_out = sut.subscribe(1, false, {0, 1});
  const auto centre_out = sut.subscribe(9, true, kCentre);
  const auto centre_over = sut.subscribe(9, true, {0, 1, 2});

  REQUIRE(platoon_out.fate == SubscribeFate::kRejectedTooMany);
  REQUIRE(platoon_out.allowed == 1);
  REQUIRE(platoon_out.subscribed == kOld);
  REQUIRE(sut.subscriptions(1) == kOld);
  REQUIRE(centre_out.fate == SubscribeFate::kAccepted);
  REQUIRE(centre_over.fate == SubscribeFate::kRejectedTooMany);
  REQUIRE(sut.subscriptions(9) == kCentre);
  REQUIRE(fais::kernel::to_string(SubscribeFate::kRejectedTooMany) == "rejected_too_many");
}

TEST_CASE("A subscription replaces the old set and skips unknown channels", "[unit][kernel][comms]") {
  CommsModel sut(comms({radio(100), radio(100)}, 2, 2), kSeed);
  sut.subscribe(1, false, {0, 1});
  const std::vector<int> kNew{1};
  const std::vector<int> kSkipped{7};

  const auto out = sut.subscribe(1, false, {1, 7});

  REQUIRE(out.fate == SubscribeFate::kAccepted);
  REQUIRE(out.subscribed == kNew);
  REQUIRE(out.skipped_unknown == kSkipped);
  REQUIRE(sut.subscriptions(1) == kNew);
}

TEST_CASE("Empty messages, unknown channels and unknown senders are dropped before any draw",
          "[unit][kernel][comms]") {
  CommsModel sut(comms({radio(100, failure(0.5))}), kSeed);
  sut.subscribe(1, false, {0});
  const std::vector<Utterance> said{{1, 0, {}}, {1, 3, bytes(2)}, {1, -1, bytes(2)}, {42, 0, bytes(2)}};
  const std::vector<MessageFate> kFates{MessageFate::kDroppedEmpty, MessageFate::kDroppedUnknownChannel,
                                        MessageFate::kDroppedUnknownChannel, MessageFate::kDroppedUnknownSender};

  const CycleOutcome out = sut.process(kCycle, said, {platoon(1)});

  REQUIRE(fates_of(out) == kFates);
  REQUIRE(out.draws == 0);
  REQUIRE(out.deliveries.empty());
}

TEST_CASE("Input dropout empties, static flips bits and output noise acts per receiver", "[unit][kernel][comms]") {
  const Bytes kPayload{0x0F, 0x00};
  const Bytes kFlipped{0xF0, 0xFF};
  CommsModel sut(comms({radio(100, dropout(1.0)), radio(100, flip(1.0)), radio(100, {}, failure(1.0)),
                        radio(100, {}, dropout(1.0))}, 4, 4),
                 kSeed);
  sut.subscribe(1, false, {0, 1, 2, 3});
  sut.subscribe(2, false, {2});
  const std::vector<Utterance> said{{1, 0, kPayload}, {1, 1, kPayload}, {1, 2, kPayload}, {1, 3, kPayload}};

  const CycleOutcome out = sut.process(kCycle, said, {platoon(1), platoon(2)});

  REQUIRE(out.messages[0].fate == MessageFate::kDeliveredEmptyInputDropout);
  REQUIRE(out.messages[1].input_bits_flipped == 16);
  REQUIRE(out.messages[2].receivers == 2);
  REQUIRE(out.count(OutputFate::kOutputFailure) == 2);
  REQUIRE(out.count(OutputFate::kOutputDropout) == 1);
  REQUIRE(out.deliveries.size() == 3);  // channel 0 empty, channel 1 flipped, channel 3 emptied
  REQUIRE(out.deliveries[0].payload.empty());
  REQUIRE(out.deliveries[1].payload == kFlipped);
  REQUIRE(out.deliveries[2].channel == 3);
  REQUIRE(out.deliveries[2].payload.empty());
  REQUIRE(out.draws == 1 + 16 + 2 + 1);
}

CommsConfig noisy() {
  const NoiseConfig kAll{{true, 0.2}, {true, 0.2}, {true, 0.05}};
  return comms({voice(30000, 64, 2, kAll, kAll), radio(200, kAll, kAll)}, 1, 2);
}

std::vector<Utterance> chatter() {
  std::vector<Utterance> said;
  for (std::uint8_t round = 0; round < 3; ++round) {
    for (EntityId sender = 1; sender <= 6; ++sender) {
      const auto size = static_cast<std::size_t>(8 + sender * 4);
      said.push_back({sender, round % 2, bytes(size, static_cast<std::uint8_t>(round + sender))});
    }
  }
  return said;
}

std::vector<Speaker> crowd() {
  return {platoon(1), platoon(2, 5000), platoon(3, 20000), platoon(4, 40000), centre(5), platoon(6, 15000, 9000)};
}

CycleOutcome run_noisy(std::uint64_t seed, std::vector<Utterance> said) {
  CommsModel sut(noisy(), seed);
  for (EntityId id = 1; id <= 6; ++id) sut.subscribe(id, id == 5, {1});
  return sut.process(kCycle, std::move(said), crowd());
}

TEST_CASE("The same seed gives the same outcome whatever the arrival order", "[unit][kernel][comms]") {
  std::vector<Utterance> shuffled;  // senders interleaved backwards, each sender's order kept
  const auto said = chatter();
  for (EntityId sender = 6; sender >= 1; --sender) {
    for (const auto& u : said) {
      if (u.sender == sender) shuffled.push_back(u);
    }
  }

  const CycleOutcome first = run_noisy(kSeed, said);
  const CycleOutcome again = run_noisy(kSeed, said);
  const CycleOutcome reordered = run_noisy(kSeed, shuffled);
  const CycleOutcome other_seed = run_noisy(kSeed + 1, said);

  REQUIRE(first.deliveries == again.deliveries);
  REQUIRE(first.messages == again.messages);
  REQUIRE(first.receivers == again.receivers);
  REQUIRE(first.deliveries == reordered.deliveries);
  REQUIRE(first.receivers == reordered.receivers);
  REQUIRE(fates_of(first) == fates_of(reordered));
  REQUIRE(first.draws == reordered.draws);
  REQUIRE(first.receivers != other_seed.receivers);
}

TEST_CASE("Input failure p=0.2 over 5000 messages drops a binomial count a replay reproduces",
          "[unit][kernel][comms]") {
  constexpr int kSenders = 50;
  constexpr int kPerSender = 100;
  constexpr int kMessages = kSenders * kPerSender;
  constexpr double kFailure = 0.2;
  constexpr double kDropout = 0.1;
  const std::vector<EntityId> kSubscribers{1, 2};
  CommsModel sut(comms({radio(1'000'000, failure(kFailure), dropout(kDropout))}), kSeed);
  std::vector<Speaker> agents;
  std::vector<Utterance> said;
  for (EntityId id = 1; id <= kSenders; ++id) agents.push_back(platoon(id));
  for (int k = 0; k < kPerSender; ++k) {
    for (EntityId id = kSenders; id >= 1; --id) said.push_back({id, 0, bytes(3)});
  }
  for (const EntityId id : kSubscribers) sut.subscribe(id, false, {0});

  const CycleOutcome out = sut.process(kCycle, said, agents);

  // Replay: per message one failure draw; a survivor draws one dropout per subscriber.
  std::mt19937_64 rng(kSeed);
  std::vector<bool> removed;
  int dropouts = 0;
  for (int i = 0; i < kMessages; ++i) {
    removed.push_back(fais::kernel::draw_unit(rng) < kFailure);
    if (removed.back()) continue;
    for (std::size_t r = 0; r < kSubscribers.size(); ++r) dropouts += fais::kernel::draw_unit(rng) < kDropout;
  }
  const int failures = static_cast<int>(std::count(removed.begin(), removed.end(), true));
  const double mean = kMessages * kFailure;
  const double sigma = std::sqrt(kMessages * kFailure * (1 - kFailure));

  REQUIRE(std::abs(out.count(MessageFate::kDroppedInputFailure) - mean) < 6 * sigma);
  REQUIRE(out.count(MessageFate::kDroppedInputFailure) == failures);
  REQUIRE(out.count(MessageFate::kDelivered) == kMessages - failures);
  REQUIRE(out.count(OutputFate::kOutputDropout) == dropouts);
  REQUIRE(out.count(OutputFate::kDelivered) == 2 * (kMessages - failures) - dropouts);
  for (int i = 0; i < kMessages; ++i) {
    REQUIRE((out.messages[i].fate == MessageFate::kDroppedInputFailure) == removed[i]);
  }
}

TEST_CASE("Every fate has its own record name", "[unit][kernel][comms]") {
  std::set<std::string> names;
  for (std::size_t f = 0; f < fais::kernel::kMessageFateCount; ++f) {
    const auto fate = static_cast<MessageFate>(f);
    names.emplace(fais::kernel::to_string(fate));
    REQUIRE(fais::kernel::is_dropped(fate) == (f >= 2));
  }
  for (std::size_t f = 0; f < fais::kernel::kOutputFateCount; ++f) {
    names.emplace(std::string("output:") + std::string(fais::kernel::to_string(static_cast<OutputFate>(f))));
  }

  REQUIRE(names.size() == fais::kernel::kMessageFateCount + fais::kernel::kOutputFateCount);
  REQUIRE(names.count("unknown") == 0);
  REQUIRE(fais::kernel::to_string(MessageFate::kDroppedBandwidth) == "dropped_bandwidth");
}

}  // namespace
