// fais::transport::participant_qos, the one recipe for every participant the project creates:
// the loopback profile's transports, and what --udp-only, --drop-data, --discovery-server and
// --flow-limit change. No participant is created: only the QoS is looked at.

#include <catch2/catch.hpp>

#include <fastdds/rtps/common/CDRMessage_t.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include <cstring>
#include <fstream>

#include "fais/core/error.hpp"
#include "fais/transport/participant_qos.hpp"
#include "temp_dir.hpp"

namespace {

namespace rtps = eprosima::fastdds::rtps;
using Catch::Matchers::Contains;

template <class Descriptor>
int count_of(const eprosima::fastdds::dds::DomainParticipantQos& qos) {
  int n = 0;
  for (const auto& t : qos.transport().user_transports) n += dynamic_cast<const Descriptor*>(t.get()) != nullptr;
  return n;
}

/// A DATA submessage body as the test transport's filter sees it (msg.pos at the body):
/// extraFlags, octetsToInlineQos, readerId, writerId, writerSN high and low (RTPS 2.3 9.4.5.3).
eprosima::fastrtps::rtps::CDRMessage_t data_body(std::uint32_t writer_entity, std::uint32_t sequence_low) {
  eprosima::fastrtps::rtps::CDRMessage_t msg(64);
  std::uint8_t body[20] = {};
  body[8] = static_cast<std::uint8_t>(writer_entity >> 24);
  body[9] = static_cast<std::uint8_t>(writer_entity >> 16);
  body[10] = static_cast<std::uint8_t>(writer_entity >> 8);
  body[11] = static_cast<std::uint8_t>(writer_entity);
  std::memcpy(body + 16, &sequence_low, 4);  // little-endian host, and the message says so
  std::memcpy(msg.buffer, body, sizeof body);
  msg.pos = 0;
  msg.length = sizeof body;
  msg.msg_endian = eprosima::fastrtps::rtps::LITTLEEND;
  return msg;
}

}  // namespace

TEST_CASE("the default profile is shared memory plus UDP restricted to 127.0.0.1, with no built-in transports", "[transport][qos]") {
  const auto qos = fais::transport::participant_qos({});
  CHECK_FALSE(qos.transport().use_builtin_transports);
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(qos) == 1);
  REQUIRE(count_of<rtps::UDPv4TransportDescriptor>(qos) == 1);
  for (const auto& t : qos.transport().user_transports) {
    if (const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t.get())) {
      CHECK(udp->interfaceWhiteList == std::vector<std::string>{"127.0.0.1"});
    }
  }
  CHECK(qos.wire_protocol().builtin.discovery_config.discoveryProtocol == eprosima::fastrtps::rtps::DiscoveryProtocol_t::SIMPLE);
  CHECK(qos.flow_controllers().empty());
}

TEST_CASE("option --udp-only leaves shared memory out", "[transport][qos]") {
  fais::transport::ParticipantOptions options;
  options.udp_only = true;
  const auto qos = fais::transport::participant_qos(options);
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(qos) == 0);
  CHECK(count_of<rtps::UDPv4TransportDescriptor>(qos) == 1);
}

TEST_CASE("option --drop-data puts the lossy test transport in place of UDP and keeps the whitelist", "[transport][qos]") {
  fais::transport::ParticipantOptions options;
  options.drop_data_percent = 100;
  std::shared_ptr<fais::transport::TransportFaults> faults;
  const auto qos = fais::transport::participant_qos(options, &faults);
  REQUIRE(faults != nullptr);
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(qos) == 0);  // SHM would bypass the loss
  CHECK(count_of<rtps::UDPv4TransportDescriptor>(qos) == 0);
  REQUIRE(count_of<rtps::test_UDPv4TransportDescriptor>(qos) == 1);
  const rtps::test_UDPv4TransportDescriptor* lossy = nullptr;
  for (const auto& t : qos.transport().user_transports) {
    if (auto* d = dynamic_cast<const rtps::test_UDPv4TransportDescriptor*>(t.get())) lossy = d;
  }
  CHECK(lossy->interfaceWhiteList == std::vector<std::string>{"127.0.0.1"});
  CHECK(lossy->maxInitialPeersRange == 120);

  // At 100%, every user sample is dropped once and only once: its repair goes through, so a
  // reliable writer cannot stall on it (toolchain.md section 6).
  auto first = data_body(0x00000102u, 7);  // a user writer (entity kind 0x02)
  CHECK(lossy->drop_data_messages_filter_(first));
  auto again = data_body(0x00000102u, 7);
  CHECK_FALSE(lossy->drop_data_messages_filter_(again));
  auto next = data_body(0x00000102u, 8);
  CHECK(lossy->drop_data_messages_filter_(next));
  // Discovery's built-in writers (kinds 0xc2, 0xc3) are never dropped.
  auto sedp = data_body(0x000003c2u, 1);
  CHECK_FALSE(lossy->drop_data_messages_filter_(sedp));
  const auto counts = faults->counts();
  CHECK(counts.data_sent == 3);
  CHECK(counts.dropped == 2);
}

TEST_CASE("option --drop-data draws are seeded: the same seed drops the same samples", "[transport][qos]") {
  auto drops_of = [](std::uint64_t seed) {
    fais::transport::ParticipantOptions options;
    options.drop_data_percent = 30;
    options.drop_seed = seed;
    const auto qos = fais::transport::participant_qos(options);
    const rtps::test_UDPv4TransportDescriptor* lossy = nullptr;
    for (const auto& t : qos.transport().user_transports) {
      if (auto* d = dynamic_cast<const rtps::test_UDPv4TransportDescriptor*>(t.get())) lossy = d;
    }
    std::vector<std::uint32_t> dropped;
    for (std::uint32_t sn = 1; sn <= 1000; ++sn) {
      auto msg = data_body(0x00000102u, sn);
      if (lossy->drop_data_messages_filter_(msg)) dropped.push_back(sn);
    }
    return dropped;
  };
  const auto a = drops_of(5), b = drops_of(5), c = drops_of(6);
  CHECK(a == b);
  CHECK(a != c);
  CHECK(a.size() > 250);  // about 300 of 1000
  CHECK(a.size() < 350);
}

