# fais::process: child processes and the agents' fork server, on their own (namespace
# fais::launch, the launcher's): agent executables serve forks and link nothing of the launcher,
# which sits above the agents.
fais_add_library(NAME fais_process ALIAS fais::process
  SOURCES src/process.cpp src/fork_server.cpp
  PUBLIC_LIBS fais::core)
