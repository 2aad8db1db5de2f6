# The smallest user of the installed package: find_package(mmm) and a program linking every
# library. Only configured (and generated) by run_find_package.cmake, which fails on any warning.
cmake_minimum_required(VERSION 3.25)
project(mmm_find_package LANGUAGES CXX)
find_package(mmm CONFIG REQUIRED)
file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/main.cpp "int main() { return 0; }\n")
add_executable(uses_mmm ${CMAKE_CURRENT_BINARY_DIR}/main.cpp)
target_link_libraries(uses_mmm PRIVATE mmm::core mmm::imageio mmm::loaders mmm::morph mmm::raster mmm::imagediff mmm::scene)
