target_sources(frictune_tests PRIVATE stribeck_test.cc synthetic_test.cc friction_model_test.cc)
