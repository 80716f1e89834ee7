target_sources(frictune_tests PRIVATE parse_number_test.cc measurements_test.cc csv_reader_test.cc
                                      speed_sweep_test.cc nearest_names_test.cc)
