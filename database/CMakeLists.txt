# SPDX-License-Identifier: GPL-3.0-or-later
add_library(neurohand_db STATIC)
add_library(neurohand::db ALIAS neurohand_db)
target_sources(neurohand_db PRIVATE
    src/connection.cpp
    include/neurohand/db/connection.h)
target_include_directories(neurohand_db PUBLIC include PRIVATE src)
target_link_libraries(neurohand_db
    PUBLIC Qt6::Core Qt6::Sql neurohand::engine
    PRIVATE neurohand::options neurohand::warnings)
