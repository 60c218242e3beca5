// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/error.h>

namespace neurohand {

std::string_view toString(ErrorCode code) noexcept {
    switch (code) {
    case ErrorCode::InvalidInput:
        return "invalid input";
    case ErrorCode::Io:
        return "i/o";
    case ErrorCode::DeviceNotFound:
        return "device not found";
    case ErrorCode::DeviceTimeout:
        return "device timeout";
    case ErrorCode::DeviceBusy:
        return "device busy";
    case ErrorCode::ModelInvalid:
        return "model invalid";
    case ErrorCode::Database:
        return "database";
    case ErrorCode::Safety:
        return "safety";
    case ErrorCode::Cancelled:
        return "cancelled";
    }
    return "unknown";
}

std::string Error::message() const {
    std::string text(toString(code));
    if (!detail.empty()) {
        text += ": ";
        text += detail;
    }
    return text;
}

} // namespace neurohand
