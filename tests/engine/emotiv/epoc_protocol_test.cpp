// SPDX-License-Identifier: GPL-3.0-or-later
// The EPOC report pipeline on reports built from the documented layout (emokit protocol notes,
// CyKit) and encrypted with the derived key: exact channel values, counter wrap, gaps, battery,
// rotating contact quality, and bad input.
#include <neurohand/engine/devices/emotiv/epoc_hid_source.h>
#include <neurohand/engine/devices/emotiv/epoc_protocol.h>

#include <gtest/gtest.h>
#include <openssl/evp.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace {

using namespace neurohand::engine;
using namespace neurohand::engine::emotiv;
using Frame = std::array<std::uint8_t, 32>;

const std::string kSerial = "SN20120526998912"; // last four: '8' '9' '1' '2'

// Writes `value` into `width` bits starting at MSB-first stream bit `start` (bit 0 = MSB of
// byte 0): the numbering of the emokit protocol notes' packet table.
void putBits(Frame& f, int start, int width, std::uint32_t value) {
    for (int i = 0; i < width; ++i) {
        const int bit = start + i;
        const std::uint32_t b = (value >> (width - 1 - i)) & 1U;
        auto& byte = f[static_cast<std::size_t>(bit / 8)];
        const auto mask = static_cast<std::uint8_t>(1U << (7 - bit % 8));
        byte = static_cast<std::uint8_t>(b != 0 ? (byte | mask) : (byte & ~mask));
    }
}

// Channel field starts in frame order F3 FC5 AF3 F7 T7 P7 O1 O2 P8 T8 F8 AF4 FC6 F4 (the notes'
// table), and raw values chosen to be distinct and to use high and low bits.
constexpr std::array<int, 14> kStart = {8,   22,  36,  50,  64,  78,  92,
                                        134, 148, 162, 176, 190, 204, 218};
constexpr std::array<std::uint32_t, 14> kRaw = {8192, 8300, 16383, 1,   4097,  9000, 12345,
                                                2048, 7777, 8191,  100, 15000, 3333, 6000};
// Output index (AF3 F7 F3 FC5 T7 P7 O1 O2 P8 T8 FC6 F4 F8 AF4) of each frame-order channel.
constexpr std::array<int, 14> kOut = {2, 3, 0, 1, 4, 5, 6, 7, 8, 9, 12, 13, 10, 11};

Frame fourteenBitFrame(std::uint8_t counter, std::uint32_t quality = 0, std::uint32_t shift = 0) {
    Frame f{};
    f[0] = counter;
    for (std::size_t ch = 0; ch < 14; ++ch) {
        putBits(f, kStart[ch], 14, (kRaw[ch] + shift) & 0x3FFFU);
    }
    putBits(f, 107, 14, quality);
    return f;
}

// Independent AES-128-ECB encryption (OpenSSL, separate from the code under test).
Frame encrypt(const Frame& plain, const std::array<std::uint8_t, 16>& key,
              std::uint8_t xorMask = 0) {
    Frame out{};
    EVP_CIPHER_CTX* ctx = EVP_CIPHER_CTX_new();
    int n = 0;
    EVP_EncryptInit_ex(ctx, EVP_aes_128_ecb(), nullptr, key.data(), nullptr);
    EVP_CIPHER_CTX_set_padding(ctx, 0);
    EVP_EncryptUpdate(ctx, out.data(), &n, plain.data(), static_cast<int>(plain.size()));
    EVP_CIPHER_CTX_free(ctx);
    for (auto& b : out) {
        b = static_cast<std::uint8_t>(b ^ xorMask);
    }
    return out;
}

// Keys written out by hand from the published tables for serial ...8912.
constexpr std::array<std::uint8_t, 16> kConsumerKey = {'2', 0, '1', 'T', '9', 0x10, '8', 'B',
                                                       '2', 0, '1', 'H', '9', 0,    '8', 'P'};
constexpr std::array<std::uint8_t, 16> kResearchKey = {'2', 0,    '1', 'H', '2', 0, '1', 'T',
                                                       '9', 0x10, '8', 'B', '9', 0, '8', 'P'};
constexpr std::array<std::uint8_t, 16> kPlusKey = {'2', '1', '1', '9', '9', '9', '1', '8',
                                                   '2', '8', '1', '1', '8', '8', '1', '2'};
constexpr std::array<std::uint8_t, 16> kPlusPremiumKey = {'1', '2', '1', '2', '9', '8', '9', '8',
                                                          '8', '9', '8', '9', '2', '1', '2', '1'};
