target_sources(frictune_tests PRIVATE
  closed_loop_test.cc
  config_test.cc
  divergence_test.cc
  encoder_test.cc
  metrics_test.cc
  reference_test.cc
  rk4_test.cc
  simulation_test.cc
  unmodelled_effects_test.cc)
