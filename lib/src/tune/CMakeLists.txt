target_sources(frictune PRIVATE scenario.cc scenario_file.cc variables.cc objective.cc tuner.cc)
