add_library(frictune)
add_library(frictune::frictune ALIAS frictune)

target_include_directories(frictune PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(frictune PUBLIC cxx_std_17)
# Eigen's heap alignment depends on the instruction set (64 bytes with AVX-512, 16 with
# SSE2). Fixing it for the library and every consumer keeps an Eigen array allocated on
# one side of the library boundary freeable on the other, whatever -march each uses.
target_compile_definitions(frictune PUBLIC EIGEN_MAX_ALIGN_BYTES=64)
target_link_libraries(frictune
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE Ceres::ceres NLopt::nlopt Threads::Threads Boost::headers PkgConfig::SLEEF)

# One folder per concept; each adds its own sources to the target.
add_subdirectory(src/common)
add_subdirectory(src/data)
add_subdirectory(src/friction)
add_subdirectory(src/optimize)
add_subdirectory(src/identify)
add_subdirectory(src/diagnose)
add_subdirectory(src/report)
add_subdirectory(src/plant)
add_subdirectory(src/control)
add_subdirectory(src/sim)
add_subdirectory(src/tune)
add_subdirectory(src/fleet)
