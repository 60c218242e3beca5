# SPDX-License-Identifier: GPL-3.0-or-later
# Repository tests run against SQLite always and against PostgreSQL when NEUROHAND_TEST_PG_URL
# names a server (packaging/test-postgres.sh start); otherwise the PostgreSQL variants skip.
add_executable(neurohand_db_crash_writer)
target_sources(neurohand_db_crash_writer PRIVATE crash_writer.cpp)
target_link_libraries(neurohand_db_crash_writer PRIVATE neurohand::db
                      neurohand::options neurohand::warnings)

add_executable(neurohand_db_session_holder)
target_sources(neurohand_db_session_holder PRIVATE session_holder.cpp)
target_link_libraries(neurohand_db_session_holder PRIVATE neurohand::db
                      neurohand::options neurohand::warnings)

neurohand_add_gtest(neurohand_db_test
    LABELS unit
    SOURCES
        accounts_test.cpp
        backup_test.cpp
        clinical_test.cpp
        connection_test.cpp
        lease_test.cpp
        patients_test.cpp
        progress_test.cpp
        records_fixture.h
        schema_test.cpp
        sessions_test.cpp
        sqlite_faults_test.cpp
        worker_test.cpp
    LIBRARIES neurohand::db Qt6::Core Qt6::Sql)
target_compile_definitions(neurohand_db_test PRIVATE
    NEUROHAND_CRASH_WRITER_PATH="$<TARGET_FILE:neurohand_db_crash_writer>"
    NEUROHAND_SESSION_HOLDER_PATH="$<TARGET_FILE:neurohand_db_session_holder>"
    NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>")
add_dependencies(neurohand_db_test neurohand_db_crash_writer neurohand_db_session_holder
    neurohand-cli)

# The PDF/CSV renderer (QtGui, offscreen) and the records commands of neurohand-cli.
neurohand_add_gtest(neurohand_report_test
    LABELS "unit;integration"
    SOURCES report_test.cpp cli_records_test.cpp records_fixture.h
    LIBRARIES neurohand::report neurohand::db Qt6::Gui Qt6::Sql)
target_compile_definitions(neurohand_report_test PRIVATE
    NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>")
add_dependencies(neurohand_report_test neurohand-cli)
