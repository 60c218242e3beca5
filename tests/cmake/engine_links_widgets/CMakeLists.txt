# SPDX-License-Identifier: GPL-3.0-or-later
# A project whose "engine" links Qt6::Widgets: configuring it must fail (run by check_headless.cmake).
cmake_minimum_required(VERSION 3.25)
project(engine_links_widgets LANGUAGES CXX)
include("${NEUROHAND_CMAKE_DIR}/NeurohandTargets.cmake")
find_package(Qt6 REQUIRED COMPONENTS Core Widgets)
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/engine.cpp" "int engine() { return 0; }\n")
add_library(bad_engine STATIC "${CMAKE_CURRENT_BINARY_DIR}/engine.cpp")
add_library(bad_engine_helper INTERFACE)
target_link_libraries(bad_engine_helper INTERFACE Qt6::Widgets) # indirect, one level down
target_link_libraries(bad_engine PRIVATE Qt6::Core bad_engine_helper)
neurohand_engine_library(bad_engine)
neurohand_check_engine_is_headless()
