// SPDX-License-Identifier: GPL-3.0-or-later
#include "exo_test_util.h"

#include <neurohand/engine/exo/crc16.h>

#include <gtest/gtest.h>

#include <random>

namespace neurohand::test {
namespace {

std::vector<exo::Frame> parseAll(exo::FrameParser& parser, const std::vector<std::uint8_t>& bytes,
                                 int* crcErrors = nullptr, int* lengthErrors = nullptr) {
    std::vector<exo::Frame> frames;
    parser.parse(bytes.data(), bytes.size(), [&](exo::ParseStatus s, const exo::Frame& f) {
        if (s == exo::ParseStatus::Frame) {
            frames.push_back(f);
        } else if (s == exo::ParseStatus::BadCrc && crcErrors != nullptr) {
            ++*crcErrors;
        } else if (s == exo::ParseStatus::BadLength && lengthErrors != nullptr) {
            ++*lengthErrors;
        }
    });
    return frames;
}

TEST(Crc16, MatchesTheCcittFalseCheckValue) {
    const std::uint8_t check[] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    EXPECT_EQ(exo::crc16Ccitt(check, sizeof check), 0x29B1);
    EXPECT_EQ(exo::crc16Ccitt(nullptr, 0), 0xFFFF);
}

TEST(Frame, HeartbeatEncodesToTheDocumentedBytes) {
    // docs/exo-protocol.md example: CRC over 00 01 02 is 0xDFEF, sent low byte first.
    const auto bytes = frameBytes(1, exo::Command::Heartbeat);
    const std::vector<std::uint8_t> expected = {0xA5, 0x00, 0x01, 0x02, 0xEF, 0xDF};
    EXPECT_EQ(bytes, expected);
    const auto hello = frameBytes(7, exo::Command::Hello, {exo::kProtocolVersion});
    const std::vector<std::uint8_t> expectedHello = {0xA5, 0x01, 0x07, 0x01, 0x02, 0x97, 0x64};
    EXPECT_EQ(hello, expectedHello);
    const auto powerOn = frameBytes(9, exo::Command::PowerOn, powerOnPayload(0));
    const std::vector<std::uint8_t> expectedPowerOn = {0xA5, 0x0A, 0x09, 0x09, 0, 0, 0,    0,
                                                       0,    0,    0,    0,    0, 0, 0x8A, 0xCB};
    EXPECT_EQ(powerOn, expectedPowerOn);
    const auto helloRequired = frameBytes(9, exo::Command::Nack, {0x03, 0x0C});
    const std::vector<std::uint8_t> expectedNack = {0xA5, 0x02, 0x09, 0xFF, 0x03, 0x0C, 0x44, 0xFD};
    EXPECT_EQ(helloRequired, expectedNack);
}

TEST(Frame, EncodeRefusesOversizedPayloadsAndSmallBuffers) {
    std::uint8_t payload[exo::kMaxPayload + 1] = {};
    std::uint8_t out[exo::kMaxFrameSize + 8];
    EXPECT_EQ(exo::encodeFrame(1, 3, payload, exo::kMaxPayload + 1, out, sizeof out), 0U);
    EXPECT_EQ(exo::encodeFrame(1, 3, payload, 4, out, 9), 0U);
    EXPECT_EQ(exo::encodeFrame(1, 3, payload, 4, out, 10), 10U);
}

TEST(FrameParser, ParsesAFrameFedOneByteAtATime) {
    const auto bytes = frameBytes(42, exo::Command::SetTargets, targetsPayload(600, 30));
    exo::FrameParser parser;
    exo::Frame frame;
    int found = 0;
    for (std::size_t i = 0; i < bytes.size(); ++i) {
        ASSERT_EQ(parser.feed(&bytes[i], 1), 1U);
        const auto status = parser.next(frame);
        if (i + 1 < bytes.size()) {
            EXPECT_EQ(status, exo::ParseStatus::NeedMore) << "byte " << i;
        } else {
            ASSERT_EQ(status, exo::ParseStatus::Frame);
            ++found;
        }
    }
    EXPECT_EQ(found, 1);
    EXPECT_EQ(frame.seq, 42);
    EXPECT_EQ(frame.command, static_cast<std::uint8_t>(exo::Command::SetTargets));
    exo::TargetsCommand cmd;
    ASSERT_TRUE(exo::decodeTargets(frame.payload.data(), frame.length, cmd));
    EXPECT_EQ(cmd.targetsDeci[4], 600);
    EXPECT_EQ(cmd.speedDps, 30);
}

TEST(FrameParser, SkipsGarbageBeforeAFrame) {
    std::vector<std::uint8_t> bytes = {0x00, 0x13, 0xFF, 0x5A, 0x11};
    const auto good = frameBytes(3, exo::Command::Heartbeat);
    bytes.insert(bytes.end(), good.begin(), good.end());
    exo::FrameParser parser;
    const auto frames = parseAll(parser, bytes);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].seq, 3);
    EXPECT_EQ(parser.stats().bytesDiscarded, 5U);
}

