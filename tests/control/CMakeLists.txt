target_sources(frictune_tests PRIVATE
  anftsm_test.cc
  sliding_mode_family_test.cc)
