// SPDX-License-Identifier: GPL-3.0-or-later
// The Emotiv EPOC / EPOC+ / EPOC X USB-dongle report format: AES key derivation from the dongle
// serial number, AES-128-ECB decryption of the 32-byte HID reports, and decoding of the
// decrypted frame (14 EEG channels, counter, battery, rotating contact quality).
//
// The facts come from public descriptions of the format: emokit's protocol notes
// (doc/emotiv_protocol.asciidoc and its C/Python decoders) and CyKit (Py3/eeg.py and its EPOC+ /
// EPOC X examples). Plain C++ and OpenSSL libcrypto only: no Qt, no hidapi, so the whole
// pipeline is tested and fuzzed without a dongle.
//
// Contact quality and battery of the 16-bit EPOC+ / EPOC X frames: the public descriptions
// disagree and none survives a check, so they are NOT decoded from the frame:
// - CommanderPho/emotiv-lsl (emotiv_lsl/emotiv_base.py extractQualityValues, and the derived
//   .kiro/specs/emotiv-protocol-specification/protocol.md §9) read 14 four-bit values from
//   bytes 16–22, which their own EEG decoder (and CyKit, emokit) reads as the O2, P8 and T8
//   samples in bytes 18–23; the code itself calls it "a simplified example".
// - CymatiCorp/CyKit Py3/eeg.py exports bytes 16–17 raw under its "battery" switch
//   (nobattery) without interpreting them; its EPOC+ contact-quality code is commented out.
// - openyou/emokit python/emokit/sensors.py marks bytes 16–17 as a commented-out 'QUALITY'
//   entry; its 16-bit packet class leaves quality handling commented out.
// - Real decrypted EPOC+ frames (openyou/emokit python/epocplusdata.txt, 31 EEG frames; and the
//   captures python/emotiv_encrypted_data_UD20160103001874_2017-04-05.17-21-32*.csv and
//   17-42-23*.txt, whose first rows decrypt with the "epoc-plus" key below to type bytes 16/32
//   and counters in sequence) show byte 17 always 0 and byte 16 cycling with counter mod 4
//   (slots 0–3: 3 (once 12), 29, 9, 89), then all 0 in 10 frames of the same headset 21 min
//   later: a multiplexed status byte, neither 4-bit per-electrode quality nor a battery level.
// So the 16-bit models keep bytes 16–17 as raw EpocFrame::auxBytes, report no battery, and get
// a signal-derived contact estimate (epocSignalContact) instead of a headset measurement.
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
    /// 16-bit EEG frames: bytes 16 and 17 as sent (a status byte multiplexed by counter mod 4,
    /// and 0; meaning not publicly established, see the file comment). Zero otherwise.
    std::array<std::uint8_t, 2> auxBytes{};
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

/// Full scale of the 16-bit frames: 65535 counts × 0.128205 µV = 8401.9 µV.
inline constexpr double kEpocSixteenBitFullScaleUv = 65535.0 * 0.128205128205129;

/// Thresholds (µV) of the signal-derived contact estimate of one electrode over its last second
/// of raw samples (mean removed). Scalp EEG with contact is tens of µV: on eegmmidb S001 (runs
/// R01–R04, 14 EPOC electrodes, band-limited to the EPOC+'s 0.16–43 Hz with a 60 Hz notch) the
/// 1-s standard deviation has percentiles 1/50/99 % of about 21/38/95–150 µV. An electrode off
/// the scalp or a lost reference shows a railing, flat or wildly swinging input. Calibrated on
/// that data (tests/engine/emotiv/epoc_signal_contact_data_test.cpp), not on an EPOC+.
struct EpocSignalContactThresholds {
    /// Any sample within this of 0 or of the full scale → Bad (saturated input).
    double railMarginUv = 100.0;
    /// Standard deviation below this → Bad: a flat (dead, shorted) or implausibly quiet input,
    /// 10× below the quietest 1 % of real scalp EEG seconds. Not verified on an EPOC+ whose
    /// electrodes hang in the air.
    double flatMaxStdUv = 2.0;
    /// Good: standard deviation and peak-to-peak at most these.
    double goodMaxStdUv = 75.0;
    double goodMaxPeakToPeakUv = 500.0;
    /// Fair: at most these (else Bad).
    double fairMaxStdUv = 150.0;
    double fairMaxPeakToPeakUv = 1000.0;
};

