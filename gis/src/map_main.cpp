// `fais map DIR`: load a map folder, validate it, print its summary. Exit 2 on bad input.
#include <chrono>
#include <iostream>

#include "fais/core/error.hpp"
#include "fais/gis/map_loader.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fais map DIR   (a RoboCup Rescue map folder with map/ and config/)\n";
    return fais::kExitBadInput;
  }
  try {
    const auto t0 = std::chrono::steady_clock::now();
    fais::gis::LoadOptions load;
    load.notes = [](const std::string& note) { std::cout << note << "\n"; };
    load.warnings = [](const std::string& warning) { std::cout << "warning: " << warning << "\n"; };
    const fais::World world = fais::gis::load_map_folder(argv[1], load);
    const auto summary = fais::gis::summarise(world);
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::cout << fais::gis::format_summary(world, summary) << "  loaded in     " << static_cast<int>(ms) << " ms\n";
    return fais::kExitOk;
  } catch (const fais::InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return fais::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return fais::kExitRuntimeError;
  }
}
