// SPDX-License-Identifier: GPL-3.0-or-later
// The Emotiv EPOC / EPOC+ / EPOC X USB-dongle report format: AES key derivation from the dongle
// serial number, AES-128-ECB decryption of the 32-byte HID reports, and decoding of the
// decrypted frame (14 EEG channels, counter, battery, rotating contact quality).
//
// The facts come from public descriptions of the format: emokit's protocol notes
// (doc/emotiv_protocol.asciidoc and its C/Python decoders) and CyKit (Py3/eeg.py and its EPOC+ /
// EPOC X examples). Plain C++ and OpenSSL libcrypto only: no Qt, no hidapi, so the whole
// pipeline is tested and fuzzed without a dongle.
#pragma once

#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::emotiv {

/// Bytes in one HID input report (without the optional leading report id).
inline constexpr std::size_t kEpocReportBytes = 32;
/// EEG channels every EPOC variant delivers.
inline constexpr std::size_t kEpocChannelCount = 14;

/// Headset / firmware variant. Each one fixes the key derivation and the frame encoding.
enum class EpocModel {
    EpocConsumer,    ///< original EPOC, consumer dongle: 14-bit samples, 128 Hz
    EpocResearch,    ///< original EPOC, research/premium dongle: 14-bit, 128 Hz
    EpocPlusLegacy,  ///< EPOC+ with firmware before 2016: research key, 14-bit, 128 Hz
    EpocPlus,        ///< EPOC+ firmware 2016 and later, 16-bit mode (consumer key), 128/256 Hz
    EpocPlusPremium, ///< EPOC+ 2016+, 16-bit mode, premium/research key, 128/256 Hz
    EpocX,           ///< EPOC X: bytes XOR 0x55 before decryption, EPOC+ 16-bit frame
};

/// Stable option text of a model ("epoc-consumer", "epoc-research", "epoc-plus-legacy",
/// "epoc-plus", "epoc-plus-premium", "epoc-x").
[[nodiscard]] std::string_view toString(EpocModel model) noexcept;

/// Parses the text of toString(); InvalidInput listing the accepted names otherwise.
[[nodiscard]] Result<EpocModel> parseEpocModel(std::string_view text);

/// True for the models whose frames use the original 14-bit packed layout.
[[nodiscard]] bool usesFourteenBitFrames(EpocModel model) noexcept;

/// AES-128 key of a dongle, derived from the last four characters of its serial number
/// (e.g. "SN20120526998912") by the model's table. InvalidInput when the serial has fewer than
/// four characters or non-ASCII characters. Never log the returned key.
[[nodiscard]] Result<std::array<std::uint8_t, 16>> deriveEpocKey(std::string_view serial,
                                                                 EpocModel model);

/// AES-128-ECB (no padding) over whole 32-byte reports, through OpenSSL EVP. Not thread-safe:
/// one instance per reading thread.
class EpocCipher {
public:
    /// InvalidInput when OpenSSL cannot set up the cipher. `xorMask` is applied to every
    /// ciphertext byte before decryption (0x55 for the EPOC X, 0 otherwise).
    [[nodiscard]] static Result<EpocCipher> create(const std::array<std::uint8_t, 16>& key,
                                                   std::uint8_t xorMask = 0);

    EpocCipher(EpocCipher&&) noexcept;
    EpocCipher& operator=(EpocCipher&&) noexcept;
    ~EpocCipher();

    /// Decrypts one report. InvalidInput naming the length when `report` is not 32 bytes.
    [[nodiscard]] Result<std::array<std::uint8_t, kEpocReportBytes>>
    decrypt(std::span<const std::uint8_t> report);

