cmake_minimum_required(VERSION 3.20)
project(frictune_consumer LANGUAGES CXX)

find_package(frictune REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE frictune::frictune)
