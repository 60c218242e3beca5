// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/exo/crc16.h>
#include <neurohand/engine/exo/frame.h>

#include <cstring>

namespace neurohand::engine::exo {

std::size_t encodeFrame(std::uint8_t seq, std::uint8_t command, const std::uint8_t* payload,
                        std::size_t payloadSize, std::uint8_t* out,
                        std::size_t outCapacity) noexcept {
    if (payloadSize > kMaxPayload || outCapacity < payloadSize + kFrameOverhead) {
        return 0;
    }
    out[0] = kStartByte;
    out[1] = static_cast<std::uint8_t>(payloadSize);
    out[2] = seq;
    out[3] = command;
    if (payloadSize > 0) {
        std::memcpy(out + 4, payload, payloadSize);
    }
    const std::uint16_t crc = crc16Ccitt(out + 1, payloadSize + 3);
    out[4 + payloadSize] = static_cast<std::uint8_t>(crc & 0xFFU);
    out[5 + payloadSize] = static_cast<std::uint8_t>(crc >> 8U);
    return payloadSize + kFrameOverhead;
}

std::size_t FrameParser::feed(const std::uint8_t* data, std::size_t size) noexcept {
    const std::size_t room = m_buffer.size() - m_size;
    const std::size_t taken = size < room ? size : room;
    if (taken > 0) {
        std::memcpy(m_buffer.data() + m_size, data, taken);
        m_size += taken;
    }
    return taken;
}

void FrameParser::drop(std::size_t count) noexcept {
    if (count >= m_size) {
        m_size = 0;
        return;
    }
    std::memmove(m_buffer.data(), m_buffer.data() + count, m_size - count);
    m_size -= count;
}

ParseStatus FrameParser::next(Frame& out) noexcept {
    for (;;) {
        std::size_t skip = 0;
        while (skip < m_size && m_buffer[skip] != kStartByte) {
            ++skip;
        }
        if (skip > 0) {
            m_stats.bytesDiscarded += static_cast<std::uint32_t>(skip);
            drop(skip);
        }
        if (m_size < 2) {
            return ParseStatus::NeedMore;
        }
        const std::size_t length = m_buffer[1];
        if (length > kMaxPayload) {
            ++m_stats.lengthErrors;
            drop(1); // rescan from the byte after this false start
            return ParseStatus::BadLength;
        }
        const std::size_t total = length + kFrameOverhead;
        if (m_size < total) {
            return ParseStatus::NeedMore;
        }
        const std::uint16_t expected = crc16Ccitt(m_buffer.data() + 1, length + 3);
        const std::uint16_t received =
            static_cast<std::uint16_t>(m_buffer[4 + length] | (m_buffer[5 + length] << 8U));
        out.length = static_cast<std::uint8_t>(length);
        out.seq = m_buffer[2];
        out.command = m_buffer[3];
        if (expected != received) {
            ++m_stats.crcErrors;
            drop(1);
            return ParseStatus::BadCrc;
        }
        std::memcpy(out.payload.data(), m_buffer.data() + 4, length);
        ++m_stats.frames;
        drop(total);
        return ParseStatus::Frame;
    }
}

} // namespace neurohand::engine::exo
