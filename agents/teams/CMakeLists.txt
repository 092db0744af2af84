# fais::teams: the one table of the teams a run can field (which brigade policy, which station).
fais_add_library(NAME fais_teams ALIAS fais::teams
  SOURCES src/teams.cpp
  PUBLIC_LIBS fais::core)