constexpr std::array<std::uint8_t, 16> kXKey = {'2', '1', '8', '8', '1', '2', '1', '8',
                                                '2', '8', '9', '1', '2', '1', '1', '9'};

TEST(EpocKey, DerivedFromTheLastFourSerialCharactersPerModelTable) {
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocConsumer).value(), kConsumerKey);
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocResearch).value(), kResearchKey);
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocPlusLegacy).value(), kResearchKey);
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocPlus).value(), kPlusKey);
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocPlusPremium).value(), kPlusPremiumKey);
    EXPECT_EQ(deriveEpocKey(kSerial, EpocModel::EpocX).value(), kXKey);
}

TEST(EpocKey, ShortOrNonAsciiSerialIsRejected) {
    const auto shortSerial = deriveEpocKey("SN1", EpocModel::EpocPlus);
    ASSERT_FALSE(shortSerial);
    EXPECT_NE(shortSerial.error().detail.find("shorter than 4"), std::string::npos);
    const auto nonAscii = deriveEpocKey("SN12\xC3\xA9", EpocModel::EpocPlus);
    ASSERT_FALSE(nonAscii);
    EXPECT_NE(nonAscii.error().detail.find("offset 4"), std::string::npos);
}

TEST(EpocModelNames, RoundTripAndUnknownNameListsTheKnownOnes) {
    for (const auto m :
         {EpocModel::EpocConsumer, EpocModel::EpocResearch, EpocModel::EpocPlusLegacy,
          EpocModel::EpocPlus, EpocModel::EpocPlusPremium, EpocModel::EpocX}) {
        EXPECT_EQ(parseEpocModel(toString(m)).value(), m);
    }
    const auto bad = parseEpocModel("insight");
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().detail.find("epoc-x"), std::string::npos);
}

TEST(EpocCipher, DecryptInvertsAnIndependentEncryption) {
    auto cipher = EpocCipher::create(kConsumerKey).value();
    const Frame plain = fourteenBitFrame(5, 432);
    const Frame enc = encrypt(plain, kConsumerKey);
    EXPECT_NE(enc, plain);
    EXPECT_EQ(cipher.decrypt(enc).value(), plain);
    EXPECT_EQ(cipher.encrypt(plain).value(), enc);
}

TEST(EpocDecoder, FourteenBitChannelsDecodeToExactMicrovolts) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocConsumer, 128).value();
    const auto sample = decoder.feed(encrypt(fourteenBitFrame(3), kConsumerKey)).value();
    ASSERT_TRUE(sample.has_value());
    for (std::size_t ch = 0; ch < 14; ++ch) {
        EXPECT_FLOAT_EQ(sample->samplesUv[static_cast<std::size_t>(kOut[ch])],
                        static_cast<float>(kRaw[ch] * 0.51))
            << "frame channel " << ch;
    }
    EXPECT_EQ(sample->counter, 3U);
    EXPECT_EQ(epocChannelLabels()[2], "F3");
    EXPECT_EQ(epocChannelLabels()[13], "AF4");
}

TEST(EpocDecoder, WrongKeyGivesDifferentValues) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocResearch, 128).value();
    const auto sample = decoder.feed(encrypt(fourteenBitFrame(3), kConsumerKey)).value();
    ASSERT_TRUE(sample.has_value());
    EXPECT_NE(sample->samplesUv[2], static_cast<float>(kRaw[0] * 0.51));
}

TEST(EpocDecoder, CounterWrapsThroughTheBatteryPacketWithoutAGap) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocResearch, 128).value();
    std::vector<std::uint64_t> counters;
    // 126, 127, battery packet (0xF5 = 245 → 93 %), 0, 1
    for (const std::uint8_t c : {std::uint8_t{126}, std::uint8_t{127}, std::uint8_t{0xF5},
                                 std::uint8_t{0}, std::uint8_t{1}}) {
        const auto s = decoder.feed(encrypt(fourteenBitFrame(c), kResearchKey)).value();
        ASSERT_TRUE(s.has_value());
        EXPECT_EQ(s->droppedBefore, 0U) << "counter byte " << int{c};
        counters.push_back(s->counter);
    }
    EXPECT_EQ(counters, (std::vector<std::uint64_t>{126, 127, 128, 129, 130}));
    EXPECT_EQ(decoder.batteryPercent(), 93);
    EXPECT_EQ(decoder.droppedTotal(), 0U);
}

