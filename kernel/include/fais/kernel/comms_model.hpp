#pragma once
// The kernel's communication model: RoboCup Rescue's ChannelCommunicationModel (rcrs-model.md 4,
// rescuecore2/standard/kernel/comms/*) as pure C++, with every message given a recorded fate.

#include <array>
#include <cstddef>
#include <cstdint>
#include <random>
#include <set>
#include <string_view>
#include <vector>

#include "fais/core/config.hpp"
#include "fais/core/geometry.hpp"
#include "fais/core/world.hpp"

namespace fais::kernel {

/// The two channel kinds of the server (`comms.channels.<i>.type`).
enum class ChannelType { kVoice, kRadio };

/// One noise stage: `use` says whether it exists (and so whether it draws at all), `p` is its
/// probability in 0..1.
struct NoiseStage {
  bool use = false;
  double p = 0.0;
  friend bool operator==(const NoiseStage&, const NoiseStage&) = default;
};

/// A chain of noise stages, applied in the server's ChainedNoise order failure -> dropout -> static.
/// Keys: `comms.channels.<i>.noise.<input|output>.<failure|dropout|static>.{use,p}`.
struct NoiseConfig {
  NoiseStage failure;      ///< removes the message
  NoiseStage dropout;      ///< empties the message (0 bytes)
  NoiseStage static_flip;  ///< the cfg's `static`: flips each bit independently
  friend bool operator==(const NoiseConfig&, const NoiseConfig&) = default;
};

/// One channel; channel i is `CommsConfig::channels[i]`. Voice uses range_mm, max_message_bytes and
/// max_messages (`.range`, `.messages.size`, `.messages.max`); radio uses bandwidth_bytes
/// (`.bandwidth`, bytes per channel per cycle).
struct ChannelConfig {
  ChannelType type = ChannelType::kRadio;
  std::int64_t range_mm = 0;
  std::int64_t max_message_bytes = 0;
  std::int64_t max_messages = 0;
  std::int64_t bandwidth_bytes = 0;
  NoiseConfig input;   ///< applied once, when the message is pushed
  NoiseConfig output;  ///< applied once per receiver
  friend bool operator==(const ChannelConfig&, const ChannelConfig&) = default;
};

/// The whole model's configuration.
/// Keys: `comms.channels.count`, `comms.channels.max.platoon` (default 1),
/// `comms.channels.max.centre` (default 2) and the per-channel keys of ChannelConfig/NoiseConfig.
struct CommsConfig {
  std::vector<ChannelConfig> channels;
  std::int64_t max_platoon = 1;  ///< channels a fire brigade (or other platoon) may subscribe to
  std::int64_t max_centre = 2;   ///< channels a fire station (or other centre) may subscribe to

  /// Parses and validates the keys above. Throws fais::InputError "<file>:<line>: <key>: <fault>"
  /// for a missing count, type, range, size, max or bandwidth, an unknown type, a negative value, a
  /// used noise stage without p, or a probability outside 0..1. A missing key is reported at the
  /// line that declared its channel (`.type`), or at the first file read.
  static CommsConfig from(const fais::Config& config);
  friend bool operator==(const CommsConfig&, const CommsConfig&) = default;
};

/// An agent as the model sees it this cycle: its id, whether it is a centre (fire station), and
/// its position in mm (voice range is measured between positions).
struct Speaker {
  EntityId id = 0;
  bool centre = false;
  Point location;
};

/// One AKSpeak: what `sender` said on `channel` this cycle.
struct Utterance {
  EntityId sender = 0;
  int channel = 0;
  std::vector<std::uint8_t> payload;
};

/// One message handed to one receiver, to be delivered by the kernel in the next cycle.
struct Delivery {
  EntityId receiver = 0;
  EntityId sender = 0;
  int channel = 0;
  std::vector<std::uint8_t> payload;  ///< after input and output noise; empty after a dropout
  std::size_t message = 0;            ///< index into CycleOutcome::messages
  friend bool operator==(const Delivery&, const Delivery&) = default;
};

/// What became of a message as a whole. Only kDelivered and kDeliveredEmptyInputDropout reach
/// receivers; what each receiver got then is an OutputFate.
enum class MessageFate {
  kDelivered,                    ///< accepted by its channel and handed to every receiver
  kDeliveredEmptyInputDropout,   ///< accepted, but input dropout emptied it
  kDroppedUnknownSender,         ///< the sender is not among this cycle's agents
  kDroppedUnknownChannel,        ///< no such channel id
  kDroppedEmpty,                 ///< 0 bytes (the server rejects an empty AKSpeak)
  kDroppedInputFailure,          ///< input failure noise removed it
  kDroppedCentreVoice,           ///< a centre spoke on a voice channel
  kDroppedTooMany,               ///< more than messages.max voice messages this cycle
  kDroppedOversize,              ///< more than messages.size bytes on voice
  kDroppedBandwidth,             ///< the radio channel's bandwidth was used up
};
inline constexpr std::size_t kMessageFateCount = 10;

/// What one receiver got of an accepted message.
enum class OutputFate {
  kDelivered,      ///< delivered (possibly with bits flipped by static noise)
  kOutputFailure,  ///< output failure noise removed it for this receiver
  kOutputDropout,  ///< delivered empty: output dropout noise
};
inline constexpr std::size_t kOutputFateCount = 3;

/// Stable snake_case names for the run record, e.g. "dropped_bandwidth".
std::string_view to_string(MessageFate fate);
/// Stable snake_case names for the run record, e.g. "output_dropout".
std::string_view to_string(OutputFate fate);
/// True for every kDropped* fate.
bool is_dropped(MessageFate fate);

/// The record of one utterance.
struct MessageRecord {
  EntityId sender = 0;
  int channel = 0;
  int utterance = 0;            ///< position among this sender's utterances this cycle
  std::size_t input_index = 0;  ///< position in the vector given to process()
  std::size_t bytes = 0;        ///< original size
  MessageFate fate = MessageFate::kDelivered;
  int input_bits_flipped = 0;   ///< by input static noise (also when later dropped)
  int receivers = 0;            ///< receivers output noise was applied for
  friend bool operator==(const MessageRecord&, const MessageRecord&) = default;
};

/// The record of one receiver of one accepted message.
struct ReceiverRecord {
  std::size_t message = 0;  ///< index into CycleOutcome::messages
  EntityId receiver = 0;
  OutputFate fate = OutputFate::kDelivered;
  int bits_flipped = 0;     ///< by output static noise
  friend bool operator==(const ReceiverRecord&, const ReceiverRecord&) = default;
};

/// Everything one cycle of speech produced.
struct CycleOutcome {
  int cycle = 0;          ///< the cycle the messages were spoken in
  int deliver_cycle = 0;  ///< cycle + 1: when the kernel hands the deliveries out
  std::vector<Delivery> deliveries;       ///< sorted by receiver, sender, channel, then message
  std::vector<MessageRecord> messages;    ///< canonical order: sender id, then utterance
  std::vector<ReceiverRecord> receivers;  ///< processing order: message, then receiver id
  std::array<int, kMessageFateCount> message_counts{};
  std::array<int, kOutputFateCount> output_counts{};
  std::uint64_t draws = 0;                ///< unit draws taken from the RNG this cycle

