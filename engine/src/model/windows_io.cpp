// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/model/windows_io.h>

#include <algorithm>
#include <cmath>

namespace neurohand::engine::model {

Result<WindowDataset>
loadLabelledWindows(const std::vector<std::filesystem::path>& files, const data::LabelRule& rule,
                    const dsp::PreprocessConfig& config, const data::WindowOptions& options,
                    bool requireBothClasses, std::vector<Eigen::MatrixXd>* references) {
    dsp::PreprocessConfig raw = config;
    raw.normMean.clear();
    raw.normStd.clear();
    raw.recentre = {}; // applied per window below, with each file's own reference
    WindowDataset out;
    for (const auto& file : files) {
        auto recording = data::readRecording(file);
        if (!recording) {
            return std::unexpected(recording.error());
        }
        auto pre =
            dsp::Preprocessor::create(raw, recording->channelLabels, recording->sampleRateHz);
        if (!pre) {
            return fail(pre.error().code, file.string() + ": " + pre.error().detail);
        }
        auto processed = pre->processRecording(*recording);
        if (!processed) {
            return fail(processed.error().code, file.string() + ": " + processed.error().detail);
        }
        auto set = data::extractWindows(*processed, rule, options);
        if (!set) {
            return fail(set.error().code, file.string() + ": " + set.error().detail);
        }
        if (requireBothClasses && (set->moveCount == 0 || set->restCount == 0)) {
            return fail(ErrorCode::InvalidInput,
                        file.string() + ": no '" + (set->moveCount == 0 ? "move" : "rest") +
                            "' windows for label rule " + rule.name + " (" +
                            std::to_string(set->candidates) + " candidate windows, " +
                            std::to_string(set->gated.size()) + " gated)");
        }
        Eigen::MatrixXf recentring;
        if (config.recentre.enabled) {
            auto reference =
                recordingReference(processed->samplesUv, processed->sampleRateHz, options.windowSec,
                                   options.skipStartSec, options.gate, config.recentre.shrinkage);
            if (!reference) {
                return fail(reference.error().code,
                            file.string() + ": " + reference.error().detail);
            }
            recentring = recentringMatrix(*reference);
            if (references != nullptr) {
                references->push_back(std::move(*reference));
            }
        } else if (references != nullptr) {
            references->emplace_back();
        }
        for (auto& w : set->windows) {
            if (recentring.size() != 0) {
                applyRecentring(w.samples, recentring);
            }
            out.add(std::move(w.samples), w.label, w.group, file.string(), w.onsetSec);
        }
    }
    if (!config.normMean.empty()) {
        normalise(out, {config.normMean, config.normStd});
    }
    return out;
}

Eigen::MatrixXd pooledReference(const std::vector<Eigen::MatrixXd>& references) {
    Eigen::MatrixXd sum;
    int n = 0;
    for (const Eigen::MatrixXd& r : references) {
        if (r.size() == 0) {
            continue;
        }
        sum = n == 0 ? r : Eigen::MatrixXd(sum + r);
        ++n;
    }
    return n == 0 ? sum : Eigen::MatrixXd(sum / n);
}

Normalisation computeNormalisation(const WindowDataset& dataset,
                                   const std::vector<std::size_t>& indices) {
    Normalisation n;
    if (indices.empty()) {
        return n;
    }
    const Eigen::Index channels = dataset.samples[indices[0]].rows();
    std::vector<double> sum(static_cast<std::size_t>(channels), 0.0);
    std::vector<double> sumSq(static_cast<std::size_t>(channels), 0.0);
    double count = 0.0;
    for (const std::size_t i : indices) {
        const SampleMatrix& w = dataset.samples[i];
        for (Eigen::Index c = 0; c < channels && c < w.rows(); ++c) {
            const auto row = w.row(c).cast<double>();
            sum[static_cast<std::size_t>(c)] += row.sum();
            sumSq[static_cast<std::size_t>(c)] += row.squaredNorm();
        }
        count += static_cast<double>(w.cols());
    }
    for (std::size_t c = 0; c < sum.size(); ++c) {
        const double mean = sum[c] / count;
        const double variance = std::max(0.0, sumSq[c] / count - mean * mean);
        n.mean.push_back(static_cast<float>(mean));
        n.std.push_back(static_cast<float>(std::max(std::sqrt(variance), 1e-6)));
    }
    return n;
}

void normalise(WindowDataset& dataset, const Normalisation& norm) {
    for (SampleMatrix& w : dataset.samples) {
        for (Eigen::Index c = 0; c < w.rows() && static_cast<std::size_t>(c) < norm.mean.size();
             ++c) {
            const auto k = static_cast<std::size_t>(c);
            w.row(c) = (w.row(c).array() - norm.mean[k]) / norm.std[k];
        }
    }
}

} // namespace neurohand::engine::model
