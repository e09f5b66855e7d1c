cmake_minimum_required(VERSION 3.25)
project(wdt VERSION 0.1.0 LANGUAGES C CXX)

# WDT: wireless digital twin for indoor robot navigation.
# One library in modules that depend downward only (see README.md, Layout):
#   core -> geometry -> scene -> rf -> sim/mapping/planning -> policy -> eval -> telemetry
# Each module is its own static library so a broken module never blocks another's tests.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # the python module links the static libraries
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(WDT_BUILD_TESTS "Build the GoogleTest suite" ON)
option(WDT_BUILD_BENCH "Build the Google Benchmark micro-benchmarks" ON)
option(WDT_BUILD_PYTHON "Build the pybind11 module" ON)
option(WDT_BUILD_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(WDT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(WdtDependencies)
include(WdtModule)

if(WDT_BUILD_TESTS)
  enable_testing()
  include(GoogleTest)
endif()

add_subdirectory(lcmtypes)
add_subdirectory(src)
include(WdtPythonInstall)  # `pip install .` (pyproject.toml)
if(WDT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(WDT_BUILD_TESTS)
  add_subdirectory(tests)  # after bench: some tests drive wdt_bench
endif()
