find_package(benchmark REQUIRED)

# frictune_add_benchmark(NAME SOURCES...): a Google Benchmark program linked to the library.
function(frictune_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE frictune::frictune benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FRICTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

frictune_add_benchmark(simulate_benchmark simulate_benchmark.cc)
frictune_add_benchmark(tune_benchmark tune_benchmark.cc)
frictune_add_benchmark(identify_methods_benchmark identify_methods_benchmark.cc)
frictune_add_benchmark(csv_reader_benchmark csv_reader_benchmark.cc)
frictune_add_benchmark(report_benchmark report_benchmark.cc)

frictune_add_benchmark(genetic_identify_benchmark genetic_identify_benchmark.cc)
# BM_BreedingAlone times the GA's operators, which lib/src/optimize keeps to itself.
target_include_directories(genetic_identify_benchmark PRIVATE
  ${PROJECT_SOURCE_DIR}/lib/src/optimize)

# pagmo2's sga on the same problem, timed in the same run; optional (Debian libpagmo-dev).
find_package(pagmo QUIET)
if(pagmo_FOUND)
  target_compile_definitions(genetic_identify_benchmark PRIVATE FRICTUNE_HAVE_PAGMO=1)
  target_link_libraries(genetic_identify_benchmark PRIVATE Pagmo::pagmo)
else()
  message(STATUS "pagmo2 not found: genetic_identify_benchmark runs without the pagmo comparison")
endif()
frictune_add_benchmark(effects_benchmark effects_benchmark.cc)
frictune_add_benchmark(diagnose_benchmark diagnose_benchmark.cc)

# The fleet end to end through the frictune command.
frictune_add_benchmark(fleet_benchmark fleet_benchmark.cc)
target_compile_definitions(fleet_benchmark PRIVATE FRICTUNE_CLI="$<TARGET_FILE:frictune_cli>")
add_dependencies(fleet_benchmark frictune_cli)
