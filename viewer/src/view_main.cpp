// fais_view: `./fais view RUN`. Reads the run folder once (fais::viewer), then serves the page,
// its bundle and /api/run on 127.0.0.1 only: the viewer never listens on another interface.
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <sys/socket.h>

#include <CLI/CLI.hpp>
#include <httplib.h>

#include "fais/core/error.hpp"
#include "fais/core/stop_signal.hpp"
#include "fais/viewer/replay.hpp"

namespace {

constexpr const char* kLoopback = "127.0.0.1";

struct ViewOptions {
  std::filesystem::path run;
  std::filesystem::path root = ".";
  std::filesystem::path web = FAIS_VIEW_WEB_DIR;
  int port = 8437;
  std::optional<int> cycle;
};

int serve(const ViewOptions& options, fais::StopLatch& stop) {
  for (const char* file : {"index.html", "app.js"}) {
    if (!std::filesystem::is_regular_file(options.web / file)) {
      throw fais::InputError((options.web / file).string() + ": missing (build the page: cmake --build build --target fais_view)");
    }
  }
  const fais::viewer::Replay replay = fais::viewer::read_replay(options.run, options.root);
  std::string data;
  try {
    data = fais::viewer::replay_json(replay).dump();
  } catch (const nlohmann::json::exception& e) {
    throw fais::InputError((options.run / "run.json").string() + ": " + e.what());  // a field of the wrong type
  }

  httplib::Server server;
  // httplib's default SO_REUSEPORT would let a second viewer share a busy port and answer in
  // turns with the first; SO_REUSEADDR alone still allows a quick restart on the same port.
  server.set_socket_options([](socket_t sock) {
    const int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  server.Get("/api/run", [&](const httplib::Request&, httplib::Response& res) { res.set_content(data, "application/json"); });
  if (!server.set_mount_point("/", options.web.string())) throw fais::Error(options.web.string() + ": cannot serve this folder");

  const int port = options.port == 0 ? server.bind_to_any_port(kLoopback) : (server.bind_to_port(kLoopback, options.port) ? options.port : -1);
  if (port <= 0) throw fais::Error(std::string(kLoopback) + ":" + std::to_string(options.port) + ": cannot listen (port in use? try --port 0)");
  std::string url = "http://" + std::string(kLoopback) + ":" + std::to_string(port) + "/";
  if (options.cycle) url += "?cycle=" + std::to_string(*options.cycle);
  std::cout << "fais view: " << replay.world.map.name << ", " << replay.cycles.size() << " cycles, from " << options.run.string() << "\n"
            << "fais view: " << url << " (Ctrl-C to stop)" << std::endl;

  // Server::stop is not for a signal handler; StopSignal calls us on its own thread instead.
  std::thread stopper([&] {
    stop.wait();
    server.stop();
  });
  const bool ok = server.listen_after_bind();
  stop.stop();
  stopper.join();
  return ok ? fais::kExitOk : fais::kExitRuntimeError;
}

}  // namespace

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais view: replay a run's record in the browser, served on 127.0.0.1", "fais view"};
  ViewOptions options;
  app.add_option("run", options.run, "the run folder (runs/<map>-<date>-...)")->required();
  app.add_option("--root", options.root, "the repository the run was made in (for relative paths in run.json)");
  app.add_option("--port", options.port, "port on 127.0.0.1; 0 picks a free one")->check(CLI::Range(0, 65535));
  app.add_option("--cycle", options.cycle, "open the page at this cycle")->check(CLI::NonNegativeNumber);
  app.add_option("--web", options.web, "the bundled page (default: the build's)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "fais view: " << e.what() << " (see --help)\n";
    return fais::kExitBadInput;
  }
  try {
    return serve(options, stop);
  } catch (const fais::InputError& e) {
    std::cerr << "fais view: error: " << e.what() << "\n";
    return fais::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "fais view: error: " << e.what() << "\n";
    return fais::kExitRuntimeError;
  }
}
