find_package(benchmark REQUIRED)

# frictune_add_benchmark(NAME SOURCES...): a Google Benchmark program linked to the library.
function(frictune_add_benchmark name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE frictune::frictune benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE FRICTUNE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endfunction()

# frictune_add_benchmark(genetic_identify_benchmark genetic_identify_benchmark.cc)
frictune_add_benchmark(identify_methods_benchmark identify_methods_benchmark.cc)

