target_sources(frictune_tests PRIVATE parse_number_test.cc measurements_test.cc csv_reader_test.cc
                                      synthetic_test.cc)
