target_sources(frictune_tests PRIVATE fit_json_test.cc output_file_test.cc)
