// fais::Config: the RoboCup Rescue server's cfg syntax (rcrs-model.md 2.3) and typed getters whose
// errors name the file, the line and the key.

#include <catch2/catch.hpp>

#include <string>

#include "fais/core/config.hpp"
#include "input_error.hpp"
#include "temp_dir.hpp"

namespace {

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using fais::Config;
using fais_test::input_error_of;
using fais_test::TempDir;
using fais_test::write_text;

TEST_CASE("Config reads key: value lines and a later line overrides", "[unit][config]") {
  const TempDir dir("cfg_set");
  write_text(dir / "a.cfg", "kernel.timesteps: 300\nkernel.agents.think-time : 1000\nkernel.timesteps: 250\n");
  constexpr std::int64_t kTimesteps = 250;
  constexpr std::int64_t kThinkMs = 1000;

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_int("kernel.timesteps", 0) == kTimesteps);
  REQUIRE(sut.get_int("kernel.agents.think-time", 0) == kThinkMs);
  REQUIRE(sut.size() == 2);
}

TEST_CASE("Config appends with +: to an existing value and sets a new key", "[unit][config]") {
  const TempDir dir("cfg_plus");
  write_text(dir / "a.cfg",
             "kernel.commandfilters: kernel.A\n"
             "kernel.commandfilters +: kernel.B\n"
             "kernel.commandfilters+: kernel.C\n"
             "fresh.key +: only\n");
  const std::string kFilters = "kernel.A kernel.B kernel.C";
  const std::string kFresh = "only";

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_string("kernel.commandfilters", "") == kFilters);
  REQUIRE(sut.get_string("fresh.key", "") == kFresh);
}

TEST_CASE("Config treats key = value as the server's additive rule", "[unit][config]") {
  const TempDir dir("cfg_eq");
  write_text(dir / "a.cfg", "gis.first = 75\ngis.list: x\ngis.list = y\n");
  const std::string kFirst = "75";
  const std::string kList = "x y";

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_string("gis.first", "") == kFirst);
  REQUIRE(sut.get_string("gis.list", "") == kList);
}

TEST_CASE("Config splits at the first separator so values may hold ':' and '='", "[unit][config]") {
  const TempDir dir("cfg_sep");
  write_text(dir / "a.cfg", "gis.map.dir : /home/ali/maps:x\nurl: a=b\n");
  const std::string kDir = "/home/ali/maps:x";
  const std::string kUrl = "a=b";

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_string("gis.map.dir", "") == kDir);
  REQUIRE(sut.get_string("url", "") == kUrl);
}

TEST_CASE("Config ignores comment lines, trailing comments and blank lines", "[unit][config]") {
  const TempDir dir("cfg_comment");
  write_text(dir / "a.cfg",
             "# a comment: with a colon\n"
             "\n"
             "   \t\n"
             "kernel.startup.connect-time: 300000 # 5 minute startup\n"
             "#kernel.timesteps: 1\n");
  constexpr std::int64_t kConnectMs = 300000;

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_int("kernel.startup.connect-time", 0) == kConnectMs);
  REQUIRE_FALSE(sut.contains("kernel.timesteps"));
  REQUIRE(sut.size() == 1);
}

TEST_CASE("Config resolves !include relative to the including file", "[unit][config]") {
  const TempDir dir("cfg_include");
  write_text(dir / "top.cfg", "a: 1\n!include sub/mid.cfg\nc: 3\n");
  write_text(dir / "sub" / "mid.cfg", "!include leaf.cfg\nb: 2\n");
  write_text(dir / "sub" / "leaf.cfg", "a: 10\n");
  constexpr std::int64_t kA = 10;  // the include came after a: 1
  constexpr std::int64_t kB = 2;
  constexpr std::int64_t kC = 3;

  const Config sut = Config::load(dir / "top.cfg");

  REQUIRE(sut.get_int("a", 0) == kA);
  REQUIRE(sut.get_int("b", 0) == kB);
  REQUIRE(sut.get_int("c", 0) == kC);
  REQUIRE(sut.files().size() == 3);
  REQUIRE_THAT(sut.files()[1], Contains("mid.cfg"));
  REQUIRE_THAT(sut.files()[2], Contains("leaf.cfg"));
}

TEST_CASE("Config remembers the file and line where each value was last set", "[unit][config]") {
  const TempDir dir("cfg_origin");
  write_text(dir / "top.cfg", "x: 1\n\n!include inc.cfg\n");
  write_text(dir / "inc.cfg", "# header\nx +: 2\n");
  constexpr int kLine = 2;

  const Config sut = Config::load(dir / "top.cfg");
  const auto origin = sut.origin("x");

  REQUIRE(origin.has_value());
  REQUIRE_THAT(origin->file, Contains("inc.cfg"));
  REQUIRE(origin->line == kLine);
  REQUIRE_FALSE(sut.origin("absent").has_value());
}

