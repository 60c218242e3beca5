// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/preprocess_config.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>

namespace neurohand::engine::dsp {

namespace {

constexpr int kConfigVersion = 1;

std::string where(std::string_view field) {
    return "preprocess config: field '" + std::string(field) + "'";
}

Result<double> number(const nlohmann::json& j, std::string_view key) {
    const auto it = j.find(std::string(key));
    if (it == j.end()) {
        return fail(ErrorCode::InvalidInput, where(key) + " missing");
    }
    if (!it->is_number()) {
        return fail(ErrorCode::InvalidInput, where(key) + " is not a number");
    }
    const double v = it->get<double>();
    if (!std::isfinite(v)) {
        return fail(ErrorCode::InvalidInput, where(key) + " is not finite");
    }
    return v;
}

nlohmann::json matrixJson(const auto& m) {
    nlohmann::json rows = nlohmann::json::array();
    for (Eigen::Index r = 0; r < m.rows(); ++r) {
        nlohmann::json row = nlohmann::json::array();
        for (Eigen::Index c = 0; c < m.cols(); ++c) {
            row.push_back(m(r, c));
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

/// A square matrix of finite numbers from an array of rows.
template <class Matrix>
Result<Matrix> squareMatrix(const nlohmann::json& value, std::string_view field) {
    if (!value.is_array() || value.empty()) {
        return fail(ErrorCode::InvalidInput, where(field) + " must be a non-empty array of rows");
    }
    const auto n = static_cast<Eigen::Index>(value.size());
    Matrix m(n, n);
    for (Eigen::Index r = 0; r < n; ++r) {
        const auto& row = value[static_cast<std::size_t>(r)];
        if (!row.is_array() || static_cast<Eigen::Index>(row.size()) != n) {
            return fail(ErrorCode::InvalidInput, where(field) + " row " + std::to_string(r) +
                                                     " must have " + std::to_string(n) +
                                                     " numbers");
        }
        for (Eigen::Index col = 0; col < n; ++col) {
            const auto& v = row[static_cast<std::size_t>(col)];
            if (!v.is_number() || !std::isfinite(v.get<double>())) {
                return fail(ErrorCode::InvalidInput, where(field) + " [" + std::to_string(r) +
                                                         "][" + std::to_string(col) +
                                                         "] is not a finite number");
            }
            m(r, col) = v.get<typename Matrix::Scalar>();
        }
    }
    return m;
}

Result<RecentreSpec> recentreFromJson(const nlohmann::json& j) {
    RecentreSpec spec;
    const auto it = j.find("recentre");
    if (it == j.end() || it->is_null()) {
        return spec;
    }
    if (!it->is_object()) {
        return fail(ErrorCode::InvalidInput, where("recentre") + " must be null or an object");
    }
    if (it->value("method", std::string()) != "euclidean") {
        return fail(ErrorCode::InvalidInput, where("recentre.method") + " must be \"euclidean\"");
    }
    spec.enabled = true;
    const auto ref = it->find("reference");
    if (ref == it->end()) {
        return fail(ErrorCode::InvalidInput, where("recentre.reference") + " missing");
    }
    auto reference = squareMatrix<Eigen::MatrixXd>(*ref, "recentre.reference");
    if (!reference) {
        return std::unexpected(reference.error());
    }
    spec.reference = std::move(*reference);
    for (const auto& [key, target] : {std::pair{"shrinkage", &spec.shrinkage},
                                      std::pair{"time_constant_sec", &spec.timeConstantSec}}) {
        if (it->contains(key)) {
            auto v = number(*it, key);
            if (!v) {
                return fail(ErrorCode::InvalidInput, "recentre: " + v.error().detail);
            }
            *target = *v;
        }
    }
    if (it->contains("prior_windows")) {
        const auto& v = (*it)["prior_windows"];
        if (!v.is_number_integer()) {
            return fail(ErrorCode::InvalidInput,
                        where("recentre.prior_windows") + " is not a whole number");
        }
        spec.priorWindows = v.get<int>();
    }
    if (it->contains("frozen")) {
        if (!(*it)["frozen"].is_boolean()) {
            return fail(ErrorCode::InvalidInput, where("recentre.frozen") + " is not true/false");
        }
        spec.frozen = (*it)["frozen"].get<bool>();
    }
    return spec;
}

Result<std::vector<float>> floatArray(const nlohmann::json& j, std::string_view key) {
    const auto it = j.find(std::string(key));
    if (it == j.end() || it->is_null()) {
        return std::vector<float>{};
    }
    if (!it->is_array()) {
        return fail(ErrorCode::InvalidInput, where(key) + " is not an array");
    }
    std::vector<float> out;
    for (std::size_t i = 0; i < it->size(); ++i) {
        const auto& v = (*it)[i];
        if (!v.is_number() || !std::isfinite(v.get<double>())) {
            return fail(ErrorCode::InvalidInput,
                        where(key) + " element " + std::to_string(i) + " is not a finite number");
        }
        out.push_back(v.get<float>());
    }
    return out;
}

} // namespace

nlohmann::json PreprocessConfig::toJson() const {
    nlohmann::json j;
    j["version"] = kConfigVersion;
    j["channels"] = channelLabels;
    j["input_rate_hz"] = inputRateHz;
    j["target_rate_hz"] = targetRateHz;
    j["band_pass"] = {
        {"low_hz", bandPass.lowHz}, {"high_hz", bandPass.highHz}, {"order", bandPass.order}};
    j["notch_hz"] = notchHz;
    j["notch_q"] = notchQ;
    j["ica_cleaning"] = icaCleaning.size() == 0 ? nlohmann::json() : matrixJson(icaCleaning);
    j["norm_mean"] = normMean;
    j["norm_std"] = normStd;
    if (recentre.enabled) {
        j["recentre"] = {{"method", "euclidean"},
                         {"reference", matrixJson(recentre.reference)},
                         {"shrinkage", recentre.shrinkage},
                         {"prior_windows", recentre.priorWindows},
                         {"time_constant_sec", recentre.timeConstantSec},
                         {"frozen", recentre.frozen}};
    } else {
        j["recentre"] = nullptr;
    }
    return j;
}

Result<PreprocessConfig> PreprocessConfig::fromJson(const nlohmann::json& j) {
    if (!j.is_object()) {
        return fail(ErrorCode::InvalidInput, "preprocess config: not a JSON object");
    }
    PreprocessConfig c;
    if (const auto it = j.find("version"); it != j.end()) {
        if (!it->is_number_integer() || it->get<int>() != kConfigVersion) {
            return fail(ErrorCode::InvalidInput,
                        where("version") + " must be " + std::to_string(kConfigVersion));
        }
    }
    const auto ch = j.find("channels");
    if (ch == j.end() || !ch->is_array()) {
        return fail(ErrorCode::InvalidInput, where("channels") + " missing or not an array");
    }
    c.channelLabels.clear();
    for (std::size_t i = 0; i < ch->size(); ++i) {
        if (!(*ch)[i].is_string()) {
            return fail(ErrorCode::InvalidInput,
                        where("channels") + " element " + std::to_string(i) + " is not a string");
        }
        c.channelLabels.push_back((*ch)[i].get<std::string>());
    }
    auto inputRate = number(j, "input_rate_hz");
    auto targetRate = number(j, "target_rate_hz");
    if (!inputRate || !targetRate) {
        return std::unexpected(!inputRate ? inputRate.error() : targetRate.error());
    }
    c.inputRateHz = *inputRate;
    c.targetRateHz = *targetRate;
    const auto bp = j.find("band_pass");
    if (bp == j.end() || !bp->is_object()) {
        return fail(ErrorCode::InvalidInput, where("band_pass") + " missing or not an object");
    }
    auto low = number(*bp, "low_hz");
    auto high = number(*bp, "high_hz");
    auto order = number(*bp, "order");
    if (!low || !high || !order) {
        const Error e = !low ? low.error() : !high ? high.error() : order.error();
        return fail(e.code, "band_pass: " + e.detail);
    }
    c.bandPass.lowHz = *low;
    c.bandPass.highHz = *high;
    if (*order != std::floor(*order)) {
        return fail(ErrorCode::InvalidInput, where("band_pass.order") + " is not an integer");
    }
    c.bandPass.order = static_cast<int>(std::clamp(*order, -1.0, 1000.0));
    if (j.contains("notch_hz")) {
        auto v = number(j, "notch_hz");
        if (!v) {
            return std::unexpected(v.error());
        }
        c.notchHz = *v;
    }
    if (j.contains("notch_q")) {
        auto v = number(j, "notch_q");
        if (!v) {
            return std::unexpected(v.error());
        }
        c.notchQ = *v;
    }
    if (const auto it = j.find("ica_cleaning"); it != j.end() && !it->is_null()) {
        auto m = squareMatrix<Eigen::MatrixXf>(*it, "ica_cleaning");
        if (!m) {
            return std::unexpected(m.error());
        }
        c.icaCleaning = std::move(*m);
    }
    auto recentre = recentreFromJson(j);
    if (!recentre) {
        return std::unexpected(recentre.error());
    }
    c.recentre = std::move(*recentre);
    auto mean = floatArray(j, "norm_mean");
    auto sd = floatArray(j, "norm_std");
    if (!mean || !sd) {
        return std::unexpected(!mean ? mean.error() : sd.error());
    }
    c.normMean = std::move(*mean);
    c.normStd = std::move(*sd);
    if (auto v = c.validate(); !v) {
        return std::unexpected(v.error());
    }
    return c;
}

Result<void> PreprocessConfig::validate() const {
    if (channelLabels.empty()) {
        return fail(ErrorCode::InvalidInput, where("channels") + " is empty");
    }
    for (std::size_t i = 0; i < channelLabels.size(); ++i) {
        if (channelLabels[i].empty()) {
            return fail(ErrorCode::InvalidInput,
                        where("channels") + " element " + std::to_string(i) + " is empty");
        }
        // The montage picks each model channel by name: a name twice feeds one electrode
        // into two inputs and leaves another out.
        for (std::size_t k = 0; k < i; ++k) {
            if (channelLabels[k] == channelLabels[i]) {
                return fail(ErrorCode::InvalidInput, where("channels") + " element " +
                                                         std::to_string(i) + " repeats '" +
                                                         channelLabels[i] + "'");
            }
        }
    }
    if (!std::isfinite(inputRateHz) || inputRateHz < 0.0) {
        return fail(ErrorCode::InvalidInput, where("input_rate_hz") + " must be >= 0");
    }
    if (!std::isfinite(targetRateHz) || targetRateHz <= 0.0) {
        return fail(ErrorCode::InvalidInput, where("target_rate_hz") + " must be > 0");
    }
    const double nyquist = targetRateHz / 2.0;
    if (!(bandPass.lowHz > 0.0 && bandPass.lowHz < bandPass.highHz && bandPass.highHz < nyquist)) {
        return fail(ErrorCode::InvalidInput, where("band_pass") + " needs 0 < low_hz < high_hz < " +
                                                 std::to_string(nyquist) + " Hz");
    }
    if (bandPass.order < 1 || bandPass.order > 8) {
        return fail(ErrorCode::InvalidInput, where("band_pass.order") + " must be 1..8");
    }
    if (!std::isfinite(notchHz) || notchHz < 0.0 || (notchHz > 0.0 && notchHz >= nyquist)) {
        return fail(ErrorCode::InvalidInput, where("notch_hz") + " must be 0 (off) or in (0, " +
                                                 std::to_string(nyquist) + ") Hz");
    }
    if (!std::isfinite(notchQ) || notchQ <= 0.0) {
        return fail(ErrorCode::InvalidInput, where("notch_q") + " must be > 0");
    }
    const auto n = static_cast<Eigen::Index>(channelLabels.size());
    if (icaCleaning.size() != 0) {
        if (icaCleaning.rows() != n || icaCleaning.cols() != n) {
            return fail(ErrorCode::InvalidInput,
                        where("ica_cleaning") + " is " + std::to_string(icaCleaning.rows()) + "x" +
                            std::to_string(icaCleaning.cols()) + ", expected " + std::to_string(n) +
                            "x" + std::to_string(n));
        }
        if (!icaCleaning.allFinite()) {
            return fail(ErrorCode::InvalidInput, where("ica_cleaning") + " has non-finite values");
        }
    }
    if (normMean.size() != normStd.size() ||
        (!normMean.empty() && normMean.size() != channelLabels.size())) {
        return fail(ErrorCode::InvalidInput, where("norm_mean/norm_std") +
                                                 " must both be empty or have " +
                                                 std::to_string(channelLabels.size()) + " entries");
    }
    for (std::size_t i = 0; i < normStd.size(); ++i) {
        if (!std::isfinite(normMean[i])) {
            return fail(ErrorCode::InvalidInput,
                        where("norm_mean") + " element " + std::to_string(i) + " must be finite");
        }
        if (!std::isfinite(normStd[i]) || normStd[i] <= 0.0F) {
            return fail(ErrorCode::InvalidInput, where("norm_std") + " element " +
                                                     std::to_string(i) + " must be finite and > 0");
        }
    }
    if (recentre.enabled) {
        const Eigen::MatrixXd& r = recentre.reference;
        if (r.rows() != n || r.cols() != n || !r.allFinite()) {
            return fail(ErrorCode::InvalidInput, where("recentre.reference") + " must be " +
                                                     std::to_string(n) + "x" + std::to_string(n) +
                                                     " finite numbers");
        }
        const double scale = std::max(1.0, r.cwiseAbs().maxCoeff());
        if ((r - r.transpose()).cwiseAbs().maxCoeff() > 1e-6 * scale ||
            !(r.diagonal().minCoeff() > 0.0)) {
            return fail(ErrorCode::InvalidInput,
                        where("recentre.reference") + " is not a symmetric covariance");
        }
        if (!(recentre.shrinkage >= 0.0 && recentre.shrinkage <= 1.0) ||
            recentre.priorWindows < 1 || !(recentre.timeConstantSec >= 0.0)) {
            return fail(
                ErrorCode::InvalidInput,
                where("recentre") +
                    " needs shrinkage in [0, 1], prior_windows >= 1, time_constant_sec >= 0");
        }
    }
    return {};
}

} // namespace neurohand::engine::dsp
