// SPDX-License-Identifier: GPL-3.0-or-later
// Keeps third-party libraries (BioSig, libxdf) from writing to the process's stdout/stderr.
#pragma once

#include <mutex>
#include <string>

namespace neurohand::engine::data::detail {

/// One mutex for every BioSig and libxdf call: neither library is documented as thread-safe.
std::mutex& thirdPartyMutex();

/// While alive, file descriptors 1 and 2 point to a temporary file; text() returns what was
/// written. Hold thirdPartyMutex() for its lifetime. Writes from other threads to stdout/stderr
/// during that time land in the capture too (they are short: one sopen/sread/load_xdf call).
class StdioCapture {
public:
    StdioCapture();
    ~StdioCapture();
    StdioCapture(const StdioCapture&) = delete;
    StdioCapture& operator=(const StdioCapture&) = delete;

    /// Restores the descriptors (idempotent) and returns the captured text, at most 4 KiB.
    std::string finish();

private:
    int m_savedOut = -1;
    int m_savedErr = -1;
    int m_capture = -1;
    bool m_active = false;
};

} // namespace neurohand::engine::data::detail
