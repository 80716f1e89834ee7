target_sources(frictune_tests PRIVATE manifest_test.cc shard_test.cc content_hash_test.cc
                                      drift_test.cc batch_test.cc fleet_table_test.cc
                                      fleet_cli_test.cc)