TEST(FrameParser, ACorruptedFrameIsReportedAndTheNextOneStillParses) {
    auto bad = frameBytes(5, exo::Command::SetMode, {1});
    bad[4] ^= 0x40; // payload bit flip
    const auto good = frameBytes(6, exo::Command::SetMode, {2});
    std::vector<std::uint8_t> bytes = bad;
    bytes.insert(bytes.end(), good.begin(), good.end());
    exo::FrameParser parser;
    int crcErrors = 0;
    const auto frames = parseAll(parser, bytes, &crcErrors);
    EXPECT_EQ(crcErrors, 1);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].seq, 6);
    EXPECT_EQ(frames[0].payload[0], 2);
}

TEST(FrameParser, FindsAFrameHiddenInsideAFalseStart) {
    // A5 30 claims a 48-byte payload; the real frame that follows lies inside that span.
    std::vector<std::uint8_t> bytes = {0xA5, 0x30};
    const auto good = frameBytes(9, exo::Command::Heartbeat);
    bytes.insert(bytes.end(), good.begin(), good.end());
    bytes.resize(bytes.size() + 60, 0x00); // enough to complete the false frame
    exo::FrameParser parser;
    int crcErrors = 0;
    const auto frames = parseAll(parser, bytes, &crcErrors);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].seq, 9);
    EXPECT_EQ(crcErrors, 1);
}

TEST(FrameParser, ImpossibleLengthIsAFramingError) {
    std::vector<std::uint8_t> bytes = {0xA5, 0xF0};
    const auto good = frameBytes(2, exo::Command::StatusRequest);
    bytes.insert(bytes.end(), good.begin(), good.end());
    exo::FrameParser parser;
    int lengthErrors = 0;
    const auto frames = parseAll(parser, bytes, nullptr, &lengthErrors);
    EXPECT_EQ(lengthErrors, 1);
    ASSERT_EQ(frames.size(), 1U);
    EXPECT_EQ(frames[0].seq, 2);
}

TEST(FrameParser, RandomNoiseBetweenFramesNeverLosesAnIntactFrame) {
    std::mt19937 rng(1234);
    std::vector<std::uint8_t> stream;
    for (int i = 0; i < 500; ++i) {
        const int noise = static_cast<int>(rng() % 20);
        for (int k = 0; k < noise; ++k) {
            // No start byte in the noise, so each intact frame must be found exactly.
            auto b = static_cast<std::uint8_t>(rng());
            stream.push_back(b == exo::kStartByte ? 0 : b);
        }
        const auto f = frameBytes(static_cast<std::uint8_t>(i % 255 + 1), exo::Command::Heartbeat);
        stream.insert(stream.end(), f.begin(), f.end());
    }
    exo::FrameParser parser;
    const auto frames = parseAll(parser, stream);
    ASSERT_EQ(frames.size(), 500U);
    for (int i = 0; i < 500; ++i) {
        EXPECT_EQ(frames[static_cast<std::size_t>(i)].seq, i % 255 + 1);
    }
}