TEST(EpocDecoder, GapsAreCountedAcrossTheWrap) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocConsumer, 128).value();
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(10), kConsumerKey)));
    const auto a = decoder.feed(encrypt(fourteenBitFrame(14), kConsumerKey)).value();
    EXPECT_EQ(a->droppedBefore, 3U);
    EXPECT_EQ(a->counter, 14U);
    // 14 → 2: 15..127 (113), the battery slot (1) and 0, 1 (2) are missing = 116.
    const auto b = decoder.feed(encrypt(fourteenBitFrame(2), kConsumerKey)).value();
    EXPECT_EQ(b->droppedBefore, 116U);
    EXPECT_EQ(b->counter, 14U + 117U);
    EXPECT_EQ(decoder.droppedTotal(), 119U);
}

TEST(EpocDecoder, BatteryTableFollowsTheNotes) {
    EXPECT_EQ(epocBatteryPercent(255), 100);
    EXPECT_EQ(epocBatteryPercent(248), 100);
    EXPECT_EQ(epocBatteryPercent(247), 99);
    EXPECT_EQ(epocBatteryPercent(240), 72);
    EXPECT_EQ(epocBatteryPercent(225), 0);
    EXPECT_EQ(epocBatteryPercent(200), 0);
}

TEST(EpocDecoder, ContactQualityRotatesThroughTheSensorsByCounter) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocConsumer, 128).value();
    // counter 0 → F3 (good: 500/540 = 0.93), 1 → FC5 (fair: 300/540 = 0.56),
    // 2 → AF3 (bad: 100/540 = 0.19), 68 → T7 (good), 20 → none.
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(0, 500), kConsumerKey)));
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(1, 300), kConsumerKey)));
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(2, 100), kConsumerKey)));
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(20, 100), kConsumerKey)));
    ASSERT_TRUE(decoder.feed(encrypt(fourteenBitFrame(68, 520), kConsumerKey)));
    const auto& q = decoder.contactQuality();
    EXPECT_EQ(q[2], ContactQuality::Good); // F3
    EXPECT_EQ(q[3], ContactQuality::Fair); // FC5
    EXPECT_EQ(q[0], ContactQuality::Bad);  // AF3
    EXPECT_EQ(q[4], ContactQuality::Good); // T7
    EXPECT_EQ(q[1], ContactQuality::None); // F7 never reported
    EXPECT_EQ(epocQualityChannel(80), 10); // FC6
    EXPECT_EQ(epocQualityChannel(40), -1);
}

Frame sixteenBitFrame(std::uint8_t counter, std::uint8_t type = 16) {
    Frame f{};
    f[0] = counter;
    f[1] = type;
    for (std::size_t ch = 0; ch < 14; ++ch) {
        const std::size_t off = ch < 7 ? 2 + 2 * ch : 18 + 2 * (ch - 7);
        const std::uint32_t raw = 32768U + static_cast<std::uint32_t>(ch) * 1000U + counter;
        f[off] = static_cast<std::uint8_t>(raw & 0xFFU);
        f[off + 1] = static_cast<std::uint8_t>(raw >> 8U);
    }
    return f;
}

TEST(EpocDecoder, EpocPlusSixteenBitFramesAt256Hz) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 256).value();
    const auto s = decoder.feed(encrypt(sixteenBitFrame(200), kPlusKey)).value();
    ASSERT_TRUE(s.has_value());
    for (std::size_t ch = 0; ch < 14; ++ch) {
        // CyKit's formula for (lo, hi): lo * 0.128205128205129 + (hi - 128) * 32.82051289 +
        // 4201.02564096001, evaluated here independently.
        const std::uint32_t raw = 32768U + static_cast<std::uint32_t>(ch) * 1000U + 200U;
        const double expected = (raw & 0xFFU) * 0.128205128205129 +
                                (static_cast<double>(raw >> 8U) - 128.0) * 32.82051289 +
                                4201.02564096001;
        EXPECT_NEAR(s->samplesUv[static_cast<std::size_t>(kOut[ch])], expected, 1e-3);
    }
    // Counter 200 → 255 → 0 wraps at 256 at this rate.
    ASSERT_TRUE(decoder.feed(encrypt(sixteenBitFrame(255), kPlusKey)));
    const auto w = decoder.feed(encrypt(sixteenBitFrame(0), kPlusKey)).value();
    EXPECT_EQ(w->counter, 256U);
    EXPECT_EQ(w->droppedBefore, 0U);
    // Motion packets carry no EEG.
    const auto motion = decoder.feed(encrypt(sixteenBitFrame(1, 32), kPlusKey)).value();
    EXPECT_FALSE(motion.has_value());
}

