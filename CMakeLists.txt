cmake_minimum_required(VERSION 3.25)
project(dustsim VERSION 0.1.0 LANGUAGES CXX)
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})

option(DUSTSIM_WERROR "Treat compiler warnings as errors" OFF)
option(DUSTSIM_BUILD_TESTS "Build the test suite" ON)
option(DUSTSIM_FUZZ "Build the libFuzzer targets (clang)" OFF)
set(DUSTSIM_SANITIZE "" CACHE STRING "Sanitizers for every target, e.g. address,undefined or thread")

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# The CPU to compile for. `native` (the default) uses every vector instruction of
# the build machine (AVX-512 where there is one: the contact kernel runs 8 pairs
# per instruction); set it empty for the compiler's portable default, or name a
# level (x86-64-v3) for binaries that must run on other machines.
set(DUSTSIM_ARCH "native" CACHE STRING "Target CPU for -march= (empty: the compiler's default)")
if(DUSTSIM_ARCH)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=${DUSTSIM_ARCH} DUSTSIM_HAS_MARCH)
  if(NOT DUSTSIM_HAS_MARCH)
    message(FATAL_ERROR "DUSTSIM_ARCH=${DUSTSIM_ARCH}: the compiler does not accept -march=${DUSTSIM_ARCH}")
  endif()
  add_compile_options(-march=${DUSTSIM_ARCH})
endif()

if(DUSTSIM_SANITIZE)
  add_compile_options(-fsanitize=${DUSTSIM_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${DUSTSIM_SANITIZE})
endif()
# DUSTSIM_FUZZ: the libFuzzer targets (tests/fuzz) are built, and the layers
# whose readers they drive carry coverage instrumentation (src/CMakeLists.txt,
# DUSTSIM_FUZZED_LAYERS); the engine and the rest stay without it, as their
# tests under the sanitizers run 1.6 times slower with it.

find_package(fmt REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(tomlplusplus REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

# Warnings for every target of the project.
add_library(dustsim_warnings INTERFACE)
target_compile_options(dustsim_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion)
if(DUSTSIM_WERROR)
  target_compile_options(dustsim_warnings INTERFACE -Werror)
endif()

# Code version recorded in every result file: git describe, refreshed at every
# build (a version taken at configure time goes stale with the next commit).
set(DUSTSIM_VERSION_HEADER ${CMAKE_BINARY_DIR}/generated/dustsim/version.hpp)
set(DUSTSIM_VERSION_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR}
    -DINPUT=${CMAKE_SOURCE_DIR}/src/core/version.hpp.in -DOUTPUT=${DUSTSIM_VERSION_HEADER}
    -DPROJECT_VERSION=${PROJECT_VERSION} -P ${CMAKE_SOURCE_DIR}/cmake/write_version.cmake)
execute_process(COMMAND ${DUSTSIM_VERSION_COMMAND})
add_custom_target(dustsim_version COMMAND ${DUSTSIM_VERSION_COMMAND} BYPRODUCTS ${DUSTSIM_VERSION_HEADER}
                  COMMENT "Code version for the results")

# The Python module (docs/python.md), for Debian's python3 and pybind11-dev.
# Left out of the sanitizer builds: a sanitized module cannot be loaded into an
# uninstrumented interpreter without preloading the runtime.
option(DUSTSIM_PYTHON "Build the Python module (needs pybind11-dev and python3-dev)" ON)
if(DUSTSIM_PYTHON AND NOT DUSTSIM_SANITIZE AND NOT DUSTSIM_FUZZ)
  # Debian's python3 (another python3 may come first on PATH); -DPython_EXECUTABLE=... chooses another.
  if(NOT Python_EXECUTABLE)
    find_program(DUSTSIM_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
    if(DUSTSIM_DEBIAN_PYTHON)
      set(Python_EXECUTABLE ${DUSTSIM_DEBIAN_PYTHON})
    endif()
  endif()
  find_package(Python COMPONENTS Interpreter Development.Module)
  if(Python_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    find_package(pybind11 CONFIG)
  endif()
  if(Python_FOUND AND pybind11_FOUND)
    # The library goes into a shared module: position-independent code.
    set(CMAKE_POSITION_INDEPENDENT_CODE ON)
    set(DUSTSIM_BUILD_PYTHON ON)
  else()
    message(WARNING "The Python module is not built: pybind11-dev or python3-dev is missing (scripts/setup.sh)")
  endif()
endif()

add_subdirectory(src)
add_subdirectory(app)
add_subdirectory(bench)

# dustsim-lammps, the reference law inside LAMMPS (docs/lammps.md), where the
# system's LAMMPS library and headers are (Debian: liblammps-dev, which
# scripts/setup.sh installs).
option(DUSTSIM_LAMMPS "Build dustsim-lammps, the reference law as a LAMMPS pair style (needs liblammps-dev)" ON)
if(DUSTSIM_LAMMPS AND NOT DUSTSIM_SANITIZE AND NOT DUSTSIM_FUZZ)
  find_package(LAMMPS CONFIG QUIET)
  if(LAMMPS_FOUND)
    set(DUSTSIM_BUILD_LAMMPS ON)
    add_subdirectory(lammps)
  else()
    message(WARNING "dustsim-lammps is not built: LAMMPS's library and headers were not found "
                    "(apt-get install liblammps-dev, or scripts/setup.sh)")
  endif()
endif()
if(DUSTSIM_BUILD_PYTHON)
  add_subdirectory(python)
endif()

if(DUSTSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DUSTSIM_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
