add_subdirectory(core)
add_subdirectory(teams)
add_subdirectory(session)
# Agent processes. scripted_agent is the baseline team of the fault and multi-host runs (and the
# kernel tests' agent): random legal walks or a BFS goal, voice and radio every cycle, spraying
# the nearest burning building it has seen. The FAIS brigades and station come in later issues.
fais_add_process(NAME scripted_agent SOURCES scripted/scripted_agent_main.cpp
  LIBS fais::agent_session CLI11::CLI11 nlohmann_json::nlohmann_json)
