cmake_minimum_required(VERSION 3.18)
project(vitrail VERSION 0.1.0 LANGUAGES CXX)

# Release unless the caller asks otherwise: vitrail is a tool people run on large photos.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Off by default: the build that the tests run is the build that ships (the Debian package),
# for any x86-64 CPU, with the per-pixel kernels in copies for each x86-64 level that the
# loader chooses from at start-up (lib/backend/cpu/kernel_targets.hpp).  On: everything for
# this machine's CPU alone.
option(VITRAIL_NATIVE "Optimise for this machine's CPU alone (-march=native)" OFF)
option(VITRAIL_BUILD_TESTS "Build the test suite" ON)
option(VITRAIL_BUILD_BENCH "Build the benchmarks" ON)
option(VITRAIL_FUZZ "Build the libFuzzer targets (clang only; see tests/fuzz.cmake, scripts/fuzz.sh)" OFF)
# Extra compile options for the code around the library, the CLI and the tests (not lib/):
# the sanitizer build compiles them at -O0, which halves its build (instrumented -O1 code
# generation for GoogleTest's macros and CLI11 dominates it), while the library under test
# keeps -O1.
set(VITRAIL_OUTER_COMPILE_OPTIONS "" CACHE STRING "Compile options for apps/ and tests/ (not lib/)")

# Warnings on for our code only (targets add them through this interface library).
add_library(vitrail_warnings INTERFACE)
target_compile_options(vitrail_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
  -Wno-sign-conversion)

# Flags for the per-pixel kernels: vectorisable math without errno, OpenMP SIMD pragmas
# only (no OpenMP runtime: threads are ours).  No -ffast-math: NaN checks and IEEE
# semantics stay intact, results stay reproducible.
add_library(vitrail_simd INTERFACE)
target_compile_options(vitrail_simd INTERFACE -fno-math-errno -fopenmp-simd -fno-trapping-math -ffp-contract=fast -mprefer-vector-width=512)
if(NOT VITRAIL_NATIVE)
  # Portable: the per-pixel loops in copies for several x86-64 levels, chosen at start-up
  # (lib/backend/cpu/kernel_targets.hpp).
  target_compile_definitions(vitrail_simd INTERFACE VITRAIL_KERNEL_CLONES)
endif()
if(VITRAIL_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native VITRAIL_HAS_MARCH_NATIVE)
  if(VITRAIL_HAS_MARCH_NATIVE)
    target_compile_options(vitrail_simd INTERFACE -march=native)
  endif()
endif()

find_package(Threads REQUIRED)
find_package(OpenCV 4.6 REQUIRED COMPONENTS core imgproc ximgproc objdetect)
find_package(OpenImageIO 2.4 CONFIG REQUIRED)
find_package(CLI11 2.1 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMesa REQUIRED IMPORTED_TARGET osmesa)

add_subdirectory(lib)
add_subdirectory(apps)

if(VITRAIL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# `cpack` builds a Debian package of what `cmake --install` puts in place: bin/vitrail, its man
# page and its bash completion.  The libraries it needs come from dpkg-shlibdeps (dpkg-dev);
# colord-data (the physical model's CIE tables), opencv-data (segment's face cascades) and
# tzdata (--tz's zones) are read at run time, so they are named by hand.
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME vitrail)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "photos into stained-glass windows, lit as real glass is lit")
set(CPACK_PACKAGE_CONTACT "vitrail maintainers <vitrail@users.noreply.github.com>")
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "colord-data, opencv-data, tzdata")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_STRIP_FILES ON)
include(CPack)
