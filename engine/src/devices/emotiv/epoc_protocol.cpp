// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/emotiv/epoc_protocol.h>

#include <openssl/evp.h>

#include <algorithm>
#include <cmath>
#include <utility>

namespace neurohand::engine::emotiv {

namespace {

// Frame order of the 14 channels in both encodings (emokit sensor tables, CyKit CSV header).
enum FrameChannel { kF3, kFC5, kAF3, kF7, kT7, kP7, kO1, kO2, kP8, kT8, kF8, kAF4, kFC6, kF4 };

// Output order (epocChannelLabels): AF3 F7 F3 FC5 T7 P7 O1 O2 P8 T8 FC6 F4 F8 AF4.
// kOutputIndex[frameChannel] = position in the output.
constexpr std::array<int, kEpocChannelCount> kOutputIndex = {
    /*F3*/ 2, /*FC5*/ 3, /*AF3*/ 0, /*F7*/ 1,  /*T7*/ 4,   /*P7*/ 5,   /*O1*/ 6,
    /*O2*/ 7, /*P8*/ 8,  /*T8*/ 9,  /*F8*/ 12, /*AF4*/ 13, /*FC6*/ 10, /*F4*/ 11};

// First bit (MSB-first stream numbering, bit 0 = MSB of byte 0) of each 14-bit channel field in
// frame order (emokit protocol notes, "Packet Layout").
constexpr std::array<int, kEpocChannelCount> kFourteenBitStart = {
    8, 22, 36, 50, 64, 78, 92, 134, 148, 162, 176, 190, 204, 218};
constexpr int kQualityStartBit = 107;
constexpr int kFieldBits = 14;
constexpr double kFourteenBitUvPerCount = 0.51;
// CyKit's EPOC+ conversion: value_1 * 0.128205128205129 + (value_2 - 128) * 32.82051289 +
// 4201.02564096001 == (value_1 + 256 * value_2) * 0.128205128205129 (to 1e-5 µV).
constexpr double kSixteenBitUvPerCount = 0.128205128205129;
constexpr std::uint8_t kSixteenBitEegType = 16;
constexpr std::uint8_t kSixteenBitMotionType = 32;

// Counter → electrode (frame order) carried by the rotating quality field (emokit tables):
// 0–15 and 64–79 cycle through F3 FC5 AF3 F7 T7 P7 O1 O2 P8 T8 F8 AF4 FC6 F4 F8 AF4; 80 is FC6.
constexpr std::array<int, 16> kQualityRotation = {kF3, kFC5, kAF3, kF7,  kT7,  kP7, kO1, kO2,
                                                  kP8, kT8,  kF8,  kAF4, kFC6, kF4, kF8, kAF4};

std::uint32_t readBits(std::span<const std::uint8_t> frame, int startBit, int width) {
    std::uint32_t value = 0;
    for (int bit = startBit; bit < startBit + width; ++bit) {
        const auto byte = frame[static_cast<std::size_t>(bit / 8)];
        value = (value << 1U) | ((byte >> (7 - bit % 8)) & 1U);
    }
    return value;
}

std::string lengthError(std::string_view what, std::size_t size) {
    return std::string(what) + " has " + std::to_string(size) + " bytes, expected " +
           std::to_string(kEpocReportBytes);
}

} // namespace

std::string_view toString(EpocModel model) noexcept {
    switch (model) {
    case EpocModel::EpocConsumer:
        return "epoc-consumer";
    case EpocModel::EpocResearch:
        return "epoc-research";
    case EpocModel::EpocPlusLegacy:
        return "epoc-plus-legacy";
    case EpocModel::EpocPlus:
        return "epoc-plus";
    case EpocModel::EpocPlusPremium:
        return "epoc-plus-premium";
    case EpocModel::EpocX:
        return "epoc-x";
    }
    return "unknown";
}

Result<EpocModel> parseEpocModel(std::string_view text) {
    for (const auto model :
         {EpocModel::EpocConsumer, EpocModel::EpocResearch, EpocModel::EpocPlusLegacy,
          EpocModel::EpocPlus, EpocModel::EpocPlusPremium, EpocModel::EpocX}) {
        if (text == toString(model)) {
            return model;
        }
    }
    return fail(ErrorCode::InvalidInput,
                "option 'model': unknown EPOC model '" + std::string(text) +
                    "' (known: epoc-consumer, epoc-research, epoc-plus-legacy, epoc-plus, "
                    "epoc-plus-premium, epoc-x)");
}

bool usesFourteenBitFrames(EpocModel model) noexcept {
    return model == EpocModel::EpocConsumer || model == EpocModel::EpocResearch ||
           model == EpocModel::EpocPlusLegacy;
}

Result<std::array<std::uint8_t, 16>> deriveEpocKey(std::string_view serial, EpocModel model) {
    if (serial.size() < 4) {
        return fail(ErrorCode::InvalidInput, "dongle serial number '" + std::string(serial) +
                                                 "' is shorter than 4 characters");
    }
    for (std::size_t i = 0; i < serial.size(); ++i) {
        if (static_cast<unsigned char>(serial[i]) > 0x7F) {
            return fail(ErrorCode::InvalidInput,
                        "dongle serial number has a non-ASCII byte at offset " + std::to_string(i));
        }
    }
    const auto s = [&](std::size_t fromEnd) {
        return static_cast<std::uint8_t>(serial[serial.size() - fromEnd]);
    };
    const std::uint8_t s1 = s(1), s2 = s(2), s3 = s(3), s4 = s(4);
    switch (model) {
    case EpocModel::EpocConsumer: // emokit crypto_key(is_research=False), CyKit model 2
        return std::array<std::uint8_t, 16>{s1, 0, s2, 'T', s3, 0x10, s4, 'B',
                                            s1, 0, s2, 'H', s3, 0,    s4, 'P'};
    case EpocModel::EpocResearch:   // emokit crypto_key(is_research=True), CyKit model 1
    case EpocModel::EpocPlusLegacy: // emokit: "EPOC+ uses this" (is_research=True)
        return std::array<std::uint8_t, 16>{s1, 0,    s2, 'H', s1, 0, s2, 'T',
                                            s3, 0x10, s4, 'B', s3, 0, s4, 'P'};
    case EpocModel::EpocPlus: // CyKit model 6 (EPOC+ consumer, 16-bit mode)
        return std::array<std::uint8_t, 16>{s1, s2, s2, s3, s3, s3, s2, s4,
                                            s1, s4, s2, s2, s4, s4, s2, s1};
    case EpocModel::EpocPlusPremium: // CyKit model 5 (EPOC+ premium, 16-bit mode)
        return std::array<std::uint8_t, 16>{s2, s1, s2, s1, s3, s4, s3, s4,
                                            s4, s3, s4, s3, s1, s2, s1, s2};
    case EpocModel::EpocX: // CyKit example_epoc_x
        return std::array<std::uint8_t, 16>{s1, s2, s4, s4, s2, s1, s2, s4,
                                            s1, s4, s3, s2, s1, s2, s2, s3};
    }
    return fail(ErrorCode::InvalidInput, "unknown EPOC model");
}

// ---------------------------------------------------------------------------------------------
struct EpocCipher::Impl {
    EVP_CIPHER_CTX* decryptCtx = nullptr;
    EVP_CIPHER_CTX* encryptCtx = nullptr;
    std::uint8_t xorMask = 0;

