cmake_minimum_required(VERSION 3.20)
project(accelscope LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(ACCELSCOPE_BUILD_TESTS "Build the GoogleTest suites and benchmarks" ON)
option(ACCELSCOPE_WITH_EMBREE "Use Embree (if found) for --reference embree" ON)

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(ACCELSCOPE_WITH_EMBREE)
  find_package(embree 3 QUIET)
endif()

# Project code is warning-clean; third-party headers are included as SYSTEM by their targets.
set(ACCELSCOPE_WARNINGS -Wall -Wextra -Werror)

add_subdirectory(core)
add_subdirectory(assets)
add_subdirectory(app)

if(ACCELSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
