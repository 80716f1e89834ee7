target_sources(frictune_tests PRIVATE csv_reader_test.cc synthetic_test.cc)
