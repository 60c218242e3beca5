// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/dsp/iir_filter.h>
#include <neurohand/engine/dsp/montage.h>
#include <neurohand/engine/realtime/eeg_profile.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

namespace neurohand::engine {

namespace {

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) {
        return {};
    }
    return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

// Samples of `recording` the estimate may use: inside a rest interval (or anywhere), after the
// skipped start, in 1-s segments whose broadband signal stays within maxAbsUv.
Result<std::vector<bool>> usableSamples(const Recording& recording, const SampleMatrix& rows,
                                        const EegProfileOptions& options) {
    const auto n = rows.cols();
    const double rate = recording.sampleRateHz;
    std::vector<bool> use(static_cast<std::size_t>(n), false);
    bool anyInterval = false;
    if (!options.restLabels.empty()) {
        for (const auto& e : recording.events) {
            if (options.restLabels.count(trimmed(e.label)) == 0 || e.durationSec <= 0.0) {
                continue;
            }
            anyInterval = true;
            const auto from = std::max<Eigen::Index>(0, std::llround(e.onsetSec * rate));
            const auto to =
                std::min<Eigen::Index>(n, std::llround((e.onsetSec + e.durationSec) * rate));
            for (auto i = from; i < to; ++i) {
                use[static_cast<std::size_t>(i)] = true;
            }
        }
    }
    if (!anyInterval) {
        std::fill(use.begin(), use.end(), true);
    }
    const auto skip = std::min<Eigen::Index>(n, std::llround(options.skipSec * rate));
    std::fill(use.begin(), use.begin() + skip, false);

    auto broadband = dsp::designButterworthBandPass(options.bands.front().first,
                                                    options.bands.back().second, 2, rate);
    if (!broadband) {
        return std::unexpected(broadband.error());
    }
    SampleMatrix filtered = rows;
    dsp::SosFilter(*broadband, static_cast<int>(rows.rows())).process(filtered);
    const auto segment = std::max<Eigen::Index>(1, std::llround(rate));
    for (Eigen::Index at = 0; at < n; at += segment) {
        const auto len = std::min(segment, n - at);
        const float peak = filtered.middleCols(at, len).cwiseAbs().maxCoeff();
        if (!std::isfinite(peak) || peak > options.maxAbsUv) {
            std::fill(use.begin() + at, use.begin() + at + len, false);
        }
    }
    return use;
}

} // namespace

Result<EegProfile> estimateEegProfile(std::span<const Recording> recordings,
                                      const EegProfileOptions& options) {
    if (recordings.empty()) {
        return fail(ErrorCode::InvalidInput, "EEG profile: no recording");
    }
    if (options.channels.empty() || options.bands.empty()) {
        return fail(ErrorCode::InvalidInput, "EEG profile: no channel or no band");
    }
    const auto channels = static_cast<Eigen::Index>(options.channels.size());
    std::vector<Eigen::MatrixXd> sums(options.bands.size(),
                                      Eigen::MatrixXd::Zero(channels, channels));
    double used = 0.0;
    double seconds = 0.0;
    std::ostringstream source;
    for (const auto& recording : recordings) {
        auto montage = dsp::Montage::fromLabels(recording.channelLabels, options.channels);
        if (!montage) {
            return fail(ErrorCode::InvalidInput,
                        "EEG profile: " + recording.path + ": " + montage.error().detail);
        }
        SampleMatrix rows;
        if (auto ok = montage->apply(recording.samplesUv, rows); !ok) {
            return std::unexpected(ok.error());
        }
        auto use = usableSamples(recording, rows, options);
        if (!use) {
            return fail(ErrorCode::InvalidInput,
                        "EEG profile: " + recording.path + ": " + use.error().detail);
        }
        const auto count = std::count(use->begin(), use->end(), true);
        if (count == 0) {
            continue;
        }
        std::vector<Eigen::Index> columns;
        columns.reserve(static_cast<std::size_t>(count));
        for (std::size_t i = 0; i < use->size(); ++i) {
            if ((*use)[i]) {
                columns.push_back(static_cast<Eigen::Index>(i));
            }
        }
        for (std::size_t b = 0; b < options.bands.size(); ++b) {
            const auto [low, high] = options.bands[b];
            auto design =
                dsp::designButterworthBandPass(low, high, options.order, recording.sampleRateHz);
            if (!design) {
                return fail(ErrorCode::InvalidInput, "EEG profile: band " + std::to_string(low) +
                                                         "-" + std::to_string(high) +
                                                         " Hz: " + design.error().detail);
            }
            SampleMatrix x = rows;
            dsp::SosFilter(*design, static_cast<int>(channels)).process(x);
            Eigen::MatrixXd picked(channels, static_cast<Eigen::Index>(columns.size()));
            for (std::size_t k = 0; k < columns.size(); ++k) {
                picked.col(static_cast<Eigen::Index>(k)) = x.col(columns[k]).cast<double>();
            }
            sums[b] += picked * picked.transpose();
        }
        used += static_cast<double>(count);
        seconds += static_cast<double>(count) / recording.sampleRateHz;
        source << (source.tellp() > 0 ? ", " : "")
               << std::filesystem::path(recording.path).filename().string();
    }
    if (used == 0.0) {
        return fail(ErrorCode::InvalidInput, "EEG profile: no usable second of EEG");
    }
    EegProfile profile;
    profile.channels = options.channels;
    profile.seconds = seconds;
    profile.filterOrder = options.order;
    std::string labels;
    for (const auto& l : options.restLabels) {
        labels += (labels.empty() ? "" : ",") + l;
    }
    profile.source = source.str() + (labels.empty() ? "" : " (intervals " + labels + ")");
    for (std::size_t b = 0; b < options.bands.size(); ++b) {
        profile.bands.push_back(
            EegBandProfile{options.bands[b].first, options.bands[b].second, sums[b] / used});
    }
    return profile;
}

