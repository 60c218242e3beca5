# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_exo_test
    LABELS unit
    SOURCES frame_test.cpp firmware_core_test.cpp safety_invariants_test.cpp modes_test.cpp
            exo_test_util.h exo_invariants.h
    LIBRARIES neurohand::exo)

# The Arduino sketch compiles the core through packaging/firmware/neurohand_exo/neurohand_core.cpp
# with an MCU toolchain (C++17, no exceptions, no RTTI). No such toolchain here, so this object
# library compiles that very file the same way on every build: a C++20 feature, an exception or
# RTTI creeping into the core fails the build instead of failing on the board.
add_library(neurohand_exo_firmware_cxx17_check OBJECT
    "${PROJECT_SOURCE_DIR}/packaging/firmware/neurohand_exo/neurohand_core.cpp")
target_include_directories(neurohand_exo_firmware_cxx17_check PRIVATE
    "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/engine/include")
set_target_properties(neurohand_exo_firmware_cxx17_check PROPERTIES
    CXX_STANDARD 17 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF AUTOMOC OFF)
target_compile_options(neurohand_exo_firmware_cxx17_check PRIVATE -fno-exceptions -fno-rtti -Os)
target_link_libraries(neurohand_exo_firmware_cxx17_check PRIVATE neurohand::warnings)
add_dependencies(neurohand_exo_test neurohand_exo_firmware_cxx17_check)
