// participant_qos: the XML profile plus the process's transport options, for every participant.
#include "fais/transport/participant_qos.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/rtps/attributes/ServerAttributes.h>
#include <fastdds/rtps/common/CDRMessage_t.h>
#include <fastdds/rtps/flowcontrol/FlowControllerDescriptor.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <fastdds/rtps/transport/test_UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>

#include <cstdlib>
#include <cstring>
#include <limits>
#include <mutex>
#include <random>
#include <set>
#include <sstream>

#include "fais/core/error.hpp"

#ifndef FAIS_QOS_DIR
#error "FAIS_QOS_DIR must name launch/qos of the source tree"
#endif

namespace fais::transport {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::types::ReturnCode_t;

std::filesystem::path default_qos_file() { return std::filesystem::path(FAIS_QOS_DIR) / "localhost.xml"; }

int domain_for_run(std::optional<int> requested) {
  // Fast DDS computes ports as 7400 + 250 * domain + offsets; past 232 they leave the u16 range.
  constexpr int kMaxDomain = 232;
  int domain = 0;
  std::string origin;
  if (requested) {
    domain = *requested;
    origin = "--domain";
  } else if (const char* env = std::getenv("FAIS_DOMAIN"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    const long value = std::strtol(env, &end, 10);
    if (*end != '\0') throw InputError("FAIS_DOMAIN: '" + std::string(env) + "' is not a number");
    domain = static_cast<int>(value);
    origin = "FAIS_DOMAIN";
  } else {
    // A run of its own: tests started in parallel each get their own domain.
    return 1 + static_cast<int>(::getpid() % 200);
  }
  if (domain < 0 || domain > kMaxDomain) {
    throw InputError(origin + ": domain " + std::to_string(domain) + " is outside 0.." + std::to_string(kMaxDomain));
  }
  return domain;
}

namespace {

/// Fast DDS reads configuration from the working directory and the environment the first time
/// its factory runs. A FAIS process must get exactly the profile it was given, so turn both off.
void neutralise_hidden_configuration() {
  ::setenv("SKIP_DEFAULT_XML_FILE", "1", 1);
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  ::unsetenv("FASTDDS_DEFAULT_PROFILES_FILE");
  ::unsetenv("FASTDDS_ENVIRONMENT_FILE");
  ::unsetenv("ROS_DISCOVERY_SERVER");
}

/// Loads each profile file once per process (Fast DDS keeps profiles globally).
void load_profile_file(const std::filesystem::path& file) {
  static std::mutex mutex;
  static std::set<std::string> loaded;
  std::lock_guard lock(mutex);
  const std::string path = std::filesystem::absolute(file).lexically_normal().string();
  if (loaded.contains(path)) return;
  if (!std::filesystem::is_regular_file(file)) throw InputError(path + ": QoS profile file not found");
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(path) != ReturnCode_t::RETCODE_OK) {
    throw InputError(path + ": not a valid Fast DDS profile file (see Fast DDS's log line above)");
  }
  loaded.insert(path);
}

/// Drops a seeded share of user DATA submessages, each (writer, sequence number) at most once:
/// Fast DDS's own percentages drop deterministically and, because a repair datagram packs many
/// DATA, can drop the same repair forever and stall a reliable writer (toolchain.md section 6, G10).
class DropOnce final : public TransportFaults {
public:
  DropOnce(int percent, std::uint64_t seed) : percent_(percent), rng_(seed) {}

  /// The filter: true drops the submessage. `msg.pos` is at the DATA body: extraFlags(2),
  /// octetsToInlineQos(2), readerId(4), writerId(4), writerSN high(4) low(4) (RTPS 2.3 9.4.5.3).
  bool drop(const eprosima::fastrtps::rtps::CDRMessage_t& msg) {
    if (msg.pos + 20 > msg.length) return false;
    const std::uint8_t* b = msg.buffer + msg.pos;
    const std::uint32_t writer = std::uint32_t{b[8]} << 24 | std::uint32_t{b[9]} << 16 | std::uint32_t{b[10]} << 8 | b[11];
    // Built-in (discovery) writers have entity kinds 0xc2/0xc3; only user data is dropped.
    if ((writer & 0xc0u) == 0xc0u) return false;
    std::uint32_t low = 0;
    std::memcpy(&low, b + 16, 4);
    if (msg.msg_endian == eprosima::fastrtps::rtps::BIGEND) low = __builtin_bswap32(low);
    std::lock_guard lock(mutex_);
    ++counts_.data_sent;
    const auto key = std::make_pair(writer, low);
    if (dropped_once_.contains(key)) return false;
    if (std::uniform_int_distribution<int>(0, 99)(rng_) >= percent_) return false;
    dropped_once_.insert(key);
    ++counts_.dropped;
    return true;
  }
  TransportDrops counts() const override {
    std::lock_guard lock(mutex_);
    return counts_;
  }

private:
  int percent_;
  mutable std::mutex mutex_;
  std::mt19937_64 rng_;
  std::set<std::pair<std::uint32_t, std::uint32_t>> dropped_once_;
  TransportDrops counts_;
};

/// "ADDRESS:PORT" as a UDPv4 locator, or InputError.
eprosima::fastrtps::rtps::Locator_t server_locator(const std::string& text) {
  using eprosima::fastrtps::rtps::IPLocator;
  const auto colon = text.rfind(':');
  const std::string fault = "--discovery-server: '" + text + "' is not ADDRESS:PORT (e.g. 10.250.1.1:11811)";
  if (colon == std::string::npos || colon == 0) throw InputError(fault);
  const std::string address = text.substr(0, colon);
  char* end = nullptr;
  const long port = std::strtol(text.c_str() + colon + 1, &end, 10);
  if (*end != '\0' || port < 1 || port > 65535 || !IPLocator::isIPv4(address)) throw InputError(fault);
  eprosima::fastrtps::rtps::Locator_t locator;
  locator.kind = LOCATOR_KIND_UDPv4;
  IPLocator::setIPv4(locator, address);
  IPLocator::setPhysicalPort(locator, static_cast<std::uint16_t>(port));
  return locator;
}

/// The hubs of a run in the order they take the free ids (pick_seats): on a domain nobody else
/// uses here, the seats are default_seats().
constexpr std::string_view kHubs[] = {"gis", "kernel", "firesim", "fais_run"};
/// The participant names of agents: they announce to the gis's and the kernel's seats only.
constexpr std::string_view kLeaves[] = {"scripted_agent", "brigade", "station"};
/// Participant ids a domain has room for: 7400 + 250 d + 11 + 2 id stays below the next domain.
constexpr int kMaxParticipantId = 119;

/// Ids taken by participants of this process: Fast DDS refuses a second participant with an id
/// it already gave out here (tests make several), while between processes it moves a taken
/// port on to the next free id by itself (port mutation).
int claim_participant_id(int wanted) {
  static std::mutex mutex;
  static std::set<int> taken;
  std::lock_guard lock(mutex);
  while (taken.contains(wanted)) ++wanted;
  taken.insert(wanted);
  return wanted;
}

}  // namespace

HubSeats default_seats() {
  // Seat i for the i-th hub, in kHubs' order (the order pick_seats takes them).
  HubSeats seats;
  int id = 0;
  for (const std::string_view hub : kHubs) seats.emplace(std::string(hub), id++);
  return seats;
}

std::string seats_text(const HubSeats& seats) {
  std::string out;
  for (const auto& [hub, id] : seats) out += (out.empty() ? "" : ",") + hub + "=" + std::to_string(id);
  return out;
}

HubSeats parse_seats(const std::string& text) {
  const std::string fault = "--seats: '" + text + "' is not HUB=ID,... for each of fais_run, gis, kernel, firesim (ids 0.." +
                            std::to_string(kMaxParticipantId) + ", each once)";
  HubSeats seats;
  std::set<int> ids;
  std::istringstream in(text);
  for (std::string item; std::getline(in, item, ',');) {
    const auto equals = item.find('=');
    if (equals == std::string::npos) throw InputError(fault);
    const std::string hub = item.substr(0, equals);
    char* end = nullptr;
    const long id = std::strtol(item.c_str() + equals + 1, &end, 10);
    if (std::find(std::begin(kHubs), std::end(kHubs), hub) == std::end(kHubs)) throw InputError(fault + ": no hub '" + hub + "'");
    if (equals + 1 == item.size() || *end != '\0' || id < 0 || id > kMaxParticipantId) throw InputError(fault + ": " + item);
    if (!seats.emplace(hub, static_cast<int>(id)).second || !ids.insert(static_cast<int>(id)).second) throw InputError(fault + ": " + item + " twice");
  }
  if (seats.size() != std::size(kHubs)) throw InputError(fault);
  return seats;
}

Seat seat_of(const std::string& name, const HubSeats& seats, bool kernel_only) {
  int highest_hub = -1;
  for (const auto& [hub, id] : seats) highest_hub = std::max(highest_hub, id);
  if (const auto it = seats.find(name); it != seats.end()) {
    // A hub announces to the low ids, where the others and the tools usually sit, and by port to
    // each other hub that sits above them.
    Seat seat{it->second, kFirstLeafId, false, true, {}};
    for (const auto& [hub, id] : seats) {
      if (hub != name && id >= kFirstLeafId) seat.peers.push_back(id);
    }
    return seat;
  }
  if (std::find(std::begin(kLeaves), std::end(kLeaves), name) != std::end(kLeaves)) {
    // Above every hub, so that an agent's id never pushes a hub that starts after it off its seat.
    Seat seat{std::max(kFirstLeafId, highest_hub + 1), 0, true, false, {}};
    if (!kernel_only) seat.peers.push_back(seats.at("gis"));
    seat.peers.push_back(seats.at("kernel"));
    return seat;
  }
  return Seat{kFirstToolId, 0, false, false, {}};
}

std::uint32_t unicast_port(const dds::DomainParticipantQos& qos, int domain, int participant_id, bool discovery) {
  const auto& port = qos.wire_protocol().port;
  return port.portBase + port.domainIDGain * static_cast<std::uint32_t>(domain) + (discovery ? port.offsetd1 : port.offsetd3) +
         port.participantIDGain * static_cast<std::uint32_t>(participant_id);
}

namespace {

/// The participant profile of `options`, loaded with Fast DDS's hidden configuration off.
dds::DomainParticipantQos profile_qos(const ParticipantOptions& options) {
  neutralise_hidden_configuration();
  load_profile_file(options.qos_file);
  dds::DomainParticipantQos qos;
  if (dds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(options.profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw InputError(options.qos_file.string() + ": no participant profile '" + options.profile + "'");
  }
  return qos;
}

}  // namespace

bool udp_port_free(std::uint32_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) throw TransportError("cannot open a UDP socket to look for free participant ids");
  sockaddr_in address{};
  address.sin_family = AF_INET;
  address.sin_addr.s_addr = htonl(INADDR_ANY);
  address.sin_port = htons(static_cast<std::uint16_t>(port));
  const bool free = ::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0;
  ::close(fd);
  return free;
}

std::optional<std::uint32_t> taken_port(const dds::DomainParticipantQos& qos, int domain, int participant_id) {
  for (const bool discovery : {true, false}) {
    const std::uint32_t port = unicast_port(qos, domain, participant_id, discovery);
    if (!udp_port_free(port)) return port;
  }
  return std::nullopt;
}

HubSeats pick_seats(const ParticipantOptions& options) {
  const dds::DomainParticipantQos qos = profile_qos(options);
  HubSeats seats;
  int id = 0;
  for (const std::string_view hub : kHubs) {
    while (id <= kMaxParticipantId && taken_port(qos, options.domain, id)) ++id;
    if (id > kMaxParticipantId) {
      throw TransportError("no free participant id left on DDS domain " + std::to_string(options.domain) +
                           " on this host for the run's " + std::string(hub) + "; choose another --domain");
    }
    seats.emplace(std::string(hub), id++);
  }
  return seats;
}

dds::DomainParticipantQos participant_qos(const ParticipantOptions& options, std::shared_ptr<TransportFaults>* faults) {
  dds::DomainParticipantQos qos = profile_qos(options);
  // The built-in transports send multicast discovery out of every interface; a FAIS profile
  // must name its transports (launch/qos/localhost.xml, or an opt-in LAN profile).
  if (qos.transport().use_builtin_transports) {
    throw InputError(options.qos_file.string() + ": profile '" + options.profile +
                     "' uses Fast DDS's built-in transports; set <useBuiltinTransports>false</useBuiltinTransports> "
                     "and name the transports");
  }
  if (options.drop_data_percent < 0 || options.drop_data_percent > 100) {
    throw InputError("--drop-data: " + std::to_string(options.drop_data_percent) + " is outside 0..100");
  }

  auto& transports = qos.transport().user_transports;
  // Agents talk over UDP: a participant's shared-memory transport costs ~50 ms of CPU at start
  // (kobe, 10 scripted agents: 86-114 ms from exec to joining the kernel with it, 56-67 ms
  // without), which a full team pays 60 to 100 times on 2 cores, while an agent's per-cycle
  // traffic (its own sense, its command) is a few kB that loopback UDP carries as fast.
  const Seat seat = seat_of(options.name, options.seats.value_or(default_seats()), options.kernel_only);
  if (options.udp_only || options.drop_data_percent > 0 || seat.leaf) {
    std::erase_if(transports, [](const auto& t) { return dynamic_cast<rtps::SharedMemTransportDescriptor*>(t.get()) != nullptr; });
  }
  if (options.drop_data_percent > 0) {
    // The lossy transport replaces each UDPv4 transport, keeping what restricts it (the
    // whitelist above all: the loopback rule holds for lossy processes too).
    auto drop = std::make_shared<DropOnce>(options.drop_data_percent, options.drop_seed);
    bool replaced = false;
    for (auto& t : transports) {
      const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t.get());
      if (udp == nullptr) continue;
      auto lossy = std::make_shared<rtps::test_UDPv4TransportDescriptor>();
      lossy->interfaceWhiteList = udp->interfaceWhiteList;
      lossy->maxInitialPeersRange = udp->maxInitialPeersRange;
      lossy->maxMessageSize = udp->maxMessageSize;
      lossy->sendBufferSize = udp->sendBufferSize;
      lossy->receiveBufferSize = udp->receiveBufferSize;
      lossy->TTL = udp->TTL;
      lossy->drop_data_messages_filter_ = [drop](eprosima::fastrtps::rtps::CDRMessage_t& msg) { return drop->drop(msg); };
      t = lossy;
      replaced = true;
    }
    if (!replaced) throw InputError(options.qos_file.string() + ": --drop-data needs a UDPv4 transport in profile '" + options.profile + "'");
    if (faults != nullptr) *faults = drop;
  }
  if (transports.empty()) {
    throw InputError(options.qos_file.string() + ": profile '" + options.profile + "' has no transport left without shared memory");
  }

