target_sources(frictune_tests PRIVATE
  disturbance_test.cc
  equilibrator_test.cc
  joint_friction_test.cc
  manipulator_test.cc)
