# Unit and property tests of the fire simulator's core.
fais_add_unit_test(NAME fais_sim_fire_radiation_tests SOURCES test_view_factors.cpp
  LIBS fais::sim_fire_radiation fais::gis_core)
fais_add_unit_test(NAME fais_sim_fire_model_tests SOURCES test_fire_model.cpp test_server_defaults.cpp test_ignition.cpp
  LIBS fais::sim_fire_core fais::gis_core)
