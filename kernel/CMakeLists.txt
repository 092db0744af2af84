# The kernel: fais::kernel_core is the world's clock and rules with no DDS (line of sight,
# comms, traffic, command checks, damage, score, the SQLite run record); fais::kernel_node binds
# it to DDS; `kernel` is the process. The parts are separate static libraries so that each
# builds and tests alone; fais::kernel_core links them all.
find_package(SQLite3 REQUIRED)

fais_add_library(NAME fais_kernel_los ALIAS fais::kernel_los SOURCES src/line_of_sight.cpp PUBLIC_LIBS fais::core)
fais_add_library(NAME fais_kernel_comms ALIAS fais::kernel_comms SOURCES src/comms_model.cpp PUBLIC_LIBS fais::core)
fais_add_library(NAME fais_kernel_traffic ALIAS fais::kernel_traffic SOURCES src/traffic.cpp PUBLIC_LIBS fais::core)
fais_add_library(NAME fais_kernel_record ALIAS fais::kernel_record SOURCES src/run_record.cpp
  PUBLIC_LIBS fais::core PRIVATE_LIBS SQLite::SQLite3)

# The rules the kernel owns itself, and the Kernel that runs a cycle over all the parts.
fais_add_library(NAME fais_kernel_core ALIAS fais::kernel_core
  SOURCES src/kernel_config.cpp src/score.cpp src/agent_health.cpp src/kernel.cpp
  PUBLIC_LIBS fais::kernel_los fais::kernel_comms fais::kernel_traffic fais::kernel_record)

fais_add_library(NAME fais_kernel_node ALIAS fais::kernel_node
  SOURCES src/kernel_node.cpp src/wire.cpp
  PUBLIC_LIBS fais::kernel_core fais::gis_node
  PRIVATE_LIBS spdlog::spdlog nlohmann_json::nlohmann_json)

fais_add_process(NAME kernel SOURCES src/kernel_main.cpp LIBS fais::kernel_node CLI11::CLI11)