  // Discovery at the scale of a team (issue 11): with unicast discovery every participant
  // announces itself to the ports of the first maxInitialPeersRange ids, and in SIMPLE discovery
  // every participant that learns of a new one re-sends its own announcement to all it knows, so
  // 60 agents that all find one another cost O(N^3) datagrams (kobe, 60 agents: 2.4 million in
  // 36 s, 29 s to the first cycle). Agents never talk to one another over DDS (what they say goes
  // through the kernel), so an agent announces itself only to the gis's and the kernel's seats,
  // and those learn of it from that (they announce only to ids 0-7 and each other: see Seat).
  // Tools announce to every id, and every agent answers a tool.
  auto& builtin = qos.wire_protocol().builtin;
  if (seat.participant_id >= 0) qos.wire_protocol().participant_id = claim_participant_id(seat.participant_id);
  // Room for a full team's ids when they move on from taken ports (default 100 tries).
  builtin.mutation_tries = 250;
  if (options.discovery_server.empty() && !builtin.initialPeersList.empty()) {
    // The peers by port, on the address of the profile's first initial peer (127.0.0.1 here).
    const eprosima::fastrtps::rtps::Locator_t address = *builtin.initialPeersList.begin();
    auto by_port = [&](int id) {
      eprosima::fastrtps::rtps::Locator_t peer = address;
      peer.port = unicast_port(qos, options.domain, id, true);
      return peer;
    };
    if (seat.leaf) builtin.initialPeersList.clear();
    for (const int id : seat.peers) builtin.initialPeersList.push_back(by_port(id));
  }
  if (seat.announce_to > 0 && options.discovery_server.empty()) {
    // A copy: the descriptor is shared with the loaded profile.
    auto narrowed = [&](const auto& descriptor) {
      auto copy = std::make_shared<std::decay_t<decltype(descriptor)>>(descriptor);
      copy->maxInitialPeersRange = std::min<std::uint32_t>(static_cast<std::uint32_t>(seat.announce_to), descriptor.maxInitialPeersRange);
      return copy;
    };
    for (auto& t : transports) {
      if (const auto* udp = dynamic_cast<const rtps::UDPv4TransportDescriptor*>(t.get())) t = narrowed(*udp);
      else if (const auto* lossy = dynamic_cast<const rtps::test_UDPv4TransportDescriptor*>(t.get())) t = narrowed(*lossy);
    }
  }
  if (!options.serve_discovery.empty()) {
    // This participant is the run's discovery server (fais run --discovery hosted), with the
    // prefix clients expect of `fast-discovery-server -i 0`, listening where they are told.
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::SERVER;
    std::istringstream prefix("44.53.00.5f.45.50.52.4f.53.49.4d.41");
    prefix >> qos.wire_protocol().prefix;
    qos.wire_protocol().builtin.metatrafficUnicastLocatorList.clear();
    qos.wire_protocol().builtin.metatrafficUnicastLocatorList.push_back(server_locator(options.serve_discovery));
    qos.wire_protocol().builtin.initialPeersList.clear();
    qos.wire_protocol().participant_id = -1;
  } else if (!options.discovery_server.empty()) {
    // fast-discovery-server -i 0 has this well-known GUID prefix (toolchain.md section 7).
    auto& discovery = qos.wire_protocol().builtin.discovery_config;
    discovery.discoveryProtocol = eprosima::fastrtps::rtps::DiscoveryProtocol_t::CLIENT;
    eprosima::fastrtps::rtps::RemoteServerAttributes server;
    server.ReadguidPrefix("44.53.00.5f.45.50.52.4f.53.49.4d.41");
    server.metatrafficUnicastLocatorList.push_back(server_locator(options.discovery_server));
    discovery.m_DiscoveryServers.push_back(server);
    qos.wire_protocol().builtin.initialPeersList.clear();
  }
  if (options.flow_bytes < 0 || options.flow_period_ms < 0 || (options.flow_bytes > 0) != (options.flow_period_ms > 0) ||
      options.flow_bytes > std::numeric_limits<std::int32_t>::max()) {
    throw InputError("--flow-limit: " + std::to_string(options.flow_bytes) + " bytes per " + std::to_string(options.flow_period_ms) +
                     " ms is not a limit (both positive, bytes below 2^31)");
  }
  if (options.flow_bytes > 0) {
    // Built in code: Fast DDS 2.9 cannot declare flow controllers in XML, and its participant-level
    // <throughputController> aborts with async writers (toolchain.md section 5, G3).
    auto controller = std::make_shared<rtps::FlowControllerDescriptor>();
    controller->name = kBudgetFlowController;
    controller->max_bytes_per_period = static_cast<std::int32_t>(options.flow_bytes);
    controller->period_ms = static_cast<std::uint64_t>(options.flow_period_ms);
    controller->scheduler = rtps::FlowControllerSchedulerPolicy::FIFO;
    qos.flow_controllers().push_back(controller);
  }
  qos.name(options.name.empty() ? std::string("fais") : options.name);
  return qos;
}

}  // namespace fais::transport
