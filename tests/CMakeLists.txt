find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(frictune_tests)
target_link_libraries(frictune_tests PRIVATE frictune::frictune GTest::gtest GTest::gtest_main)
target_include_directories(frictune_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(frictune_tests PRIVATE
  FRICTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FRICTUNE_CLI="$<TARGET_FILE:frictune_cli>")
if(FRICTUNE_SANITIZE)
  target_compile_definitions(frictune_tests PRIVATE FRICTUNE_SANITIZED=1)
endif()
add_dependencies(frictune_tests frictune_cli)

# Tests mirror lib/: one folder per concept, each adding its sources.
add_subdirectory(data)
add_subdirectory(friction)
add_subdirectory(optimize)
add_subdirectory(identify)
add_subdirectory(diagnose)
add_subdirectory(report)
add_subdirectory(plant)
add_subdirectory(control)
add_subdirectory(sim)
add_subdirectory(tune)
add_subdirectory(fleet)
add_subdirectory(apps)
add_subdirectory(toolchain)

gtest_discover_tests(frictune_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_subdirectory(install)

add_test(NAME Scripts.SetupWithoutSudoListsThePackages
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/scripts/setup_without_sudo_test.sh
                 ${PROJECT_SOURCE_DIR}/scripts/setup)
set_tests_properties(Scripts.SetupWithoutSudoListsThePackages PROPERTIES PASS_REGULAR_EXPRESSION "PASS")
