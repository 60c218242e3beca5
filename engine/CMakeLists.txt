# SPDX-License-Identifier: GPL-3.0-or-later
# The engine: plain C++ DSP, data, models and evaluation; Qt Core only in devices.
# Each sub-library lives in its own folder under src/ and registers itself with
# neurohand_engine_library() so that the configure step can check it never links QtGui/QtWidgets.

add_subdirectory(src/core)
add_subdirectory(src/dsp)
add_subdirectory(src/data)
add_subdirectory(src/model)
add_subdirectory(src/calibration)
if(NEUROHAND_TRAINER_ENABLED)
    add_subdirectory(trainer) # libtorch; never linked into neurohand_engine
endif()
add_subdirectory(src/exo)
add_subdirectory(src/devices/exo)
add_subdirectory(src/devices/emotiv)
add_subdirectory(src/realtime)
add_subdirectory(src/devices/session)
add_subdirectory(src/session)

add_library(neurohand_engine INTERFACE)
add_library(neurohand::engine ALIAS neurohand_engine)
target_link_libraries(neurohand_engine INTERFACE
    neurohand::engine_core
    neurohand::dsp
    neurohand::data
    neurohand::model
    neurohand::calibration
    neurohand::emotiv
    neurohand::exo
    neurohand::exo_host
    neurohand::realtime
    neurohand::session
    neurohand::therapy)
neurohand_engine_library(neurohand_engine)
