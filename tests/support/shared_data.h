// SPDX-License-Identifier: GPL-3.0-or-later
// Locating ../shared/data for tests labelled "data". Such tests call NEUROHAND_REQUIRE_DATA(path)
// first: it skips the test with a visible message when the file is absent, never passes silently.
#pragma once

#include <cstdlib>
#include <filesystem>
#include <string>

namespace neurohand::test {

/// The shared data folder: $NEUROHAND_SHARED_DATA_DIR, else the configure-time default.
inline std::filesystem::path sharedDataDir() {
    if (const char* env = std::getenv("NEUROHAND_SHARED_DATA_DIR"); env != nullptr && *env) {
        return env;
    }
    return NEUROHAND_DEFAULT_SHARED_DATA_DIR;
}

/// Absolute path of a file below the shared data folder, e.g. "eegmmidb/S001/S001R03.edf".
inline std::filesystem::path sharedDataFile(const std::string& relative) {
    return sharedDataDir() / relative;
}

} // namespace neurohand::test

/// Skips the current GoogleTest with a clear message when `relative` is missing.
#define NEUROHAND_REQUIRE_DATA(relative)                                                           \
    do {                                                                                           \
        const auto nhDataPath_ = ::neurohand::test::sharedDataFile(relative);                      \
        if (!std::filesystem::exists(nhDataPath_)) {                                               \
            GTEST_SKIP() << "shared data file not found: " << nhDataPath_.string()                 \
                         << " (set NEUROHAND_SHARED_DATA_DIR to the shared/data folder)";          \
        }                                                                                          \
    } while (false)
