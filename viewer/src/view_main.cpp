// fais_view: `./fais view RUN`. Reads the run folder once (fais::viewer), then serves the page,
// its bundle and /api/run on 127.0.0.1 only: the viewer never listens on another interface.
// `./fais view --live --domain N`: joins the running system on domain N over DDS instead
// (fais::viewer::LiveFeed) and also serves /api/live?since=C, which the page polls.
#include <chrono>
#include <cstdlib>
#include <functional>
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
#include "fais/transport/participant.hpp"
#include "fais/viewer/live.hpp"
#include "fais/viewer/replay.hpp"

namespace {

constexpr const char* kLoopback = "127.0.0.1";

struct ViewOptions {
  std::filesystem::path run;
  std::filesystem::path root = ".";
  std::filesystem::path web = FAIS_VIEW_WEB_DIR;
  int port = 8437;
  std::optional<int> cycle;
  bool live = false;
  std::optional<int> domain;
  std::filesystem::path qos = fais::transport::default_qos_file();
  int start_timeout_s = 30;
};

void check_page(const ViewOptions& options) {
  for (const char* file : {"index.html", "app.js"}) {
    if (!std::filesystem::is_regular_file(options.web / file)) {
      throw fais::InputError((options.web / file).string() + ": missing (build the page: cmake --build build --target fais_view)");
    }
  }
}

// Serves the page and `install`'s API on 127.0.0.1 until `stop`; `what` is the first line printed.
int serve(const ViewOptions& options, fais::StopLatch& stop, const std::string& what,
          const std::function<void(httplib::Server&)>& install) {
  httplib::Server server;
  // httplib's default SO_REUSEPORT would let a second viewer share a busy port and answer in
  // turns with the first; SO_REUSEADDR alone still allows a quick restart on the same port.
  server.set_socket_options([](socket_t sock) {
    const int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
  });
  install(server);
  if (!server.set_mount_point("/", options.web.string())) throw fais::Error(options.web.string() + ": cannot serve this folder");

  const int port = options.port == 0 ? server.bind_to_any_port(kLoopback) : (server.bind_to_port(kLoopback, options.port) ? options.port : -1);
  if (port <= 0) throw fais::Error(std::string(kLoopback) + ":" + std::to_string(options.port) + ": cannot listen (port in use? try --port 0)");
  std::string url = "http://" + std::string(kLoopback) + ":" + std::to_string(port) + "/";
  if (options.cycle) url += "?cycle=" + std::to_string(*options.cycle);
  std::cout << "fais view: " << what << "\n"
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

int replay(const ViewOptions& options, fais::StopLatch& stop) {
  check_page(options);
  const fais::viewer::Replay replay = fais::viewer::read_replay(options.run, options.root);
  std::string data;
  try {
    data = fais::viewer::replay_json(replay).dump();
  } catch (const nlohmann::json::exception& e) {
    throw fais::InputError((options.run / "run.json").string() + ": " + e.what());  // a field of the wrong type
  }
  const std::string what = replay.world.map.name + ", " + std::to_string(replay.cycles.size()) + " cycles, from " + options.run.string();
  return serve(options, stop, what, [&](httplib::Server& server) {
    server.Get("/api/mode", [](const httplib::Request&, httplib::Response& res) { res.set_content(R"({"mode":"replay"})", "application/json"); });
    server.Get("/api/run", [&](const httplib::Request&, httplib::Response& res) { res.set_content(data, "application/json"); });
  });
}

int live(const ViewOptions& options, fais::StopLatch& stop) {
  check_page(options);
  fais::viewer::LiveOptions live;
  live.participant.qos_file = options.qos;
  live.participant.domain = *options.domain;
  live.start_timeout = std::chrono::seconds(options.start_timeout_s);
  std::cout << "fais view: joining domain " << *options.domain << ", waiting for the gis's map (up to " << options.start_timeout_s
            << " s)" << std::endl;
  fais::viewer::LiveFeed feed(live, [&] { return !stop.stopped(); });
  const std::string what = "live, " + feed.map_name() + " (" + std::to_string(feed.buildings()) + " buildings) on DDS domain " +
                           std::to_string(*options.domain);
  return serve(options, stop, what, [&](httplib::Server& server) {
    server.Get("/api/mode", [](const httplib::Request&, httplib::Response& res) { res.set_content(R"({"mode":"live"})", "application/json"); });
    server.Get("/api/run", [&](const httplib::Request&, httplib::Response& res) {
      res.set_content(feed.run_json().dump(), "application/json");
    });
    server.Get("/api/live", [&](const httplib::Request& req, httplib::Response& res) {
      int since = -1;
      if (req.has_param("since")) {
        try {
          since = std::stoi(req.get_param_value("since"));
        } catch (const std::exception&) {
          res.status = 400;
          res.set_content("since: not a cycle number", "text/plain");
          return;
        }
      }
      res.set_content(feed.since(since).dump(), "application/json");
    });
  });
}

}  // namespace

int main(int argc, char** argv) {
  fais::StopLatch stop;
  fais::StopSignal signals([&](int) { stop.stop(); });
  CLI::App app{"fais view: replay a run's record in the browser, or follow a running system (--live), served on 127.0.0.1",
               "fais view"};
  ViewOptions options;
  app.add_option("run", options.run, "the run folder (runs/<map>-<date>-...); not with --live");
  app.add_flag("--live", options.live, "follow a running system over DDS instead of a run folder");
  auto* domain = app.add_option("--domain", options.domain, "with --live: the run's DDS domain (default: $FAIS_DOMAIN; fais run prints it)")
                     ->check(CLI::Range(0, 232));
  auto* qos = app.add_option("--qos", options.qos, "with --live: Fast DDS XML profile file (default: loopback only)")->check(CLI::ExistingFile);
  auto* timeout = app.add_option("--start-timeout", options.start_timeout_s, "with --live: seconds to wait for the gis's map (default 30)")
                      ->check(CLI::Range(1, 3600));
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
  const std::string who = options.live ? "fais view --live: " : "fais view: error: ";
  try {
    if (options.live) {
      if (!options.run.empty()) throw fais::InputError("give a run folder or --live, not both (" + options.run.string() + ")");
      if (!options.domain) {
        const char* env = std::getenv("FAIS_DOMAIN");
        // A domain of its own (domain_for_run's pid fallback) would never see a run.
        if (env == nullptr || *env == '\0') throw fais::InputError("which run? give --domain N or set FAIS_DOMAIN (fais run prints its domain)");
        options.domain = fais::transport::domain_for_run();
      }
    } else {
      for (const CLI::Option* o : {domain, qos, timeout}) {
        if (o->count() > 0) throw fais::InputError(o->get_name() + " is for --live only");
      }
      if (options.run.empty()) throw fais::InputError("give a run folder (runs/<map>-...) or --live (see --help)");
    }
    return options.live ? live(options, stop) : replay(options, stop);
  } catch (const fais::InputError& e) {
    std::cerr << who << e.what() << "\n";
    return fais::kExitBadInput;
  } catch (const std::exception& e) {
    if (stop.stopped()) return fais::kExitOk;  // Ctrl-C while waiting for the map
    std::cerr << who << e.what() << "\n";
    return fais::kExitRuntimeError;
  }
}
