target_sources(frictune_tests PRIVATE objective_test.cc bounds_test.cc identifier_test.cc
                                      genetic_identifier_test.cc)
