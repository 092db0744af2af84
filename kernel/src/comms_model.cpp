#include "fais/kernel/comms_model.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>
#include <string>
#include <tuple>
#include <unordered_map>
#include <utility>

#include "fais/core/error.hpp"

namespace fais::kernel {
namespace {

const std::string kPrefix = "comms.channels.";

/// Reads the comms keys and turns every fault into an InputError at the right file and line.
class KeyReader {
public:
  explicit KeyReader(const fais::Config& config) : config_(config) {}

  /// "file:line" of `key`, else of `anchor` (the line that declared the channel), else the first file.
  std::string where(const std::string& key, const std::string& anchor = {}) const {
    for (const std::string* k : {&key, &anchor}) {
      if (k->empty()) continue;
      if (const auto o = config_.origin(*k)) return o->file + ":" + std::to_string(o->line);
    }
    return config_.files().empty() ? std::string("<comms config>") : config_.files().front();
  }

  [[noreturn]] void fail(const std::string& key, const std::string& fault, const std::string& anchor = {}) const {
    throw fais::InputError(where(key, anchor) + ": " + key + ": " + fault);
  }

  std::int64_t required_int(const std::string& key, const std::string& anchor = {}) const {
    if (!config_.contains(key)) fail(key, "missing", anchor);
    return non_negative(key, config_.get_int(key, 0));
  }

  std::int64_t optional_int(const std::string& key, std::int64_t fallback) const {
    return non_negative(key, config_.get_int(key, fallback));
  }

  NoiseStage stage(const std::string& key) const {
    NoiseStage s;
    s.use = config_.get_bool(key + ".use", false);
    const std::string p_key = key + ".p";
    if (s.use && !config_.contains(p_key)) fail(p_key, "missing (the stage is used)", key + ".use");
    if (config_.contains(p_key)) {
      s.p = config_.get_double(p_key, 0.0);
      // Also checked when unused: a bad probability is a typo waiting to be switched on.
      if (!(s.p >= 0.0 && s.p <= 1.0)) fail(p_key, "probability " + config_.get_string(p_key, "") + " outside 0..1");
    }
    return s;
  }

  NoiseConfig noise(const std::string& key) const {
    return {stage(key + ".failure"), stage(key + ".dropout"), stage(key + ".static")};
  }

  std::string string(const std::string& key) const { return config_.get_string(key, ""); }
  bool contains(const std::string& key) const { return config_.contains(key); }

private:
  std::int64_t non_negative(const std::string& key, std::int64_t v) const {
    if (v < 0) fail(key, "must not be negative, got " + std::to_string(v));
    return v;
  }

