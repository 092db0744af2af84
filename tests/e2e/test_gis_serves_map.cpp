// The gis process serves a real map over real DDS to separate subscriber processes (map_check),
// on a private domain with the loopback-only profile; bad maps end the gis with exit 2.

#include <catch2/catch.hpp>

#include <chrono>
#include <regex>

#include "e2e.hpp"

namespace {

using namespace std::chrono_literals;
using fais::launch::Process;
using fais_test::bundled_map;
using fais_test::private_domain;
using fais_test::read_file;
using fais_test::ScratchDir;

constexpr auto kMapDeadline = 60s;

std::vector<std::string> gis_argv(const std::filesystem::path& map, int domain) {
  return {FAIS_GIS_EXE, "--map", map.string(), "--domain", std::to_string(domain)};
}

std::vector<std::string> check_argv(const std::filesystem::path& map, int domain) {
  return {FAIS_MAP_CHECK_EXE, "--map", map.string(), "--domain", std::to_string(domain), "--timeout", "50"};
}

TEST_CASE("gis serves sakae whole, field by field, to an early and a late subscriber process", "[e2e][gis]") {
  const ScratchDir dir("sakae");
  const int domain = private_domain();
  const auto map = bundled_map("sakae");

  // The early subscriber starts first, so it must discover the gis when it comes up.
  Process early("map_check early", check_argv(map, domain), dir / "early.log");
  Process gis("gis", gis_argv(map, domain), dir / "gis.log");
  const auto early_exit = early.wait_until(std::chrono::steady_clock::now() + kMapDeadline);
  INFO("early map_check log:\n" << read_file(dir / "early.log") << "gis log:\n" << read_file(dir / "gis.log"));
  REQUIRE(early_exit.has_value());
  REQUIRE(early_exit->ok());
  REQUIRE_THAT(read_file(dir / "early.log"), Catch::Contains("map_check: OK sakae: 626 buildings, 1182 roads"));

  // The late one joins after the gis published everything: transient-local history serves it.
  Process late("map_check late", check_argv(map, domain), dir / "late.log");
  const auto late_exit = late.wait_until(std::chrono::steady_clock::now() + kMapDeadline);
  INFO("late map_check log:\n" << read_file(dir / "late.log"));
  REQUIRE(late_exit.has_value());
  REQUIRE(late_exit->ok());

  // SIGTERM is a clean stop, not a crash.
  const auto gis_exit = gis.stop(5000ms);
  REQUIRE(gis_exit.signal == 0);
  REQUIRE(gis_exit.code == 0);
}

TEST_CASE("map_check fails when the served map differs from its files", "[e2e][gis]") {
  // The comparison must be able to fail: serve the test map, compare against a copy in which
  // one node (so every area around it) has moved by 0.5 m.
  const ScratchDir dir("differs");
  const int domain = private_domain();
  std::filesystem::copy(bundled_map("test"), dir / "test", std::filesystem::copy_options::recursive);
  const auto gml = dir / "test" / "map" / "map.gml";
  std::string text = read_file(gml);
  const std::string first_node = "<gml:coordinates>83.160,43.160</gml:coordinates>";
  const auto at = text.find(first_node);
  REQUIRE(at != std::string::npos);
  text.replace(at, first_node.size(), "<gml:coordinates>83.660,43.160</gml:coordinates>");
  std::ofstream(gml, std::ios::binary) << text;

  Process gis("gis", gis_argv(bundled_map("test"), domain), dir / "gis.log");
  Process check("map_check", check_argv(dir / "test", domain), dir / "check.log");
  const auto exit = check.wait_until(std::chrono::steady_clock::now() + kMapDeadline);
  INFO("map_check log:\n" << read_file(dir / "check.log"));
  REQUIRE(exit.has_value());
  REQUIRE(exit->code == 1);
  REQUIRE_THAT(read_file(dir / "check.log"), Catch::Contains("apex") && Catch::Contains("difference(s)"));
}

TEST_CASE("gis exits 2 with one line naming file, line and fault on a broken map", "[e2e][gis][bad-input]") {
  const ScratchDir dir("broken");
  std::filesystem::copy(bundled_map("test"), dir / "test", std::filesystem::copy_options::recursive);
  const auto gml = dir / "test" / "map" / "map.gml";
  std::string text = read_file(gml);
  // Point the first edge reference of a face at a node id that does not exist.
  const std::regex directed_edge(R"re(xlink:href="#(\d+)")re");
  std::smatch m;
  REQUIRE(std::regex_search(text, m, directed_edge));
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(text.begin(), text.begin() + m.position(0), '\n'));
  text.replace(static_cast<std::size_t>(m.position(0)), static_cast<std::size_t>(m.length(0)), R"(xlink:href="#987654321")");
  std::ofstream(gml, std::ios::binary) << text;

  Process gis("gis", gis_argv(dir / "test", private_domain()), dir / "gis.log");
  const auto exit = gis.wait_until(std::chrono::steady_clock::now() + 30s);
  const std::string log = read_file(dir / "gis.log");
  INFO("gis log:\n" << log);
  REQUIRE(exit.has_value());
  REQUIRE(exit->code == 2);
  const auto lines = fais_test::lines_of(log);
  REQUIRE(lines.size() == 1);
  REQUIRE_THAT(lines[0], Catch::Contains("map.gml:" + std::to_string(line) + ":") && Catch::Contains("987654321"));
}

TEST_CASE("gis exits 2 on a missing map folder and on a bad flag", "[e2e][gis][bad-input]") {
  const ScratchDir dir("missing");
  Process missing("gis", gis_argv(dir / "nowhere", private_domain()), dir / "missing.log");
  const auto missing_exit = missing.wait_until(std::chrono::steady_clock::now() + 30s);
  REQUIRE(missing_exit.has_value());
  REQUIRE(missing_exit->code == 2);
  REQUIRE(fais_test::lines_of(read_file(dir / "missing.log")).size() == 1);
  REQUIRE_THAT(read_file(dir / "missing.log"), Catch::Contains("nowhere"));

  Process bad_flag("gis", {FAIS_GIS_EXE, "--map", bundled_map("test").string(), "--domain", "999"}, dir / "flag.log");
  const auto flag_exit = bad_flag.wait_until(std::chrono::steady_clock::now() + 30s);
  REQUIRE(flag_exit.has_value());
  REQUIRE(flag_exit->code == 2);
  REQUIRE_THAT(read_file(dir / "flag.log"), Catch::Contains("--domain"));
}

}  // namespace