std::string eegProfileToJson(const EegProfile& profile) {
    nlohmann::json j;
    j["format"] = "neurohand-eeg-profile";
    j["version"] = 1;
    j["source"] = profile.source;
    j["seconds"] = profile.seconds;
    j["filter_order"] = profile.filterOrder;
    j["channels"] = profile.channels;
    j["bands"] = nlohmann::json::array();
    for (const auto& band : profile.bands) {
        nlohmann::json b;
        b["low_hz"] = band.lowHz;
        b["high_hz"] = band.highHz;
        nlohmann::json rows = nlohmann::json::array();
        for (Eigen::Index r = 0; r < band.covarianceUv2.rows(); ++r) {
            nlohmann::json row = nlohmann::json::array();
            for (Eigen::Index c = 0; c < band.covarianceUv2.cols(); ++c) {
                // 1e-4 µV² resolution keeps the file small and is far below any band's power.
                row.push_back(std::round(band.covarianceUv2(r, c) * 1e4) / 1e4);
            }
            rows.push_back(row);
        }
        b["covariance_uv2"] = rows;
        j["bands"].push_back(b);
    }
    return j.dump(1) + "\n";
}

Result<EegProfile> eegProfileFromJson(const std::string& text) {
    const auto j = nlohmann::json::parse(text, nullptr, false);
    if (j.is_discarded() || !j.is_object()) {
        return fail(ErrorCode::InvalidInput, "EEG profile: not a JSON object");
    }
    try {
        if (j.value("format", std::string()) != "neurohand-eeg-profile" ||
            j.value("version", 0) != 1) {
            return fail(ErrorCode::InvalidInput,
                        "EEG profile: format must be neurohand-eeg-profile version 1");
        }
        EegProfile profile;
        profile.channels = j.at("channels").get<std::vector<std::string>>();
        profile.source = j.value("source", std::string());
        profile.seconds = j.value("seconds", 0.0);
        profile.filterOrder = j.value("filter_order", 2);
        if (profile.filterOrder < 1 || profile.filterOrder > 8) {
            return fail(ErrorCode::InvalidInput, "EEG profile: filter_order must be 1..8");
        }
        const auto n = static_cast<Eigen::Index>(profile.channels.size());
        if (n == 0) {
            return fail(ErrorCode::InvalidInput, "EEG profile: channels is empty");
        }
        double previousHigh = 0.0;
        const auto& bands = j.at("bands");
        for (std::size_t b = 0; b < bands.size(); ++b) {
            const std::string where = "EEG profile: bands[" + std::to_string(b) + "]";
            EegBandProfile band;
            band.lowHz = bands[b].at("low_hz").get<double>();
            band.highHz = bands[b].at("high_hz").get<double>();
            if (!(band.lowHz > 0.0) || !(band.highHz > band.lowHz) ||
                band.lowHz < previousHigh - 1e-9) {
                return fail(ErrorCode::InvalidInput, where + ": edges not ascending and > 0");
            }
            previousHigh = band.highHz;
            const auto& rows = bands[b].at("covariance_uv2");
            if (static_cast<Eigen::Index>(rows.size()) != n) {
                return fail(ErrorCode::InvalidInput,
                            where + ".covariance_uv2: not " + std::to_string(n) + " rows");
            }
            band.covarianceUv2.resize(n, n);
            for (Eigen::Index r = 0; r < n; ++r) {
                const auto& row = rows[static_cast<std::size_t>(r)];
                if (static_cast<Eigen::Index>(row.size()) != n) {
                    return fail(ErrorCode::InvalidInput, where + ".covariance_uv2[" +
                                                             std::to_string(r) + "]: not " +
                                                             std::to_string(n) + " values");
                }
                for (Eigen::Index c = 0; c < n; ++c) {
                    band.covarianceUv2(r, c) = row[static_cast<std::size_t>(c)].get<double>();
                }
            }
            const Eigen::MatrixXd& cov = band.covarianceUv2;
            if (!cov.allFinite() || ((cov - cov.transpose()).cwiseAbs().maxCoeff() >
                                     1e-3 * std::max(1.0, cov.cwiseAbs().maxCoeff()))) {
                return fail(ErrorCode::InvalidInput,
                            where + ".covariance_uv2: not a finite symmetric matrix");
            }
            const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
            if (eig.eigenvalues().minCoeff() <
                -1e-3 * std::max(1.0, eig.eigenvalues().maxCoeff())) {
                return fail(ErrorCode::InvalidInput,
                            where + ".covariance_uv2: not positive semi-definite");
            }
            profile.bands.push_back(std::move(band));
        }
        if (profile.bands.empty()) {
            return fail(ErrorCode::InvalidInput, "EEG profile: no band");
        }
        return profile;
    } catch (const nlohmann::json::exception& e) {
        return fail(ErrorCode::InvalidInput, std::string("EEG profile: ") + e.what());
    }
}

Result<EegProfile> loadEegProfile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) {
        return fail(ErrorCode::Io, "EEG profile: cannot open " + file.string());
    }
    std::ostringstream text;
    text << in.rdbuf();
    auto profile = eegProfileFromJson(text.str());
    if (!profile) {
        return fail(profile.error().code, file.string() + ": " + profile.error().detail);
    }
    return profile;
}

} // namespace neurohand::engine
