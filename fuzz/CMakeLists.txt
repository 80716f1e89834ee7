# libFuzzer targets for frictune's parsers, built with AddressSanitizer and
# UndefinedBehaviorSanitizer. A project of its own, so that only the parsers (not Ceres,
# NLopt or the solvers) are compiled with the fuzzer's instrumentation:
#   cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ && cmake --build build-fuzz
# scripts/fuzz does this and runs every target; docs/fuzzing.md says how to run longer.
cmake_minimum_required(VERSION 3.20)
project(frictune_fuzz LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "libFuzzer needs clang: configure with -DCMAKE_CXX_COMPILER=clang++")
endif()
find_package(nlohmann_json 3 REQUIRED)

set(sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
add_compile_options(-g -O1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link ${sanitizers})
add_link_options(${sanitizers})

set(lib ${CMAKE_CURRENT_SOURCE_DIR}/../lib)
add_library(frictune_parsers STATIC
  ${lib}/src/common/validation.cc
  ${lib}/src/control/switching_function.cc
  ${lib}/src/data/csv_text.cc
  ${lib}/src/data/csv_reader.cc
  ${lib}/src/data/drive.cc
  ${lib}/src/data/measurements.cc
  ${lib}/src/data/nearest_names.cc
  ${lib}/src/data/parse_number.cc
  ${lib}/src/data/speed_sweep.cc
  ${lib}/src/friction/stribeck.cc
  ${lib}/src/friction/parameter_layout.cc
  ${lib}/src/friction/effect.cc
  ${lib}/src/friction/friction_model.cc
  ${lib}/src/friction/model_json.cc
  ${lib}/src/friction/synthetic.cc
  ${lib}/src/friction/effects/stribeck_exponent.cc
  ${lib}/src/friction/effects/temperature.cc
  ${lib}/src/friction/effects/load_dependent.cc
  ${lib}/src/friction/effects/lugre.cc
  ${lib}/src/friction/effects/quadratic_viscous.cc
  ${lib}/src/friction/effects/position_ripple.cc
  ${lib}/src/friction/effects/inertia.cc
  ${lib}/src/plant/joint_friction.cc
  ${lib}/src/sim/config.cc
  ${lib}/src/sim/reference.cc)
target_include_directories(frictune_parsers PUBLIC ${lib}/include)
target_link_libraries(frictune_parsers PUBLIC nlohmann_json::nlohmann_json)

# Scenario files resolve each scenario's friction and may identify a compensation from a
# sweep (the separable solver and what it stands on); their objective settings are defined
# beside the objective, which runs the closed loop.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)  # for its Jet header only
find_package(NLopt REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)
add_library(frictune_scenarios STATIC
  ${lib}/src/data/differentiate.cc
  ${lib}/src/identify/bounded_least_squares.cc
  ${lib}/src/identify/bounds.cc
  ${lib}/src/identify/identifier.cc
  ${lib}/src/identify/inertia_estimate.cc
  ${lib}/src/identify/model_data.cc
  ${lib}/src/identify/model_derivatives.cc
  ${lib}/src/identify/objective.cc
  ${lib}/src/identify/position_period.cc
  ${lib}/src/identify/separable_identifier.cc
  ${lib}/src/identify/uncertainty.cc
  ${lib}/src/identify/vectorised_branch.cc
  ${lib}/src/identify/vector_sincos.cc
  ${lib}/src/control/anftsm.cc
  ${lib}/src/control/nominal_model.cc
  ${lib}/src/control/nonsingular_terminal_sliding_mode.cc
  ${lib}/src/control/pid.cc
  ${lib}/src/control/sliding_mode.cc
  ${lib}/src/control/terminal_sliding_mode.cc
  ${lib}/src/optimize/box_problem.cc
  ${lib}/src/optimize/worker_team.cc
  ${lib}/src/plant/disturbance.cc
  ${lib}/src/plant/equilibrator.cc
  ${lib}/src/plant/manipulator.cc
  ${lib}/src/sim/encoder.cc
  ${lib}/src/sim/metrics.cc
  ${lib}/src/sim/simulation.cc
  ${lib}/src/sim/simulator.cc
  ${lib}/src/sim/trajectory.cc
  ${lib}/src/tune/objective.cc
  ${lib}/src/tune/scenario.cc
  ${lib}/src/tune/scenario_file.cc
  ${lib}/src/tune/variables.cc)
target_link_libraries(frictune_scenarios PUBLIC frictune_parsers Eigen3::Eigen Ceres::ceres
                      NLopt::nlopt Boost::headers Threads::Threads PkgConfig::SLEEF)

foreach(name csv_reader sim_config command_line fit_json tune_scenarios)
  add_executable(fuzz_${name} ${name}_fuzzer.cc)
  target_link_libraries(fuzz_${name} PRIVATE frictune_parsers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_tune_scenarios PRIVATE frictune_scenarios)
