// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/reader.h"

#include "data/header_check.h"
#include "data/stdio_capture.h"
#include "neurohand/engine/data/way_eeg_gal.h"

#include <biosig.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <memory>
#include <string>

namespace neurohand::engine::data {

namespace {

constexpr std::size_t kMaxHeaderRead = (4096U + 1U) * 256U;
constexpr std::uint16_t kPhysDimVolt = 4256; // PhysDimCode("V"); the low 5 bits are the prefix

struct HdrDeleter {
    void operator()(HDRTYPE* hdr) const noexcept {
        if (hdr != nullptr) {
            sclose(hdr);
            destructHDR(hdr);
        }
    }
};
using HdrPtr = std::unique_ptr<HDRTYPE, HdrDeleter>;

/// BioSig's pending error text, or "" when there is none (reading it does not print).
std::string biosigError(HDRTYPE* hdr) {
    if (hdr == nullptr) {
        return "BioSig could not allocate a header";
    }
    if (biosig_check_error(hdr) == 0) {
        return {};
    }
    char* msg = biosig_get_errormsg(hdr);
    std::string text = msg != nullptr ? msg : "unknown BioSig error";
    std::free(msg);
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) {
        text.pop_back();
    }
    return text.empty() ? "unknown BioSig error" : text;
}

Result<std::string> readBytes(const std::filesystem::path& path, std::size_t limit) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return fail(ErrorCode::Io, path.string() + ": cannot open");
    }
    std::string bytes(limit, '\0');
    in.read(bytes.data(), static_cast<std::streamsize>(limit));
    bytes.resize(static_cast<std::size_t>(in.gcount()));
    return bytes;
}

Result<void> checkFinite(const Recording& rec) {
    for (Eigen::Index r = 0; r < rec.samplesUv.rows(); ++r) {
        const auto row = rec.samplesUv.row(r);
        for (Eigen::Index c = 0; c < row.size(); ++c) {
            if (!(std::isfinite)(row(c))) {
                return fail(
                    ErrorCode::InvalidInput,
                    rec.path + ": channel '" + rec.channelLabels[static_cast<std::size_t>(r)] +
                        "' sample " + std::to_string(c) +
                        " (t = " + std::to_string(static_cast<double>(c) / rec.sampleRateHz) +
                        " s) is " + ((std::isnan)(row(c)) ? "NaN" : "infinite"));
            }
        }
    }
    return {};
}

void sortEvents(std::vector<Event>& events) {
    std::stable_sort(events.begin(), events.end(),
                     [](const Event& a, const Event& b) { return a.onsetSec < b.onsetSec; });
}

std::string trimLabel(const char* label) {
    std::string s = label != nullptr ? label : "";
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) {
        s.pop_back();
    }
    return s;
}