TEST_CASE("option --discovery-server makes the participant a client of that server only", "[transport][qos]") {
  fais::transport::ParticipantOptions options;
  options.discovery_server = "10.250.1.1:11811";
  const auto qos = fais::transport::participant_qos(options);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  CHECK(discovery.discoveryProtocol == eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT);
  REQUIRE(discovery.m_DiscoveryServers.size() == 1);
  const auto& server = discovery.m_DiscoveryServers.front();
  REQUIRE(server.metatrafficUnicastLocatorList.size() == 1);
  CHECK(server.metatrafficUnicastLocatorList.begin()->port == 11811);
  CHECK(qos.wire_protocol().builtin.initialPeersList.empty());
}

TEST_CASE("option --flow-limit adds the budget's flow controller", "[transport][qos]") {
  fais::transport::ParticipantOptions options;
  options.flow_bytes = 12608;
  options.flow_period_ms = 50;
  const auto qos = fais::transport::participant_qos(options);
  REQUIRE(qos.flow_controllers().size() == 1);
  CHECK(std::string(qos.flow_controllers().front()->name) == fais::transport::kBudgetFlowController);
  CHECK(qos.flow_controllers().front()->max_bytes_per_period == 12608);
  CHECK(qos.flow_controllers().front()->period_ms == 50);
}

TEST_CASE("bad transport options and profiles are refused with the option or file named", "[transport][qos]") {
  fais::transport::ParticipantOptions options;
  options.discovery_server = "nonsense";
  CHECK_THROWS_WITH(fais::transport::participant_qos(options), Contains("--discovery-server: 'nonsense'"));
  options.discovery_server = "10.0.0.1:70000";
  CHECK_THROWS_AS(fais::transport::participant_qos(options), fais::InputError);
  options = {};
  options.drop_data_percent = 101;
  CHECK_THROWS_WITH(fais::transport::participant_qos(options), Contains("--drop-data"));
  options = {};
  options.flow_bytes = 1000;
  CHECK_THROWS_WITH(fais::transport::participant_qos(options), Contains("--flow-limit"));

  // A profile on Fast DDS's built-in transports would multicast out of every interface.
  const fais_test::TempDir dir("participant_qos");
  const auto file = dir.path() / "builtin.xml";
  std::ofstream(file) << R"(<?xml version="1.0" encoding="UTF-8" ?>
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles"><profiles>
  <participant profile_name="builtin_participant"><rtps/></participant>
</profiles></dds>
)";
  // (Its own profile name: Fast DDS keeps profiles per process and ignores a second
  // "fais_participant".)
  options = {};
  options.qos_file = file;
  options.profile = "builtin_participant";
  CHECK_THROWS_WITH(fais::transport::participant_qos(options), Contains("built-in transports"));
  options.qos_file = dir.path() / "missing.xml";
  CHECK_THROWS_WITH(fais::transport::participant_qos(options), Contains("not found"));
}

TEST_CASE("discovery seats: agents announce to the gis's and kernel's ids only and leave shared memory out", "[transport][qos][seat]") {
  auto udp_range = [](const eprosima::fastdds::dds::DomainParticipantQos& qos) {
    for (const auto& t : qos.transport().user_transports) {
      if (const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t.get())) return static_cast<int>(udp->maxInitialPeersRange);
    }
    return -1;
  };
  fais::transport::ParticipantOptions options;
  options.name = "scripted_agent";
  const auto agent = fais::transport::participant_qos(options);
  CHECK(agent.wire_protocol().participant_id >= fais::transport::kFirstLeafId);
  CHECK(udp_range(agent) == 2);
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(agent) == 0);
  // A second agent in the same process gets the next id (Fast DDS refuses a repeated one here).
  const auto second = fais::transport::participant_qos(options);
  CHECK(second.wire_protocol().participant_id > agent.wire_protocol().participant_id);

  options.name = "firesim";
  const auto firesim = fais::transport::participant_qos(options);
  CHECK(udp_range(firesim) == fais::transport::kFirstLeafId);
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(firesim) == 1);

  options.name = "some_tool";
  const auto tool = fais::transport::participant_qos(options);
  CHECK(tool.wire_protocol().participant_id >= fais::transport::kFirstToolId);
  CHECK(tool.wire_protocol().participant_id < fais::transport::kFirstLeafId);
  CHECK(udp_range(tool) == 120);  // the profile's: every id of the domain

  CHECK(fais::transport::seat_of("gis").participant_id == 0);
  CHECK(fais::transport::seat_of("kernel").participant_id == 1);
  CHECK(fais::transport::seat_of("kernel").announce_to == fais::transport::kFirstLeafId);
  CHECK(fais::transport::seat_of("gis").announce_to == fais::transport::kFirstLeafId);
  CHECK(fais::transport::seat_of("brigade").leaf);
  CHECK_FALSE(fais::transport::seat_of("fais_spy").leaf);

  // The loaded profile itself is untouched: the narrowed descriptor is a copy.
  options.name = "some_tool";
  CHECK(udp_range(fais::transport::participant_qos(options)) == 120);
}
