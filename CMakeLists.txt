cmake_minimum_required(VERSION 3.25)
project(Geste VERSION 0.1.0
        DESCRIPTION "Motion-analysis workbench for wearable attitude sensors"
        LANGUAGES CXX)

# The build type is chosen by the presets (or the user), never forced here.
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(GESTE_BUILD_APP "Build the Qt workbench (geste_app, geste-workbench)" ON)
option(GESTE_BUILD_TESTS "Build the GoogleTest / Qt Test suites" ON)
option(GESTE_BUILD_BENCH "Build the Google Benchmark programs in bench/" OFF)
option(GESTE_BUILD_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

# ccache makes CI re-runs and helper rebuilds cheap; use it when present and not already chosen.
find_program(GESTE_CCACHE ccache)
if(GESTE_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${GESTE_CCACHE}")
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake" "/usr/share/cmake/geographiclib")
include(GesteWarnings)
include(GesteSanitizers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Ceres REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(FastFloat REQUIRED)
find_package(dragonbox REQUIRED)
find_package(GeographicLib REQUIRED)

# Executables land at the top of the build tree, so `./build/geste` and
# `./build/geste-workbench` are where the README says.
set(GESTE_TOOL_OUTPUT_DIR "${CMAKE_BINARY_DIR}")
set(GESTE_SOURCE_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(GESTE_TEST_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/tests/data")

if(GESTE_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# Core modules, in dependency order; each is src/core/<m> -> geste_<m>, tested in tests/core/<m>.
set(GESTE_CORE_MODULES common model io dsp earth attitude sim calibration analysis fusion pipeline
                       protocols feedback)

add_subdirectory(src)
# The Qt workbench wraps the core: geste_app (ui/) and geste-workbench.
if(GESTE_BUILD_APP)
  add_subdirectory(ui)
endif()

if(GESTE_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(GESTE_BUILD_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(GESTE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
