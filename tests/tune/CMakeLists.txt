target_sources(frictune_tests PRIVATE variables_test.cc scenario_test.cc objective_test.cc tuner_test.cc)
