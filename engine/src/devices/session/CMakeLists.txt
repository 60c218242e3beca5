# SPDX-License-Identifier: GPL-3.0-or-later
# The session's decoding loop on Qt Core: acquisition thread, ring, decoder, queued signals.
add_library(neurohand_session STATIC)
add_library(neurohand::session ALIAS neurohand_session)
target_sources(neurohand_session PRIVATE
    session_runner.cpp
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/devices/session_runner.h")
set_target_properties(neurohand_session PROPERTIES AUTOMOC ON)
target_link_libraries(neurohand_session
    PUBLIC Qt6::Core neurohand::realtime
    PRIVATE neurohand::options neurohand::warnings)
neurohand_engine_library(neurohand_session)