Result<Recording> readWithBiosig(const std::filesystem::path& path, std::string formatName) {
    const std::string name = path.string();
    std::lock_guard lock(detail::thirdPartyMutex());
    detail::StdioCapture capture;
    HdrPtr hdr(sopen(name.c_str(), "r", nullptr));
    if (const std::string err = biosigError(hdr.get()); !err.empty()) {
        capture.finish();
        if (err.find("not known") != std::string::npos ||
            err.find("too short") != std::string::npos) {
            return fail(ErrorCode::InvalidInput,
                        name + ": not an EEG file in a format BioSig reads (" + err + ")");
        }
        return fail(ErrorCode::InvalidInput, name + ": " + err);
    }
    HDRTYPE* h = hdr.get();
    if (!(std::isfinite)(h->SampleRate) || h->SampleRate <= 0.0) {
        return fail(ErrorCode::InvalidInput,
                    name + ": sample rate " + std::to_string(h->SampleRate) + " Hz (must be > 0)");
    }
    if (h->NRec < 0) {
        return fail(ErrorCode::InvalidInput, name + ": number of records unknown");
    }
    // Only channels at the highest per-channel rate: BioSig would repeat slower ones.
    std::vector<int> kept;
    for (int k = 0; k < h->NS; ++k) {
        CHANNEL_TYPE& ch = h->CHANNEL[k];
        if (ch.OnOff != 1) {
            continue;
        }
        if (ch.SPR != h->SPR) {
            ch.OnOff = 0;
            continue;
        }
        kept.push_back(k);
    }
    if (kept.empty()) {
        return fail(ErrorCode::InvalidInput, name + ": no data channels");
    }
    biosig_reset_flag(h, BIOSIG_FLAG_OVERFLOWDETECTION); // keep clipped values, not NaN
    biosig_reset_flag(h, BIOSIG_FLAG_UCAL);
    biosig_reset_flag(h, BIOSIG_FLAG_ROW_BASED_CHANNELS);
    const std::size_t got = sread(nullptr, 0, static_cast<std::size_t>(h->NRec), h);
    if (const std::string err = biosigError(h); !err.empty()) {
        return fail(ErrorCode::InvalidInput, name + ": reading samples: " + err);
    }
    const std::size_t samples = h->data.size[0];
    const std::size_t columns = h->data.size[1];
    if (got != static_cast<std::size_t>(h->NRec) || h->data.block == nullptr ||
        columns != kept.size() || samples != static_cast<std::size_t>(h->NRec) * h->SPR) {
        return fail(ErrorCode::InvalidInput, name + ": BioSig read " + std::to_string(got) +
                                                 " of " + std::to_string(h->NRec) + " records (" +
                                                 std::to_string(samples) + "x" +
                                                 std::to_string(columns) +
                                                 " values); the file is truncated or inconsistent");
    }
    Recording rec;
    rec.path = name;
    rec.format = std::move(formatName);
    if (rec.format.empty()) {
        const char* type = GetFileTypeString(h->TYPE);
        rec.format = type != nullptr ? type : "unknown";
    }
    rec.sampleRateHz = h->SampleRate;
    rec.samplesUv.resize(static_cast<Eigen::Index>(kept.size()),
                         static_cast<Eigen::Index>(samples));
    for (std::size_t c = 0; c < kept.size(); ++c) {
        const CHANNEL_TYPE& ch = h->CHANNEL[kept[c]];
        rec.channelLabels.push_back(trimLabel(ch.Label));
        double scale = 1.0;
        if ((ch.PhysDimCode & 0xFFE0U) == kPhysDimVolt) {
            scale = PhysDimScale(ch.PhysDimCode) * 1e6;
        }
        const biosig_data_type* column = h->data.block + c * samples;
        for (std::size_t s = 0; s < samples; ++s) {
            rec.samplesUv(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(s)) =
                static_cast<float>(column[s] * scale);
        }
    }
    const double eventRate = h->EVENT.SampleRate > 0.0 ? h->EVENT.SampleRate : h->SampleRate;
    const std::size_t eventCount = biosig_get_number_of_events(h);
    for (std::size_t e = 0; e < eventCount; ++e) {
        Event ev;
        ev.code = h->EVENT.TYP[e];
        ev.onsetSec = static_cast<double>(h->EVENT.POS[e]) / eventRate;
        ev.durationSec =
            h->EVENT.DUR != nullptr ? static_cast<double>(h->EVENT.DUR[e]) / eventRate : 0.0;
        const char* desc = GetEventDescription(h, e);
        ev.label = desc != nullptr && *desc != '\0' ? std::string(desc) : std::to_string(ev.code);
        rec.events.push_back(std::move(ev));
    }
    hdr.reset();
    capture.finish();
    sortEvents(rec.events);
    if (auto f = checkFinite(rec); !f) {
        return std::unexpected(f.error());
    }
    return rec;
}

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return s;
}

double unitToMicrovolt(const std::string& unitText) {
    const std::string u = lower(unitText);
    if (u == "v" || u == "volt" || u == "volts") {
        return 1e6;
    }
    if (u == "mv" || u == "millivolt" || u == "millivolts") {
        return 1e3;
    }
    if (u == "nv" || u == "nanovolt" || u == "nanovolts") {
        return 1e-3;
    }
    return 1.0;
}

