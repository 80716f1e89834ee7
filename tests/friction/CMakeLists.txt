target_sources(frictune_tests PRIVATE stribeck_test.cc)
