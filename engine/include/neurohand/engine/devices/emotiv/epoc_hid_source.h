// SPDX-License-Identifier: GPL-3.0-or-later
// The "epoc-hid" EEG source: reads the Emotiv USB dongle directly through hidapi and decodes
// its encrypted reports (epoc_protocol.h). The only way to get EPOC EEG on a standalone Jetson.
#pragma once

#include <neurohand/engine/devices/emotiv/epoc_protocol.h>
#include <neurohand/engine/eeg_source.h>

#include <atomic>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace neurohand::engine::emotiv {

/// USB ids of the dongles: EPOC+ / EPOC X receiver 1234:ed02, original EPOC receiver 21a1:0001.
inline constexpr unsigned short kEmotivVendorId = 0x1234;
inline constexpr unsigned short kEmotivProductId = 0xED02;
inline constexpr unsigned short kEmotivLegacyVendorId = 0x21A1;
inline constexpr unsigned short kEmotivLegacyProductId = 0x0001;

/// One HID interface that looks like an Emotiv dongle.
struct EpocDongleInfo {
    std::string path;         ///< hidapi path, e.g. "/dev/hidraw3"
    std::string serial;       ///< serial number string (feeds the key derivation)
    std::string manufacturer; ///< USB manufacturer string
    std::string product;      ///< USB product string
    unsigned short vendorId = 0;
    unsigned short productId = 0;
    int interfaceNumber = -1;
};

/// Every Emotiv-looking HID interface present (by USB id, or by the product strings "EPOC",
/// "Emotiv", "EEG Signals", "Brain Waves"). Empty when none is plugged in. Any thread.
[[nodiscard]] std::vector<EpocDongleInfo> listEpocDongles();

/// Options of the "epoc-hid" source (SourceOptions keys):
/// - "model": epoc-consumer | epoc-research | epoc-plus-legacy | epoc-plus (default) |
///   epoc-plus-premium | epoc-x (see EpocModel)
/// - "rate": 128 or 256 Hz (default 128 for the 14-bit models, 256 for the others)
/// - "serial": use the dongle with this serial number (default: the first one found)
/// - "path": open this hidapi path instead of searching (the serial is then read from it)
/// - "stall_ms": read() reports DeviceTimeout when no report arrived for this long (default 1000)
struct EpocHidOptions {
    EpocModel model = EpocModel::EpocPlus;
    double sampleRateHz = 256.0;
    std::string serial;
    std::string path;
    int stallMs = 1000;

    /// InvalidInput naming the key for a malformed value.
    [[nodiscard]] static Result<EpocHidOptions> parse(const SourceOptions& options);
};

/// EPOC dongle source. Capabilities: ContactQuality for every model (14-bit: the headset's
/// rotating measurement; 16-bit EPOC+/EPOC X: the signal-derived estimate of EpocDecoder, as no
/// public description of their quality bytes holds, see epoc_protocol.h); Battery for the 14-bit
/// models only.
/// Threading: start()/stop() control thread (stop() any thread, idempotent, wakes read() within
/// ~50 ms); read() acquisition thread; contactQuality()/batteryPercent() any thread.
class EpocHidSource final : public EegSource {
public:
    explicit EpocHidSource(EpocHidOptions options);
    ~EpocHidSource() override;
    EpocHidSource(const EpocHidSource&) = delete;
    EpocHidSource& operator=(const EpocHidSource&) = delete;

    /// DeviceNotFound "no Emotiv EPOC dongle found …" when none is plugged in (or none has the
    /// requested serial), DeviceNotFound naming the path when it cannot be opened (permissions:
    /// install packaging/udev/60-neurohand-epoc.rules), InvalidInput for an unusable serial.
    [[nodiscard]] Result<void> start() override;
    void stop() noexcept override;
    /// Decodes what arrived within `timeout`. DeviceNotFound when the dongle was unplugged,
    /// DeviceTimeout when nothing arrived for stall_ms, InvalidInput when reports do not decode
    /// (wrong model/key). Each sample's counter is the unwrapped dongle counter, so gaps show.
    [[nodiscard]] Result<std::size_t> read(SampleBlock& out,
                                           std::chrono::milliseconds timeout) override;
    [[nodiscard]] const SourceInfo& info() const noexcept override { return m_info; }
    [[nodiscard]] std::vector<ContactQuality> contactQuality() const override;
    [[nodiscard]] int batteryPercent() const override;

private:
    struct Device;
    EpocHidOptions m_options;
    SourceInfo m_info;
    std::unique_ptr<Device> m_device;
    std::optional<EpocDecoder> m_decoder;
    std::atomic<bool> m_stopRequested{false};
    mutable std::mutex m_deviceMutex; // guards m_device against stop() from another thread
    mutable std::mutex m_stateMutex;  // guards m_quality, m_battery
    std::vector<ContactQuality> m_quality;
    int m_battery = -1;
    std::int64_t m_lastReportNs = 0;
};

} // namespace neurohand::engine::emotiv