  const fais::Config& config_;
};

void check_stage(const NoiseStage& s, std::size_t channel) {
  if (!(s.p >= 0.0 && s.p <= 1.0)) {
    throw std::invalid_argument("comms: channel " + std::to_string(channel) + ": probability outside 0..1");
  }
}

void check(const CommsConfig& c) {
  if (c.max_platoon < 0 || c.max_centre < 0) throw std::invalid_argument("comms: negative subscription limit");
  for (std::size_t i = 0; i < c.channels.size(); ++i) {
    const ChannelConfig& ch = c.channels[i];
    if (ch.range_mm < 0 || ch.max_message_bytes < 0 || ch.max_messages < 0 || ch.bandwidth_bytes < 0) {
      throw std::invalid_argument("comms: channel " + std::to_string(i) + ": negative limit");
    }
    for (const NoiseConfig* n : {&ch.input, &ch.output}) {
      check_stage(n->failure, i);
      check_stage(n->dropout, i);
      check_stage(n->static_flip, i);
    }
  }
}

}  // namespace

CommsConfig CommsConfig::from(const fais::Config& config) {
  const KeyReader keys(config);
  CommsConfig out;
  const std::int64_t count = keys.required_int(kPrefix + "count");
  out.max_platoon = keys.optional_int(kPrefix + "max.platoon", out.max_platoon);
  out.max_centre = keys.optional_int(kPrefix + "max.centre", out.max_centre);
  for (std::int64_t i = 0; i < count; ++i) {
    const std::string base = kPrefix + std::to_string(i);
    const std::string type_key = base + ".type";
    if (!keys.contains(type_key)) keys.fail(type_key, "missing (comms.channels.count is " + std::to_string(count) + ")",
                                            kPrefix + "count");
    ChannelConfig ch;
    const std::string type = keys.string(type_key);
    if (type == "voice") {
      ch.type = ChannelType::kVoice;
      ch.range_mm = keys.required_int(base + ".range", type_key);
      ch.max_message_bytes = keys.required_int(base + ".messages.size", type_key);
      ch.max_messages = keys.required_int(base + ".messages.max", type_key);
    } else if (type == "radio") {
      ch.type = ChannelType::kRadio;
      ch.bandwidth_bytes = keys.required_int(base + ".bandwidth", type_key);
    } else {
      keys.fail(type_key, "unknown channel type '" + type + "' (expected voice or radio)");
    }
    ch.input = keys.noise(base + ".noise.input");
    ch.output = keys.noise(base + ".noise.output");
    out.channels.push_back(ch);
  }
  return out;
}

std::string_view to_string(MessageFate fate) {
  switch (fate) {
    case MessageFate::kDelivered: return "delivered";
    case MessageFate::kDeliveredEmptyInputDropout: return "delivered_empty_input_dropout";
    case MessageFate::kDroppedUnknownSender: return "dropped_unknown_sender";
    case MessageFate::kDroppedUnknownChannel: return "dropped_unknown_channel";
    case MessageFate::kDroppedEmpty: return "dropped_empty";
    case MessageFate::kDroppedInputFailure: return "dropped_input_failure";
    case MessageFate::kDroppedCentreVoice: return "dropped_centre_voice";
    case MessageFate::kDroppedTooMany: return "dropped_too_many";
    case MessageFate::kDroppedOversize: return "dropped_oversize";
    case MessageFate::kDroppedBandwidth: return "dropped_bandwidth";
  }
  return "unknown";
}

std::string_view to_string(OutputFate fate) {
  switch (fate) {
    case OutputFate::kDelivered: return "delivered";
    case OutputFate::kOutputFailure: return "output_failure";
    case OutputFate::kOutputDropout: return "output_dropout";
  }
  return "unknown";
}

std::string_view to_string(SubscribeFate fate) {
  switch (fate) {
    case SubscribeFate::kAccepted: return "accepted";
    case SubscribeFate::kRejectedTooMany: return "rejected_too_many";
  }
  return "unknown";
}

bool is_dropped(MessageFate fate) {
  return fate != MessageFate::kDelivered && fate != MessageFate::kDeliveredEmptyInputDropout;
}

double draw_unit(std::mt19937_64& rng) {
  // 53 bits fill a double's mantissa exactly, so every value is k * 2^-53 with k < 2^53.
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

CommsModel::CommsModel(CommsConfig config, std::uint64_t seed)
    : config_(std::move(config)), rng_(seed), subscribers_(config_.channels.size()) {
  check(config_);
}

SubscribeOutcome CommsModel::subscribe(EntityId agent, bool centre, const std::vector<int>& channels) {
  SubscribeOutcome out;
  out.allowed = centre ? config_.max_centre : config_.max_platoon;
  // The server compares the raw request length (duplicates and unknown ids included).
  if (static_cast<std::int64_t>(channels.size()) > out.allowed) {
    out.fate = SubscribeFate::kRejectedTooMany;
    out.subscribed = subscriptions(agent);
    return out;
  }
  for (auto& members : subscribers_) members.erase(agent);
  for (const int ch : channels) {
    if (ch >= 0 && static_cast<std::size_t>(ch) < subscribers_.size()) {
      subscribers_[static_cast<std::size_t>(ch)].insert(agent);
    } else {
      out.skipped_unknown.push_back(ch);
    }
  }
  out.subscribed = subscriptions(agent);
  return out;
}

std::vector<int> CommsModel::subscriptions(EntityId agent) const {
  std::vector<int> out;
  for (std::size_t ch = 0; ch < subscribers_.size(); ++ch) {
    if (subscribers_[ch].count(agent) != 0) out.push_back(static_cast<int>(ch));
  }
  return out;
}

CommsModel::Applied CommsModel::apply_noise(const NoiseConfig& noise, std::vector<std::uint8_t>& payload,
                                            std::uint64_t& draws) {
  // ChainedNoise: failure -> dropout -> static, stopping once the message is gone. A stage that is
  // not used draws nothing, so switching a stage off changes the stream for everything after it.
  Applied a;
  if (noise.failure.use) {
    ++draws;
    if (draw_unit(rng_) < noise.failure.p) {
      a.removed = true;
      return a;
    }
  }
  if (noise.dropout.use) {
    ++draws;
    if (draw_unit(rng_) < noise.dropout.p) {
      payload.clear();
      a.emptied = true;
    }
  }
  if (noise.static_flip.use) {
    for (std::uint8_t& byte : payload) {
      for (int bit = 0; bit < 8; ++bit) {
        ++draws;
        if (draw_unit(rng_) < noise.static_flip.p) {
          byte = static_cast<std::uint8_t>(byte ^ (1u << bit));
          ++a.bits_flipped;
        }
      }
    }
  }
  return a;
}

CycleOutcome CommsModel::process(int cycle, std::vector<Utterance> utterances, const std::vector<Speaker>& agents) {
  CycleOutcome out;
  out.cycle = cycle;
  out.deliver_cycle = cycle + 1;

  std::unordered_map<EntityId, const Speaker*> by_id;
  for (const Speaker& s : agents) by_id.emplace(s.id, &s);
  // Voice hearers are the platoons (server: FB, AT, PF, civilians), in id order for the draws.
  std::vector<const Speaker*> platoons;
  for (const auto& [id, s] : by_id) {
    if (!s->centre) platoons.push_back(s);
  }
  std::sort(platoons.begin(), platoons.end(), [](const Speaker* a, const Speaker* b) { return a->id < b->id; });

  // Canonical order makes the draws independent of arrival order: by sender, then by the
  // sender's own order (a stable sort keeps it).
  std::vector<std::size_t> order(utterances.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return utterances[a].sender < utterances[b].sender; });

  std::vector<std::int64_t> used_bytes(config_.channels.size(), 0);
  std::vector<std::unordered_map<EntityId, std::int64_t>> uttered(config_.channels.size());
  std::unordered_map<EntityId, int> utterance_no;

  for (const std::size_t idx : order) {
    Utterance& u = utterances[idx];
    const std::size_t msg = out.messages.size();
    MessageRecord& rec = out.messages.emplace_back();
    rec.sender = u.sender;
    rec.channel = u.channel;
    rec.utterance = utterance_no[u.sender]++;
    rec.input_index = idx;
    rec.bytes = u.payload.size();

    const auto finish = [&](MessageFate fate) {
      out.messages[msg].fate = fate;
      ++out.message_counts[static_cast<std::size_t>(fate)];
    };

    const auto sender = by_id.find(u.sender);
    if (sender == by_id.end()) {
      finish(MessageFate::kDroppedUnknownSender);
      continue;
    }
    if (u.channel < 0 || static_cast<std::size_t>(u.channel) >= config_.channels.size()) {
      finish(MessageFate::kDroppedUnknownChannel);
      continue;
    }
    if (u.payload.empty()) {
      finish(MessageFate::kDroppedEmpty);
      continue;
    }
    const auto ch = static_cast<std::size_t>(u.channel);
    const ChannelConfig& channel = config_.channels[ch];
    const auto original = static_cast<std::int64_t>(u.payload.size());

    // AbstractChannel.push applies input noise before the channel's own checks.
    const Applied in = apply_noise(channel.input, u.payload, out.draws);
    rec.input_bits_flipped = in.bits_flipped;

    std::vector<EntityId> receivers;
    if (channel.type == ChannelType::kRadio) {
      // RadioChannel.pushImpl charges the original size before looking at the noise result.
      used_bytes[ch] += original;
      if (in.removed) {
        finish(MessageFate::kDroppedInputFailure);
        continue;
      }
      if (used_bytes[ch] > channel.bandwidth_bytes) {
        finish(MessageFate::kDroppedBandwidth);
        continue;
      }
      receivers.assign(subscribers_[ch].begin(), subscribers_[ch].end());
    } else {
      if (in.removed) {
        finish(MessageFate::kDroppedInputFailure);
        continue;
      }
      const Speaker& speaker = *sender->second;
      if (speaker.centre) {
        finish(MessageFate::kDroppedCentreVoice);
        continue;
      }
      std::int64_t& count = uttered[ch][u.sender];
      if (count >= channel.max_messages) {
        finish(MessageFate::kDroppedTooMany);
        continue;
      }
      if (original > channel.max_message_bytes) {
        finish(MessageFate::kDroppedOversize);
        continue;
      }
      ++count;
      for (const Speaker* s : platoons) {
        // The server's world.getDistance truncates to an int number of mm.
        if (static_cast<std::int64_t>(distance_mm(speaker.location, s->location)) <= channel.range_mm) {
          receivers.push_back(s->id);
        }
      }
    }

    finish(in.emptied ? MessageFate::kDeliveredEmptyInputDropout : MessageFate::kDelivered);
    out.messages[msg].receivers = static_cast<int>(receivers.size());
    for (const EntityId receiver : receivers) {
      std::vector<std::uint8_t> payload = u.payload;
      const Applied o = apply_noise(channel.output, payload, out.draws);
      const OutputFate fate = o.removed   ? OutputFate::kOutputFailure
                              : o.emptied ? OutputFate::kOutputDropout
                                          : OutputFate::kDelivered;
      out.receivers.push_back({msg, receiver, fate, o.bits_flipped});
      ++out.output_counts[static_cast<std::size_t>(fate)];
      if (!o.removed) out.deliveries.push_back({receiver, u.sender, u.channel, std::move(payload), msg});
    }
  }

  std::sort(out.deliveries.begin(), out.deliveries.end(), [](const Delivery& a, const Delivery& b) {
    return std::tie(a.receiver, a.sender, a.channel, a.message) < std::tie(b.receiver, b.sender, b.channel, b.message);
  });
  return out;
}

}  // namespace fais::kernel
