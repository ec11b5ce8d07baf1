cmake_minimum_required(VERSION 3.22)

project(mpm
  VERSION 0.1.0
  DESCRIPTION "Motion planning for manipulators by heuristic search on a lattice, with MuJoCo collision checking and OMPL integration"
  LANGUAGES CXX)

include(GNUInstallDirs)

option(MPM_BUILD_TESTS "Build the GoogleTest suite" ${PROJECT_IS_TOP_LEVEL})
option(MPM_BUILD_APPS "Build the mpm command-line tool" ON)
option(MPM_BUILD_OMPL_BRIDGE "Build the OMPL bridge (mpm::ompl_bridge)" ON)
option(MPM_BUILD_PYTHON "Build the Python module mpm (needs pybind11)" ON)
option(MPM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the fuzz preset)" OFF)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Executables land in build/bin so the CLI is always build/bin/mpm.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

# Warnings are applied to our own targets only (never to consumers).
add_library(mpm_warnings INTERFACE)
target_compile_options(mpm_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor>)

# Absolute path of the shipped scenes, baked into the apps and tests so they find the
# default scene from any working directory of a build tree.
set(MPM_SCENES_DIR ${PROJECT_SOURCE_DIR}/scenes)

find_package(Eigen3 REQUIRED NO_MODULE)
find_package(mujoco REQUIRED)
find_package(ompl REQUIRED)
find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

add_subdirectory(libmpm)
if(MPM_BUILD_OMPL_BRIDGE)
  add_subdirectory(ompl_bridge)
endif()
# The tool drives OMPL's Benchmark, so it needs the bridge.
if(MPM_BUILD_APPS AND MPM_BUILD_OMPL_BRIDGE)
  add_subdirectory(apps)
endif()

if(MPM_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
  add_subdirectory(tests)
endif()
# The fuzz targets, and (with the tests) the replay of their committed corpus.
if(MPM_BUILD_FUZZERS OR MPM_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()

# `import mpm` (pybind11; python/CMakeLists.txt says when it is skipped). It shares the
# tool's plumbing (joint value checks, the plan's JSON), so it comes with the apps;
# after enable_testing(), for its pytest suite.
if(MPM_BUILD_PYTHON AND TARGET mpm_cli)
  add_subdirectory(python)
endif()

# The installable package (find_package(mpm); cmake/install.cmake) and the OMPL example.
if(NOT CMAKE_SKIP_INSTALL_RULES)
  include(cmake/install.cmake)
endif()
add_subdirectory(examples)
