#pragma once
// A DDS domain participant made from an XML profile file that is loaded explicitly. No Fast DDS
// header here: processes include this without paying for the DDS headers (G17).

#include <filesystem>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace fais::transport {

namespace detail {
class ParticipantImpl;
}

/// The loopback-only profile file of this source tree (launch/qos/localhost.xml), the default of
/// every process's --qos flag.
std::filesystem::path default_qos_file();

/// The DDS domain of a run: `requested` (a --domain flag) if given, else $FAIS_DOMAIN, else
/// 1 + pid % 200, so that parallel test runs never share a domain. Throws fais::InputError when
/// the value is outside 0..232 (Fast DDS port arithmetic caps domain ids).
int domain_for_run(std::optional<int> requested = std::nullopt);

/// The first participant id of a leaf (see Seat); ids below it are the hubs' and the tools'.
inline constexpr int kFirstLeafId = 8;
/// The first participant id of a process without a seat (tools, tests): above the default hubs'
/// ids, so that a tool started before the gis or the kernel rarely takes a hub's id.
inline constexpr int kFirstToolId = 4;

/// The participant id each hub of a run sits at: "gis", "kernel", "firesim" and "fais_run" (the
/// launcher). Agents announce themselves to the gis's and the kernel's seats only (see Seat), so
/// these must be where the hubs really are, whatever else runs on the domain on this host: fais
/// run picks them among the ids free when it starts (pick_seats) and hands them to every process
/// it starts (--seats). Another vendor's participant, or any Fast DDS or ROS 2 program with
/// default settings, takes the lowest free id of a domain; with fixed seats the hubs then moved
/// up by port mutation and agents announced to the stranger and never found the kernel (issue 24).
using HubSeats = std::map<std::string, int>;
struct ParticipantOptions;
/// gis 0, kernel 1, firesim 2, fais_run 3: the seats of a process given no --seats.
HubSeats default_seats();
/// "fais_run=3,firesim=2,gis=0,kernel=1": the text of --seats.
std::string seats_text(const HubSeats& seats);
/// The seats from their text; fais::InputError naming --seats and the fault (an unknown hub, a
/// missing one, an id outside 0..119, an id twice).
HubSeats parse_seats(const std::string& text);
/// Seats for a run on `options.domain` with `options.qos_file`'s ports: the hubs take, in the
/// order gis, kernel, firesim, fais_run (default_seats() on a domain nobody else uses here), the
/// lowest participant ids whose two unicast ports (its discovery and its user traffic) nothing on
/// this host binds now. Microseconds: one bind each.
HubSeats pick_seats(const ParticipantOptions& options);

/// Where a process sits in discovery, by its participant name (participant_qos.cpp): the gis,
/// the kernel, firesim and fais_run sit at their HubSeats ids and announce only to ids below
/// kFirstLeafId (and to each other's seats when those are higher); agents (scripted_agent,
/// brigade, station) start at the first id above every hub's and kFirstLeafId - 1 and announce
/// only to the gis's and the kernel's seats, by their ports. So agents never discover one
/// another, nor the processes that never talk to them (they share nothing over DDS), and a
/// newcomer costs O(1) announcements, not O(N). The gis and the kernel learn of each agent from
/// its own announcements (every second, so also after a hub restarts): announcing to the agents'
/// ids as well doubled every announcement an agent received, since Fast DDS 2.9 re-sends a
/// participant's DATA(p) to all it knows and to all its initial peers on each discovery (kobe, 60
/// agents: 97k heartbeats to agents before cycle 1 and 6-7.8 s to cycle 1; announcing below id
/// 8: 32k and 3.8-5.3 s). Everything else (tools, tests) takes the first free id from
/// kFirstToolId and announces to every id, as the profile says. Only the profile's unicast
/// initial peers are changed; a discovery server or multicast is unchanged. Agents also leave
/// shared memory out (participant_qos.cpp says why).
struct Seat {
  int participant_id = -1;  ///< the id asked for (the next free one above it if taken); -1: Fast DDS's pick
  int announce_to = 0;      ///< announce to ids 0..announce_to-1; 0: the profile's range (leaves: see `peers`)
  bool leaf = false;        ///< an agent
  bool hub = false;         ///< one of HubSeats: it must sit at participant_id (Participant checks)
  std::vector<int> peers;   ///< ids announced to by port, beside the range (a leaf: only these)
};
/// The seat of a participant called `name` in a run with `seats`; `kernel_only`: a forked agent
/// announces to the kernel alone (ParticipantOptions::kernel_only).
Seat seat_of(const std::string& name, const HubSeats& seats = default_seats(), bool kernel_only = false);

