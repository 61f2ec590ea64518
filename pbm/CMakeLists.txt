cmake_minimum_required(VERSION 3.16)
project(granulePBM LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

find_package(Eigen3 3.3 REQUIRED NO_MODULE)

add_compile_options(-Wall -Wextra -Wpedantic)

# The library: state, mechanisms, integrators, case reading and outputs.
file(GLOB_RECURSE PBM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pbm STATIC ${PBM_SOURCES})
target_include_directories(pbm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pbm PUBLIC Eigen3::Eigen)

# The case driver.
add_executable(granulePBM app/granulePBM.cpp)
target_link_libraries(granulePBM PRIVATE pbm)
set_target_properties(granulePBM PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})

enable_testing()
add_subdirectory(tests)

# Benchmarks live beside the other benchmarks of the project.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/../bench/pbm/CMakeLists.txt)
  add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../bench/pbm ${CMAKE_CURRENT_BINARY_DIR}/bench)
endif()
