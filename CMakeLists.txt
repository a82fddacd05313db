cmake_minimum_required(VERSION 3.25)
project(ergopark VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Feedback-controlled parking incentives, abstract and in SUMO")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")

option(ERGOPARK_WARNINGS_AS_ERRORS "Treat warnings on ergopark's own targets as errors" OFF)
option(ERGOPARK_NATIVE "Optimise for this machine's CPU (-march=native)" OFF)
option(ERGOPARK_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(ERGOPARK_BUILD_TESTS "Build the tests" ON)
# The blocks are object libraries, linked into one shared libergopark (src/CMakeLists.txt); they are
# position-independent for that.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# All shared libraries in one directory: the loader then looks for each library it maps (libstdc++ too)
# in one run-path directory.
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}/lib")
option(ERGOPARK_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(ERGOPARK_MPI "Build MPI ensembles (OpenMPI)" ON)
option(ERGOPARK_FUZZ "Build the libFuzzer targets (clang; ASan + UBSan)" OFF)

include(ErgoparkOptions)   # ergopark_options: warnings/sanitizers, linked only by our targets

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(PCG REQUIRED)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Random's exact binomial draws
find_package(muparser REQUIRED)    # `ergopark estimate`'s expressions over data columns
find_package(SUMO 1.15 REQUIRED)  # Debian bookworm's; newer ones: docs/sumo-plants.md, "SUMO versions"
if(ERGOPARK_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()
# tools/ and `ergopark network` need sumolib: Debian's python3 has it (sumo-tools), a pyenv or virtualenv
# python3 first on PATH usually not, so FindPython3 gets the first python3 on PATH that imports it.
function(ergopark_imports_sumolib result candidate)
  execute_process(COMMAND "${candidate}" -c "import sumolib" RESULT_VARIABLE code OUTPUT_QUIET ERROR_QUIET)
  if(NOT code EQUAL 0)
    set(${result} FALSE PARENT_SCOPE)
  endif()
endfunction()
find_program(ERGOPARK_PYTHON_WITH_SUMOLIB NAMES python3 VALIDATOR ergopark_imports_sumolib
             DOC "python3 that imports sumolib (Debian's sumo-tools)")
if(NOT ERGOPARK_PYTHON_WITH_SUMOLIB)
  message(FATAL_ERROR "no python3 on PATH imports sumolib: install Debian's sumo-tools (tools/setup.sh)")
endif()
set(Python3_EXECUTABLE "${ERGOPARK_PYTHON_WITH_SUMOLIB}")
find_package(Python3 REQUIRED COMPONENTS Interpreter)

add_subdirectory(src)

if(ERGOPARK_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(ERGOPARK_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(ERGOPARK_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
