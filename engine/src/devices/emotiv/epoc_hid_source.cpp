// SPDX-License-Identifier: GPL-3.0-or-later
// The thin device side of the EPOC source: hidapi discovery, open, and blocking reads in short
// slices. Everything that interprets bytes lives in epoc_protocol.cpp (tested without a dongle).
#include <neurohand/engine/devices/emotiv/epoc_hid_source.h>

#include <hidapi/hidapi.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cwchar>

namespace neurohand::engine::emotiv {

namespace {

constexpr int kReadSliceMs = 50; // longest a stop() waits for read() to let go
constexpr int kMaxReportsPerRead = 512;

std::string narrow(const wchar_t* text) {
    std::string out;
    if (text == nullptr) {
        return out;
    }
    for (; *text != L'\0'; ++text) {
        const auto c = static_cast<std::uint32_t>(*text);
        out.push_back(c < 0x80 ? static_cast<char>(c) : '?');
    }
    return out;
}

bool containsCaseless(const std::string& haystack, std::string_view needle) {
    return std::search(haystack.begin(), haystack.end(), needle.begin(), needle.end(),
                       [](char a, char b) {
                           return std::tolower(static_cast<unsigned char>(a)) ==
                                  std::tolower(static_cast<unsigned char>(b));
                       }) != haystack.end();
}

bool looksLikeEmotiv(const EpocDongleInfo& d) {
    if ((d.vendorId == kEmotivVendorId && d.productId == kEmotivProductId) ||
        (d.vendorId == kEmotivLegacyVendorId && d.productId == kEmotivLegacyProductId)) {
        return true;
    }
    return containsCaseless(d.manufacturer, "emotiv") || containsCaseless(d.product, "emotiv") ||
           containsCaseless(d.product, "epoc") || containsCaseless(d.product, "eeg signals") ||
           containsCaseless(d.product, "brain waves");
}

std::int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

Result<int> parseInt(const SourceOptions& options, const std::string& key, int fallback) {
    const auto it = options.find(key);
    if (it == options.end()) {
        return fallback;
    }
    int value = 0;
    const auto* end = it->second.data() + it->second.size();
    const auto [ptr, ec] = std::from_chars(it->second.data(), end, value);
    if (ec != std::errc() || ptr != end) {
        return fail(ErrorCode::InvalidInput,
                    "option '" + key + "': '" + it->second + "' is not an integer");
    }
    return value;
}

} // namespace

std::vector<EpocDongleInfo> listEpocDongles() {
    std::vector<EpocDongleInfo> out;
    hid_device_info* all = hid_enumerate(0, 0);
    for (const hid_device_info* d = all; d != nullptr; d = d->next) {
        EpocDongleInfo info;
        info.path = d->path != nullptr ? d->path : "";
        info.serial = narrow(d->serial_number);
        info.manufacturer = narrow(d->manufacturer_string);
        info.product = narrow(d->product_string);
        info.vendorId = d->vendor_id;
        info.productId = d->product_id;
        info.interfaceNumber = d->interface_number;
        if (looksLikeEmotiv(info)) {
            out.push_back(std::move(info));
        }
    }
    hid_free_enumeration(all);
    return out;
}

Result<EpocHidOptions> EpocHidOptions::parse(const SourceOptions& options) {
    EpocHidOptions out;
    if (const auto it = options.find("model"); it != options.end()) {
        auto model = parseEpocModel(it->second);
        if (!model) {
            return std::unexpected(model.error());
        }
        out.model = *model;
    }
    const int defaultRate = usesFourteenBitFrames(out.model) ? 128 : 256;
    auto rate = parseInt(options, "rate", defaultRate);
    if (!rate) {
        return std::unexpected(rate.error());
    }
    if (*rate != 128 && *rate != 256) {
        return fail(ErrorCode::InvalidInput,
                    "option 'rate': " + std::to_string(*rate) + " Hz (expected 128 or 256)");
    }
    if (*rate == 256 && usesFourteenBitFrames(out.model)) {
        return fail(ErrorCode::InvalidInput,
                    "option 'rate': " + std::string(toString(out.model)) + " only runs at 128 Hz");
    }
    out.sampleRateHz = *rate;
    auto stall = parseInt(options, "stall_ms", out.stallMs);
    if (!stall) {
        return std::unexpected(stall.error());
    }
    if (*stall < 100) {
        return fail(ErrorCode::InvalidInput, "option 'stall_ms': must be at least 100");
    }
    out.stallMs = *stall;
    if (const auto it = options.find("serial"); it != options.end()) {
        out.serial = it->second;
    }
    if (const auto it = options.find("path"); it != options.end()) {
        out.path = it->second;
    }
    return out;
}

struct EpocHidSource::Device {
    hid_device* handle = nullptr;
    Device() = default;
    Device(const Device&) = delete;
    Device& operator=(const Device&) = delete;
    ~Device() {
        if (handle != nullptr) {
            hid_close(handle);
        }
    }
};

EpocHidSource::EpocHidSource(EpocHidOptions options)
    : m_options(std::move(options)) {
    m_info.kind = "epoc-hid";
    m_info.name = "Emotiv " + std::string(toString(m_options.model));
    m_info.channelLabels = epocChannelLabels();
    m_info.sampleRateHz = m_options.sampleRateHz;
    m_info.capabilities = usesFourteenBitFrames(m_options.model)
                              ? (SourceCapability::ContactQuality | SourceCapability::Battery)
                              : SourceCapability::ContactQuality;
    m_quality.assign(kEpocChannelCount, ContactQuality::None);
}

EpocHidSource::~EpocHidSource() {
    stop();
}

Result<void> EpocHidSource::start() {
    stop();
    m_stopRequested = false;
    std::string path = m_options.path;
    std::string serial = m_options.serial;
    if (path.empty()) {
        const auto dongles = listEpocDongles();
        std::vector<EpocDongleInfo> matching;
        for (const auto& d : dongles) {
            if (serial.empty() || d.serial == serial) {
                matching.push_back(d);
            }
        }
        if (matching.empty()) {
            return fail(ErrorCode::DeviceNotFound,
                        serial.empty()
                            ? "no Emotiv EPOC dongle found (USB 1234:ed02 or 21a1:0001): plug in "
                              "the receiver; as non-root install packaging/udev/"
                              "60-neurohand-epoc.rules"
                            : "no Emotiv EPOC dongle with serial '" + serial + "' found (" +
                                  std::to_string(dongles.size()) + " other dongle(s) present)");
        }
        // The receiver exposes two HID interfaces; the EEG reports come on interface 1 where
        // it exists (emokit picks the last one enumerated, which is the same on Linux).
        const auto it = std::find_if(matching.begin(), matching.end(), [](const EpocDongleInfo& d) {
            return d.interfaceNumber == 1;
        });
        const EpocDongleInfo& chosen = it != matching.end() ? *it : matching.back();
        path = chosen.path;
        serial = chosen.serial;
    }
    auto device = std::make_unique<Device>();
    device->handle = hid_open_path(path.c_str());
    if (device->handle == nullptr) {
        return fail(ErrorCode::DeviceNotFound,
                    "cannot open Emotiv dongle at " + path + " (" + narrow(hid_error(nullptr)) +
                        "): check permissions (packaging/udev/60-neurohand-epoc.rules, group "
                        "plugdev)");
    }
    if (serial.empty()) {
        std::array<wchar_t, 64> buffer{};
        if (hid_get_serial_number_string(device->handle, buffer.data(), buffer.size()) == 0) {
            serial = narrow(buffer.data());
        }
    }
    auto decoder = EpocDecoder::create(serial, m_options.model, m_options.sampleRateHz);
    if (!decoder) {
        return std::unexpected(decoder.error());
    }
    m_decoder.emplace(std::move(*decoder));
    m_info.name = "Emotiv " + std::string(toString(m_options.model)) + " dongle " + serial;
    {
        const std::lock_guard lock(m_stateMutex);
        m_quality.assign(kEpocChannelCount, ContactQuality::None);
        m_battery = -1;
    }
    const std::lock_guard lock(m_deviceMutex);
    m_device = std::move(device);
    m_lastReportNs = nowNs();
    return {};
}

void EpocHidSource::stop() noexcept {
    m_stopRequested = true;
    const std::lock_guard lock(m_deviceMutex); // waits for a read() slice to end (≤ 50 ms)
    m_device.reset();
}

Result<std::size_t> EpocHidSource::read(SampleBlock& out, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::vector<EpocSample> samples;
    std::vector<std::int64_t> stamps;
    std::array<std::uint8_t, 64> buffer{};
    while (!m_stopRequested && static_cast<int>(samples.size()) < kMaxReportsPerRead) {
        const auto remaining = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        // Once something arrived, drain what is queued without waiting further.
        const int waitMs =
            samples.empty()
                ? static_cast<int>(std::clamp<std::int64_t>(remaining.count(), 0, kReadSliceMs))
                : 0;
        int n = 0;
        {
            const std::lock_guard lock(m_deviceMutex);
            if (!m_device || !m_decoder) {
                break;
            }
            n = hid_read_timeout(m_device->handle, buffer.data(), buffer.size(), waitMs);
            if (n < 0) {
                return fail(ErrorCode::DeviceNotFound,
                            "Emotiv dongle stopped answering (unplugged?): " +
                                narrow(hid_error(m_device->handle)));
            }
        }
        if (n == 0) {
            if (!samples.empty() || remaining.count() <= 0) {
                break;
            }
            if (nowNs() - m_lastReportNs > std::int64_t{m_options.stallMs} * 1'000'000) {
                return fail(ErrorCode::DeviceTimeout,
                            "no report from the Emotiv dongle for " +
                                std::to_string(m_options.stallMs) +
                                " ms: is the headset switched on and in range?");
            }
            continue;
        }
        m_lastReportNs = nowNs();
        auto sample = m_decoder->feed(
            std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
        if (!sample) {
            return std::unexpected(sample.error());
        }
        if (sample->has_value()) {
            samples.push_back(**sample);
            stamps.push_back(m_lastReportNs);
        }
    }
    if (m_decoder) {
        const std::lock_guard lock(m_stateMutex);
        const auto& q = m_decoder->contactQuality();
        m_quality.assign(q.begin(), q.end());
        m_battery = m_decoder->batteryPercent();
    }
    out.samplesUv.resize(static_cast<Eigen::Index>(kEpocChannelCount),
                         static_cast<Eigen::Index>(samples.size()));
    out.counter.resize(samples.size());
    out.timestampNs = std::move(stamps);
    out.events.clear();
    for (std::size_t i = 0; i < samples.size(); ++i) {
        for (std::size_t ch = 0; ch < kEpocChannelCount; ++ch) {
            out.samplesUv(static_cast<Eigen::Index>(ch), static_cast<Eigen::Index>(i)) =
                samples[i].samplesUv[ch];
        }
        out.counter[i] = samples[i].counter;
    }
    return samples.size();
}

std::vector<ContactQuality> EpocHidSource::contactQuality() const {
    const std::lock_guard lock(m_stateMutex);
    return m_quality;
}

int EpocHidSource::batteryPercent() const {
    const std::lock_guard lock(m_stateMutex);
    return m_battery;
}

} // namespace neurohand::engine::emotiv
