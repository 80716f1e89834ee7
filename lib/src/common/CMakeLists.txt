target_sources(frictune PRIVATE validation.cc)
