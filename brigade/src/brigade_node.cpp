#include "fais/brigade/brigade_node.hpp"


namespace fais::brigade {

msg::AgentCommand to_command(EntityId me, int cycle, const Decision& decision, const std::vector<agent::Record>& feedback,
                             const Channels& channels, bool subscribe) {
  msg::AgentCommand command = agent::rest_command(me, cycle, "brigade");
  switch (decision.action) {
    case Decision::Action::kMove:
      command.action(msg::ACTION_KIND_MOVE);
      command.path(decision.path);
      break;
    case Decision::Action::kExtinguish:
      command.action(msg::ACTION_KIND_EXTINGUISH);
      command.target(decision.target);
      command.water_l(decision.water_l);
      break;
    case Decision::Action::kRest:
      command.action(msg::ACTION_KIND_REST);
      break;
  }
  // Radio first: it reaches the whole team, voice only who is within range; what does not fit
  // the radio share goes by voice, still most useful first.
  agent::say(command, feedback, channels, subscribe);
  return command;
}

}  // namespace fais::brigade
