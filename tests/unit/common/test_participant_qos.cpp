// fais::transport::participant_qos, the one recipe for every participant the project creates:
// the loopback profile's transports, and what --udp-only, --drop-data, --discovery-server and
// --flow-limit change, and where each process sits in discovery (its seat). Only the QoS is looked
// at, but for one participant made to show that a hub refuses a seat it cannot take.

#include <catch2/catch.hpp>

#include <fastdds/rtps/common/CDRMessage_t.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstring>
#include <fstream>

#include "fais/core/error.hpp"
#include "fais/transport/participant.hpp"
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
  // The discovery ports an agent announces to, by participant id on domain 0 (7400 + 10 + 2 id).
  auto peer_ports = [](const eprosima::fastdds::dds::DomainParticipantQos& qos) {
    std::vector<std::uint32_t> ports;
    for (const auto& locator : qos.wire_protocol().builtin.initialPeersList) ports.push_back(locator.port);
    return ports;
  };
  fais::transport::ParticipantOptions options;
  options.name = "scripted_agent";
  const auto agent = fais::transport::participant_qos(options);
  CHECK(agent.wire_protocol().participant_id >= fais::transport::kFirstLeafId);
  CHECK(peer_ports(agent) == std::vector<std::uint32_t>{7410, 7412});  // the gis (0) and the kernel (1), by port
  CHECK(count_of<rtps::SharedMemTransportDescriptor>(agent) == 0);
  // A second agent in the same process gets the next id (Fast DDS refuses a repeated one here).
  const auto second = fais::transport::participant_qos(options);
  CHECK(second.wire_protocol().participant_id > agent.wire_protocol().participant_id);
  // Forked with the map, it announces to the kernel alone.
  options.kernel_only = true;
  CHECK(peer_ports(fais::transport::participant_qos(options)) == std::vector<std::uint32_t>{7412});
  options.kernel_only = false;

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

TEST_CASE("discovery seats handed by fais run: agents announce where the hubs sit, hubs above id 7 announce to each other",
          "[transport][qos][seat]") {
  using fais::transport::HubSeats;
  const HubSeats seats = fais::transport::parse_seats("fais_run=5,gis=6,kernel=9,firesim=10");
  CHECK(fais::transport::seats_text(seats) == "fais_run=5,firesim=10,gis=6,kernel=9");
  CHECK(fais::transport::parse_seats(fais::transport::seats_text(seats)) == seats);
  CHECK(fais::transport::parse_seats(fais::transport::seats_text(fais::transport::default_seats())) == fais::transport::default_seats());

  fais::transport::ParticipantOptions options;
  options.seats = seats;
  options.domain = 3;
  const std::uint32_t base = 7400 + 250 * 3 + 10;
  auto peer_ports = [](const eprosima::fastdds::dds::DomainParticipantQos& qos) {
    std::vector<std::uint32_t> ports;
    for (const auto& locator : qos.wire_protocol().builtin.initialPeersList) ports.push_back(locator.port);
    return ports;
  };
  options.name = "brigade";
  const auto brigade = fais::transport::participant_qos(options);
  CHECK(peer_ports(brigade) == std::vector<std::uint32_t>{base + 2 * 6, base + 2 * 9});
  // Above every hub, so that no agent takes the seat of a hub that starts after it.
  CHECK(brigade.wire_protocol().participant_id > 10);

  options.name = "kernel";
  const auto kernel = fais::transport::participant_qos(options);
  CHECK(kernel.wire_protocol().participant_id == 9);
  CHECK(fais::transport::seat_of("kernel", seats).hub);
  // The profile's range (port 0: ids 0..7) and, by port, the hub above it.
  const auto ports = peer_ports(kernel);
  CHECK(std::count(ports.begin(), ports.end(), base + 2 * 10) == 1);
  CHECK(std::count(ports.begin(), ports.end(), base + 2 * 6) == 0);  // inside the range already

  for (const std::string bad : {"", "gis=0", "gis=0,kernel=1,firesim=2,fais_run=2", "gis=0,kernel=1,firesim=2,fais_run=200",
                                "gis=0,kernel=1,firesim=2,station=3", "gis=0,kernel=1,firesim=2,fais_run=x", "gis=0,kernel=1,firesim=2,fais_run"}) {
    INFO("--seats '" << bad << "'");
    CHECK_THROWS_WITH(fais::transport::parse_seats(bad), Contains("--seats"));
  }
}

namespace {

/// A UDP socket bound to `port` on every address, held while it lives: another program's seat.
class HeldPort {
public:
  explicit HeldPort(std::uint32_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_addr.s_addr = htonl(INADDR_ANY);
    address.sin_port = htons(static_cast<std::uint16_t>(port));
    REQUIRE(::bind(fd_, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0);
  }
  ~HeldPort() { ::close(fd_); }
  HeldPort(const HeldPort&) = delete;
  HeldPort& operator=(const HeldPort&) = delete;

private:
  int fd_;
};

}  // namespace

TEST_CASE("fais run seats the hubs on free ids, and a hub whose seat was taken says so", "[transport][seat]") {
  fais::transport::ParticipantOptions options;
  options.domain = fais::transport::domain_for_run();
  const std::uint32_t base = 7400 + 250 * static_cast<std::uint32_t>(options.domain) + 10;
  const std::string held_text = "domain " + std::to_string(options.domain);
  {
    // Another program holds id 0's discovery port and id 2's user port: the hubs go around them.
    const HeldPort discovery0(base);
    const HeldPort user2(base + 1 + 4);
    const auto seats = fais::transport::pick_seats(options);
    INFO(fais::transport::seats_text(seats) << " on " << held_text);
    CHECK(seats == fais::transport::HubSeats{{"gis", 1}, {"kernel", 3}, {"firesim", 4}, {"fais_run", 5}});
  }
  CHECK(fais::transport::pick_seats(options) == fais::transport::default_seats());  // a domain of its own here
  // The kernel is told id 1, which another program took after the seats were chosen.
  options.seats = fais::transport::parse_seats("fais_run=3,gis=0,kernel=1,firesim=2");
  options.name = "kernel";
  CHECK(fais::transport::udp_port_free(base + 2));
  const HeldPort stolen(base + 2);
  CHECK_FALSE(fais::transport::udp_port_free(base + 2));
  CHECK_THROWS_WITH(fais::transport::Participant(options),
                    Contains("kernel cannot take its discovery seat") && Contains("participant id 1") && Contains(held_text));
}
