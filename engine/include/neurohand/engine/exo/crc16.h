// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core: C++17, no heap, no exceptions, no Arduino or Qt headers. The same file is
// compiled into the host library and into the sketch in packaging/firmware/.

#include <cstddef>
#include <cstdint>

namespace neurohand::engine::exo {

/// Initial value of CRC-16/CCITT-FALSE (poly 0x1021, init 0xFFFF, no reflection, xorout 0).
inline constexpr std::uint16_t kCrc16Init = 0xFFFF;

/// Continues a CRC-16/CCITT-FALSE over `size` bytes. Check value: "123456789" → 0x29B1.
/// Pure function, any thread.
[[nodiscard]] std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t size,
                                       std::uint16_t crc = kCrc16Init) noexcept;

} // namespace neurohand::engine::exo