/// Signal-derived contact quality of one electrode from a window of its raw samples (µV, as
/// decoded, DC offset included), checked in the order railing, flat, Good, Fair, else Bad.
/// None for fewer than 2 samples or a non-finite sample. `fullScaleUv` is the ADC range
/// (kEpocSixteenBitFullScaleUv for the 16-bit frames). Not an impedance measurement: it tells
/// whether the electrode delivers plausible EEG. Pure function; any thread.
[[nodiscard]] ContactQuality epocSignalContact(std::span<const float> windowUv, double fullScaleUv,
                                               const EpocSignalContactThresholds& t = {}) noexcept;

/// The 16-bit models (epoc-plus, epoc-plus-premium, epoc-x) whose key, derived from `serial`,
/// decrypts `report` (32 bytes, or 33 with a leading zero report id) into a frame with type byte
/// 16 or 32. Empty for another length or a bad serial. Used for the hint in EpocDecoder's
/// wrong-model error; a random report matches a model by chance with probability 2/256.
[[nodiscard]] std::vector<EpocModel> sixteenBitModelsDecoding(std::string_view serial,
                                                              std::span<const std::uint8_t> report);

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
    /// for a short or long report. 16-bit models: InvalidInput for a type byte other than 16/32
    /// (naming the model whose key does decode the report, if one does), for a counter beyond
    /// the configured rate ("set rate=256"), and when the counter wraps after 127 twice in a row
    /// at a configured 256 Hz ("set rate=128"). A refused report adds no sample and leaves the
    /// contact quality and battery as they were.
    [[nodiscard]] Result<std::optional<EpocSample>> feed(std::span<const std::uint8_t> report);

    /// Latest quality per channel. 14-bit models: the headset's rotating measurement (None
    /// until the rotation reached the channel). 16-bit models: epocSignalContact() over the last
    /// second of samples, refreshed every 1/8 s (None until a full second arrived).
    [[nodiscard]] const std::array<ContactQuality, kEpocChannelCount>& contactQuality() const {
        return m_quality;
    }
    /// Latest battery percentage, -1 until a battery packet arrived (always -1 for the 16-bit
    /// models, whose battery byte is not publicly established).
    [[nodiscard]] int batteryPercent() const noexcept { return m_battery; }
    /// Bytes 16–17 of the latest 16-bit EEG frame (diagnostics; see EpocFrame::auxBytes).
    [[nodiscard]] std::array<std::uint8_t, 2> lastAuxBytes() const noexcept { return m_aux; }
    /// Reports lost so far (sum of the gaps).
    [[nodiscard]] std::uint64_t droppedTotal() const noexcept { return m_droppedTotal; }
    [[nodiscard]] EpocModel model() const noexcept { return m_model; }
    [[nodiscard]] double sampleRateHz() const noexcept { return m_rateHz; }

private:
    EpocDecoder(EpocCipher cipher, EpocModel model, double rateHz, std::string serial);
    void updateSignalContact(const std::array<float, kEpocChannelCount>& samplesUv);

    EpocCipher m_cipher;
    std::string m_serial; // for the wrong-model hint only
    EpocModel m_model;
    double m_rateHz;
    std::array<ContactQuality, kEpocChannelCount> m_quality{};
    int m_battery = -1;
    bool m_haveCounter = false;
    std::uint32_t m_lastSlot = 0;
    std::uint64_t m_counter = 0;
    std::uint64_t m_droppedTotal = 0;
    int m_wrapsAfter127 = 0; // consecutive 127 → 0 wraps seen at a configured 256 Hz
    std::array<std::uint8_t, 2> m_aux{};
    // 16-bit models: the last second of samples per channel (channel-major ring).
    std::vector<float> m_history;
    std::size_t m_historyLength = 0; // samples per channel in the ring
    std::size_t m_historyPos = 0;
    std::size_t m_historyFill = 0;
    std::size_t m_sinceContactUpdate = 0;
};

} // namespace neurohand::engine::emotiv
