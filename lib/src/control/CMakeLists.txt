target_sources(frictune PRIVATE
  anftsm.cc
  nominal_model.cc
  nonsingular_terminal_sliding_mode.cc
  pid.cc
  sliding_mode.cc
  switching_function.cc
  terminal_sliding_mode.cc)