  /// How many messages ended with `fate`.
  int count(MessageFate fate) const { return message_counts[static_cast<std::size_t>(fate)]; }
  /// How many receiver records ended with `fate`.
  int count(OutputFate fate) const { return output_counts[static_cast<std::size_t>(fate)]; }
};

/// Why a subscription request was taken or ignored.
enum class SubscribeFate {
  kAccepted,         ///< old subscriptions replaced by the known requested channels
  kRejectedTooMany,  ///< more channels than max.platoon/max.centre: ignored, old ones kept
};
/// Stable snake_case names for the run record.
std::string_view to_string(SubscribeFate fate);

/// The result of one AKSubscribe.
struct SubscribeOutcome {
  SubscribeFate fate = SubscribeFate::kAccepted;
  std::int64_t allowed = 0;          ///< the limit that applied
  std::vector<int> subscribed;       ///< the agent's channels afterwards, ascending
  std::vector<int> skipped_unknown;  ///< requested ids that are no channel (accepted requests only)
};

/// One uniform draw in [0, 1) from the model's generator: the top 53 bits of one mt19937_64
/// output, times 2^-53 (portable, unlike std::uniform_real_distribution). A noise stage fires
/// when draw < p. Public so that the kernel's record and the tests can replay the model's draws.
double draw_unit(std::mt19937_64& rng);

/// The channel communication model. Owned and called by the kernel's step thread only (not
/// thread-safe). Reads no config itself: build it from CommsConfig::from.
///
/// Each process() call is one cycle: per-cycle voice counts and radio bandwidth restart. Messages
/// are handled in canonical order (sender id, then that sender's utterance order), so the
/// outcome does not depend on how the commands arrived. Per message:
///  1. unknown sender, unknown channel, empty -> dropped, no draws;
///  2. input noise (the server applies it before the channel's own checks);
///  3. radio: the original size is added to the channel's used bandwidth even when input noise
///     removed the message; a surviving message is dropped while used > bandwidth;
///     voice: a removed message does not count; then centre sender, too many (count >= max),
///     oversize (original size > messages.size) are dropped; an accepted one counts;
///  4. receivers, ascending id: radio subscribers (sender too if subscribed); for voice every
///     non-centre agent whose truncated distance to the sender is <= range (sender too);
///     output noise per receiver.
/// RNG draw order (one draw_unit each): per noise chain, failure (if used), then dropout (if used
/// and not failed), then static (if used and not failed) 8 draws per byte, byte order, bit 0 first.
class CommsModel {
public:
  /// @param seed seeds the single std::mt19937_64 shared by every channel and stage.
  /// Throws std::invalid_argument for a hand-built config with a negative limit or a p outside 0..1.
  CommsModel(CommsConfig config, std::uint64_t seed);

  /// AKSubscribe: over the agent's limit the request is ignored (old subscriptions kept);
  /// otherwise the agent leaves every channel and joins the requested ones, unknown ids skipped.
  /// Duplicates and unknown ids count towards the limit, as in the server. Draws nothing.
  SubscribeOutcome subscribe(EntityId agent, bool centre, const std::vector<int>& channels);

  /// The channels `agent` is subscribed to, ascending.
  std::vector<int> subscriptions(EntityId agent) const;

  /// Runs one cycle of speech. `agents` are all agents with their positions this cycle; a
  /// subscriber missing from it still gets radio messages (subscriptions outlive cycles).
  CycleOutcome process(int cycle, std::vector<Utterance> utterances, const std::vector<Speaker>& agents);

  /// The configuration in use (for the kernel's startup log).
  const CommsConfig& config() const { return config_; }

private:
  struct Applied {
    bool removed = false;
    bool emptied = false;
    int bits_flipped = 0;
  };
  Applied apply_noise(const NoiseConfig& noise, std::vector<std::uint8_t>& payload, std::uint64_t& draws);

  CommsConfig config_;
  std::mt19937_64 rng_;
  std::vector<std::set<EntityId>> subscribers_;  ///< per channel
};

}  // namespace fais::kernel
