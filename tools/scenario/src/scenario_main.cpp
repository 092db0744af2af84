// fais_scenario: `./fais scenario --map DIR --seed S [...]`, a scenario made for a map (fires,
// refuges, hydrants, gas stations, brigades, the fire station), written as rcrs scenario XML and
// read back as a run would read it before it is kept. `fais run --scenario FILE` plays it.
#include <CLI/CLI.hpp>
#include <fstream>
#include <iostream>
#include <optional>
#include <set>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"
#include "fais/gis/scenario_maker.hpp"
#include "fais/scenario/jam_site.hpp"

int main(int argc, char** argv) {
  CLI::App app{"fais scenario: a scenario for a map from a seed (by default as many of each kind as the map's own)", "fais scenario"};
  std::string map_dir;
  std::string out;
  std::string brigades_from;
  fais::gis::ScenarioSpec spec;
  bool no_station = false;
  app.add_option("--map", map_dir, "map folder")->required()->check(CLI::ExistingDirectory);
  app.add_option("--seed", spec.seed, "random seed")->capture_default_str();
  app.add_option("--fires", spec.fires, "fires at cycle 0, in ordinary buildings")->check(CLI::NonNegativeNumber);
  app.add_option("--refuges", spec.refuges, "refuges")->check(CLI::NonNegativeNumber);
  app.add_option("--hydrants", spec.hydrants, "hydrants (on roads)")->check(CLI::NonNegativeNumber);
  app.add_option("--gas-stations", spec.gas_stations, "gas stations")->check(CLI::NonNegativeNumber);
  app.add_option("--brigades", spec.brigades, "fire brigades (on roads)")->check(CLI::NonNegativeNumber);
  app.add_flag("--no-station", no_station, "no fire station");
  app.add_option("--fire-cluster", spec.fire_cluster_m, "every fire within this many metres of the first (0: anywhere)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--brigades-from-fire", brigades_from, "A-B: brigades on roads A to B metres from the nearest fire");
  app.add_option("--fire-at", spec.fires_at, "a fire at this building (repeatable; the first is the cluster's centre)");
  bool jam_site = false;
  app.add_flag("--fire-at-jam-site", jam_site,
               "the first fire where the roads in extinguishing range hold the fewest brigades while buildings in range open onto other roads (a traffic case)");
  app.add_option("--out", out, "scenario file to write (default: standard output)");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    spec.fire_station = !no_station;
    if (!brigades_from.empty()) {
      const auto dash = brigades_from.find('-');
      try {
        if (dash == std::string::npos) throw std::invalid_argument("no dash");
        spec.brigades_from_fire_m = {std::stod(brigades_from.substr(0, dash)), std::stod(brigades_from.substr(dash + 1))};
      } catch (const std::logic_error&) {
        throw fais::InputError("--brigades-from-fire '" + brigades_from + "': expected A-B in metres, e.g. 150-300");
      }
      if (spec.brigades_from_fire_m->first > spec.brigades_from_fire_m->second) {
        throw fais::InputError("--brigades-from-fire '" + brigades_from + "': A is beyond B");
      }
    }
    const fais::World shipped = fais::gis::load_map_folder(map_dir);
    if (jam_site) {
      const fais::scenario::JamSite site = fais::scenario::find_jam_site(shipped, fais::gis::load_map_config(map_dir, std::nullopt));
      std::cerr << "fais scenario: jam site " << site.building << ": its in-range roads hold " << site.road_room << " brigades, "
                << site.stands << " buildings in range open onto other roads" << std::endl;
      spec.fires_at.insert(spec.fires_at.begin(), site.building);
    }
    const fais::Scenario made = fais::gis::make_scenario(shipped.map, shipped.scenario, spec);
    const std::string xml = fais::gis::scenario_xml(made);
    const std::filesystem::path file = out.empty() ? std::filesystem::temp_directory_path() / ("fais-scenario-" + std::to_string(::getpid()) + ".xml") : std::filesystem::path(out);
    {
      std::ofstream f(file);
      f << xml;
      if (!f) throw fais::Error(file.string() + ": cannot be written");
    }
    // Read back as a run reads it: what is kept is a scenario the gis accepts.
    fais::gis::LoadOptions load;
    load.scenario = file;
    const fais::World check = fais::gis::load_map_folder(map_dir, load);
    std::cerr << "fais scenario: " << check.map.name << " seed " << spec.seed << ": " << check.scenario.fires.size() << " fires, "
              << check.scenario.refuges.size() << " refuges, " << check.scenario.hydrants.size() << " hydrants, "
              << check.scenario.gas_stations.size() << " gas stations, " << check.scenario.count(fais::AgentKind::kFireBrigade)
              << " brigades, " << check.scenario.count(fais::AgentKind::kFireStation) << " fire station(s)"
              << (out.empty() ? "" : " -> " + out) << std::endl;
    if (out.empty()) {
      std::cout << xml;
      std::filesystem::remove(file);
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "fais scenario: " << e.what() << std::endl;
    return 2;
  }
}
