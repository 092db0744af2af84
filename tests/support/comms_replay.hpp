#pragma once
// Replays a run record's speech through the kernel's CommsModel: the record's message fates and
// counts must be exactly what the seeded model decides (kernel tests, fault tests of issue 5).

#include <sstream>
#include <string>
#include <vector>

#include "fais/kernel/comms_model.hpp"
#include "kernel_run.hpp"

namespace fais_test {

/// The channel numbers of a subscribe command row's detail ("0 1").
inline std::vector<int> channels_of(const std::string& detail) {
  std::istringstream in(detail);
  std::vector<int> out;
  for (int ch = 0; in >> ch;) out.push_back(ch);
  return out;
}

/// Replays every cycle's speech through a CommsModel built from `config` (the map's, with any
/// overlay the run had) and the run's seed: subscriptions from the subscribe command rows in record order, utterances from the
/// message rows, speakers at their recorded positions. Each message row must have the fate and
/// counts the model decides.
inline std::vector<std::string> replay_comms(const fais::kernel::CommsConfig& config, const Record& r, fais::EntityId station,
                                             int cycles, int& replayed) {
  using namespace fais::kernel;
  std::vector<std::string> faults;
  for (const ChannelConfig& ch : config.channels) {
    // With static noise the payload's bytes would decide bit flips; the record keeps only sizes.
    if (ch.input.static_flip.use || ch.output.static_flip.use) faults.emplace_back("static noise in use: cannot replay from sizes");
  }
  CommsModel model(config, std::stoull(r.run.at("seed")));
  const auto commands = by_cycle(r.commands);
  const auto messages = by_cycle(r.messages);
  const auto states = by_cycle(r.states);
  for (int cycle = 1; cycle <= cycles; ++cycle) {
    const std::string at = "cycle " + std::to_string(cycle) + ": ";
    if (auto it = commands.find(cycle); it != commands.end()) {
      for (const CommandRow* c : it->second) {
        if (c->kind != "subscribe") continue;
        const SubscribeOutcome out = model.subscribe(c->agent, c->agent == station, channels_of(c->detail));
        const bool accepted = out.fate == SubscribeFate::kAccepted;
        if (accepted != c->accepted || (!accepted && c->reason != to_string(out.fate))) {
          faults.push_back(at + "subscribe of " + std::to_string(c->agent) + " recorded as '" + c->reason + "'");
        }
      }
    }
    std::vector<Utterance> said;
    std::vector<const MessageRow*> rows;
    if (auto it = messages.find(cycle); it != messages.end()) {
      for (const MessageRow* m : it->second) {
        said.push_back(Utterance{m->sender, m->channel, std::vector<std::uint8_t>(static_cast<std::size_t>(m->bytes), 0)});
        rows.push_back(m);
      }
    }
    std::vector<Speaker> speakers;
    for (const AgentStateRow* s : states.at(cycle)) {
      if (s->status != "uncontrolled") speakers.push_back(Speaker{s->agent, s->agent == station, {s->x, s->y}});
    }
    const CycleOutcome out = model.process(cycle, std::move(said), speakers);
    if (out.messages.size() != rows.size()) {
      faults.push_back(at + "the model has " + std::to_string(out.messages.size()) + " messages");
      continue;
    }
    std::vector<int> delivered(rows.size(), 0), lost(rows.size(), 0);
    for (const ReceiverRecord& rr : out.receivers) (rr.fate == OutputFate::kOutputFailure ? lost : delivered)[rr.message]++;
    for (std::size_t i = 0; i < rows.size(); ++i) {
      const MessageRecord& m = out.messages[i];
      const MessageRow& row = *rows[i];
      ++replayed;
      if (row.fate != to_string(m.fate) || row.receivers != m.receivers || row.delivered != delivered[i] || row.dropped_output != lost[i]) {
        faults.push_back(at + "message " + std::to_string(i) + " from " + std::to_string(row.sender) + " recorded " + row.fate + " " +
                         std::to_string(row.delivered) + "/" + std::to_string(row.receivers) + ", model " +
                         std::string(to_string(m.fate)) + " " + std::to_string(delivered[i]) + "/" + std::to_string(m.receivers));
      }
    }
  }
  return faults;
}

}  // namespace fais_test
