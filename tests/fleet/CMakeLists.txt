target_sources(frictune_tests PRIVATE manifest_test.cc shard_test.cc content_hash_test.cc
                                      drift_test.cc batch_test.cc fleet_table_test.cc
                                      fleet_cli_test.cc)
add_test(NAME fleet.engine COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/engine_test.sh $<TARGET_FILE:frictune_cli>)
set_tests_properties(fleet.engine PROPERTIES TIMEOUT 600)
