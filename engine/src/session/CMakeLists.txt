# SPDX-License-Identifier: GPL-3.0-or-later
# The one therapy session (GUI and neurohand-cli demo): hand, headset, decoder, cues, trials,
# calibration and records on the session's own thread. Qt Core only.
add_library(neurohand_therapy STATIC)
add_library(neurohand::therapy ALIAS neurohand_therapy)
target_sources(neurohand_therapy PRIVATE
    therapy_session.cpp
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/session/therapy_session.h"
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/session/recording_sink.h")
set_target_properties(neurohand_therapy PROPERTIES AUTOMOC ON)
target_link_libraries(neurohand_therapy
    PUBLIC Qt6::Core neurohand::session neurohand::exo_host neurohand::calibration
           neurohand::realtime
    PRIVATE neurohand::options neurohand::warnings)
neurohand_engine_library(neurohand_therapy)

# The records' side of a session: the RecordingSink interface alone (header only), for
# database/ to implement without linking the engine's devices and models.
add_library(neurohand_session_records INTERFACE)
add_library(neurohand::session_records ALIAS neurohand_session_records)
target_include_directories(neurohand_session_records INTERFACE "${PROJECT_SOURCE_DIR}/engine/include")
target_link_libraries(neurohand_session_records INTERFACE Qt6::Core neurohand::engine_core)
