// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/writer.h"

#include "data/stdio_capture.h"
#include "neurohand/engine/data/reader.h"

#include <biosig.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <set>
#include <string>
#include <vector>

namespace neurohand::engine::data {

namespace {

constexpr std::uint16_t kGdfFloat32 = 16;
constexpr std::size_t kMaxLabels = 255;
constexpr std::size_t kMaxLabelBytes = 255;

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
    return text;
}

} // namespace

namespace {

Result<void> writeGdf(const Recording& rec, const std::filesystem::path& path) {
    const std::string name = path.string();
    const auto channels = static_cast<std::size_t>(rec.channelCount());
    const auto samples = static_cast<std::size_t>(rec.sampleCount());
    if (channels == 0 || samples == 0) {
        return fail(ErrorCode::InvalidInput, name + ": nothing to write (no channels or samples)");
    }
    if (channels > 65535 || rec.channelLabels.size() != channels) {
        return fail(ErrorCode::InvalidInput,
                    name + ": channel labels do not match the sample rows");
    }
    if (!(std::isfinite)(rec.sampleRateHz) || rec.sampleRateHz <= 0.0) {
        return fail(ErrorCode::InvalidInput, name + ": sample rate must be > 0");
    }
    if (!rec.samplesUv.allFinite()) {
        return fail(ErrorCode::InvalidInput, name + ": samples contain NaN or Inf");
    }
    std::set<std::string> distinct;
    for (const Event& e : rec.events) {
        const std::string label = e.label.empty() ? std::to_string(e.code) : e.label;
        if (label.size() > kMaxLabelBytes) {
            return fail(ErrorCode::InvalidInput, name + ": event label longer than 255 bytes");
        }
        distinct.insert(label);
        if (!(std::isfinite)(e.onsetSec) || e.onsetSec < 0.0 || !(std::isfinite)(e.durationSec) ||
            e.durationSec < 0.0 || e.onsetSec * rec.sampleRateHz > 4.0e9 ||
            e.durationSec * rec.sampleRateHz > 4.0e9) {
            return fail(ErrorCode::InvalidInput,
                        name + ": event '" + label +
                            "' has a negative or out-of-range onset/duration");
        }
    }
    if (distinct.size() > kMaxLabels) {
        return fail(ErrorCode::InvalidInput, name + ": more than 255 distinct event labels");
    }

    // One record per second of samples (or one record for short recordings), padded with the
    // last value so BioSig sees whole records; the header states the true sample count is
    // NRec·SPR, so padding is avoided by using SPR = 1 when the length is not a multiple.
    const auto rate = static_cast<std::size_t>(std::lround(rec.sampleRateHz));
    std::size_t spr = 1;
    if (std::abs(rec.sampleRateHz - static_cast<double>(rate)) < 1e-9 && rate > 0 &&
        samples % rate == 0) {
        spr = rate;
    }
    const std::size_t records = samples / spr;

    std::vector<double> data(channels * samples);
    for (std::size_t c = 0; c < channels; ++c) {
        for (std::size_t s = 0; s < samples; ++s) {
            data[c * samples + s] =
                rec.samplesUv(static_cast<Eigen::Index>(c), static_cast<Eigen::Index>(s));
        }
    }

    std::lock_guard lock(detail::thirdPartyMutex());
    detail::StdioCapture capture;
    HDRTYPE* h =
        constructHDR(static_cast<unsigned>(channels), static_cast<unsigned>(rec.events.size()));
    if (h == nullptr) {
        return fail(ErrorCode::Io, name + ": BioSig could not allocate a header");
    }
    h->TYPE = GDF;
    h->SampleRate = rec.sampleRateHz;
    h->SPR = static_cast<std::uint32_t>(spr);
    h->NRec = static_cast<nrec_t>(records);
    h->FLAG.ROW_BASED_CHANNELS = 0;
    for (std::size_t c = 0; c < channels; ++c) {
        CHANNEL_TYPE* ch = h->CHANNEL + c;
        std::snprintf(ch->Label, sizeof ch->Label, "%s", rec.channelLabels[c].c_str());
        ch->OnOff = 1;
        ch->SPR = static_cast<std::uint32_t>(spr);
        ch->PhysDimCode = PhysDimCode("uV");
        ch->GDFTYP = kGdfFloat32;
        const float peak =
            std::max(rec.samplesUv.row(static_cast<Eigen::Index>(c)).cwiseAbs().maxCoeff(), 1.0F);
        ch->PhysMax = peak;
        ch->PhysMin = -peak;
        ch->DigMax = peak;
        ch->DigMin = -peak;
        ch->Cal = 1.0;
        ch->Off = 0.0;
        ch->LeadIdCode = 0;
    }
    // FreeTextEvent keeps the pointer, not a copy: the labels must outlive sclose().
    std::vector<std::string> labels;
    labels.reserve(rec.events.size());
    h->EVENT.SampleRate = rec.sampleRateHz;
    h->EVENT.N = static_cast<std::uint32_t>(rec.events.size());
    for (std::size_t e = 0; e < rec.events.size(); ++e) {
        const Event& ev = rec.events[e];
        h->EVENT.POS[e] = static_cast<std::uint32_t>(std::lround(ev.onsetSec * rec.sampleRateHz));
        h->EVENT.DUR[e] =
            static_cast<std::uint32_t>(std::lround(ev.durationSec * rec.sampleRateHz));
        h->EVENT.CHN[e] = 0;
        labels.push_back(ev.label.empty() ? std::to_string(ev.code) : ev.label);
        FreeTextEvent(h, e, labels.back().c_str());
    }
    h = sopen(name.c_str(), "w", h);
    std::string err = biosigError(h);
    if (err.empty()) {
        const std::size_t written = swrite(data.data(), records, h);
        err = biosigError(h);
        if (err.empty() && written != records) {
            err =
                "wrote " + std::to_string(written) + " of " + std::to_string(records) + " records";
        }
    }
    if (h != nullptr) {
        sclose(h);
        if (err.empty()) {
            err = biosigError(h);
        }
        destructHDR(h);
    }
    capture.finish();
    if (!err.empty()) {
        return fail(ErrorCode::Io, name + ": BioSig: " + err);
    }
    return {};
}

} // namespace

Result<void> writeRecording(const Recording& rec, const std::filesystem::path& path,
                            RecordingFormat format) {
    (void)format; // only GDF 2 (see writer.h)
    if (auto written = writeGdf(rec, path); !written) {
        return written;
    }
    // Read back: a disk that did not take every byte (a full disk, a file size limit) must not
    // pass for a saved recording, whatever BioSig's buffered writes reported.
    auto back = readRecording(path);
    if (!back) {
        return fail(ErrorCode::Io, path.string() + ": the file written does not read back (" +
                                       back.error().message() + ")");
    }
    if (back->channelCount() != rec.channelCount() || back->sampleCount() != rec.sampleCount() ||
        back->events.size() != rec.events.size()) {
        return fail(ErrorCode::Io, path.string() + ": the file written reads back as " +
                                       std::to_string(back->channelCount()) + " channels, " +
                                       std::to_string(back->sampleCount()) + " samples and " +
                                       std::to_string(back->events.size()) + " events, not " +
                                       std::to_string(rec.channelCount()) + ", " +
                                       std::to_string(rec.sampleCount()) + " and " +
                                       std::to_string(rec.events.size()));
    }
    return {};
}

} // namespace neurohand::engine::data