TEST_CASE("Config include cycle is an InputError naming the file and line of the include", "[unit][config]") {
  const TempDir dir("cfg_cycle");
  write_text(dir / "a.cfg", "x: 1\n!include b.cfg\n");
  write_text(dir / "b.cfg", "# b\ny: 2\n!include a.cfg\n");
  const std::string kWhere = (dir / "b.cfg").string() + ":3:";

  const std::string message = input_error_of([&] { Config::load(dir / "a.cfg"); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("include cycle") && Contains("a.cfg"));
  REQUIRE(message.find('\n') == std::string::npos);
}

TEST_CASE("Config include of itself is a cycle", "[unit][config]") {
  const TempDir dir("cfg_self");
  write_text(dir / "a.cfg", "!include ./a.cfg\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":1:";

  const std::string message = input_error_of([&] { Config::load(dir / "a.cfg"); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("include cycle"));
}

TEST_CASE("Config includes the same file twice when it is not a cycle", "[unit][config]") {
  const TempDir dir("cfg_twice");
  write_text(dir / "a.cfg", "!include common.cfg\n!include common.cfg\n");
  write_text(dir / "common.cfg", "list +: x\n");
  const std::string kList = "x x";

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_string("list", "") == kList);
}

TEST_CASE("Config missing include is an InputError naming the file, line and target", "[unit][config]") {
  const TempDir dir("cfg_missing_inc");
  write_text(dir / "a.cfg", "x: 1\n\n!include nowhere.cfg\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":3:";

  const std::string message = input_error_of([&] { Config::load(dir / "a.cfg"); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("nowhere.cfg") && Contains("does not exist"));
}

TEST_CASE("Config missing file is an InputError naming the file", "[unit][config]") {
  const TempDir dir("cfg_missing");
  const std::string kFile = (dir / "absent.cfg").string();

  const std::string message = input_error_of([&] { Config::load(dir / "absent.cfg"); });

  REQUIRE_THAT(message, StartsWith(kFile) && Contains("cannot open"));
}

TEST_CASE("Config line without a separator is an InputError naming file and line", "[unit][config]") {
  const TempDir dir("cfg_syntax");
  write_text(dir / "a.cfg", "x: 1\njust words\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":2:";

  const std::string message = input_error_of([&] { Config::load(dir / "a.cfg"); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("just words"));
}

TEST_CASE("Config !include without a file name is an InputError naming file and line", "[unit][config]") {
  const TempDir dir("cfg_include_empty");
  write_text(dir / "a.cfg", "x: 1\n!include   \n");
  const std::string kWhere = (dir / "a.cfg").string() + ":2:";

  const std::string message = input_error_of([&] { Config::load(dir / "a.cfg"); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("without a file name"));
}

TEST_CASE("Config line with an empty key is an InputError naming file and line", "[unit][config]") {
  const TempDir dir("cfg_empty_key");
  write_text(dir / "a.cfg", ": 1\n");
  write_text(dir / "b.cfg", "x: 1\n +: 2\n");
  const std::string kWhereA = (dir / "a.cfg").string() + ":1:";
  const std::string kWhereB = (dir / "b.cfg").string() + ":2:";

  const std::string message_a = input_error_of([&] { Config::load(dir / "a.cfg"); });
  const std::string message_b = input_error_of([&] { Config::load(dir / "b.cfg"); });

  REQUIRE_THAT(message_a, StartsWith(kWhereA) && Contains("expected 'key: value'"));
  REQUIRE_THAT(message_b, StartsWith(kWhereB) && Contains("empty key"));
}

TEST_CASE("Config get_int on a non-number names file, line and key", "[unit][config]") {
  const TempDir dir("cfg_int");
  write_text(dir / "a.cfg", "# seeds\n\nrandom.seed: abc\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":3:";
  const Config sut = Config::load(dir / "a.cfg");

  const std::string message = input_error_of([&] { sut.get_int("random.seed", 0); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("random.seed") && Contains("expected an integer") &&
                            Contains("'abc'"));
}

TEST_CASE("Config get_int rejects trailing garbage and a fraction", "[unit][config]") {
  const TempDir dir("cfg_int2");
  write_text(dir / "a.cfg", "a: 12x\nb: 1.5\n");
  const Config sut = Config::load(dir / "a.cfg");

  const std::string message_a = input_error_of([&] { sut.get_int("a", 0); });
  const std::string message_b = input_error_of([&] { sut.get_int("b", 0); });

  REQUIRE_THAT(message_a, Contains("a.cfg:1:") && Contains("a: expected an integer"));
  REQUIRE_THAT(message_b, Contains("a.cfg:2:") && Contains("b: expected an integer"));
}

TEST_CASE("Config get_bool on maybe names file, line and key", "[unit][config]") {
  const TempDir dir("cfg_bool");
  write_text(dir / "a.cfg", "gis.map.floor-placement.random: maybe\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":1:";
  const Config sut = Config::load(dir / "a.cfg");

  const std::string message = input_error_of([&] { sut.get_bool("gis.map.floor-placement.random", false); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("gis.map.floor-placement.random") &&
                            Contains("expected true or false") && Contains("'maybe'"));
}

TEST_CASE("Config get_double on a non-number names file, line and key", "[unit][config]") {
  const TempDir dir("cfg_double");
  write_text(dir / "a.cfg", "x: 1\nfire.rate: 0.5.1\n");
  const std::string kWhere = (dir / "a.cfg").string() + ":2:";
  const Config sut = Config::load(dir / "a.cfg");

  const std::string message = input_error_of([&] { sut.get_double("fire.rate", 0); });

  REQUIRE_THAT(message, StartsWith(kWhere) && Contains("fire.rate") && Contains("expected a number"));
}

TEST_CASE("Config typed getters parse good values and fall back when absent", "[unit][config]") {
  const TempDir dir("cfg_typed");
  write_text(dir / "a.cfg", "i: -42\nd: 0.0025\nt1: true\nt2: YES\nt3: 1\nf1: false\nf2: No\nf3: 0\n");
  constexpr std::int64_t kInt = -42;
  constexpr double kDouble = 0.0025;
  constexpr std::int64_t kIntFallback = 7;
  constexpr double kDoubleFallback = 2.5;

  const Config sut = Config::load(dir / "a.cfg");

  REQUIRE(sut.get_int("i", 0) == kInt);
  REQUIRE(sut.get_double("d", 0) == kDouble);
  REQUIRE(sut.get_bool("t1", false));
  REQUIRE(sut.get_bool("t2", false));
  REQUIRE(sut.get_bool("t3", false));
  REQUIRE_FALSE(sut.get_bool("f1", true));
  REQUIRE_FALSE(sut.get_bool("f2", true));
  REQUIRE_FALSE(sut.get_bool("f3", true));
  REQUIRE(sut.get_int("absent", kIntFallback) == kIntFallback);
  REQUIRE(sut.get_double("absent", kDoubleFallback) == kDoubleFallback);
  REQUIRE(sut.get_bool("absent", true));
  REQUIRE(sut.get_string("absent", "fb") == "fb");
  REQUIRE_FALSE(sut.find("absent").has_value());
}

TEST_CASE("Config merge_file reads more files on top and set overrides with an origin", "[unit][config]") {
  const TempDir dir("cfg_merge");
  write_text(dir / "a.cfg", "x: 1\ny: 1\n");
  write_text(dir / "b.cfg", "y: 2\n");
  Config sut = Config::load(dir / "a.cfg");
  constexpr std::int64_t kY = 2;
  constexpr std::int64_t kX = 5;

  sut.merge_file(dir / "b.cfg");
  sut.set("x", "5", "--set");

  REQUIRE(sut.get_int("y", 0) == kY);
  REQUIRE(sut.get_int("x", 0) == kX);
  REQUIRE(sut.origin("x")->file == "--set");
  REQUIRE(sut.files().size() == 2);
}

TEST_CASE("Config wrong type of an override names who set it", "[unit][config]") {
  Config sut;
  sut.set("random.seed", "abc", "--set");

  const std::string message = input_error_of([&] { sut.get_int("random.seed", 0); });

  REQUIRE_THAT(message, StartsWith("--set") && Contains("random.seed"));
}

}  // namespace

TEST_CASE("Config resolves a relative path value against the file that set it", "[unit][config]") {
  const TempDir dir("cfg_path");
  write_text(dir / "variant.cfg", "!include base/settings.cfg\n");
  write_text(dir / "base" / "settings.cfg", "networks: ../nets\nabsolute: /opt/nets\n");
  const Config c = Config::load(dir / "variant.cfg");
  CHECK(std::filesystem::weakly_canonical(c.get_path("networks", "x")) == std::filesystem::weakly_canonical(dir / "nets"));
  CHECK(c.get_path("absolute", "x") == "/opt/nets");
  CHECK(c.get_path("missing", "../default") == "../default");
}
