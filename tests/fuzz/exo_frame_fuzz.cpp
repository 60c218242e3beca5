// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzz target: the exoskeleton frame parser and the firmware core behind it.
// 1. Any byte stream must parse without a crash, and every frame returned must re-encode to the
//    same bytes; the firmware fed the same stream (with ticks in between) keeps its outputs
//    inside the limits.
// 2. The same input read as a program of valid-CRC commands, ticks, hardware events and resets
//    (clock starting near the 32-bit wrap): the safety invariants of
//    tests/engine/exo/exo_invariants.h must hold after every step.
#include "exo_invariants.h"

#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/firmware_storage.h>
#include <neurohand/engine/exo/frame.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <vector>

namespace exo = neurohand::engine::exo;

namespace {

void check(const std::string& failure) {
    if (!failure.empty()) {
        std::fprintf(stderr, "invariant violated: %s\n", failure.c_str());
        std::abort();
    }
}

/// Reads the input front to back; past the end it yields zeros.
struct Reader {
    const std::uint8_t* data;
    std::size_t size;
    std::size_t pos = 0;
    [[nodiscard]] bool done() const { return pos >= size; }
    std::uint8_t u8() { return pos < size ? data[pos++] : 0; }
    std::uint16_t u16() { return static_cast<std::uint16_t>(u8() | (u8() << 8U)); }
};

void runProgram(const std::uint8_t* data, std::size_t size) {
    Reader in{data, size};
    exo::FirmwareConfig config;
    config.feedbackMask = static_cast<std::uint8_t>(in.u8() & 0x1FU);
    exo::MemoryFirmwareStorage storage;
    std::uint32_t now = 0xFFFFFFFFU - 4999U;
    std::optional<exo::FirmwareCore> core;
    core.emplace(config, storage, exo::BootInfo{exo::ResetCause::PowerOn, 1}, now);
    neurohand::test::InvariantChecker checker(config);
    std::array<std::uint16_t, exo::kFingerCount> hand{};
    std::uint8_t seq = 0;
    std::vector<std::uint8_t> out;
    const auto drain = [&] {
        out.resize(core->pendingOutput());
        out.resize(core->takeOutput(out.data(), out.size()));
    };
    // Codes 1..9 are host commands; the rest lands on device codes and unknown ones.
    static constexpr std::size_t kPayloadSize[10] = {
        0, exo::kHelloSize,  0, exo::kSetTargetsSize, exo::kSetModeSize, 0, 0, 0,
        0, exo::kPowerOnSize};
    for (int steps = 0; !in.done() && steps < 4000; ++steps) {
        const std::uint8_t op = in.u8();
        switch (op % 8) {
        case 0:
        case 1: { // a valid-CRC command
            const std::uint8_t code = in.u8();
            const std::uint8_t command = code < 200 ? static_cast<std::uint8_t>(code % 10) : code;
            std::uint8_t payload[exo::kMaxPayload] = {};
            std::size_t length = command < 10 ? kPayloadSize[command] : in.u8() % 8;
            if ((op & 0x80U) != 0) {
                length = in.u8() % (exo::kMaxPayload + 1); // a wrong length now and then
            }
            for (std::size_t i = 0; i < length; ++i) {
                payload[i] = in.u8();
            }
            if (command == static_cast<std::uint8_t>(exo::Command::Hello) && (op & 0x40U) == 0) {
                payload[0] = exo::kProtocolVersion;
            }
            if (command == static_cast<std::uint8_t>(exo::Command::PowerOn) && (op & 0x40U) == 0) {
                exo::encodePowerOn(hand, payload); // where the hand is, like a careful host
            }
            // Mostly the next seq; sometimes a repeat (a retransmission). Never 0 (host rule).
            if ((op & 0x20U) == 0 || seq == 0) {
                seq = static_cast<std::uint8_t>(seq % 255 + 1);
            }
            std::uint8_t frame[exo::kMaxFrameSize];
            const std::size_t n =
                exo::encodeFrame(seq, command, payload, length, frame, sizeof frame);
            checker.before(*core);
            core->receive(frame, n, now);
            drain();
            check(checker.afterReceive(*core, frame, n, now, out));
            break;
        }
        case 2:
        case 3: { // time passes
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                if (core->servoPowered(i)) {
                    hand[i] = core->outputDeci(i);
                }
                core->reportMeasuredDeci(i, hand[i], now);
            }
            const std::uint32_t step = 1U + in.u8() % 80U;
            checker.before(*core);
            now += step;
            core->tick(now);
            drain();
            check(checker.afterTick(*core, now, step));
            break;
        }
        case 4: { // the e-stop button, or a supply reading
            checker.before(*core);
            if ((op & 0x80U) != 0) {
                core->emergencyStop();
                checker.onLocalEStop();
            } else {
                core->reportSupplyMv(static_cast<std::uint16_t>(3500U + in.u16() % 2000U));
            }
            drain();
            check(checker.afterReceive(*core, nullptr, 0, now, out));
            break;
        }
        case 5: { // a finger moved by hand while unpowered, or a stall report
            const std::size_t finger = in.u8() % exo::kFingerCount;
            if ((op & 0x80U) != 0) {
                checker.before(*core);
                core->reportStall(finger);
                drain();
                check(checker.afterReceive(*core, nullptr, 0, now, out));
            } else if (!core->servoPowered(finger)) {
                hand[finger] = static_cast<std::uint16_t>(in.u16() % (exo::kServoTravelDeci + 1));
            }
            break;
        }
        case 6:
            if ((op & 0xF0U) == 0xF0U) { // a reset of the board
                const auto faults = core->status(now).faults;
                const auto boot = core->bootId();
                now += 500;
                core.emplace(config, storage, exo::BootInfo{exo::ResetCause::Watchdog, op}, now);
                check(checker.afterReset(*core, faults, boot, now));
            }
            break;
        default:
            break;
        }
    }
}

} // namespace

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
    exo::MemoryFirmwareStorage storage;
    exo::FirmwareCore core(exo::FirmwareConfig{}, storage, {}, 0);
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

    runProgram(data, size);
    return 0;
}
