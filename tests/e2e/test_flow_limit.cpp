// The transport bound on an agent's commands (issue 5): a participant with a flow limit sends its
// agent/command samples at most `flow_bytes` per period, however fast it writes, and reliable
// KEEP_ALL delivers every one of them. Two participants in this process on the test's private
// domain, with intraprocess delivery off so samples go through the transport and its controller.

#include <catch2/catch.hpp>

#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <chrono>

#include "e2e.hpp"
#include "fais/transport/endpoint.hpp"
#include "fais/transport/participant.hpp"

namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace msg = fais::msg;

constexpr int kSamples = 40;
constexpr std::size_t kSpeechBytes = 2000;

void intraprocess_off() {
  eprosima::fastrtps::LibrarySettingsAttributes settings;
  settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
  eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
}

/// Writes kSamples commands of ~2 kB at once from a participant with `options`; returns how long
/// the reader took to have them all (or nullopt if they did not all arrive within 20 s).
std::optional<double> burst_seconds(fais::transport::ParticipantOptions options, int domain) {
  options.domain = domain;
  options.name = "flow_writer";
  fais::transport::ParticipantOptions reader_options;
  reader_options.domain = domain;
  reader_options.name = "flow_reader";
  fais::transport::Participant sender(options);
  fais::transport::Participant receiver(reader_options);
  fais::transport::Reader<msg::AgentCommand> reader(receiver);
  fais::transport::Writer<msg::AgentCommand> writer(sender);
  REQUIRE(writer.wait_for_readers(1, Clock::now() + 10s));
  REQUIRE(reader.wait_for_writers(1, Clock::now() + 10s));

  msg::AgentCommand command;
  command.agent(1);
  msg::Utterance speech;
  speech.channel(1);
  speech.payload(std::vector<std::uint8_t>(kSpeechBytes, 7));
  command.say().push_back(speech);
  const auto t0 = Clock::now();
  for (int i = 0; i < kSamples; ++i) {
    command.header().cycle(static_cast<std::uint32_t>(i + 1));
    REQUIRE(writer.write(command));
  }
  int received = 0;
  const auto deadline = t0 + 20s;
  while (received < kSamples && Clock::now() < deadline) {
    reader.wait(deadline);
    received += static_cast<int>(reader.take().size());
  }
  if (received < kSamples) return std::nullopt;
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

TEST_CASE("a flow-limited agent/command writer sends no faster than its limit and loses nothing", "[e2e][flow]") {
  intraprocess_off();
  const fais_test::DomainLease lease;
  fais::transport::ParticipantOptions limited;
  limited.flow_bytes = 10000;
  limited.flow_period_ms = 100;
  // 10 kB per 100 ms: the ~84 kB burst needs at least 0.8 s
  const auto throttled = burst_seconds(limited, lease.domain());
  REQUIRE(throttled.has_value());
  const auto free = burst_seconds({}, lease.domain());
  REQUIRE(free.has_value());
  INFO("burst of " << kSamples << " x " << kSpeechBytes << " B: " << *throttled << " s limited, " << *free << " s without");
  // Each period sends at most 10 kB, i.e. 4 samples: the last of 40 goes 9 period boundaries after
  // the first write, and the period running at that write may be nearly over: more than 0.8 s.
  CHECK(*throttled > 0.75);
  CHECK(*throttled > *free);
}

TEST_CASE("a flow limit that is not a limit is refused with the flag's name", "[e2e][flow]") {
  const fais_test::DomainLease lease;
  fais::transport::ParticipantOptions bad;
  bad.domain = lease.domain();
  bad.flow_bytes = 1000;  // no period
  REQUIRE_THROWS_WITH(fais::transport::Participant(bad), Catch::Contains("--flow-limit"));
}

// The kernel answers a (re)joining simulator only once its VOLATILE kernel/sim_commands writer
// has matched that process's reader (kernel_node.cpp): the wait is per participant, not a count,
// since the kernel's writer already has other readers when a restarted simulator comes back.
TEST_CASE("a writer waits for a reader of one named participant, not for any reader", "[e2e][flow]") {
  const fais_test::DomainLease lease;
  auto options = [&](const std::string& name) {
    fais::transport::ParticipantOptions o;
    o.domain = lease.domain();
    o.name = name;
    return o;
  };
  fais::transport::Participant kernel(options("match_writer"));
  fais::transport::Participant old_sim(options("match_old_reader"));
  fais::transport::Participant new_sim(options("match_new_reader"));
  fais::transport::Writer<msg::SimCommands> writer(kernel);
  fais::transport::Reader<msg::SimCommands> old_reader(old_sim);
  REQUIRE(writer.wait_for_reader_of(old_sim.guid_prefix(), Clock::now() + 10s));
  // A reader matched, but none of the newcomer's yet: the wait runs out.
  CHECK_FALSE(writer.wait_for_reader_of(new_sim.guid_prefix(), Clock::now() + 300ms));
  fais::transport::Reader<msg::SimCommands> new_reader(new_sim);
  CHECK(writer.wait_for_reader_of(new_sim.guid_prefix(), Clock::now() + 10s));
  CHECK(writer.matched_readers() == 2);
}