TEST(EpocDecoder, EpocXXorsBeforeDecrypting) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocX, 128).value();
    const auto s = decoder.feed(encrypt(sixteenBitFrame(7), kXKey, 0x55)).value();
    ASSERT_TRUE(s.has_value());
    EXPECT_NEAR(s->samplesUv[2], (32768.0 + 7.0) * 0.128205128205129, 1e-3); // F3
    EXPECT_EQ(s->counter, 7U);
    // Without the XOR the EEG type byte does not decode.
    const auto bad = decoder.feed(encrypt(sixteenBitFrame(8), kXKey, 0x00));
    ASSERT_FALSE(bad);
    EXPECT_NE(bad.error().detail.find("wrong key or model"), std::string::npos);
}

TEST(EpocDecoder, ShortLongAndReportIdPrefixedReports) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocConsumer, 128).value();
    const Frame enc = encrypt(fourteenBitFrame(9), kConsumerKey);
    const auto shortReport = decoder.feed(std::span<const std::uint8_t>(enc.data(), 20));
    ASSERT_FALSE(shortReport);
    EXPECT_EQ(shortReport.error().code, neurohand::ErrorCode::InvalidInput);
    EXPECT_NE(shortReport.error().detail.find("has 20 bytes, expected 32"), std::string::npos);
    std::vector<std::uint8_t> prefixed(1, 0);
    prefixed.insert(prefixed.end(), enc.begin(), enc.end());
    const auto ok = decoder.feed(prefixed).value();
    ASSERT_TRUE(ok.has_value());
    EXPECT_EQ(ok->counter, 9U);
    prefixed.push_back(0);
    EXPECT_FALSE(decoder.feed(prefixed));
    EXPECT_FALSE(decoder.feed({}));
}

TEST(EpocDecoder, RateMustMatchTheModel) {
    EXPECT_FALSE(EpocDecoder::create(kSerial, EpocModel::EpocConsumer, 256));
    EXPECT_FALSE(EpocDecoder::create(kSerial, EpocModel::EpocPlus, 100));
    EXPECT_TRUE(EpocDecoder::create(kSerial, EpocModel::EpocPlus, 128));
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 128).value();
    const auto tooHigh = decoder.feed(encrypt(sixteenBitFrame(200), kPlusKey));
    ASSERT_FALSE(tooHigh);
    EXPECT_NE(tooHigh.error().detail.find("counter byte 200"), std::string::npos);
}

// ---------------------------------------------------------------------------------------------
// 16-bit models: bytes 16–17 kept raw, no battery, signal-derived contact quality.

constexpr double kUvPerCount16 = 0.128205128205129;
constexpr double kPi = 3.14159265358979323846;

// Raw count of a µV value in the 16-bit layout (the inverse of the CyKit conversion).
std::uint32_t countsOf(double uv) {
    return static_cast<std::uint32_t>(std::lround(uv / kUvPerCount16));
}

// A 16-bit EEG frame whose 14 channels (frame order F3 FC5 AF3 F7 T7 P7 O1 O2 P8 T8 F8 AF4 FC6
// F4) carry `countsFor(frameChannel)`, with bytes 16–17 = aux.
template <typename F>
Frame sixteenBitFrameWith(std::uint8_t counter, F countsFor, std::array<std::uint8_t, 2> aux = {}) {
    Frame f{};
    f[0] = counter;
    f[1] = 16;
    for (std::size_t ch = 0; ch < 14; ++ch) {
        const std::size_t off = ch < 7 ? 2 + 2 * ch : 18 + 2 * (ch - 7);
        const std::uint32_t raw = countsFor(ch);
        f[off] = static_cast<std::uint8_t>(raw & 0xFFU);
        f[off + 1] = static_cast<std::uint8_t>(raw >> 8U);
    }
    f[16] = aux[0];
    f[17] = aux[1];
    return f;
}

// Per frame-order channel, the µV signal at sample n of a rate-Hz stream: around the EPOC+ DC
// level of ~4200 µV, a 10 Hz sine of 10 µV amplitude (std 7.1 µV: good) on most channels,
// 130 µV amplitude on F3 (std 92 µV, p2p 260 µV: fair), flat on FC5, 300 µV amplitude on AF3
// (std 212 µV: bad), railing at full scale on O2.
double testSignalUv(std::size_t frameChannel, int n, double rateHz) {
    const double phase = 2.0 * kPi * 10.0 * n / rateHz;
    switch (frameChannel) {
    case 0: // F3
        return 4200.0 + 130.0 * std::sin(phase);
    case 1: // FC5
        return 4200.0;
    case 2: // AF3
        return 4200.0 + 300.0 * std::sin(phase);
    case 7: // O2
        return 65535 * kUvPerCount16;
    default:
        return 4200.0 + 10.0 * std::sin(phase + static_cast<double>(frameChannel));
    }
}

