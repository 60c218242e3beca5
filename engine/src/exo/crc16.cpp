// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/crc16.h>

namespace neurohand::engine::exo {

std::uint16_t crc16Ccitt(const std::uint8_t* data, std::size_t size, std::uint16_t crc) noexcept {
    // Bitwise rather than a 512-byte table: frames are short and the ATmega328 has 2 KiB of RAM.
    for (std::size_t i = 0; i < size; ++i) {
        crc = static_cast<std::uint16_t>(crc ^ (static_cast<std::uint16_t>(data[i]) << 8U));
        for (int bit = 0; bit < 8; ++bit) {
            crc = (crc & 0x8000U) != 0 ? static_cast<std::uint16_t>((crc << 1U) ^ 0x1021U)
                                       : static_cast<std::uint16_t>(crc << 1U);
        }
    }
    return crc;
}

} // namespace neurohand::engine::exo
