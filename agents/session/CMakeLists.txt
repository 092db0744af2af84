# What every agent process does over DDS (fais/agent/session.hpp): fork-server start, the map, the
# join, its own senses, its commands; and for FAIS agents (wire.hpp) senses as agent::Sense and
# records said within the map's channels. Scripted agents, FAIS brigades and the station use it.
fais_add_library(NAME fais_agent_session ALIAS fais::agent_session
  SOURCES src/session.cpp src/wire.cpp
  PUBLIC_LIBS fais::gis_node fais::transport fais::agent_core
  PRIVATE_LIBS fais::process CLI11::CLI11 fais::kernel_comms)
