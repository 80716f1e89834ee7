target_sources(frictune_tests PRIVATE cli_test.cc)
