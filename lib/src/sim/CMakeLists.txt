target_sources(frictune PRIVATE
  config.cc
  encoder.cc
  metrics.cc
  reference.cc
  simulation.cc
  simulator.cc
  trajectory.cc)