// Expected quality in output order (AF3 F7 F3 FC5 T7 P7 O1 O2 P8 T8 FC6 F4 F8 AF4).
const std::array<ContactQuality, 14> kExpectedSignalQuality = {
    ContactQuality::Bad,  ContactQuality::Good, ContactQuality::Fair, ContactQuality::Bad,
    ContactQuality::Good, ContactQuality::Good, ContactQuality::Good, ContactQuality::Bad,
    ContactQuality::Good, ContactQuality::Good, ContactQuality::Good, ContactQuality::Good,
    ContactQuality::Good, ContactQuality::Good};

TEST(EpocSignalContact, ThresholdsOnKnownSignals) {
    auto sine = [](double offset, double amplitude, int count) {
        std::vector<float> v;
        for (int n = 0; n < count; ++n) {
            v.push_back(
                static_cast<float>(offset + amplitude * std::sin(2.0 * kPi * 10.0 * n / 256.0)));
        }
        return v;
    };
    const double fs = kEpocSixteenBitFullScaleUv;
    EXPECT_NEAR(fs, 8401.92, 0.01);
    // Sample std of 10 whole cycles over 256 samples = amplitude / sqrt(2) · sqrt(256 / 255).
    EXPECT_EQ(epocSignalContact(sine(4200, 10, 256), fs), ContactQuality::Good);  // 7.1 µV
    EXPECT_EQ(epocSignalContact(sine(4200, 105, 256), fs), ContactQuality::Good); // 74.5, p2p 210
    EXPECT_EQ(epocSignalContact(sine(4200, 106, 256), fs), ContactQuality::Fair); // 75.1
    EXPECT_EQ(epocSignalContact(sine(4200, 211, 256), fs), ContactQuality::Fair); // 149.5
    EXPECT_EQ(epocSignalContact(sine(4200, 213, 256), fs), ContactQuality::Bad);  // 150.9
    EXPECT_EQ(epocSignalContact(sine(4200, 2.5, 256), fs), ContactQuality::Bad);  // 1.77: quiet
    EXPECT_EQ(epocSignalContact(sine(4200, 3.0, 256), fs), ContactQuality::Good); // 2.13
    EXPECT_EQ(epocSignalContact(std::vector<float>(256, 4200.0F), fs), ContactQuality::Bad);
    // A 5 µV signal with one spike: the std stays small (≈ 38 µV for +600 µV), the peak-to-peak
    // decides: 605 µV > 500 → fair, 1105 µV > 1000 → bad.
    auto spike = sine(4200, 5, 256);
    spike[100] = 4800.0F;
    EXPECT_EQ(epocSignalContact(spike, fs), ContactQuality::Fair);
    spike[100] = 5300.0F;
    EXPECT_EQ(epocSignalContact(spike, fs), ContactQuality::Bad);
    // Railing: a sample within 100 µV of either end of the range.
    auto low = sine(4200, 10, 256);
    low[7] = 99.0F;
    EXPECT_EQ(epocSignalContact(low, fs), ContactQuality::Bad);
    // Near the top of the range: peaks at fs − 101 µV still pass, at fs − 99 µV they rail.
    EXPECT_EQ(epocSignalContact(sine(fs - 111.0, 10, 256), fs), ContactQuality::Good);
    EXPECT_EQ(epocSignalContact(sine(fs - 109.0, 10, 256), fs), ContactQuality::Bad);
    EXPECT_EQ(epocSignalContact(sine(111.0, 10, 256), fs), ContactQuality::Good);
    EXPECT_EQ(epocSignalContact(sine(109.0, 10, 256), fs), ContactQuality::Bad);
    // Too short or non-finite: no verdict.
    EXPECT_EQ(epocSignalContact({}, fs), ContactQuality::None);
    const std::array<float, 1> one = {4200.0F};
    EXPECT_EQ(epocSignalContact(one, fs), ContactQuality::None);
    auto nan = sine(4200, 10, 256);
    nan[3] = std::numeric_limits<float>::quiet_NaN();
    EXPECT_EQ(epocSignalContact(nan, fs), ContactQuality::None);
}

