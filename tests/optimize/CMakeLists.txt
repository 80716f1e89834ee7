target_sources(frictune_tests PRIVATE genetic_algorithm_test.cc genetic_operators_test.cc
                                      island_epochs_test.cc worker_team_test.cc
                                      nlopt_minimizer_test.cc)
# The operators, the island schedule and the worker team are internal to the library:
# their tests read the private headers.
target_include_directories(frictune_tests PRIVATE ${PROJECT_SOURCE_DIR}/lib/src/optimize)
