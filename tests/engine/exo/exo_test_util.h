// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/frame.h>
#include <neurohand/engine/exo/protocol.h>

#include <array>
#include <cstdint>
#include <vector>

namespace neurohand::test {

namespace exo = neurohand::engine::exo;

/// Encodes one host frame.
inline std::vector<std::uint8_t> frameBytes(std::uint8_t seq, exo::Command command,
                                            std::vector<std::uint8_t> payload = {}) {
    std::vector<std::uint8_t> out(exo::kMaxFrameSize);
    const std::size_t n = exo::encodeFrame(seq, static_cast<std::uint8_t>(command), payload.data(),
                                           payload.size(), out.data(), out.size());
    out.resize(n);
    return out;
}

inline std::vector<std::uint8_t> powerOnPayload(std::uint16_t allDeci) {
    std::array<std::uint16_t, exo::kFingerCount> angles{};
    angles.fill(allDeci);
    std::vector<std::uint8_t> out(exo::kPowerOnSize);
    exo::encodePowerOn(angles, out.data());
    return out;
}

inline std::vector<std::uint8_t> targetsPayload(std::uint16_t allDeci, std::uint16_t speedDps) {
    exo::TargetsCommand cmd;
    cmd.targetsDeci.fill(allDeci);
    cmd.speedDps = speedDps;
    std::vector<std::uint8_t> out(exo::kSetTargetsSize);
    exo::encodeTargets(cmd, out.data());
    return out;
}

/// Every frame the core has sent since the last call.
inline std::vector<exo::Frame> drainFrames(exo::FirmwareCore& core, exo::FrameParser& parser) {
    std::vector<exo::Frame> frames;
    std::uint8_t buffer[256];
    for (std::size_t n = core.takeOutput(buffer, sizeof buffer); n > 0;
         n = core.takeOutput(buffer, sizeof buffer)) {
        parser.parse(buffer, n, [&](exo::ParseStatus s, const exo::Frame& f) {
            if (s == exo::ParseStatus::Frame) {
                frames.push_back(f);
            }
        });
    }
    return frames;
}

} // namespace neurohand::test
