// `./fais dataset` and `./fais train` (issue 14): examples from the standalone fire model, and the
// FANN networks trained on them with the held-out table beside the baselines.
#include <CLI/CLI.hpp>

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <set>

#include "fais/core/error.hpp"
#include "fais/predict/dataset.hpp"
#include "fais/predict/evaluation.hpp"
#include "fais/predict/network.hpp"

namespace {

using namespace fais::predict;

/// One progress line: scenarios done of the total and the time left, rewritten in place on a
/// terminal, a line per tenth when piped (as ./fais's install and build lines).
std::function<void(int, int)> progress_line() {
  const auto t0 = std::chrono::steady_clock::now();
  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  return [t0, terminal](int done, int total) {
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double left = done > 0 ? s / done * (total - done) : 0;
    const int tenth = std::max(1, total / 10);
    if (!terminal && done % tenth != 0 && done != total) return;
    std::fprintf(stderr, "%sdataset: %d/%d scenarios, %.0f s, about %.0f s left%s", terminal ? "\r" : "", done, total, s, left,
                 terminal && done != total ? "   " : "\n");
    std::fflush(stderr);
  };
}

std::set<std::string> map_names(const std::vector<Example>& rows) {
  std::set<std::string> out;
  for (const Example& e : rows) out.insert(e.map);
  return out;
}

int run(int argc, char** argv) {
  CLI::App app{"fais dataset | train: the station's fire-spread prediction (FANN)", "fais"};
  app.require_subcommand(1);
  DatasetOptions d;
  std::filesystem::path out_csv = "runs/dataset.csv";
  auto* dataset = app.add_subcommand("dataset", "examples from the standalone fire model over random scenarios");
  dataset->add_option("--maps", d.maps, "map folders")->required()->check(CLI::ExistingDirectory);
  dataset->add_option("--scenarios", d.scenarios_per_map, "scenarios per map");
  dataset->add_option("--cycles", d.cycles, "cycles per scenario");
  dataset->add_option("--seed", d.seed, "seed of the scenarios");
  dataset->add_option("--cache", d.cache_dir, "view-factor cache folder");
  dataset->add_option("--out", out_csv, "CSV file to write");

  std::filesystem::path data_csv = "runs/dataset.csv";
  std::filesystem::path net_dir = "runs/networks";
  std::vector<std::string> holdout;
  std::filesystem::path evaluate;
  TrainOptions t;
  auto* train = app.add_subcommand("train", "train the networks on a dataset and print the held-out table");
  train->add_option("--data", data_csv, "dataset CSV (from ./fais dataset)");
  train->add_option("--holdout-map", holdout, "map names held out whole (default: none; scenarios 5, 10, ... of every map are held out)");
  train->add_option("--out", net_dir, "folder for ignition.net and water.net");
  train->add_option("--epochs", t.epochs, "RPROP epochs");
  train->add_option("--hidden", t.hidden, "hidden units");
  train->add_option("--seed", t.seed, "seed of the initial weights");
  train->add_option("--evaluate", evaluate, "a folder with saved ignition.net and water.net: evaluate it on --data instead of training");
  bool held_out_only = false;
  DatasetOptions fresh;
  fresh.scenarios_per_map = 40;
  fresh.cycles = 80;
  fresh.seed = 1000;
  train->add_option("--maps", fresh.maps, "with --evaluate: draw fresh scenarios on these map folders instead of reading --data")
      ->check(CLI::ExistingDirectory);
  train->add_option("--scenarios", fresh.scenarios_per_map, "with --maps: scenarios per map (default 40)");
  train->add_option("--scenario-seed", fresh.seed, "with --maps: the scenarios' seed (default 1000, apart from the training seeds)");
  train->add_option("--cache", fresh.cache_dir, "with --maps: view-factor cache folder");
  train->add_flag("--held-out", held_out_only, "with --evaluate: only the rows training holds out (the table training printed)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  if (*dataset) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto examples = generate_dataset(d, progress_line());
    if (out_csv.has_parent_path()) std::filesystem::create_directories(out_csv.parent_path());
    std::ofstream out(out_csv);
    write_csv(out, examples);
    if (!out.flush()) throw fais::Error(out_csv.string() + ": cannot write");
    int ignite = 0;
    for (const Example& e : examples) ignite += e.kind == Example::Kind::kIgnite;
    std::printf("dataset: %zu examples (%d ignition, %zu water) from %zu maps x %d scenarios in %.1f s -> %s\n", examples.size(), ignite,
                examples.size() - static_cast<std::size_t>(ignite), d.maps.size(), d.scenarios_per_map,
                std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), out_csv.c_str());
    return 0;
  }
  if (!fresh.maps.empty() && evaluate.empty()) throw fais::InputError("--maps: only with --evaluate (training reads --data)");
  const auto rows = fresh.maps.empty() ? read_csv(data_csv) : generate_dataset(fresh, progress_line());
  const auto maps = map_names(rows);
  std::set<std::string> held(holdout.begin(), holdout.end());
  if (!evaluate.empty()) {
    // The baseline's per-fieryness means come from the training side when there is one.
    std::vector<Example> chosen, baseline_rows;
    for (const Example& e : rows) {
      const bool out = held_out(e, held);
      if (!held_out_only || out) chosen.push_back(e);
      if (!held_out_only || !out) baseline_rows.push_back(e);
    }
    std::printf("evaluate: %s on %s%zu rows of %s\n", evaluate.c_str(), held_out_only ? "the held-out " : "all ", chosen.size(),
                fresh.maps.empty() ? data_csv.c_str() : "fresh scenarios");
    const Network ignition = Network::load(evaluate / "ignition.net", 3);
    const Network water = Network::load(evaluate / "water.net", 1);
    std::array<double, 3> thresholds{0.5, 0.5, 0.5};
    if (std::ifstream th(evaluate / "thresholds.txt"); th) th >> thresholds[0] >> thresholds[1] >> thresholds[2];
    print_table(std::cout, chosen, ignition, water, thresholds, baseline_rows);
    return 0;
  }
  std::vector<Example> train_rows, test_rows;
  for (const Example& e : rows) (held_out(e, held) ? test_rows : train_rows).push_back(e);
  std::printf("train: %zu rows; held out: %zu (maps held out whole:", rows.size(), test_rows.size());
  for (const auto& m : held) std::printf(" %s", m.c_str());
  std::printf("; and scenarios 5, 10, ... of every map)\n");
  const auto t0 = std::chrono::steady_clock::now();
  Trained trained = train_networks(train_rows, t);
  std::filesystem::create_directories(net_dir);
  trained.ignition.save(net_dir / "ignition.net");
  trained.water.save(net_dir / "water.net");
  std::ofstream(net_dir / "thresholds.txt") << trained.thresholds[0] << " " << trained.thresholds[1] << " " << trained.thresholds[2] << "\n";
  std::printf("train: %d epochs, %d hidden, seed %llu in %.1f s; thresholds %.2f %.2f %.2f (best F1 on the training side); saved in %s\n", t.epochs,
              t.hidden, static_cast<unsigned long long>(t.seed), std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
              trained.thresholds[0], trained.thresholds[1], trained.thresholds[2], net_dir.c_str());
  print_table(std::cout, test_rows, trained.ignition, trained.water, trained.thresholds, train_rows);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::cerr << "fais: " << e.what() << std::endl;
    return 2;
  }
}
