target_sources(frictune PRIVATE objective.cc bounds.cc identifier.cc genetic_identifier.cc)
