// brigade: one fire brigade of a team (FAIS's three layers, fais/brigade/brigade.hpp, or a
// baseline's policy) as its own process (fais/brigade/brigade_node.hpp). It joins the kernel, and
// each cycle turns its sense into a decision and a command, saying what it found within the map's
// message budget. At the end it writes a JSON report: the plans it followed, the core rules that
// fired, the messages it could not decode.
#include "fais/brigade/brigade_node.hpp"

namespace {

int brigade_main(int argc, char** argv, fais::agent::Preloaded* preloaded) {
  CLI::App app{"brigade: one FAIS fire brigade (heuristic, decision and core layers)", "brigade"};
  fais::brigade::BrigadeNodeOptions options;
  fais::brigade::add_brigade_options(app, options);
  fais::brigade::BrigadeNode node(preloaded);
  fais::StopSignal signals([&](int) { node.stop(); });
  return fais::transport::guarded_main(app, argc, argv, [&] {
    node.configure(options);
    node.run();
    return 0;
  });
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string_view(argv[1]) == "--fork-server") return fais::agent::serve_agent_forks(argc, argv, "brigade", brigade_main);
  return brigade_main(argc, argv, nullptr);
}