TEST(Protocol, StatusRoundTripsAndRejectsUnknownEnums) {
    exo::DeviceStatus s;
    s.anglesDeci = {1, 2, 3, 4, 1200};
    s.targetsDeci = {10, 20, 30, 40, 50};
    s.speedDps = 45;
    s.mode = exo::DeviceMode::AssistAsNeeded;
    s.motion = exo::MotionState::Relaxing;
    s.powerMask = 0x1F;
    s.faults = exo::kFaultWatchdog | exo::kFaultStall;
    s.supplyMv = 5012;
    s.heartbeatLive = true;
    s.boot = {70000, 0xDEADBEEF};
    s.resetCause = exo::ResetCause::Watchdog;
    s.helloSeen = true;
    s.measuredDeci = {exo::kNoMeasurement, 420, exo::kMeasurementMissing, 0, 1800};
    std::uint8_t buffer[exo::kStatusSize];
    ASSERT_EQ(exo::encodeStatus(s, buffer), exo::kStatusSize);
    exo::DeviceStatus d;
    ASSERT_TRUE(exo::decodeStatus(buffer, sizeof buffer, d));
    EXPECT_EQ(d.anglesDeci, s.anglesDeci);
    EXPECT_EQ(d.targetsDeci, s.targetsDeci);
    EXPECT_EQ(d.speedDps, 45);
    EXPECT_EQ(d.mode, exo::DeviceMode::AssistAsNeeded);
    EXPECT_EQ(d.motion, exo::MotionState::Relaxing);
    EXPECT_EQ(d.faults, s.faults);
    EXPECT_EQ(d.supplyMv, 5012);
    EXPECT_TRUE(d.heartbeatLive);
    EXPECT_EQ(d.boot, s.boot);
    EXPECT_EQ(d.resetCause, exo::ResetCause::Watchdog);
    EXPECT_TRUE(d.helloSeen);
    EXPECT_EQ(d.measuredDeci, s.measuredDeci);
    EXPECT_EQ(buffer[38], 5); // documented offsets
    EXPECT_EQ(exo::getU32(buffer + 30), 70000U);
    EXPECT_EQ(exo::getU16(buffer + 42), 420);
    buffer[38] = 7; // a reset cause this host does not know reads as unknown (docs)
    ASSERT_TRUE(exo::decodeStatus(buffer, sizeof buffer, d));
    EXPECT_EQ(d.resetCause, exo::ResetCause::Unknown);
    buffer[38] = 5;
    buffer[23] = 5; // unknown motion
    EXPECT_FALSE(exo::decodeStatus(buffer, sizeof buffer, d));
    buffer[23] = 4;
    buffer[22] = 9; // unknown mode
    EXPECT_FALSE(exo::decodeStatus(buffer, sizeof buffer, d));
    EXPECT_FALSE(exo::decodeStatus(buffer, sizeof buffer - 1, d));
}

TEST(Protocol, DeviceInfoRoundTrips) {
    exo::DeviceInfo info;
    info.firmwareVersion = {1, 2, 3};
    info.limits[2] = {100, 1100};
    info.speedCapDps = 50;
    info.boot = {3, 0x01020304};
    info.resetCause = exo::ResetCause::PowerOn;
    info.feedbackMask = 0x12;
    info.brownOutMv = 4100;
    std::uint8_t buffer[exo::kDeviceInfoSize];
    ASSERT_EQ(exo::encodeDeviceInfo(info, buffer), exo::kDeviceInfoSize);
    exo::DeviceInfo d;
    ASSERT_TRUE(exo::decodeDeviceInfo(buffer, sizeof buffer, d));
    EXPECT_EQ(d.firmwareVersion[2], 3);
    EXPECT_EQ(d.limits[2].minDeci, 100);
    EXPECT_EQ(d.limits[2].maxDeci, 1100);
    EXPECT_EQ(d.speedCapDps, 50);
    EXPECT_EQ(d.heartbeatTimeoutMs, 250);
    EXPECT_EQ(d.boot, info.boot);
    EXPECT_EQ(d.resetCause, exo::ResetCause::PowerOn);
    EXPECT_EQ(d.feedbackMask, 0x12);
    EXPECT_EQ(d.brownOutMv, 4100);
    EXPECT_EQ(buffer[33], 3); // documented offsets
    EXPECT_EQ(buffer[41], 1);
    EXPECT_EQ(buffer[42], 0x12);
    buffer[41] = 200; // unknown reset cause: still a readable reply
    ASSERT_TRUE(exo::decodeDeviceInfo(buffer, sizeof buffer, d));
    EXPECT_EQ(d.resetCause, exo::ResetCause::Unknown);
    EXPECT_EQ(d.brownOutMv, 4100);
    buffer[41] = 1;
    // A version-1 reply (33 bytes) decodes only as "version 1", so the host can name it.
    std::uint8_t v1[exo::kDeviceInfoSizeV1] = {1, 1, 0, 0, 5};
    ASSERT_TRUE(exo::decodeDeviceInfo(v1, sizeof v1, d));
    EXPECT_EQ(d.protocolVersion, 1);
    EXPECT_FALSE(exo::decodeDeviceInfo(buffer, sizeof buffer - 1, d));
}

} // namespace
} // namespace neurohand::test
