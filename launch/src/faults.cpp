#include "fais/launch/faults.hpp"

#include <cstdlib>
#include <sstream>

#include "fais/core/error.hpp"

namespace fais::launch {

namespace {

double probability(const std::string& text, const std::string& spec) {
  char* end = nullptr;
  const double p = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !(p >= 0.0 && p <= 1.0)) {
    throw InputError("--noise '" + spec + "': '" + text + "' is not a probability in 0..1");
  }
  return p;
}

int whole_number(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > 1'000'000'000) throw InputError(what + ": '" + text + "' is not a whole number");
  return static_cast<int>(v);
}

}  // namespace

std::string noise_config(const std::vector<std::string>& specs, const Config& map_config) {
  const int channels = static_cast<int>(map_config.get_int("comms.channels.count", 0));
  std::map<int, std::pair<double, double>> levels;
  for (const std::string& spec : specs) {
    std::string rest = spec;
    std::vector<int> which;
    if (const auto eq = spec.find('='); eq != std::string::npos) {
      const int ch = whole_number(spec.substr(0, eq), "--noise '" + spec + "' channel");
      if (ch >= channels) throw InputError("--noise '" + spec + "': the map has channels 0.." + std::to_string(channels - 1));
      which.push_back(ch);
      rest = spec.substr(eq + 1);
    } else {
      for (int ch = 0; ch < channels; ++ch) which.push_back(ch);
    }
    const auto slash = rest.find('/');
    if (slash == std::string::npos) throw InputError("--noise '" + spec + "': expected FAILURE/DROPOUT, e.g. 0.2/0.2 or 1=0.2/0.1");
    const double failure = probability(rest.substr(0, slash), spec);
    const double dropout = probability(rest.substr(slash + 1), spec);
    for (int ch : which) levels[ch] = {failure, dropout};
  }
  std::ostringstream cfg;
  cfg << "# written by fais run from --noise\n";
  for (const auto& [ch, level] : levels) {
    const std::string base = "comms.channels." + std::to_string(ch) + ".noise.";
    cfg << base << "input.failure.use: " << (level.first > 0 ? "yes" : "no") << "\n"
        << base << "input.failure.p: " << level.first << "\n"
        << base << "input.dropout.use: " << (level.second > 0 ? "yes" : "no") << "\n"
        << base << "input.dropout.p: " << level.second << "\n"
        << base << "input.static.use: no\n"
        << base << "output.failure.use: no\n"
        << base << "output.dropout.use: no\n"
        << base << "output.static.use: no\n";
  }
  return cfg.str();
}

std::map<std::string, int> parse_drops(const std::vector<std::string>& specs) {
  std::map<std::string, int> out;
  for (const std::string& spec : specs) {
    std::string group = "agents";
    std::string value = spec;
    if (const auto eq = spec.find('='); eq != std::string::npos) {
      group = spec.substr(0, eq);
      value = spec.substr(eq + 1);
    }
    if (group != "gis" && group != "kernel" && group != "firesim" && group != "agents") {
      throw InputError("--drop '" + spec + "': '" + group + "' is not gis, kernel, firesim or agents");
    }
    const int percent = whole_number(value, "--drop '" + spec + "'");
    if (percent > 100) throw InputError("--drop '" + spec + "': " + value + " is over 100 percent");
    out[group] = percent;
  }
  return out;
}

Kill parse_kill(const std::string& spec) {
  Kill kill;
  kill.spec = spec;
  const auto at = spec.find('@');
  if (at == std::string::npos || at == 0) throw InputError("--kill '" + spec + "': expected PROCESS@CYCLE[:after-update][+DELAY], e.g. firesim@20+2s");
  kill.process = spec.substr(0, at);
  if (kill.process != "firesim" && !kill.process.starts_with("agent_")) {
    throw InputError("--kill '" + spec + "': only firesim and agent_<id> can be killed and restarted");
  }
  std::string rest = spec.substr(at + 1);
  if (const auto plus = rest.find('+'); plus != std::string::npos) {
    std::string delay = rest.substr(plus + 1);
    rest = rest.substr(0, plus);
    int scale = 1000;
    if (delay.ends_with("ms")) {
      scale = 1;
      delay.resize(delay.size() - 2);
    } else if (delay.ends_with("s")) {
      delay.resize(delay.size() - 1);
    }
    kill.delay = std::chrono::milliseconds(static_cast<long long>(whole_number(delay, "--kill '" + spec + "' delay")) * scale);
  }
  if (rest.ends_with(":after-update")) {
    if (kill.process != "firesim") throw InputError("--kill '" + spec + "': only firesim has an after-update crash point");
    kill.after_update = true;
    rest.resize(rest.size() - std::string_view(":after-update").size());
  }
  kill.cycle = whole_number(rest, "--kill '" + spec + "' cycle");
  if (kill.cycle < 1) throw InputError("--kill '" + spec + "': cycles start at 1");
  return kill;
}

}  // namespace fais::launch
