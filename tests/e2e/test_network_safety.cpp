// No traffic of ours may leave the machine: run the gis and a subscriber under strace and check
// the destination of every datagram they send.

#include <catch2/catch.hpp>

#include <chrono>
#include <map>
#include <regex>

#include "e2e.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::read_file;



TEST_CASE("every datagram the gis and a subscriber send goes to 127.0.0.1", "[e2e][network]") {
  REQUIRE(std::filesystem::exists("/usr/bin/strace"));  // installed by launch/bootstrap.sh
  const fais_test::ScratchDir dir("strace");
  const int domain = fais_test::private_domain();
  const auto map = fais_test::bundled_map("test");
  Process gis("gis", fais_test::traced(dir / "gis.trace", {FAIS_GIS_EXE, "--map", map.string(), "--domain", std::to_string(domain)}),
              dir / "gis.log");
  Process check("map_check",
                fais_test::traced(dir / "check.trace", {FAIS_MAP_CHECK_EXE, "--map", map.string(), "--domain", std::to_string(domain)}),
                dir / "check.log");
  const auto exit = check.wait_until(std::chrono::steady_clock::now() + 60s);
  INFO("map_check log:\n" << read_file(dir / "check.log"));
  REQUIRE(exit.has_value());
  REQUIRE(exit->ok());
  gis.stop(5000ms);

  for (const char* trace : {"gis.trace", "check.trace"}) {
    INFO(trace);
    const auto sent = fais_test::send_destinations(read_file(dir / trace));
    // The map did travel, so there were sends to check (a test that cannot fail is a defect).
    REQUIRE(sent.contains("127.0.0.1"));
    REQUIRE(sent.at("127.0.0.1") > 10);
    for (const auto& [address, count] : sent) {
      INFO(count << " send(s) to " << address);
      CHECK(address == "127.0.0.1");
    }
  }
}

}  // namespace
