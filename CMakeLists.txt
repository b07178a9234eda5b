cmake_minimum_required(VERSION 3.18)
project(granular_rheology LANGUAGES C CXX)

# Release by default: the engine's speed sets how long `make all` takes.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# Portable by default: every file is built for the compiler's baseline, and only the
# engine's kernels get wider instruction sets, chosen at run time (src/dem/README.md).
# -march=native builds every file for the host; GCC 12.2 miscompiles such a build on
# AVX-512 hosts (cmake/CompilerChecks.cmake), so it is a choice, not the default.
option(GR_NATIVE "Compile every file for the host CPU (-march=native; not portable)" OFF)
option(GR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(GR_BUILD_BENCH "Build the benchmarks" ON)

include(cmake/CompilerChecks.cmake)

add_compile_options(-Wall -Wextra -Wpedantic)
if(GR_NATIVE)
  add_compile_options(-march=native ${GR_NATIVE_EXTRA_FLAGS})
endif()
# Results must not depend on the thread count or the instruction set, so no
# -ffast-math (the summation order is fixed by the code) and no contraction of a*b+c
# into an FMA, which the compiler makes only where the CPU has one: every path, with
# FMA or without, rounds each product and each sum alike.
add_compile_options(-ffp-contract=off)
set(CMAKE_CXX_FLAGS_RELEASE "-O3 -DNDEBUG")

find_package(OpenMP REQUIRED)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(CLI11 CONFIG REQUIRED)
find_package(hwy REQUIRED)

add_subdirectory(src)
add_subdirectory(stages)
if(GR_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(GR_BUILD_BENCH AND EXISTS ${CMAKE_SOURCE_DIR}/bench/CMakeLists.txt)
  add_subdirectory(bench)
endif()
