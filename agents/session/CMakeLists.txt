# What every agent process does over DDS (fais/agent/session.hpp): fork-server start, the map, the
# join, its own senses, its commands. Scripted agents and FAIS brigades both use it.
fais_add_library(NAME fais_agent_session ALIAS fais::agent_session
  SOURCES src/session.cpp
  PUBLIC_LIBS fais::gis_node fais::transport
  PRIVATE_LIBS fais::process CLI11::CLI11)
