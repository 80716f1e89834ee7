target_sources(frictune_tests PRIVATE cli_test.cc simulate_cli_test.cc tune_cli_test.cc
                                      report_cli_test.cc generate_effects_cli_test.cc)
