#include "fais/sim_fire/standalone.hpp"

#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <fstream>
#include <string_view>
#include <vector>
#include <cstdio>
#include <ostream>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/sim_fire/fire_model.hpp"

namespace fais::sim_fire {

namespace {

/// --cycles, or the map's own length (kernel.timesteps), as `fais run` plays it.
int cycles_of(const StandaloneOptions& options, const Config& config) {
  if (options.cycles > 0) return options.cycles;
  const std::int64_t n = config.get_int("kernel.timesteps", 300);
  if (n <= 0 || n > 100000) {
    const auto at = config.origin("kernel.timesteps");
    throw InputError((at ? at->file + ":" + std::to_string(at->line) + ": " : std::string()) +
                     "kernel.timesteps: must be 1-100000, got " + std::to_string(n));
  }
  return static_cast<int>(n);
}

/// Buildings set alight over a run, by cause.
std::array<std::uint32_t, kIgnitionCauses> ignitions_of(const std::vector<CycleRow>& run) {
  std::array<std::uint32_t, kIgnitionCauses> total{};
  for (const CycleRow& r : run)
    for (std::size_t k = 0; k < kIgnitionCauses; ++k) total[k] += r.ignitions[k];
  return total;
}

/// Mean and sample standard deviation of one figure across the seeds' runs.
struct Spread {
  double mean = 0, sd = 0;
};
Spread spread(const std::vector<double>& v) {
  Spread s;
  if (v.empty()) return s;
  for (double x : v) s.mean += x;
  s.mean /= static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0;
    for (double x : v) ss += (x - s.mean) * (x - s.mean);
    s.sd = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  return s;
}

int run_seed_range(const StandaloneOptions& options, StopLatch& stop, std::ostream& out) {
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  const auto [first, last] = *options.seeds;
  const std::uint64_t count = last - first + 1;
  std::vector<std::vector<CycleRow>> runs;
  // The files are read once; each seed only draws its own city on a copy, as load_map_folder
  // does after reading them: random.seed set, floors and materials drawn from it.
  gis::LoadOptions load;
  load.seed = first;
  const World first_city = gis::load_map_folder(options.map_dir, load);
  const Config first_config = gis::load_map_config(options.map_dir, first);
  const std::string& map_name = first_city.map.name;
  const int run_cycles = cycles_of(options, first_config);
  char line[256];
  for (std::uint64_t seed = first; seed <= last && !stop.stopped(); ++seed) {
    World world = first_city;
    Config config = first_config;
    config.set("random.seed", std::to_string(seed), "--seeds");
    world.seed = seed;
    gis::place_floors_and_materials(world.map, config, seed);
    ViewFactors factors = load_or_compute(world.map, RadiationConfig::from(config), seed, options.cache_dir);
    runs.push_back(run_standalone(world, config, seed, run_cycles, std::move(factors)));
    const auto ignited = ignitions_of(runs.back());
    const double elapsed = std::chrono::duration<double>(Clock::now() - t0).count();
    const double left = elapsed / static_cast<double>(runs.size()) * static_cast<double>(count - runs.size());
    std::snprintf(line, sizeof line,
                  "firesim: seed %llu (%zu/%llu): final score %.4f, %u burning, %u burnt out; ignited: %u scenario, %u "
                  "random, %u gas station, %u spread; %.1f s, about %.0f s left",
                  static_cast<unsigned long long>(seed), runs.size(), static_cast<unsigned long long>(count),
                  runs.back().empty() ? 1.0 : runs.back().back().damage_score, runs.back().empty() ? 0U : runs.back().back().burning,
                  runs.back().empty() ? 0U : runs.back().back().burnt_out, ignited[0], ignited[1], ignited[2], ignited[3],
                  elapsed, left);
    out << line << std::endl;
  }
  if (runs.size() < count) out << "firesim: interrupted after " << runs.size() << " of " << count << " seeds" << std::endl;
  if (runs.empty()) return kExitOk;

  const int cycles = static_cast<int>(runs.front().size());
  struct Row {
    int cycle;
    Spread burning, burnt_out, score;
  };
  std::vector<Row> rows;
  for (int c = 0; c < cycles; ++c) {
    std::vector<double> burning, burnt_out, score;
    for (const auto& run : runs) {
      burning.push_back(run[static_cast<std::size_t>(c)].burning);
      burnt_out.push_back(run[static_cast<std::size_t>(c)].burnt_out);
      score.push_back(run[static_cast<std::size_t>(c)].damage_score);
    }
    rows.push_back({c + 1, spread(burning), spread(burnt_out), spread(score)});
  }
  out << "firesim: " << map_name << ", seeds " << first << "-" << first + runs.size() - 1
      << ", mean and standard deviation over " << runs.size() << " cities\n"
      << "cycle   burning         burnt out       score" << std::endl;
  const int step = std::max(1, cycles / 10);
  std::array<Spread, kIgnitionCauses> ignited;
  for (std::size_t k = 0; k < kIgnitionCauses; ++k) {
    std::vector<double> v;
    for (const auto& run : runs) v.push_back(ignitions_of(run)[k]);
    ignited[k] = spread(v);
  }
  for (const Row& r : rows) {
    if (r.cycle % step != 0 && r.cycle != 50 && r.cycle != 100 && r.cycle != cycles) continue;
    std::snprintf(line, sizeof line, "%5d   %6.1f +- %-5.1f  %6.1f +- %-5.1f  %.4f +- %.4f", r.cycle, r.burning.mean,
                  r.burning.sd, r.burnt_out.mean, r.burnt_out.sd, r.score.mean, r.score.sd);
    out << line << std::endl;
  }
  std::snprintf(line, sizeof line,
                "buildings ignited per run: scenario %.1f +- %.1f, random %.1f +- %.1f, gas station %.1f +- %.1f, "
                "spread %.1f +- %.1f",
                ignited[0].mean, ignited[0].sd, ignited[1].mean, ignited[1].sd, ignited[2].mean, ignited[2].sd,
                ignited[3].mean, ignited[3].sd);
  out << line << std::endl;
  if (!options.csv.empty()) {
    std::ofstream csv(options.csv, std::ios::trunc);
    csv << "cycle,seeds,burning_mean,burning_sd,burnt_out_mean,burnt_out_sd,score_mean,score_sd\n";
    for (const Row& r : rows) {
      std::snprintf(line, sizeof line, "%d,%zu,%.4f,%.4f,%.4f,%.4f,%.6f,%.6f\n", r.cycle, runs.size(), r.burning.mean,
                    r.burning.sd, r.burnt_out.mean, r.burnt_out.sd, r.score.mean, r.score.sd);
      csv << line;
    }
    if (!csv.flush()) throw Error("cannot write " + options.csv.string());
    out << "firesim: wrote " << rows.size() << " rows to " << options.csv.string() << std::endl;
  }
  std::snprintf(line, sizeof line, "firesim: %zu seeds in %.1f s", runs.size(),
                std::chrono::duration<double>(Clock::now() - t0).count());
  out << line << std::endl;
  return kExitOk;
}

}  // namespace

std::pair<std::uint64_t, std::uint64_t> parse_seed_range(const std::string& text) {
  const auto dash = text.find('-');
  auto number = [&](std::string_view s) {
    std::uint64_t v = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
    if (s.empty() || ec != std::errc() || end != s.data() + s.size()) {
      throw InputError("--seeds '" + text + "': expected A-B with A <= B, two non-negative integers");
    }
    return v;
  };
  const std::string_view all(text);
  const std::uint64_t a = number(all.substr(0, dash));
  const std::uint64_t b = dash == std::string_view::npos ? a : number(all.substr(dash + 1));
  if (b < a) throw InputError("--seeds '" + text + "': the first seed is after the last");
  if (b - a >= 100000) throw InputError("--seeds '" + text + "': more than 100000 seeds");
  return {a, b};
}

int run_standalone_command(const StandaloneOptions& options, StopLatch& stop, std::ostream& out) {
  if (options.seeds) return run_seed_range(options, stop, out);
  using Clock = std::chrono::steady_clock;
  const auto t0 = Clock::now();
  gis::LoadOptions load;
  load.seed = options.seed;
  const World world = gis::load_map_folder(options.map_dir, load);
  const Config config = gis::load_map_config(options.map_dir, options.seed);
  const FireConfig fire_config = FireConfig::from(config);
  const std::uint64_t seed = options.seed.value_or(world.seed);
  CacheOutcome cache;
  ViewFactors factors = load_or_compute(world.map, RadiationConfig::from(config), seed, options.cache_dir, &cache);
  out << "firesim: " << world.map.name << ", " << world.map.buildings.size() << " buildings, "
      << world.scenario.fires.size() << " scenario fires, seed " << seed << "; view factors "
      << (cache.status == CacheOutcome::Status::kHit ? "cached" : "computed") << " in "
      << static_cast<int>(cache.milliseconds) << " ms" << std::endl;

  FireModel model(world, fire_config, std::move(factors), seed);
  std::vector<CycleRow> rows;
  char line[200];
  const int cycles = cycles_of(options, config);
  for (int c = 1; c <= cycles; ++c) {
    if (stop.stopped()) {
      out << "firesim: interrupted after cycle " << (c - 1) << std::endl;
      break;
    }
    const StepReport report = model.step();
    rows.push_back(summarise(model, world.map));
    for (const Ignition& g : report.ignitions) ++rows.back().ignitions[static_cast<std::size_t>(g.cause)];
    const CycleRow& r = rows.back();
    if (c % std::max(1, cycles / 10) == 0 || c == cycles) {
      std::snprintf(line, sizeof line, "cycle %4d  burning %4u  burnt out %4u  burnt area %6.2f%%  score %.4f", r.cycle,
                    r.burning, r.burnt_out, 100 * r.burnt_area_ratio, r.damage_score);
      out << line << std::endl;
    }
  }
  if (!options.csv.empty()) {
    write_csv(options.csv, rows);
    out << "firesim: wrote " << rows.size() << " rows to " << options.csv.string() << std::endl;
  }
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::snprintf(line, sizeof line, "firesim: %zu cycles in %.2f s; final score %.4f, burnt area %.2f%%", rows.size(), s,
                rows.empty() ? 1.0 : rows.back().damage_score, rows.empty() ? 0.0 : 100 * rows.back().burnt_area_ratio);
  out << line << std::endl;
  const auto ignited = ignitions_of(rows);
  std::snprintf(line, sizeof line, "firesim: buildings ignited: %u scenario, %u random, %u gas station, %u spread",
                ignited[0], ignited[1], ignited[2], ignited[3]);
  out << line << std::endl;
  return kExitOk;
}

}  // namespace fais::sim_fire
