// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <expected>
#include <string>
#include <string_view>

namespace neurohand {

/// Category of an expected failure. The UI maps each to translated text; the engine never
/// formats user-facing messages itself beyond `Error::detail`.
enum class ErrorCode {
    InvalidInput,   ///< malformed file, bad argument, out-of-range value
    Io,             ///< file system or stream failure
    DeviceNotFound, ///< headset, dongle or serial port not present
    DeviceTimeout,  ///< device stopped answering
    DeviceBusy,     ///< device present but refused: held by another program, or not permitted
    ModelInvalid,   ///< model bundle missing, corrupt or incompatible
    Database,       ///< SQL driver or schema failure
    Safety,         ///< a request refused because it would break a safety invariant
    Cancelled,      ///< work stopped because its caller no longer wants it (nothing written)
};

/// An expected failure: what kind and a precise detail (file, line or byte offset, field).
struct Error {
    ErrorCode code = ErrorCode::InvalidInput;
    std::string detail;

    /// "invalid input: <detail>" — stable English text for logs and the CLI.
    [[nodiscard]] std::string message() const;
};

/// Result of fallible work: the value, or an `Error` saying why not.
template <class T>
using Result = std::expected<T, Error>;

/// Shorthand for `std::unexpected(Error{code, detail})`.
[[nodiscard]] inline std::unexpected<Error> fail(ErrorCode code, std::string detail) {
    return std::unexpected(Error{code, std::move(detail)});
}

/// Stable lower-case name of a code ("invalid input", "i/o", …).
[[nodiscard]] std::string_view toString(ErrorCode code) noexcept;

} // namespace neurohand
