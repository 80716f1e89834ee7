target_sources(frictune_tests PRIVATE stribeck_test.cc synthetic_test.cc)
