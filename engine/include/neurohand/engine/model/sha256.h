// SPDX-License-Identifier: GPL-3.0-or-later
// SHA-256 (FIPS 180-4) for model-bundle integrity and training-file provenance.
#pragma once

#include <neurohand/engine/error.h>

#include <cstdint>
#include <filesystem>
#include <span>
#include <string>

namespace neurohand::engine::model {

/// Lower-case hex SHA-256 of `bytes`.
[[nodiscard]] std::string sha256Hex(std::span<const std::uint8_t> bytes);

/// Lower-case hex SHA-256 of a file's content; Io error naming the file when unreadable.
[[nodiscard]] Result<std::string> sha256OfFile(const std::filesystem::path& path);

} // namespace neurohand::engine::model