TEST(EpocDecoder, EpocPlusContactQualityFromTheLastSecondOfSignal) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 256).value();
    for (int n = 0; n < 256; ++n) {
        const auto frame = sixteenBitFrameWith(
            static_cast<std::uint8_t>(n),
            [n](std::size_t ch) { return countsOf(testSignalUv(ch, n, 256.0)); },
            {static_cast<std::uint8_t>(n % 4 == 3 ? 89 : 29), 0});
        const auto s = decoder.feed(encrypt(frame, kPlusKey)).value();
        ASSERT_TRUE(s.has_value());
        // A motion packet between EEG packets changes nothing.
        EXPECT_FALSE(decoder.feed(encrypt(sixteenBitFrame(7, 32), kPlusKey)).value().has_value());
        if (n < 255) {
            for (const auto q : decoder.contactQuality()) {
                ASSERT_EQ(q, ContactQuality::None) << "before a whole second, sample " << n;
            }
        }
    }
    const auto& q = decoder.contactQuality();
    for (std::size_t i = 0; i < 14; ++i) {
        EXPECT_EQ(q[i], kExpectedSignalQuality[i]) << epocChannelLabels()[i];
    }
    EXPECT_EQ(decoder.batteryPercent(), -1); // no public battery byte for the 16-bit models
    EXPECT_EQ(decoder.lastAuxBytes(), (std::array<std::uint8_t, 2>{89, 0}));
    EXPECT_EQ(decoder.droppedTotal(), 0U);
}

TEST(EpocDecoder, EpocPlusContactFollowsTheSignalAndIgnoresCorruptReports) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlusPremium, 128).value();
    int n = 0;
    auto feedSeconds = [&](double seconds, double f3AmplitudeUv) {
        for (int i = 0; i < static_cast<int>(seconds * 128); ++i, ++n) {
            const auto frame =
                sixteenBitFrameWith(static_cast<std::uint8_t>(n % 128), [&](std::size_t ch) {
                    const double phase = 2.0 * kPi * 10.0 * n / 128.0;
                    return countsOf(4200.0 + (ch == 0 ? f3AmplitudeUv : 10.0) * std::sin(phase));
                });
            ASSERT_TRUE(decoder.feed(encrypt(frame, kPlusPremiumKey)));
        }
    };
    feedSeconds(1.0, 10.0);
    EXPECT_EQ(decoder.contactQuality()[2], ContactQuality::Good); // F3
    // A corrupt report (one flipped ciphertext bit garbles its whole AES block, and with it the
    // type byte) is refused and leaves the estimate alone.
    auto corrupt = encrypt(sixteenBitFrameWith(static_cast<std::uint8_t>(n % 128),
                                               [](std::size_t) { return countsOf(4200.0); }),
                           kPlusPremiumKey);
    corrupt[3] ^= 0x10U;
    const auto refused = decoder.feed(corrupt);
    ASSERT_FALSE(refused);
    EXPECT_EQ(refused.error().code, neurohand::ErrorCode::InvalidInput);
    EXPECT_EQ(decoder.contactQuality()[2], ContactQuality::Good);
    // F3 comes off the scalp (300 µV swings): within one second plus one refresh (1/8 s) it is
    // bad, the others stay good.
    feedSeconds(1.125, 300.0);
    EXPECT_EQ(decoder.contactQuality()[2], ContactQuality::Bad);
    EXPECT_EQ(decoder.contactQuality()[0], ContactQuality::Good); // AF3
    // Back on: good again after the next second.
    feedSeconds(1.125, 10.0);
    EXPECT_EQ(decoder.contactQuality()[2], ContactQuality::Good);
}

TEST(EpocDecoder, EpocXContactQualityAt128Hz) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocX, 128).value();
    for (int n = 0; n < 128; ++n) {
        const auto frame = sixteenBitFrameWith(static_cast<std::uint8_t>(n), [n](std::size_t ch) {
            return countsOf(testSignalUv(ch, n, 128.0));
        });
        ASSERT_TRUE(decoder.feed(encrypt(frame, kXKey, 0x55)).value().has_value());
    }
    const auto& q = decoder.contactQuality();
    for (std::size_t i = 0; i < 14; ++i) {
        EXPECT_EQ(q[i], kExpectedSignalQuality[i]) << epocChannelLabels()[i];
    }
}

TEST(EpocDecoder, SixteenBitShortAndLongReportsAreRefused) {
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 256).value();
    const Frame enc = encrypt(sixteenBitFrame(1), kPlusKey);
    for (const std::size_t n : {std::size_t{0}, std::size_t{16}, std::size_t{31}}) {
        const auto r = decoder.feed(std::span<const std::uint8_t>(enc.data(), n));
        ASSERT_FALSE(r) << n;
        EXPECT_NE(r.error().detail.find("has " + std::to_string(n) + " bytes, expected 32"),
                  std::string::npos);
    }
    std::vector<std::uint8_t> longer(enc.begin(), enc.end());
    longer.push_back(0);
    EXPECT_FALSE(decoder.feed(longer)); // 33 bytes without a leading zero report id
    for (const auto q : decoder.contactQuality()) {
        EXPECT_EQ(q, ContactQuality::None);
    }
}

