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
option(ACCELSCOPE_FUZZ "Build only core, assets and the libFuzzer targets of tests/fuzz (clang)" OFF)
# scripts/test-sanitizers.sh: "address,undefined" or "thread" (GCC or clang), empty by default.
set(ACCELSCOPE_SANITIZE "" CACHE STRING "Sanitizers for every target (-fsanitize=...)")

find_package(glm REQUIRED)
find_package(TBB REQUIRED)
find_package(TinyGLTF REQUIRED)
find_package(OpenMesh REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(GIF QUIET)  # giflib (optional): the stepper's GIF export
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
if(ACCELSCOPE_WITH_EMBREE)
  find_package(embree 3 QUIET)
endif()

# Project code is warning-clean; third-party headers are included as SYSTEM by their targets.
set(ACCELSCOPE_WARNINGS -Wall -Wextra -Werror)

if(ACCELSCOPE_SANITIZE)
  add_compile_options(-fsanitize=${ACCELSCOPE_SANITIZE} -fno-omit-frame-pointer
                      -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${ACCELSCOPE_SANITIZE})
  # GCC 12 reports -Wmaybe-uninitialized false positives only under -fsanitize (the
  # std::optional<BvhStats> moves of tests/ui/test_structures_table.cpp, <regex> in the
  # tests/app/test_cli_view*.cpp files): still shown, but not errors, in the sanitizer build.
  list(APPEND ACCELSCOPE_WARNINGS -Wno-error=maybe-uninitialized)
endif()

if(ACCELSCOPE_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "ACCELSCOPE_FUZZ needs clang for libFuzzer: -DCMAKE_CXX_COMPILER=clang++")
  endif()
  # Every object is instrumented for coverage and checked by ASan and UBSan (UB aborts); the
  # fuzz targets link libFuzzer's main. Only what the loaders and the BVH need is built.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  add_subdirectory(tests/fuzz)
  return()
endif()

add_subdirectory(core)
add_subdirectory(assets)
add_subdirectory(render)
add_subdirectory(ui)
add_subdirectory(app)

if(ACCELSCOPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
