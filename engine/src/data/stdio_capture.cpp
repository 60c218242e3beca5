// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/stdio_capture.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>

namespace neurohand::engine::data::detail {

std::mutex& thirdPartyMutex() {
    static std::mutex mutex;
    return mutex;
}

StdioCapture::StdioCapture() {
    std::fflush(stdout);
    std::fflush(stderr);
    std::FILE* tmp = std::tmpfile();
    if (tmp == nullptr) {
        return;
    }
    m_capture = ::dup(::fileno(tmp));
    std::fclose(tmp);
    if (m_capture < 0) {
        return;
    }
    m_savedOut = ::dup(1);
    m_savedErr = ::dup(2);
    if (m_savedOut < 0 || m_savedErr < 0) {
        return;
    }
    ::dup2(m_capture, 1);
    ::dup2(m_capture, 2);
    m_active = true;
}

StdioCapture::~StdioCapture() {
    finish();
    if (m_capture >= 0) {
        ::close(m_capture);
    }
}

std::string StdioCapture::finish() {
    std::string text;
    if (!m_active) {
        return text;
    }
    std::fflush(stdout);
    std::fflush(stderr);
    ::dup2(m_savedOut, 1);
    ::dup2(m_savedErr, 2);
    ::close(m_savedOut);
    ::close(m_savedErr);
    m_savedOut = -1;
    m_savedErr = -1;
    m_active = false;
    if (::lseek(m_capture, 0, SEEK_SET) == 0) {
        char buf[4096];
        const ssize_t n = ::read(m_capture, buf, sizeof buf);
        if (n > 0) {
            text.assign(buf, static_cast<std::size_t>(n));
        }
    }
    return text;
}

} // namespace neurohand::engine::data::detail
