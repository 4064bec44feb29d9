cmake_minimum_required(VERSION 3.25)
project(fishbone VERSION 0.1.0 LANGUAGES CXX)

# fishbone: feature resampling and editing of triangle meshes (Botsch & Kobbelt 2001).
# Targets, dependencies one way:  fishbone_geom   fishbone_lang
#                                         \         /
#                                       fishbone_stdlib
#                                              |
#                                        fishbone (cli/)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FISHBONE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(FISHBONE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(FISHBONE_BUILD_BENCH "Build the benchmarks in bench/" ON)
# libFuzzer targets in fuzz/ (docs/fuzzing.md): Clang only, never part of the default build.
option(FISHBONE_FUZZ "Build the libFuzzer targets of fuzz/ (Clang only)" OFF)
set(FISHBONE_FUZZ_SANITIZERS "address,undefined" CACHE STRING
    "Sanitizers of the fuzz build besides libFuzzer's coverage (empty: none)")
if(FISHBONE_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "FISHBONE_FUZZ needs Clang (-DCMAKE_CXX_COMPILER=clang++)")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  # base_dir makes the cache hit across checkouts in different folders (a CI clone).
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} ${CCACHE_PROGRAM})
endif()

find_package(OpenMesh REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(pegtl REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
find_library(EDIT_LIBRARY edit)
find_path(EDIT_INCLUDE_DIR editline/readline.h)

# Shared compile settings: warnings on, no fast-math, no contraction (results must not depend on
# whether the compiler fuses a*b+c), see DESIGN.md "Numerics and reproducibility".
add_library(fishbone_options INTERFACE)
target_compile_options(fishbone_options INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor -Wold-style-cast -Wcast-align
  -Woverloaded-virtual -Wnull-dereference -Wdouble-promotion -Wformat=2 -Wimplicit-fallthrough
  -ffp-contract=off -fno-fast-math)
target_compile_definitions(fishbone_options INTERFACE _USE_MATH_DEFINES
  FISHBONE_VERSION="${PROJECT_VERSION}")
target_include_directories(fishbone_options INTERFACE ${PROJECT_SOURCE_DIR})
if(FISHBONE_SANITIZE)
  target_compile_options(fishbone_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize-recover=undefined -fno-omit-frame-pointer
    # GCC documents that -fsanitize makes -Wmaybe-uninitialized give false positives; here it
    # fires inside OpenMesh's PropertyT<Vec3>::push_back (a default VectorT copied into a new
    # slot). The release build keeps the warning on and is clean.
    -Wno-maybe-uninitialized)
  target_link_options(fishbone_options INTERFACE -fsanitize=address,undefined)
endif()

if(FISHBONE_FUZZ)
  # Coverage for libFuzzer in every library; the fuzz targets link the fuzzer's main.
  target_compile_options(fishbone_options INTERFACE -fsanitize=fuzzer-no-link -g)
  if(FISHBONE_FUZZ_SANITIZERS)
    target_compile_options(fishbone_options INTERFACE -fsanitize=${FISHBONE_FUZZ_SANITIZERS}
      -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(fishbone_options INTERFACE -fsanitize=${FISHBONE_FUZZ_SANITIZERS})
  endif()
endif()

add_subdirectory(geom)
add_subdirectory(lang)
add_subdirectory(stdlib)
add_subdirectory(cli)

if(FISHBONE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(FISHBONE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(FISHBONE_FUZZ OR FISHBONE_BUILD_TESTS)
  add_subdirectory(fuzz)  # the libFuzzer targets, or their replay over the seeds as tests
endif()
