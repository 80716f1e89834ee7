target_sources(frictune PRIVATE scenario.cc variables.cc objective.cc tuner.cc)