TEST(EpocDecoder, WrongSixteenBitModelNamesTheModelThatDecodes) {
    const Frame xReport = encrypt(sixteenBitFrame(5), kXKey, 0x55);
    const auto matches = sixteenBitModelsDecoding(kSerial, xReport);
    EXPECT_NE(std::find(matches.begin(), matches.end(), EpocModel::EpocX), matches.end());
    EXPECT_TRUE(sixteenBitModelsDecoding(kSerial, std::span(xReport.data(), 31)).empty());
    auto plus = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 128).value();
    const auto refused = plus.feed(xReport);
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().detail.find("wrong key or model"), std::string::npos);
    EXPECT_NE(refused.error().detail.find("option model=epoc-x"), std::string::npos)
        << refused.error().detail;
    // The premium key is told apart from the consumer one the same way.
    const auto premium =
        sixteenBitModelsDecoding(kSerial, encrypt(sixteenBitFrame(9), kPlusPremiumKey));
    EXPECT_NE(std::find(premium.begin(), premium.end(), EpocModel::EpocPlusPremium), premium.end());
}

TEST(EpocDecoder, RateMismatchIsNamed) {
    // A 128 Hz headset read as 256 Hz: the counter wraps after 127; the second wrap in a row
    // is refused (the first could be a real loss of 128 packets).
    auto decoder = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 256).value();
    for (int n = 0; n < 256; ++n) {
        ASSERT_TRUE(
            decoder.feed(encrypt(sixteenBitFrame(static_cast<std::uint8_t>(n % 128)), kPlusKey)))
            << n;
    }
    EXPECT_EQ(decoder.droppedTotal(), 128U); // the first wrap, taken as a loss
    const auto refused = decoder.feed(encrypt(sixteenBitFrame(0), kPlusKey));
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().detail.find("set rate=128"), std::string::npos);
    // A 256 Hz headset read as 128 Hz.
    auto slow = EpocDecoder::create(kSerial, EpocModel::EpocX, 128).value();
    const auto high = slow.feed(encrypt(sixteenBitFrame(130), kXKey, 0x55));
    ASSERT_FALSE(high);
    EXPECT_NE(high.error().detail.find("set rate=256"), std::string::npos);
    // Real 256 Hz streams pass counters above 127 and never trip the 128 Hz check.
    auto fast = EpocDecoder::create(kSerial, EpocModel::EpocPlus, 256).value();
    for (int n = 0; n < 1024; ++n) {
        ASSERT_TRUE(
            fast.feed(encrypt(sixteenBitFrame(static_cast<std::uint8_t>(n % 256)), kPlusKey)));
    }
    EXPECT_EQ(fast.droppedTotal(), 0U);
}

// packaging/udev/60-neurohand-epoc.rules must let a non-root user open every dongle id the
// source looks for, through hidraw (the hidapi backend linked here), without world access.
TEST(EpocHidSource, UdevRuleCoversEveryDongleId) {
    std::ifstream in(std::string(NEUROHAND_SOURCE_DIR) + "/packaging/udev/60-neurohand-epoc.rules");
    ASSERT_TRUE(in) << "udev rule missing";
    std::vector<std::string> rules;
    for (std::string line; std::getline(in, line);) {
        if (!line.empty() && line[0] != '#') {
            rules.push_back(line);
        }
    }
    auto hex = [](unsigned short v) {
        std::array<char, 5> buf{};
        std::snprintf(buf.data(), buf.size(), "%04x", static_cast<unsigned>(v));
        return std::string(buf.data());
    };
    for (const auto& [vid, pid] : {std::pair{kEmotivVendorId, kEmotivProductId},
                                   std::pair{kEmotivLegacyVendorId, kEmotivLegacyProductId}}) {
        const std::string vendor = "ATTRS{idVendor}==\"" + hex(vid) + "\"";
        const std::string product = "ATTRS{idProduct}==\"" + hex(pid) + "\"";
        const bool covered = std::any_of(rules.begin(), rules.end(), [&](const std::string& r) {
            return r.find("SUBSYSTEM==\"hidraw\"") != std::string::npos &&
                   r.find(vendor) != std::string::npos && r.find(product) != std::string::npos &&
                   (r.find("TAG+=\"uaccess\"") != std::string::npos ||
                    r.find("GROUP=") != std::string::npos);
        });
        EXPECT_TRUE(covered) << hex(vid) << ":" << hex(pid);
    }
    for (const auto& r : rules) {
        EXPECT_EQ(r.find("0666"), std::string::npos) << "world-writable: " << r;
    }
}

