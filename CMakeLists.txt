cmake_minimum_required(VERSION 3.25)
project(pendulum_cosim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Several sources to a translation unit (CMake's unity build): the headers we
# lean on cost more to compile than our code, most in the sanitizer build
# (CLI11 2.1 constructs its global validators in every file that includes it:
# ~26 s a file there). -DCMAKE_UNITY_BUILD=OFF compiles file by file, so each
# file's own includes stay checked.
if(NOT DEFINED CMAKE_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
endif()

option(COSIM_BUILD_TESTS "Build the GoogleTest suites" ON)
option(COSIM_BUILD_BENCH "Build the benchmarks in bench/" ON)

list(APPEND CMAKE_MODULE_PATH "${CMAKE_SOURCE_DIR}/cmake")
include(Simavr)
include(AvrFirmware)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)

add_simavr_variant(patched PATCH_DIR "${CMAKE_SOURCE_DIR}/patches/simavr")
if(COSIM_BUILD_BENCH)
  # The unpatched library, only for before/after benchmarks.
  add_simavr_variant(stock PATCH_DIR "${CMAKE_SOURCE_DIR}/patches/none")
endif()

# One set of warnings for every C++ target (plant's, since the start); the ci
# preset makes them errors. simavr and the AVR firmware have their own flags.
option(COSIM_WARNINGS_AS_ERRORS "Treat compiler warnings in our C++ sources as errors" OFF)
add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Wall;-Wextra;-Wpedantic;-Wshadow;-Wconversion;-Wno-sign-conversion>")
# GCC 12 reports -Wrestrict and -Wmaybe-uninitialized inside libstdc++'s own
# std::string code when it is inlined into ours (GCC bug 105329, fixed in 13).
add_compile_options("$<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict;-Wno-maybe-uninitialized>")
# A unity translation unit #includes our .cpp files, which GCC's
# -Wsubobject-linkage takes for headers: a class there that holds a member of a
# type from the file's anonymous namespace is fine in a source file.
if(CMAKE_UNITY_BUILD)
  add_compile_options("$<$<AND:$<COMPILE_LANGUAGE:CXX>,$<CXX_COMPILER_ID:GNU>>:-Wno-subobject-linkage>")
endif()
if(COSIM_WARNINGS_AS_ERRORS)
  add_compile_options("$<$<COMPILE_LANGUAGE:CXX>:-Werror>")
endif()

add_subdirectory(firmware)
add_subdirectory(plant)
add_subdirectory(cosim)

if(COSIM_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
if(COSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
