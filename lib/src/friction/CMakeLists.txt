target_sources(frictune PRIVATE stribeck.cc)
