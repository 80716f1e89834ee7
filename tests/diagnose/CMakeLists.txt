target_sources(frictune_tests PRIVATE binned_structure_test.cc serial_correlation_test.cc
                                      position_structure_test.cc cross_validation_test.cc
                                      diagnosis_test.cc hidden_effect_test.cc diagnose_cli_test.cc
                                      lugre_start_test.cc)
