# What FAIS brigades and the station share, DDS-free: the message codec so far; the agent's world
# model built from its senses and what it hears comes with the brigade (issue 12).
fais_add_library(NAME fais_agent_core ALIAS fais::agent_core
  SOURCES src/codec.cpp src/agent_world.cpp
  PUBLIC_LIBS fais::core)
