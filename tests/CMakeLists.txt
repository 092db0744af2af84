# Unit tests (Catch2, one folder per library) and multi-process tests over real DDS.
add_subdirectory(unit)
add_subdirectory(unit/kernel)
add_subdirectory(unit/sim_fire)
add_subdirectory(e2e)
add_subdirectory(interop)
