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
  ${lib}/src/data/parse_number.cc
  ${lib}/src/data/speed_sweep.cc
  ${lib}/src/friction/stribeck.cc
  ${lib}/src/friction/parameter_layout.cc
  ${lib}/src/friction/effect.cc
  ${lib}/src/friction/friction_model.cc
  ${lib}/src/friction/model_json.cc
  ${lib}/src/friction/effects/stribeck_exponent.cc
  ${lib}/src/friction/effects/temperature.cc
  ${lib}/src/friction/effects/load_dependent.cc
  ${lib}/src/friction/effects/lugre.cc
  ${lib}/src/friction/effects/quadratic_viscous.cc
  ${lib}/src/friction/effects/position_ripple.cc
  ${lib}/src/friction/effects/inertia.cc
  ${lib}/src/plant/joint_friction.cc
  ${lib}/src/sim/config.cc)
target_include_directories(frictune_parsers PUBLIC ${lib}/include)
target_link_libraries(frictune_parsers PUBLIC nlohmann_json::nlohmann_json)

foreach(name csv_reader sim_config command_line fit_json)
  add_executable(fuzz_${name} ${name}_fuzzer.cc)
  target_link_libraries(fuzz_${name} PRIVATE frictune_parsers)
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
endforeach()
