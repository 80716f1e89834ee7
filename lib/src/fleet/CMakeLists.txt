target_sources(frictune PRIVATE manifest.cc shard.cc content_hash.cc result_store.cc drift.cc
                               batch.cc identify_joint.cc diagnose_joint.cc
                               fleet_table.cc joint_files.cc)
