// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap): see crc16.h.

#include <array>
#include <cstddef>
#include <cstdint>

namespace neurohand::engine::exo {

/// First byte of every frame.
inline constexpr std::uint8_t kStartByte = 0xA5;
/// Largest payload a frame may carry, in bytes. A longer length field is a framing error.
inline constexpr std::size_t kMaxPayload = 64;
/// Bytes around the payload: start, length, sequence, command, CRC low, CRC high.
inline constexpr std::size_t kFrameOverhead = 6;
/// Largest encoded frame, in bytes.
inline constexpr std::size_t kMaxFrameSize = kMaxPayload + kFrameOverhead;

/// One decoded frame. `payload[0..length)` is valid.
struct Frame {
    std::uint8_t length = 0;
    std::uint8_t seq = 0;
    std::uint8_t command = 0;
    std::array<std::uint8_t, kMaxPayload> payload{};
};

/// Encodes a frame into `out` (capacity `outCapacity`). Layout: A5 len seq cmd payload crcLo crcHi,
/// CRC-16/CCITT-FALSE over len..payload. Returns the encoded size, or 0 when `payloadSize` exceeds
/// kMaxPayload or the frame does not fit in `out`. Pure function, any thread.
[[nodiscard]] std::size_t encodeFrame(std::uint8_t seq, std::uint8_t command,
                                      const std::uint8_t* payload, std::size_t payloadSize,
                                      std::uint8_t* out, std::size_t outCapacity) noexcept;

/// What FrameParser::next() found.
enum class ParseStatus : std::uint8_t {
    NeedMore,  ///< no complete frame buffered yet
    Frame,     ///< a valid frame was written to the output argument
    BadCrc,    ///< a complete frame failed its CRC; its seq/command are reported best-effort
    BadLength, ///< a start byte was followed by a length above kMaxPayload
};

/// Incremental, resynchronising frame parser with a fixed buffer (no heap).
///
/// Usage: feed() bytes, then call next() until it returns NeedMore; repeat with the bytes feed()
/// did not take. On a CRC or length error the parser drops only the start byte and rescans the
/// buffered bytes, so a valid frame hidden behind garbage (or behind a corrupted frame) is still
/// found. Any sequence of input bytes is safe. Not thread-safe: one owner.
class FrameParser {
public:
    /// Buffers up to `size` bytes; returns how many were taken (less when the buffer is full).
    std::size_t feed(const std::uint8_t* data, std::size_t size) noexcept;

    /// Extracts the next event from the buffered bytes (see ParseStatus). On Frame the frame is
    /// in `out`; on BadCrc `out.seq` and `out.command` hold the corrupted frame's header bytes.
    ParseStatus next(Frame& out) noexcept;

    /// Feeds all `size` bytes and calls `onEvent(ParseStatus, const Frame&)` for every event that
    /// is not NeedMore.
    template <class Handler>
    void parse(const std::uint8_t* data, std::size_t size, Handler&& onEvent) {
        Frame frame;
        while (size > 0) {
            const std::size_t taken = feed(data, size);
            data += taken;
            size -= taken;
            for (ParseStatus s = next(frame); s != ParseStatus::NeedMore; s = next(frame)) {
                onEvent(s, frame);
            }
        }
    }

    /// Discards every buffered byte.
    void reset() noexcept { m_size = 0; }

    /// Bytes currently buffered.
    [[nodiscard]] std::size_t buffered() const noexcept { return m_size; }

    /// Counters since construction.
    struct Stats {
        std::uint32_t frames = 0;         ///< valid frames returned
        std::uint32_t crcErrors = 0;      ///< complete frames with a wrong CRC
        std::uint32_t lengthErrors = 0;   ///< start bytes followed by an impossible length
        std::uint32_t bytesDiscarded = 0; ///< bytes skipped while looking for a start byte
    };
    [[nodiscard]] const Stats& stats() const noexcept { return m_stats; }

private:
    void drop(std::size_t count) noexcept;

    std::array<std::uint8_t, kMaxFrameSize * 2> m_buffer{};
    std::size_t m_size = 0;
    Stats m_stats;
};

} // namespace neurohand::engine::exo