Result<Recording> readXdf(const std::filesystem::path& path, std::uint64_t fileSize) {
    const std::string name = path.string();
    auto bytes = readBytes(path, static_cast<std::size_t>(fileSize));
    if (!bytes) {
        return std::unexpected(bytes.error());
    }
    auto streams = detail::parseXdf(*bytes, name);
    if (!streams) {
        return std::unexpected(streams.error());
    }
    const detail::XdfStream* eeg = nullptr;
    for (const auto& s : *streams) {
        if (lower(s.type) == "eeg" && s.valueBytes > 0) {
            eeg = &s;
            break;
        }
    }
    for (const auto& s : *streams) {
        if (eeg == nullptr && s.valueBytes > 0 && s.nominalRateHz > 0.0) {
            eeg = &s;
        }
    }
    if (eeg == nullptr) {
        return fail(ErrorCode::InvalidInput, name + ": no EEG (numeric, regularly sampled) stream");
    }
    if (!(eeg->nominalRateHz > 0.0)) {
        return fail(ErrorCode::InvalidInput,
                    name + ": EEG stream '" + eeg->name + "' has sample rate 0");
    }
    const auto channels = static_cast<std::size_t>(eeg->channels);
    const std::size_t samples = eeg->timestamps.size();
    if (samples == 0) {
        return fail(ErrorCode::InvalidInput,
                    name + ": EEG stream '" + eeg->name + "' has no samples");
    }
    Recording rec;
    rec.path = name;
    rec.format = "XDF";
    rec.sampleRateHz = eeg->nominalRateHz;
    rec.samplesUv.resize(static_cast<Eigen::Index>(channels), static_cast<Eigen::Index>(samples));
    for (std::size_t c = 0; c < channels; ++c) {
        const std::string label = c < eeg->labels.size() ? eeg->labels[c] : std::string();
        rec.channelLabels.push_back(label.empty() ? "Ch" + std::to_string(c + 1) : label);
        const auto scale =
            static_cast<float>(unitToMicrovolt(c < eeg->units.size() ? eeg->units[c] : ""));
        for (std::size_t i = 0; i < samples; ++i) {
            rec.samplesUv(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(i)) =
                eeg->values[i * channels + c] * scale;
        }
    }
    const double start = eeg->timestamps.front();
    for (const auto& s : *streams) {
        if (s.valueBytes != 0) {
            continue;
        }
        for (std::size_t i = 0; i < s.timestamps.size(); ++i) {
            Event ev;
            ev.label = s.strings[i * s.channels];
            ev.onsetSec = s.timestamps[i] - start;
            rec.events.push_back(std::move(ev));
        }
    }
    sortEvents(rec.events);
    if (auto f = checkFinite(rec); !f) {
        return std::unexpected(f.error());
    }
    return rec;
}

} // namespace

Result<Recording> readRecording(const std::filesystem::path& path) {
    std::error_code ec;
    const auto status = std::filesystem::status(path, ec);
    if (ec || !std::filesystem::exists(status)) {
        return fail(ErrorCode::Io, path.string() + ": no such file");
    }
    if (!std::filesystem::is_regular_file(status)) {
        return fail(ErrorCode::InvalidInput, path.string() + ": not a regular file");
    }
    const std::uint64_t size = std::filesystem::file_size(path, ec);
    if (ec) {
        return fail(ErrorCode::Io, path.string() + ": cannot read its size: " + ec.message());
    }
    if (isWayEegGalDataFile(path)) {
        return readWayEegGal(path);
    }
    auto head = readBytes(path, kMaxHeaderRead);
    if (!head) {
        return std::unexpected(head.error());
    }
    if (size == 0) {
        return fail(ErrorCode::InvalidInput, path.string() + ": empty file");
    }
    std::string format;
    switch (detail::sniff(*head)) {
    case detail::Magic::Xdf:
        return readXdf(path, size);
    case detail::Magic::Edf:
    case detail::Magic::Bdf: {
        auto f = detail::checkEdfHeader(*head, size, path.string());
        if (!f) {
            return std::unexpected(f.error());
        }
        if (f->ends_with("+")) {
            if (auto a = detail::checkEdfAnnotations(*head, path, path.string()); !a) {
                return std::unexpected(a.error());
            }
        }
        format = *f;
        break;
    }
    case detail::Magic::Gdf: {
        auto f = detail::checkGdfHeader(*head, size, path.string());
        if (!f) {
            return std::unexpected(f.error());
        }
        format = *f;
        break;
    }
    case detail::Magic::Other:
        if (path.extension() == ".csv") {
            return fail(ErrorCode::InvalidInput,
                        path.string() + ": CSV files must be WAY-EEG-GAL '*_data.csv' files");
        }
        if (!head->starts_with("Brain Vision") && !head->starts_with("BrainVision")) {
            // BioSig's other readers (dozens of formats) are not hardened against malformed
            // files; the fuzz target crashed several of them, so only formats we check first
            // are handed to it.
            return fail(ErrorCode::InvalidInput,
                        path.string() + ": not an EEG file in a supported format (EDF, EDF+, BDF, "
                                        "GDF, BrainVision .vhdr, XDF, WAY-EEG-GAL *_data.csv)");
        }
        {
            // BioSig crashes on a header whose data file is missing, so check it first.
            if (auto bv = detail::checkBrainVision(*head, path.parent_path(), path.string()); !bv) {
                return std::unexpected(bv.error());
            }
            format = "BrainVision";
        }
        break;
    }
    // BioSig's format detection looks for other formats' signatures inside the header and then
    // hands the file to that reader; its Alpha-Trace reader crashes on such files (found by
    // fuzzing a BDF header), so a file carrying that signature is refused here.
    if (const auto at = head->find("ALPHA-TRACE-MEDICAL"); at != std::string::npos) {
        return fail(ErrorCode::InvalidInput,
                    path.string() + ": byte " + std::to_string(at) +
                        ": header carries the Alpha-Trace signature; not a supported EEG file");
    }
    return readWithBiosig(path, format);
}

} // namespace neurohand::engine::data
