cmake_minimum_required(VERSION 3.20)
project(frictune_consumer LANGUAGES CXX)

find_package(frictune REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE frictune::frictune)

# The README's library snippet, written out by consume_installed.cmake.
if(DEFINED README_SNIPPET)
  add_executable(readme_snippet ${README_SNIPPET})
  target_link_libraries(readme_snippet PRIVATE frictune::frictune)
endif()
