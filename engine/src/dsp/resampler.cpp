// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/resampler.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>

namespace neurohand::engine::dsp {

namespace {

constexpr double kStopbandDb = 60.0;
constexpr int kMaxFactor = 10000;

/// Modified Bessel function of the first kind, order 0 (series; converges fast for β ≤ 20).
double besselI0(double x) {
    double sum = 1.0;
    double term = 1.0;
    for (int k = 1; k < 60; ++k) {
        term *= (x / (2.0 * k)) * (x / (2.0 * k));
        sum += term;
        if (term < 1e-16 * sum) {
            break;
        }
    }
    return sum;
}

Result<long long> wholeRate(double hz, const char* what) {
    if (!std::isfinite(hz) || hz <= 0.0) {
        return fail(ErrorCode::InvalidInput, std::string("resampler: ") + what + " rate " +
                                                 std::to_string(hz) + " Hz must be > 0");
    }
    const double rounded = std::round(hz);
    if (std::abs(hz - rounded) > 1e-6 || rounded > 1e7) {
        return fail(ErrorCode::InvalidInput, std::string("resampler: ") + what + " rate " +
                                                 std::to_string(hz) +
                                                 " Hz is not a whole number of Hz up to 10 MHz");
    }
    return static_cast<long long>(rounded);
}

} // namespace

Result<PolyphaseResampler> PolyphaseResampler::create(double inputRateHz, double outputRateHz,
                                                      int channelCount) {
    auto in = wholeRate(inputRateHz, "input");
    if (!in) {
        return std::unexpected(in.error());
    }
    auto out = wholeRate(outputRateHz, "output");
    if (!out) {
        return std::unexpected(out.error());
    }
    if (channelCount < 1) {
        return fail(ErrorCode::InvalidInput,
                    "resampler: channel count " + std::to_string(channelCount) + " must be >= 1");
    }
    const long long g = std::gcd(*in, *out);
    const long long up = *out / g;
    const long long down = *in / g;
    if (up > kMaxFactor || down > kMaxFactor) {
        return fail(ErrorCode::InvalidInput, "resampler: " + std::to_string(*in) + " Hz → " +
                                                 std::to_string(*out) + " Hz needs factors " +
                                                 std::to_string(up) + "/" + std::to_string(down) +
                                                 " (limit " + std::to_string(kMaxFactor) + ")");
    }
    PolyphaseResampler r;
    r.m_up = static_cast<int>(up);
    r.m_down = static_cast<int>(down);
    r.m_channels = channelCount;

    const double fsUp = static_cast<double>(*in) * static_cast<double>(up);
    const double minRate = static_cast<double>(std::min(*in, *out));
    const double cutoff = 0.45 * minRate;
    const double transition = 0.1 * minRate;
    const double beta = 0.1102 * (kStopbandDb - 8.7);
    const double wantTaps =
        std::ceil((kStopbandDb - 8.0) / (2.285 * 2.0 * std::numbers::pi * transition / fsUp)) + 1;
    const int taps = static_cast<int>(std::ceil(wantTaps / static_cast<double>(up)));
    r.m_tapsPerPhase = std::max(taps, 1);
    const int total = r.m_tapsPerPhase * r.m_up;
    const double centre = (total - 1) / 2.0;
    std::vector<double> h(static_cast<std::size_t>(total));
    const double i0Beta = besselI0(beta);
    for (int n = 0; n < total; ++n) {
        const double t = n - centre;
        const double x = 2.0 * cutoff / fsUp * t;
        const double sinc =
            t == 0.0 ? 1.0 : std::sin(std::numbers::pi * x) / (std::numbers::pi * x);
        const double ratio = total > 1 ? 2.0 * n / (total - 1) - 1.0 : 0.0;
        const double window =
            besselI0(beta * std::sqrt(std::max(0.0, 1.0 - ratio * ratio))) / i0Beta;
        h[static_cast<std::size_t>(n)] = sinc * window;
    }
    // Each phase is scaled to unit DC gain, so a constant input gives exactly that constant.
    const int p = r.m_tapsPerPhase;
    r.m_phases.assign(static_cast<std::size_t>(r.m_up) * static_cast<std::size_t>(p), 0.0F);
    for (int ph = 0; ph < r.m_up; ++ph) {
        double sum = 0.0;
        for (int i = 0; i < p; ++i) {
            sum += h[static_cast<std::size_t>(ph + i * r.m_up)];
        }
        for (int k = 0; k < p; ++k) {
            const double coef = h[static_cast<std::size_t>(ph + (p - 1 - k) * r.m_up)];
            r.m_phases[static_cast<std::size_t>(ph) * static_cast<std::size_t>(p) +
                       static_cast<std::size_t>(k)] = static_cast<float>(coef / sum);
        }
    }
    r.m_delaySec = centre / fsUp;
    r.reset();
    return r;
}

void PolyphaseResampler::reset() {
    const std::size_t keep = static_cast<std::size_t>(m_tapsPerPhase - 1);
    m_history.assign(static_cast<std::size_t>(m_channels) * keep, 0.0F);
    m_inputCount = 0;
    m_outputCount = 0;
}

std::int64_t PolyphaseResampler::outputCountFor(std::int64_t inputSamples) const noexcept {
    if (inputSamples <= 0) {
        return 0;
    }
    return (inputSamples * m_up + m_down - 1) / m_down;
}

void PolyphaseResampler::process(const SampleMatrix& in, SampleMatrix& out) {
    const Eigen::Index len = in.cols();
    const std::int64_t total = m_inputCount + len;
    const std::int64_t produce = outputCountFor(total) - m_outputCount;
    out.resize(m_channels, static_cast<Eigen::Index>(produce));
    if (len == 0) {
        return;
    }
    const std::size_t keep = static_cast<std::size_t>(m_tapsPerPhase - 1);
    const std::size_t stride = keep + static_cast<std::size_t>(len);
    // m_history holds `keep` samples per channel between calls; grow to keep + len for the work.
    if (m_work.size() < static_cast<std::size_t>(m_channels) * stride) {
        m_work.resize(static_cast<std::size_t>(m_channels) * stride);
    }
    const int p = m_tapsPerPhase;
    const int rows = std::min<int>(m_channels, static_cast<int>(in.rows()));
    for (int c = 0; c < m_channels; ++c) {
        float* buf = m_work.data() + static_cast<std::size_t>(c) * stride;
        std::copy_n(m_history.data() + static_cast<std::size_t>(c) * keep, keep, buf);
        if (c < rows) {
            std::copy_n(in.row(c).data(), len, buf + keep);
        } else {
            std::fill_n(buf + keep, len, 0.0F);
        }
        float* dst = out.row(c).data();
        for (std::int64_t j = 0; j < produce; ++j) {
            const std::int64_t u = (m_outputCount + j) * m_down;
            const std::int64_t base = u / m_up;
            const auto phase = static_cast<std::size_t>(u % m_up);
            const float* coef = m_phases.data() + phase * static_cast<std::size_t>(p);
            const float* x = buf + (base - m_inputCount);
            dst[j] = Eigen::Map<const Eigen::VectorXf>(coef, p).dot(
                Eigen::Map<const Eigen::VectorXf>(x, p));
        }
        std::copy_n(buf + len, keep, m_history.data() + static_cast<std::size_t>(c) * keep);
    }
    m_inputCount = total;
    m_outputCount += produce;
}

} // namespace neurohand::engine::dsp
