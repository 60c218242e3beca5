// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/preprocessor.h"

#include <cmath>
#include <string>

namespace neurohand::engine::dsp {

Result<Preprocessor> Preprocessor::create(const PreprocessConfig& config,
                                          const std::vector<std::string>& sourceLabels,
                                          double sourceRateHz) {
    if (auto v = config.validate(); !v) {
        return std::unexpected(v.error());
    }
    auto montage = Montage::fromLabels(sourceLabels, config.channelLabels);
    if (!montage) {
        return std::unexpected(montage.error());
    }
    const int channels = static_cast<int>(config.channelLabels.size());
    auto resampler = PolyphaseResampler::create(sourceRateHz, config.targetRateHz, channels);
    if (!resampler) {
        return std::unexpected(resampler.error());
    }
    auto band = designButterworthBandPass(config.bandPass.lowHz, config.bandPass.highHz,
                                          config.bandPass.order, config.targetRateHz);
    if (!band) {
        return std::unexpected(band.error());
    }
    Preprocessor p;
    p.m_config = config;
    p.m_sourceLabels = sourceLabels;
    p.m_sourceRateHz = sourceRateHz;
    p.m_montage = std::move(*montage);
    p.m_resampler = std::move(*resampler);
    p.m_bandPass = SosFilter(std::move(*band), channels);
    if (config.notchHz > 0.0) {
        auto notch = designNotch(config.notchHz, config.notchQ, config.targetRateHz);
        if (!notch) {
            return std::unexpected(notch.error());
        }
        p.m_notch.emplace(std::move(*notch), channels);
    }
    if (!config.normStd.empty()) {
        p.m_normScale.resize(channels);
        p.m_normOffset.resize(channels);
        for (int c = 0; c < channels; ++c) {
            p.m_normScale(c) = 1.0F / config.normStd[static_cast<std::size_t>(c)];
            p.m_normOffset(c) = -config.normMean[static_cast<std::size_t>(c)] * p.m_normScale(c);
        }
    }
    return p;
}

Result<void> Preprocessor::push(const SampleMatrix& blockUv, SampleMatrix& out250) {
    if (auto m = m_montage.apply(blockUv, m_montaged); !m) {
        return m;
    }
    m_resampler.process(m_montaged, m_resampled);
    m_bandPass.process(m_resampled);
    if (m_notch) {
        m_notch->process(m_resampled);
    }
    if (m_config.icaCleaning.size() != 0) {
        out250.noalias() = m_config.icaCleaning * m_resampled;
    } else {
        out250 = m_resampled;
    }
    if (m_normScale.size() != 0) {
        for (Eigen::Index r = 0; r < out250.rows(); ++r) {
            out250.row(r) = (out250.row(r).array() * m_normScale(r) + m_normOffset(r)).matrix();
        }
    }
    return {};
}

Result<Recording> Preprocessor::processRecording(const Recording& recording) const {
    if (recording.channelLabels != m_sourceLabels) {
        return fail(ErrorCode::InvalidInput,
                    "preprocessor: recording " + recording.path +
                        " has other channel labels than the preprocessor was created for");
    }
    if (std::abs(recording.sampleRateHz - m_sourceRateHz) > 1e-9) {
        return fail(ErrorCode::InvalidInput,
                    "preprocessor: recording " + recording.path + " is at " +
                        std::to_string(recording.sampleRateHz) + " Hz, expected " +
                        std::to_string(m_sourceRateHz) + " Hz");
    }
    Preprocessor fresh = *this;
    fresh.reset();
    Recording out;
    out.path = recording.path;
    out.format = recording.format + " (preprocessed)";
    out.channelLabels = m_config.channelLabels;
    out.sampleRateHz = m_config.targetRateHz;
    out.events = recording.events;
    if (auto r = fresh.push(recording.samplesUv, out.samplesUv); !r) {
        return std::unexpected(r.error());
    }
    return out;
}

void Preprocessor::reset() {
    m_resampler.reset();
    m_bandPass.reset();
    if (m_notch) {
        m_notch->reset();
    }
}

int Preprocessor::warmUpSamples() const noexcept {
    return static_cast<int>(std::lround(m_config.targetRateHz));
}

} // namespace neurohand::engine::dsp
