# Installs this build into a scratch prefix, then configures, builds and runs a small
# project that finds it with find_package(frictune). Skipped in sanitizer builds, whose
# static library would need the sanitizer runtime in the consumer too.
if(NOT FRICTUNE_SANITIZE)
  add_test(NAME InstalledPackage.ConsumerBuildsAndRuns
           COMMAND ${CMAKE_COMMAND}
                   -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test
                   -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}
                   -DREADME=${PROJECT_SOURCE_DIR}/README.md
                   -DSWEEP=${PROJECT_SOURCE_DIR}/data/example_sweep.csv
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/consume_installed.cmake)
  # The consumer prints J_e of a two-row sweep whose value is known (see main.cc); the
  # README's library snippet is built and run beside it.
  set_tests_properties(InstalledPackage.ConsumerBuildsAndRuns PROPERTIES
                       PASS_REGULAR_EXPRESSION "consumer: J_e = 0.00625 .*readme snippet: built and ran"
                       TIMEOUT 600)
endif()