    Impl() = default;
    Impl(const Impl&) = delete;
    Impl& operator=(const Impl&) = delete;
    ~Impl() {
        EVP_CIPHER_CTX_free(decryptCtx);
        EVP_CIPHER_CTX_free(encryptCtx);
    }
};

EpocCipher::EpocCipher(std::unique_ptr<Impl> impl)
    : m_impl(std::move(impl)) {}
EpocCipher::EpocCipher(EpocCipher&&) noexcept = default;
EpocCipher& EpocCipher::operator=(EpocCipher&&) noexcept = default;
EpocCipher::~EpocCipher() = default;

Result<EpocCipher> EpocCipher::create(const std::array<std::uint8_t, 16>& key,
                                      std::uint8_t xorMask) {
    auto impl = std::make_unique<Impl>();
    impl->xorMask = xorMask;
    impl->decryptCtx = EVP_CIPHER_CTX_new();
    impl->encryptCtx = EVP_CIPHER_CTX_new();
    if (impl->decryptCtx == nullptr || impl->encryptCtx == nullptr ||
        EVP_DecryptInit_ex(impl->decryptCtx, EVP_aes_128_ecb(), nullptr, key.data(), nullptr) !=
            1 ||
        EVP_EncryptInit_ex(impl->encryptCtx, EVP_aes_128_ecb(), nullptr, key.data(), nullptr) !=
            1 ||
        EVP_CIPHER_CTX_set_padding(impl->decryptCtx, 0) != 1 ||
        EVP_CIPHER_CTX_set_padding(impl->encryptCtx, 0) != 1) {
        return fail(ErrorCode::InvalidInput, "OpenSSL could not set up AES-128-ECB");
    }
    return EpocCipher(std::move(impl));
}

Result<std::array<std::uint8_t, kEpocReportBytes>>
EpocCipher::decrypt(std::span<const std::uint8_t> report) {
    if (report.size() != kEpocReportBytes) {
        return fail(ErrorCode::InvalidInput, lengthError("encrypted EPOC report", report.size()));
    }
    std::array<std::uint8_t, kEpocReportBytes> in{};
    std::transform(
        report.begin(), report.end(), in.begin(),
        [mask = m_impl->xorMask](std::uint8_t b) { return static_cast<std::uint8_t>(b ^ mask); });
    std::array<std::uint8_t, kEpocReportBytes> out{};
    int written = 0;
    // ECB without padding on a whole number of blocks: Update writes all 32 bytes at once, and
    // the context stays reusable for the next report.
    if (EVP_DecryptUpdate(m_impl->decryptCtx, out.data(), &written, in.data(),
                          static_cast<int>(in.size())) != 1 ||
        written != static_cast<int>(kEpocReportBytes)) {
        return fail(ErrorCode::InvalidInput, "AES-128-ECB decryption of an EPOC report failed");
    }
    return out;
}

Result<std::array<std::uint8_t, kEpocReportBytes>>
EpocCipher::encrypt(std::span<const std::uint8_t> frame) {
    if (frame.size() != kEpocReportBytes) {
        return fail(ErrorCode::InvalidInput, lengthError("EPOC frame", frame.size()));
    }
    std::array<std::uint8_t, kEpocReportBytes> out{};
    int written = 0;
    if (EVP_EncryptUpdate(m_impl->encryptCtx, out.data(), &written, frame.data(),
                          static_cast<int>(frame.size())) != 1 ||
        written != static_cast<int>(kEpocReportBytes)) {
        return fail(ErrorCode::InvalidInput, "AES-128-ECB encryption of an EPOC frame failed");
    }
    for (auto& b : out) {
        b = static_cast<std::uint8_t>(b ^ m_impl->xorMask);
    }
    return out;
}

// ---------------------------------------------------------------------------------------------
const std::vector<std::string>& epocChannelLabels() {
    static const std::vector<std::string> labels = {"AF3", "F7", "F3", "FC5", "T7", "P7", "O1",
                                                    "O2",  "P8", "T8", "FC6", "F4", "F8", "AF4"};
    return labels;
}

int epocBatteryPercent(std::uint8_t counterByte) noexcept {
    // emokit battery table: 248..255 → 100, then 247 → 99 … 225 → 0 (rounded percentages).
    static constexpr std::array<int, 23> kTable = {// values 225..247
                                                   0,  1,  2,  2,  2,  3,  4,  6,  12, 20, 32, 46,
                                                   55, 62, 66, 72, 77, 82, 85, 89, 93, 97, 99};
    if (counterByte >= 248) {
        return 100;
    }
    if (counterByte < 225) {
        return 0;
    }
    return kTable[static_cast<std::size_t>(counterByte - 225)];
}

int epocQualityChannel(std::uint8_t counterByte) noexcept {
    int frameChannel = -1;
    if (counterByte < 16) {
        frameChannel = kQualityRotation[counterByte];
    } else if (counterByte >= 64 && counterByte < 80) {
        frameChannel = kQualityRotation[static_cast<std::size_t>(counterByte - 64)];
    } else if (counterByte == 80) {
        frameChannel = kFC6;
    }
    return frameChannel < 0 ? -1 : kOutputIndex[static_cast<std::size_t>(frameChannel)];
}

ContactQuality epocContactQuality(std::uint16_t raw) noexcept {
    // emokit protocol notes: "divide each readout by ~540. A value of 0.8-1.0 means good".
    const double ratio = static_cast<double>(raw) / 540.0;
    if (ratio >= 0.8) {
        return ContactQuality::Good;
    }
    if (ratio >= 0.4) {
        return ContactQuality::Fair;
    }
    return ContactQuality::Bad;
}

ContactQuality epocSignalContact(std::span<const float> windowUv, double fullScaleUv,
                                 const EpocSignalContactThresholds& t) noexcept {
    if (windowUv.size() < 2) {
        return ContactQuality::None;
    }
    double sum = 0.0;
    float lo = windowUv.front();
    float hi = windowUv.front();
    for (const float v : windowUv) {
        if (!std::isfinite(v)) {
            return ContactQuality::None;
        }
        sum += v;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
    }
    if (lo <= t.railMarginUv || hi >= fullScaleUv - t.railMarginUv) {
        return ContactQuality::Bad;
    }
    const double mean = sum / static_cast<double>(windowUv.size());
    double squares = 0.0;
    for (const float v : windowUv) {
        squares += (v - mean) * (v - mean);
    }
    const double stdUv = std::sqrt(squares / static_cast<double>(windowUv.size() - 1));
    const double peakToPeak = static_cast<double>(hi) - static_cast<double>(lo);
    if (stdUv < t.flatMaxStdUv) {
        return ContactQuality::Bad;
    }
    if (stdUv <= t.goodMaxStdUv && peakToPeak <= t.goodMaxPeakToPeakUv) {
        return ContactQuality::Good;
    }
    if (stdUv <= t.fairMaxStdUv && peakToPeak <= t.fairMaxPeakToPeakUv) {
        return ContactQuality::Fair;
    }
    return ContactQuality::Bad;
}

Result<EpocFrame> decodeEpocFrame(std::span<const std::uint8_t> frame, EpocModel model) {
    if (frame.size() != kEpocReportBytes) {
        return fail(ErrorCode::InvalidInput, lengthError("decrypted EPOC frame", frame.size()));
    }
    EpocFrame out;
    out.counterByte = frame[0];
    if (usesFourteenBitFrames(model)) {
        out.isBatteryPacket = (frame[0] & 0x80U) != 0;
        if (out.isBatteryPacket) {
            out.batteryPercent = epocBatteryPercent(frame[0]);
        }
        for (std::size_t ch = 0; ch < kEpocChannelCount; ++ch) {
            const auto raw = readBits(frame, kFourteenBitStart[ch], kFieldBits);
            out.samplesUv[static_cast<std::size_t>(kOutputIndex[ch])] =
                static_cast<float>(raw * kFourteenBitUvPerCount);
        }
        if (!out.isBatteryPacket) {
            out.qualityChannel = epocQualityChannel(frame[0]);
            out.qualityRaw =
                static_cast<std::uint16_t>(readBits(frame, kQualityStartBit, kFieldBits));
        }
        return out;
    }
    if (frame[1] == kSixteenBitMotionType) {
        out.isMotionPacket = true;
        return out;
    }
    if (frame[1] != kSixteenBitEegType) {
        return fail(ErrorCode::InvalidInput,
                    "EPOC+ frame byte 1 is " + std::to_string(frame[1]) +
                        ", expected 16 (EEG) or 32 (motion): wrong key or model?");
    }
    for (std::size_t ch = 0; ch < kEpocChannelCount; ++ch) {
        const std::size_t offset = ch < 7 ? 2 + 2 * ch : 18 + 2 * (ch - 7);
        const auto raw =
            static_cast<unsigned>(frame[offset]) | (static_cast<unsigned>(frame[offset + 1]) << 8U);
        out.samplesUv[static_cast<std::size_t>(kOutputIndex[ch])] =
            static_cast<float>(raw * kSixteenBitUvPerCount);
    }
    out.auxBytes = {frame[16], frame[17]};
    return out;
}

// ---------------------------------------------------------------------------------------------
std::vector<EpocModel> sixteenBitModelsDecoding(std::string_view serial,
                                                std::span<const std::uint8_t> report) {
    if (report.size() == kEpocReportBytes + 1 && report[0] == 0) {
        report = report.subspan(1);
    }
    std::vector<EpocModel> out;
    if (report.size() != kEpocReportBytes) {
        return out;
    }
    for (const auto model : {EpocModel::EpocPlus, EpocModel::EpocPlusPremium, EpocModel::EpocX}) {
        auto key = deriveEpocKey(serial, model);
        if (!key) {
            return out;
        }
        auto cipher = EpocCipher::create(*key, model == EpocModel::EpocX ? 0x55 : 0x00);
        if (!cipher) {
            continue;
        }
        const auto plain = cipher->decrypt(report);
        if (plain && ((*plain)[1] == kSixteenBitEegType || (*plain)[1] == kSixteenBitMotionType)) {
            out.push_back(model);
        }
    }
    return out;
}

EpocDecoder::EpocDecoder(EpocCipher cipher, EpocModel model, double rateHz, std::string serial)
    : m_cipher(std::move(cipher))
    , m_serial(std::move(serial))
    , m_model(model)
    , m_rateHz(rateHz) {
    m_quality.fill(ContactQuality::None);
    if (!usesFourteenBitFrames(model)) {
        m_historyLength = static_cast<std::size_t>(rateHz); // one second
        m_history.assign(kEpocChannelCount * m_historyLength, 0.0F);
    }
}

void EpocDecoder::updateSignalContact(const std::array<float, kEpocChannelCount>& samplesUv) {
    for (std::size_t ch = 0; ch < kEpocChannelCount; ++ch) {
        m_history[ch * m_historyLength + m_historyPos] = samplesUv[ch];
    }
    m_historyPos = (m_historyPos + 1) % m_historyLength;
    m_historyFill = std::min(m_historyFill + 1, m_historyLength);
    // Refresh when the first whole second is there, then 8 times a second (the order in the
    // window does not matter to the estimate, so the ring is read as it lies).
    if (m_historyFill < m_historyLength) {
        return;
    }
    const bool due = m_sinceContactUpdate == 0;
    m_sinceContactUpdate = (m_sinceContactUpdate + 1) % (m_historyLength / 8);
    if (!due) {
        return;
    }
    for (std::size_t ch = 0; ch < kEpocChannelCount; ++ch) {
        const std::span<const float> window(m_history.data() + ch * m_historyLength,
                                            m_historyLength);
        m_quality[ch] = epocSignalContact(window, kEpocSixteenBitFullScaleUv);
    }
}

Result<EpocDecoder> EpocDecoder::create(std::string_view serial, EpocModel model,
                                        double sampleRateHz) {
    const bool fourteen = usesFourteenBitFrames(model);
    if (sampleRateHz != 128.0 && (fourteen || sampleRateHz != 256.0)) {
        return fail(ErrorCode::InvalidInput,
                    "option 'rate': " + std::to_string(sampleRateHz) + " Hz is not valid for " +
                        std::string(toString(model)) + (fourteen ? " (128)" : " (128 or 256)"));
    }
    auto key = deriveEpocKey(serial, model);
    if (!key) {
        return std::unexpected(key.error());
    }
    auto cipher = EpocCipher::create(*key, model == EpocModel::EpocX ? 0x55 : 0x00);
    if (!cipher) {
        return std::unexpected(cipher.error());
    }
    return EpocDecoder(std::move(*cipher), model, sampleRateHz, std::string(serial));
}

Result<std::optional<EpocSample>> EpocDecoder::feed(std::span<const std::uint8_t> report) {
    // hidapi on some platforms hands the report id (0) in front of the 32 data bytes.
    if (report.size() == kEpocReportBytes + 1 && report[0] == 0) {
        report = report.subspan(1);
    }
    if (report.size() != kEpocReportBytes) {
        return fail(ErrorCode::InvalidInput, lengthError("EPOC HID report", report.size()));
    }
    auto plain = m_cipher.decrypt(report);
    if (!plain) {
        return std::unexpected(plain.error());
    }
    auto frame = decodeEpocFrame(*plain, m_model);
    if (!frame) {
        Error error = frame.error();
        for (const auto other : sixteenBitModelsDecoding(m_serial, report)) {
            if (other != m_model) {
                error.detail += "; this report does decode as model '" +
                                std::string(toString(other)) +
                                "' (option model=" + std::string(toString(other)) + ")";
                break;
            }
        }
        return std::unexpected(error);
    }
    if (frame->isMotionPacket) {
        return std::optional<EpocSample>{};
    }
    if (frame->isBatteryPacket) {
        m_battery = frame->batteryPercent;
    }
    if (frame->qualityChannel >= 0) {
        m_quality[static_cast<std::size_t>(frame->qualityChannel)] =
            epocContactQuality(frame->qualityRaw);
    }

    // 14-bit frames count 0..127, then one battery packet (slot 128), then wrap: 129 slots.
    // 16-bit frames count 0..rate-1 in byte 0.
    const bool fourteen = usesFourteenBitFrames(m_model);
    const std::uint32_t slots = fourteen ? 129U : static_cast<std::uint32_t>(m_rateHz);
    const std::uint32_t slot =
        fourteen ? (frame->isBatteryPacket ? 128U : frame->counterByte) : frame->counterByte;
    if (slot >= slots) {
        return fail(ErrorCode::InvalidInput,
                    "EPOC+ counter byte " + std::to_string(slot) + " exceeds the " +
                        std::to_string(slots) +
                        "-sample cycle of the configured rate: the headset sends 256 Hz, set "
                        "rate=256");
    }
    if (!fourteen && slots == 256U && m_haveCounter) {
        if (m_lastSlot == 127U && slot == 0U) {
            if (++m_wrapsAfter127 >= 2) {
                return fail(ErrorCode::InvalidInput,
                            "EPOC+ counter wrapped after 127 twice in a row at a configured "
                            "256 Hz: the headset sends 128 Hz, set rate=128");
            }
        } else if (slot >= 128U) {
            m_wrapsAfter127 = 0;
        }
    }
    if (!fourteen) {
        m_aux = frame->auxBytes;
        updateSignalContact(frame->samplesUv);
    }
    EpocSample sample;
    sample.samplesUv = frame->samplesUv;
    if (!m_haveCounter) {
        m_haveCounter = true;
        m_counter = slot;
    } else {
        std::uint32_t step = (slot + slots - m_lastSlot) % slots;
        if (step == 0) {
            step = slots; // the same slot again: a whole cycle was lost
        }
        sample.droppedBefore = step - 1;
        m_droppedTotal += sample.droppedBefore;
        m_counter += step;
    }
    m_lastSlot = slot;
    sample.counter = m_counter;
    return std::optional<EpocSample>{sample};
}

} // namespace neurohand::engine::emotiv
