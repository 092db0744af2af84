// The agents' fork server (fais/process/fork_server.hpp) with a probe server: children run with
// their own argv, log and process group, and once the server has gone they are this process's
// children, whose exits it sees like those of processes it started itself.
#include <catch2/catch.hpp>

#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <sstream>

#include "../common/temp_dir.hpp"
#include "fais/core/error.hpp"
#include "fais/process/fork_server.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::ForkClient;
using fais::launch::Process;

std::string read_file(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

auto soon() { return std::chrono::steady_clock::now() + 10s; }

}  // namespace

TEST_CASE("forked children run their own argv and log, lead their own group, and become ours when the server ends",
          "[launch][fork]") {
  fais_test::TempDir dir("fork");
  fais::launch::become_subreaper();
  ForkClient forks({FORK_PROBE_EXE}, dir.path() / "server.log");
  const pid_t seven = forks.fork({"probe", "7", "one two"}, dir.path() / "seven.log", soon());
  const pid_t crash = forks.fork({"probe", "crash"}, dir.path() / "crash.log", soon());
  CHECK(seven != crash);
  CHECK(forks.finish(soon()).ok());

  Process a = Process::adopt("seven", seven);
  Process b = Process::adopt("crash", crash);
  const auto a_end = a.wait_until(soon());
  const auto b_end = b.wait_until(soon());
  REQUIRE(a_end);
  REQUIRE(b_end);
  CHECK(a_end->code == 7);
  CHECK(b_end->signal == SIGKILL);
  const std::string log = read_file(dir.path() / "seven.log");
  CHECK(log.find("group " + std::to_string(seven) + ", self " + std::to_string(seven) + ": probe 7 one two") != std::string::npos);
  // ps shows the child, not the server: its name from its log file, its own command line.
  CHECK(log.find("comm seven, cmdline probe 7 one two") != std::string::npos);
  CHECK(read_file(dir.path() / "server.log").find("fork_probe: serving") != std::string::npos);
}

TEST_CASE("a request the server cannot carry, or a server that is gone, is a clear error", "[launch][fork]") {
  fais_test::TempDir dir("fork");
  fais::launch::become_subreaper();
  ForkClient forks({FORK_PROBE_EXE}, dir.path() / "server.log");
  CHECK_THROWS_WITH(forks.fork({"probe", "a\tb"}, dir.path() / "x.log", soon()), Catch::Contains("holds a tab or a newline"));
  const pid_t ok = forks.fork({"probe", "0"}, dir.path() / "ok.log", soon());
  ::kill(forks.pid(), SIGKILL);
  CHECK_THROWS_WITH(forks.fork({"probe", "0"}, dir.path() / "late.log", soon()), Catch::Contains("fork server ended (killed by signal 9"));
  CHECK_FALSE(forks.finish(soon()).ok());
  CHECK(Process::adopt("ok", ok).wait_until(soon())->code == 0);
}
