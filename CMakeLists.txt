# SPDX-License-Identifier: GPL-3.0-or-later
cmake_minimum_required(VERSION 3.25)
project(NeuroHand
    VERSION 0.1.0
    DESCRIPTION "Brain-computer interface for stroke hand rehabilitation"
    HOMEPAGE_URL "https://neurohand.invalid"
    LANGUAGES C CXX)

list(APPEND CMAKE_MODULE_PATH "${PROJECT_SOURCE_DIR}/cmake")

option(NEUROHAND_BUILD_TESTS "Build the test suite" ON)
option(NEUROHAND_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(NEUROHAND_BUILD_GUI "Build the Qt Widgets GUI" ON)
option(NEUROHAND_ENABLE_ASAN "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NEUROHAND_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(NEUROHAND_FUZZ "Build the libFuzzer targets (clang only) instead of the test suite" OFF)
set(NEUROHAND_FUZZ_SECONDS 120 CACHE STRING "Upper bound on how long ctest runs each libFuzzer target")
set(NEUROHAND_FUZZ_RUNS 20000 CACHE STRING "Inputs ctest feeds each libFuzzer target")
set(NEUROHAND_FUZZ_SEED 1 CACHE STRING "libFuzzer seed in ctest, for repeatable CI runs")
set(NEUROHAND_WITH_TRAINER "AUTO" CACHE STRING "Build the libtorch trainer (ON, OFF or AUTO = when libtorch is found)")
set(NEUROHAND_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Folder with the real recorded EEG used by tests tagged 'data'")

include(NeurohandTargets)   # neurohand::options, neurohand::warnings
include(NeurohandDependencies)
include(NeurohandTesting)

add_subdirectory(engine)
add_subdirectory(database)
if(NEUROHAND_BUILD_GUI)
    add_subdirectory(ui)
endif()
add_subdirectory(resources)
add_subdirectory(app)
if(NEUROHAND_BUILD_GUI)
    add_subdirectory(translations) # reads the sources of the ui and app targets
endif()
add_subdirectory(packaging)

if(NEUROHAND_BUILD_TESTS)
    include(CTest)
    add_subdirectory(tests)
endif()

neurohand_check_engine_is_headless()
include(NeurohandPackaging) # CPack DEB; last, after every install() rule
