# The station's prediction (issue 14): fais::predict is DDS-free (features from what a station
# knows, the dataset from the standalone fire model, the FANN networks, the held-out metrics);
# `fais_predict` is `./fais dataset` and `./fais train`.
pkg_check_modules(FANN REQUIRED IMPORTED_TARGET fann)
fais_add_library(NAME fais_predict_core ALIAS fais::predict_core
  SOURCES src/features.cpp src/dataset.cpp src/network.cpp src/evaluation.cpp src/radiation.cpp
  PUBLIC_LIBS fais::core fais::sim_fire_core
  PRIVATE_LIBS fais::gis_core PkgConfig::FANN)
fais_add_process(NAME fais_predict SOURCES src/predict_main.cpp LIBS fais::predict_core CLI11::CLI11)
