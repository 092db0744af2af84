// fais_report: `./fais report RUN...`, the anatomy of each run from its record (anatomy.hpp).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "fais/core/error.hpp"
#include "fais/eval/anatomy.hpp"

namespace fs = std::filesystem;

int main(int argc, char** argv) {
  CLI::App app{"fais report: the anatomy of a run, from its record (run.sqlite)", "fais report"};
  std::vector<std::string> runs;
  app.add_option("RUN", runs, "run folders (with run.sqlite), or run.sqlite files")->required();
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  int rc = 0;
  for (const std::string& run : runs) {
    const fs::path folder = fs::is_directory(run) ? fs::path(run) : fs::path(run).parent_path();
    const fs::path record = fs::is_directory(run) ? folder / "run.sqlite" : fs::path(run);
    try {
      if (!fs::is_regular_file(record)) throw fais::InputError(record.string() + ": no such record");
      std::cout << "== " << run;
      // summary.json (fais run writes it when a run ends) names the map and the final score.
      if (std::ifstream in(folder / "summary.json"); in) {
        try {
          const auto s = nlohmann::json::parse(in);
          std::cout << ": " << s.value("map", "?") << ", score " << s.value("building_damage_score", 0.0) << ", "
                    << s.value("status", "?");
        } catch (const nlohmann::json::exception&) {
          std::cout << " (summary.json unreadable)";
        }
      }
      fais::eval::RunAnatomy anatomy = fais::eval::anatomy_of(record);
      fais::eval::add_station_knowledge(anatomy, folder);
      std::cout << "\n" << fais::eval::anatomy_text(anatomy);
    } catch (const std::exception& e) {
      std::cerr << "fais report: " << e.what() << std::endl;
      rc = 2;
    }
  }
  return rc;
}
