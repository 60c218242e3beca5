// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the exoskeleton frame parser and the firmware core behind it. Any byte stream must
// parse without a crash, every frame returned must re-encode to the same bytes, and the firmware
// fed the same stream (with ticks in between) must keep its outputs inside the limits.
#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/frame.h>

#include <cstdint>
#include <cstdlib>
#include <cstring>

namespace exo = neurohand::engine::exo;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    exo::FrameParser parser;
    parser.parse(data, size, [](exo::ParseStatus status, const exo::Frame& frame) {
        if (status != exo::ParseStatus::Frame) {
            return;
        }
        if (frame.length > exo::kMaxPayload) {
            std::abort();
        }
        std::uint8_t encoded[exo::kMaxFrameSize];
        const std::size_t n = exo::encodeFrame(frame.seq, frame.command, frame.payload.data(),
                                               frame.length, encoded, sizeof encoded);
        exo::FrameParser again;
        exo::Frame round;
        again.feed(encoded, n);
        if (n != frame.length + exo::kFrameOverhead ||
            again.next(round) != exo::ParseStatus::Frame || round.seq != frame.seq ||
            round.command != frame.command ||
            std::memcmp(round.payload.data(), frame.payload.data(), frame.length) != 0) {
            std::abort();
        }
    });

    // The same bytes as a host talking to the firmware, a tick every 7 bytes, 3 ms apart.
    exo::FirmwareCore core(exo::FirmwareConfig{}, 0);
    std::uint32_t nowMs = 0;
    std::uint8_t sink[512];
    for (std::size_t offset = 0; offset < size; offset += 7) {
        const std::size_t chunk = size - offset < 7 ? size - offset : 7;
        core.receive(data + offset, chunk, nowMs);
        nowMs += 3;
        core.tick(nowMs);
        while (core.takeOutput(sink, sizeof sink) > 0) {
        }
        for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
            const auto angle = core.outputDeci(i);
            if (angle < core.config().limits[i].minDeci ||
                angle > core.config().limits[i].maxDeci) {
                std::abort();
            }
        }
    }
    return 0;
}
