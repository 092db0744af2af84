# What FAIS brigades and the station share, DDS-free: the message codec, the agent's world model
# built from its senses and what it hears, and its knowledge of which roads are open.
fais_add_library(NAME fais_agent_core ALIAS fais::agent_core
  SOURCES src/codec.cpp src/agent_world.cpp src/road_knowledge.cpp
  PUBLIC_LIBS fais::core)