    /// The inverse of decrypt() (XOR applied after encryption): used by tests and tools that
    /// build reports from a known frame.
    [[nodiscard]] Result<std::array<std::uint8_t, kEpocReportBytes>>
    encrypt(std::span<const std::uint8_t> frame);

private:
    struct Impl;
    explicit EpocCipher(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> m_impl;
};

/// One decoded (decrypted) frame, before counter unwrapping.
struct EpocFrame {
    std::uint8_t counterByte = 0; ///< first byte as sent
    bool isBatteryPacket = false; ///< 14-bit frames: high bit of the counter byte set
    bool isMotionPacket = false;  ///< 16-bit frames: motion (gyro) packet, carries no EEG
    int batteryPercent = -1;      ///< from a battery packet, else -1
    std::array<float, kEpocChannelCount> samplesUv{}; ///< in epocChannelLabels() order
    int qualityChannel = -1;      ///< index (epocChannelLabels order) of the rotating quality
    std::uint16_t qualityRaw = 0; ///< raw 14-bit contact-quality value for qualityChannel
};

/// Channel order of EpocFrame::samplesUv and of every EPOC source:
/// AF3 F7 F3 FC5 T7 P7 O1 O2 P8 T8 FC6 F4 F8 AF4.
[[nodiscard]] const std::vector<std::string>& epocChannelLabels();

/// Decodes a decrypted 32-byte frame of `model`. InvalidInput naming the length for a short or
/// long frame. 14-bit frames: F3 at bits 8–21 of the MSB-first bit stream, FC5 22–35, AF3 36–49,
/// F7 50–63, T7 64–77, P7 78–91, O1 92–105, quality 107–120, O2 134–147, P8 148–161,
/// T8 162–175, F8 176–189, AF4 190–203, FC6 204–217, F4 218–231; 0.51 µV per count.
/// 16-bit frames: byte 1 is 16 for EEG, 32 for motion; 7 little-endian channels in bytes 2–15
/// (F3 FC5 AF3 F7 T7 P7 O1) and 7 in bytes 18–31 (O2 P8 T8 F8 AF4 FC6 F4), 0.128205 µV per count.
[[nodiscard]] Result<EpocFrame> decodeEpocFrame(std::span<const std::uint8_t> frame,
                                                EpocModel model);

/// Battery percentage of a 14-bit battery packet's counter byte (≥ 248 → 100, 225 → 0).
[[nodiscard]] int epocBatteryPercent(std::uint8_t counterByte) noexcept;

/// Electrode index (epocChannelLabels order) whose quality a 14-bit frame with this counter
/// byte carries, or -1 when that counter carries none.
[[nodiscard]] int epocQualityChannel(std::uint8_t counterByte) noexcept;

/// Contact quality of a raw 14-bit quality value: ratio = raw / 540; ≥ 0.8 Good, ≥ 0.4 Fair,
/// else Bad.
[[nodiscard]] ContactQuality epocContactQuality(std::uint16_t raw) noexcept;

/// What one report produced after decoding and counter tracking.
struct EpocSample {
    std::array<float, kEpocChannelCount> samplesUv{};
    std::uint64_t counter = 0;       ///< unwrapped running counter (monotonic)
    std::uint64_t droppedBefore = 0; ///< packets missing between the previous sample and this one
};

/// The whole report pipeline: decrypt → decode → counter unwrapping and gap detection →
/// contact quality and battery state. Acquisition thread only (not thread-safe).
class EpocDecoder {
public:
    /// InvalidInput for a bad serial. `sampleRateHz` must be 128, or 256 for 16-bit models.
    [[nodiscard]] static Result<EpocDecoder> create(std::string_view serial, EpocModel model,
                                                    double sampleRateHz);

    /// Feeds one encrypted report (32 bytes, or 33 with a leading zero report id). Returns the
    /// EEG sample it carried, std::nullopt for a motion packet, InvalidInput naming the length
    /// for a short or long report.
    [[nodiscard]] Result<std::optional<EpocSample>> feed(std::span<const std::uint8_t> report);

    /// Latest quality per channel (None until the rotation reached it; always None for 16-bit
    /// models, whose quality bytes are not publicly described).
    [[nodiscard]] const std::array<ContactQuality, kEpocChannelCount>& contactQuality() const {
        return m_quality;
    }
    /// Latest battery percentage, -1 until a battery packet arrived.
    [[nodiscard]] int batteryPercent() const noexcept { return m_battery; }
    /// Reports lost so far (sum of the gaps).
    [[nodiscard]] std::uint64_t droppedTotal() const noexcept { return m_droppedTotal; }
    [[nodiscard]] EpocModel model() const noexcept { return m_model; }
    [[nodiscard]] double sampleRateHz() const noexcept { return m_rateHz; }

private:
    EpocDecoder(EpocCipher cipher, EpocModel model, double rateHz);

    EpocCipher m_cipher;
    EpocModel m_model;
    double m_rateHz;
    std::array<ContactQuality, kEpocChannelCount> m_quality{};
    int m_battery = -1;
    bool m_haveCounter = false;
    std::uint32_t m_lastSlot = 0;
    std::uint64_t m_counter = 0;
    std::uint64_t m_droppedTotal = 0;
};

} // namespace neurohand::engine::emotiv