TEST(EpocHidSource, CapabilitiesPerModel) {
    const EpocHidSource plus(EpocHidOptions::parse({{"model", "epoc-plus"}}).value());
    EXPECT_TRUE(hasCapability(plus.info().capabilities, SourceCapability::ContactQuality));
    EXPECT_FALSE(hasCapability(plus.info().capabilities, SourceCapability::Battery));
    const EpocHidSource x(EpocHidOptions::parse({{"model", "epoc-x"}}).value());
    EXPECT_TRUE(hasCapability(x.info().capabilities, SourceCapability::ContactQuality));
    const EpocHidSource legacy(EpocHidOptions::parse({{"model", "epoc-research"}}).value());
    EXPECT_TRUE(hasCapability(legacy.info().capabilities, SourceCapability::ContactQuality));
    EXPECT_TRUE(hasCapability(legacy.info().capabilities, SourceCapability::Battery));
    EXPECT_EQ(plus.info().channelLabels, epocChannelLabels());
    EXPECT_EQ(plus.info().sampleRateHz, 256.0);
}

TEST(EpocHidSource, ReportsNoHeadsetFoundWithoutADongle) {
    if (!listEpocDongles().empty()) {
        GTEST_SKIP() << "an Emotiv dongle is plugged in";
    }
    EpocHidSource source(EpocHidOptions::parse({{"model", "epoc-plus"}}).value());
    const auto started = source.start();
    ASSERT_FALSE(started);
    EXPECT_EQ(started.error().code, neurohand::ErrorCode::DeviceNotFound);
    EXPECT_NE(started.error().detail.find("no Emotiv EPOC dongle found"), std::string::npos);
    SampleBlock block;
    EXPECT_EQ(source.read(block, std::chrono::milliseconds(10)).value(), 0U);
    source.stop();
}

TEST(EpocHidSource, NamesTheMissingSerialAndTheUnopenablePath) {
    if (!listEpocDongles().empty()) {
        GTEST_SKIP() << "an Emotiv dongle is plugged in";
    }
    EpocHidSource bySerial(EpocHidOptions::parse({{"serial", "SN0000TEST"}}).value());
    const auto noSerial = bySerial.start();
    ASSERT_FALSE(noSerial);
    EXPECT_EQ(noSerial.error().code, neurohand::ErrorCode::DeviceNotFound);
    EXPECT_NE(noSerial.error().detail.find("no Emotiv EPOC dongle with serial 'SN0000TEST'"),
              std::string::npos)
        << noSerial.error().detail;
    EpocHidSource byPath(EpocHidOptions::parse({{"path", "/dev/hidraw-neurohand-test"}}).value());
    const auto noPath = byPath.start();
    ASSERT_FALSE(noPath);
    EXPECT_EQ(noPath.error().code, neurohand::ErrorCode::DeviceNotFound);
    EXPECT_NE(noPath.error().detail.find("cannot open Emotiv dongle at /dev/hidraw-neurohand-test"),
              std::string::npos)
        << noPath.error().detail;
    EXPECT_NE(noPath.error().detail.find("60-neurohand-epoc.rules"), std::string::npos);
    SampleBlock block;
    EXPECT_EQ(byPath.read(block, std::chrono::milliseconds(5)).value(), 0U);
}

TEST(EpocHidOptions, DefaultsAndBadValues) {
    const auto plus = EpocHidOptions::parse({}).value();
    EXPECT_EQ(plus.model, EpocModel::EpocPlus);
    EXPECT_EQ(plus.sampleRateHz, 256.0);
    EXPECT_EQ(EpocHidOptions::parse({{"model", "epoc-research"}}).value().sampleRateHz, 128.0);
    const auto badRate = EpocHidOptions::parse({{"rate", "fast"}});
    ASSERT_FALSE(badRate);
    EXPECT_NE(badRate.error().detail.find("'rate'"), std::string::npos);
    EXPECT_FALSE(EpocHidOptions::parse({{"model", "epoc-consumer"}, {"rate", "256"}}));
    EXPECT_FALSE(EpocHidOptions::parse({{"stall_ms", "5"}}));
}

} // namespace
