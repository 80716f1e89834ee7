target_sources(frictune PRIVATE
  disturbance.cc
  equilibrator.cc
  joint_friction.cc
  manipulator.cc)