/// How to make a participant.
struct ParticipantOptions {
  std::filesystem::path qos_file = default_qos_file(); ///< XML profiles, loaded explicitly
  std::string profile = "fais_participant";            ///< participant profile in qos_file
  int domain = 0;
  std::string name;                                    ///< participant name, e.g. "gis"
  /// Leave the profile's shared-memory transports out: a process restarted after SIGKILL is deaf
  /// over Fast DDS 2.9's SHM in some runs (issue 3 note), and tshark sees only UDP (G12).
  bool udp_only = false;
  /// "ADDRESS:PORT" of a Fast DDS discovery server (fast-discovery-server -i 0): discover peers
  /// through it instead of the profile's own discovery. Empty: the profile's discovery.
  std::string discovery_server;
  /// "ADDRESS:PORT": be the discovery server there yourself (the well-known prefix of
  /// fast-discovery-server -i 0), for the clients given discovery_server = the same. fais run
  /// --discovery hosted. Empty: not a server.
  std::string serve_discovery;
  /// Share of this participant's user DATA submessages its transport drops on send, 0..100:
  /// Fast DDS's test UDPv4 transport with a seeded filter that drops each sample at most once,
  /// so reliable topics recover and best-effort ones lose (toolchain.md section 6). Implies UDP only.
  int drop_data_percent = 0;
  std::uint64_t drop_seed = 1;                          ///< seed of the drop draws
  /// A Fast DDS flow controller on this participant's budgeted writers (agent/command: what an
  /// agent says rides on its commands): at most `flow_bytes` per `flow_period_ms`, so a runaway
  /// agent cannot flood the network. 0: none. The kernel still applies the exact per-cycle
  /// message budget of comms.cfg; this is the transport's bound (issue 5).
  std::int64_t flow_bytes = 0;
  std::int64_t flow_period_ms = 0;
  /// An agent forked with the map (fork_server.hpp) announces itself to the kernel's id only: it
  /// needs nothing from the gis (the kernel's connect reply carries the world's digest), and
  /// every participant it discovers sends it discovery traffic for as long as others join
  /// (kobe with 60: 11 000 of the gis's heartbeats at the start). Ignored with discovery_server.
  bool kernel_only = false;
  /// The run's hub seats (--seats, set by fais run and fais node). Given, a hub must take its
  /// seat or its participant throws TransportError saying so (agents would announce to whoever
  /// took it); not given, default_seats() and a hub that is moved on keeps running (a process
  /// started by hand, a test).
  std::optional<HubSeats> seats;
};

/// What the lossy test transport of a participant did (drop_data_percent > 0).
struct TransportDrops {
  std::uint64_t data_sent = 0;  ///< user DATA submessages offered to the transport, repairs included
  std::uint64_t dropped = 0;    ///< of which dropped
};

/// A writer someone else announced, as discovery saw it.
struct DiscoveredWriter {
  std::string topic;
  std::string type_name;
  bool announces_type_information = false; ///< XTypes TypeInformation in SEDP (G13: we must not)
};

/// One DDS domain participant with one publisher and one subscriber.
///
/// The constructor neutralises Fast DDS's hidden configuration before the factory first runs: it
/// sets SKIP_DEFAULT_XML_FILE=1 and unsets FASTRTPS_DEFAULT_PROFILES_FILE, FASTDDS_ENVIRONMENT_FILE
/// and ROS_DISCOVERY_SERVER, so neither ./DEFAULT_FASTRTPS_PROFILES.xml nor the environment can
/// change transports or discovery (STYLE pitfall 5, G4). It then loads `qos_file` and refuses a
/// profile that uses the built-in transports (they send multicast on every interface, G2).
/// Writers and readers must be destroyed before their participant. Thread-safe.
/// Throws fais::TransportError on failure, fais::InputError when the profile file is unusable.
class Participant {
public:
  explicit Participant(const ParticipantOptions& options);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  /// The domain id this participant joined.
  int domain() const;
  /// The participant's name.
  const std::string& name() const;
  /// Writers of other participants discovered so far.
  std::vector<DiscoveredWriter> discovered_writers() const;
  /// This participant's GUID prefix as text (what Origin::participant shows to others).
  std::string guid_prefix() const;
  /// Called on a DDS thread with the GUID prefix of every participant that left the domain or
  /// whose lease expired (a killed process: within the profile's leaseDuration). Must not block.
  void on_participant_lost(std::function<void(const std::string& participant)> callback);
  /// The lossy transport's counts, or nullopt when drop_data_percent was 0.
  std::optional<TransportDrops> transport_drops() const;

  /// For Writer/Reader only.
  detail::ParticipantImpl& impl() { return *impl_; }

private:
  std::unique_ptr<detail::ParticipantImpl> impl_;
};

}  // namespace fais::transport
