cmake_minimum_required(VERSION 3.20)
project(frictune VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FRICTUNE_BUILD_TESTS "Build the GoogleTest suite" ON)
option(FRICTUNE_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(FRICTUNE_NATIVE "Compile for this machine's instruction set (-march=native)" ON)
option(FRICTUNE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

include(GNUInstallDirs)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(Threads REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
# SLEEF, the vectorised sine and cosine of the position ripple, ships a pkg-config file only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SLEEF REQUIRED IMPORTED_TARGET sleef)

# Project-wide warnings and instruction set, applied to every target defined below.
add_compile_options(-Wall -Wextra)
if(FRICTUNE_NATIVE)
  add_compile_options(-march=native)
  # GCC 12 reports a false -Wmaybe-uninitialized inside its own AVX-512 intrinsics when
  # Eigen vectorises exp (GCC bug 105593); the warning is not about this code.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
    add_compile_options(-Wno-maybe-uninitialized)
  endif()
endif()
# GCC 12 with AVX-512 builds a 256- or 512-bit constant whose non-zero elements are equal
# and the others zero as a broadcast from a general register, so {2, 2, 0, 0} is stored as
# {2, 2, 2, 2} (tests/toolchain/constant_vector_test.cc shows it). Without moves from
# general to vector registers it loads such constants from memory, as written.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12
   AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-mtune-ctrl=^inter_unit_moves_to_vec)
endif()
if(FRICTUNE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(lib)
add_subdirectory(apps)

if(FRICTUNE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FRICTUNE_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

# Installation: library, headers and a package configuration for find_package(frictune).
include(CMakePackageConfigHelpers)
install(TARGETS frictune EXPORT frictuneTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS frictune_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY lib/include/frictune DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT frictuneTargets NAMESPACE frictune::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frictune)
configure_package_config_file(cmake/frictuneConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/frictuneConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frictune)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/frictuneConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/frictuneConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/frictuneConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/frictune)
