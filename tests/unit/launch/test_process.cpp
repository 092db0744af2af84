// Process::stop_all (fais/process/process.hpp): every child is asked to stop at once, and one
// that ignores SIGTERM is killed once the shared grace is over.
#include <catch2/catch.hpp>

#include <signal.h>

#include <chrono>
#include <filesystem>
#include <thread>

#include "../common/temp_dir.hpp"
#include "fais/process/process.hpp"

using namespace std::chrono_literals;
using fais::launch::Process;

TEST_CASE("stop_all asks every child at once and kills one that will not stop", "[launch][process]") {
  // Children that run until stopped (tail -f /dev/null never ends by itself); `exec` makes it the
  // child itself, so SIGTERM reaches it as the default action.
  Process a("a", {"/bin/sh", "-c", "exec tail -f /dev/null"});
  Process b("b", {"/bin/sh", "-c", "exec tail -f /dev/null"});
  // Ignores SIGTERM (an ignored signal stays ignored across exec) and says so by a file first.
  fais_test::TempDir dir("stop_all");
  const auto ready = dir.path() / "ready";
  Process stubborn("stubborn", {"/bin/sh", "-c", "trap '' TERM; touch '" + ready.string() + "'; exec tail -f /dev/null"});
  const auto deadline = std::chrono::steady_clock::now() + 10s;
  while (!std::filesystem::exists(ready) && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
  REQUIRE(std::filesystem::exists(ready));
  const auto ended = Process::stop_all({&a, &b, &stubborn}, 500ms);
  REQUIRE(ended.size() == 3);
  CHECK(ended[0].signal == SIGTERM);
  CHECK(ended[1].signal == SIGTERM);
  CHECK(ended[2].signal == SIGKILL);
  CHECK(a.poll());
  CHECK(stubborn.poll());
}

TEST_CASE("stop_all leaves alone what has already ended", "[launch][process]") {
  Process done("done", {"/bin/sh", "-c", "exit 3"});
  REQUIRE(done.wait_until(std::chrono::steady_clock::now() + 10s));
  const auto ended = Process::stop_all({&done});
  REQUIRE(ended.size() == 1);
  CHECK(ended[0].code == 3);
}
