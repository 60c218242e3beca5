// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/iir_filter.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>

namespace neurohand::engine::dsp {

namespace {

using Complex = std::complex<double>;

constexpr int kMaxOrder = 8;

std::string num(double v) {
    std::string s = std::to_string(v);
    while (s.size() > 1 && s.back() == '0') {
        s.pop_back();
    }
    if (!s.empty() && s.back() == '.') {
        s.pop_back();
    }
    return s;
}

Result<void> checkRate(double sampleRateHz) {
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0.0) {
        return fail(ErrorCode::InvalidInput,
                    "filter design: sample rate " + num(sampleRateHz) + " Hz must be > 0");
    }
    return {};
}

Result<void> checkOrder(int order) {
    if (order < 1 || order > kMaxOrder) {
        return fail(ErrorCode::InvalidInput, "filter design: order " + std::to_string(order) +
                                                 " outside 1.." + std::to_string(kMaxOrder));
    }
    return {};
}

Result<void> checkEdge(double hz, double sampleRateHz, const char* what) {
    if (!std::isfinite(hz) || hz <= 0.0 || hz >= sampleRateHz / 2.0) {
        return fail(ErrorCode::InvalidInput, std::string("filter design: ") + what + " " + num(hz) +
                                                 " Hz outside (0, " + num(sampleRateHz / 2.0) +
                                                 ") Hz");
    }
    return {};
}

/// Analog Butterworth prototype poles (cutoff 1 rad/s), left half plane.
std::vector<Complex> prototypePoles(int order) {
    std::vector<Complex> poles;
    for (int k = 0; k < order; ++k) {
        const double theta =
            std::numbers::pi * (2.0 * k + order + 1) / (2.0 * static_cast<double>(order));
        poles.emplace_back(std::cos(theta), std::sin(theta));
    }
    return poles;
}

Complex bilinear(Complex s, double fs) {
    return (2.0 * fs + s) / (2.0 * fs - s);
}

double prewarp(double hz, double fs) {
    return 2.0 * fs * std::tan(std::numbers::pi * hz / fs);
}

/// Builds biquads from digital poles (closed under conjugation) and real zeros, then scales the
/// cascade to unit gain at `refHz`.
SosCascade fromZpk(const std::vector<double>& zeros, std::vector<Complex> poles, double refHz,
                   double fs) {
    constexpr double kImagEps = 1e-10;
    std::vector<Complex> upper;
    std::vector<double> reals;
    for (const Complex& p : poles) {
        if (std::abs(p.imag()) <= kImagEps) {
            reals.push_back(p.real());
        } else if (p.imag() > 0.0) {
            upper.push_back(p);
        }
    }
    SosCascade cascade;
    std::size_t zi = 0;
    const auto nextZero = [&]() -> std::optional<double> {
        if (zi < zeros.size()) {
            return zeros[zi++];
        }
        return std::nullopt;
    };
    const auto setNumerator = [&](Biquad& b, int count) {
        const auto z1 = nextZero();
        const auto z2 = count > 1 ? nextZero() : std::nullopt;
        b.b0 = 1.0;
        b.b1 = 0.0;
        b.b2 = 0.0;
        if (z1 && z2) {
            b.b1 = -(*z1 + *z2);
            b.b2 = *z1 * *z2;
        } else if (z1) {
            b.b1 = -*z1;
        }
    };
    for (const Complex& p : upper) {
        Biquad b;
        b.a1 = -2.0 * p.real();
        b.a2 = std::norm(p);
        setNumerator(b, 2);
        cascade.sections.push_back(b);
    }
    std::sort(reals.begin(), reals.end());
    for (std::size_t i = 0; i < reals.size(); i += 2) {
        Biquad b;
        if (i + 1 < reals.size()) {
            b.a1 = -(reals[i] + reals[i + 1]);
            b.a2 = reals[i] * reals[i + 1];
            setNumerator(b, 2);
        } else {
            b.a1 = -reals[i];
            setNumerator(b, 1);
        }
        cascade.sections.push_back(b);
    }
    const double g = std::abs(cascade.response(refHz, fs));
    if (g > 0.0 && std::isfinite(g) && !cascade.sections.empty()) {
        const double perSection = std::pow(g, -1.0 / static_cast<double>(cascade.sections.size()));
        for (Biquad& b : cascade.sections) {
            b.b0 *= perSection;
            b.b1 *= perSection;
            b.b2 *= perSection;
        }
    }
    return cascade;
}

} // namespace

Complex SosCascade::response(double frequencyHz, double sampleRateHz) const {
    const double w = 2.0 * std::numbers::pi * frequencyHz / sampleRateHz;
    const Complex z1 = std::polar(1.0, -w);
    const Complex z2 = z1 * z1;
    Complex h = 1.0;
    for (const Biquad& b : sections) {
        h *= (b.b0 + b.b1 * z1 + b.b2 * z2) / (1.0 + b.a1 * z1 + b.a2 * z2);
    }
    return h;
}

double SosCascade::gainDb(double frequencyHz, double sampleRateHz) const {
    return 20.0 * std::log10(std::max(std::abs(response(frequencyHz, sampleRateHz)), 1e-300));
}

Result<SosCascade> designButterworthBandPass(double lowHz, double highHz, int order,
                                             double sampleRateHz) {
    if (auto r = checkRate(sampleRateHz); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkOrder(order); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkEdge(lowHz, sampleRateHz, "low edge"); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkEdge(highHz, sampleRateHz, "high edge"); !r) {
        return std::unexpected(r.error());
    }
    if (lowHz >= highHz) {
        return fail(ErrorCode::InvalidInput, "filter design: low edge " + num(lowHz) +
                                                 " Hz not below high edge " + num(highHz) + " Hz");
    }
    const double w1 = prewarp(lowHz, sampleRateHz);
    const double w2 = prewarp(highHz, sampleRateHz);
    const double w0 = std::sqrt(w1 * w2);
    const double bw = w2 - w1;
    std::vector<Complex> poles;
    for (const Complex& p : prototypePoles(order)) {
        const Complex half = p * bw / 2.0;
        const Complex root = std::sqrt(half * half - w0 * w0);
        poles.push_back(bilinear(half + root, sampleRateHz));
        poles.push_back(bilinear(half - root, sampleRateHz));
    }
    std::vector<double> zeros;
    for (int k = 0; k < order; ++k) {
        zeros.push_back(1.0);
        zeros.push_back(-1.0);
    }
    const double centreHz = sampleRateHz / std::numbers::pi * std::atan(w0 / (2.0 * sampleRateHz));
    return fromZpk(zeros, poles, centreHz, sampleRateHz);
}

Result<SosCascade> designButterworthLowPass(double cutoffHz, int order, double sampleRateHz) {
    if (auto r = checkRate(sampleRateHz); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkOrder(order); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkEdge(cutoffHz, sampleRateHz, "cutoff"); !r) {
        return std::unexpected(r.error());
    }
    const double wc = prewarp(cutoffHz, sampleRateHz);
    std::vector<Complex> poles;
    for (const Complex& p : prototypePoles(order)) {
        poles.push_back(bilinear(p * wc, sampleRateHz));
    }
    return fromZpk(std::vector<double>(static_cast<std::size_t>(order), -1.0), poles, 0.0,
                   sampleRateHz);
}

Result<SosCascade> designButterworthHighPass(double cutoffHz, int order, double sampleRateHz) {
    if (auto r = checkRate(sampleRateHz); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkOrder(order); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkEdge(cutoffHz, sampleRateHz, "cutoff"); !r) {
        return std::unexpected(r.error());
    }
    const double wc = prewarp(cutoffHz, sampleRateHz);
    std::vector<Complex> poles;
    for (const Complex& p : prototypePoles(order)) {
        poles.push_back(bilinear(wc / p, sampleRateHz));
    }
    return fromZpk(std::vector<double>(static_cast<std::size_t>(order), 1.0), poles,
                   sampleRateHz / 2.0, sampleRateHz);
}

Result<SosCascade> designNotch(double centreHz, double q, double sampleRateHz) {
    if (auto r = checkRate(sampleRateHz); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = checkEdge(centreHz, sampleRateHz, "notch centre"); !r) {
        return std::unexpected(r.error());
    }
    if (!std::isfinite(q) || q <= 0.0) {
        return fail(ErrorCode::InvalidInput, "filter design: notch Q " + num(q) + " must be > 0");
    }
    const double w0 = 2.0 * std::numbers::pi * centreHz / sampleRateHz;
    const double alpha = std::sin(w0) / (2.0 * q);
    const double a0 = 1.0 + alpha;
    Biquad b;
    b.b0 = 1.0 / a0;
    b.b1 = -2.0 * std::cos(w0) / a0;
    b.b2 = 1.0 / a0;
    b.a1 = -2.0 * std::cos(w0) / a0;
    b.a2 = (1.0 - alpha) / a0;
    return SosCascade{{b}};
}

SosFilter::SosFilter(SosCascade cascade, int channelCount)
    : m_cascade(std::move(cascade))
    , m_channels(std::max(channelCount, 0))
    , m_state(static_cast<std::size_t>(m_channels) * m_cascade.sections.size() * 2, 0.0) {}

void SosFilter::processChannel(int channel, float* samples, Eigen::Index count) {
    double* state =
        m_state.data() + static_cast<std::size_t>(channel) * m_cascade.sections.size() * 2;
    for (const Biquad& b : m_cascade.sections) {
        double s1 = state[0];
        double s2 = state[1];
        for (Eigen::Index n = 0; n < count; ++n) {
            const double x = samples[n];
            const double y = b.b0 * x + s1;
            s1 = b.b1 * x - b.a1 * y + s2;
            s2 = b.b2 * x - b.a2 * y;
            samples[n] = static_cast<float>(y);
        }
        state[0] = s1;
        state[1] = s2;
        state += 2;
    }
}

void SosFilter::process(SampleMatrix& block) {
    const int rows = std::min(static_cast<int>(block.rows()), m_channels);
    for (int c = 0; c < rows; ++c) {
        processChannel(c, block.row(c).data(), block.cols());
    }
}

void SosFilter::reset() {
    std::fill(m_state.begin(), m_state.end(), 0.0);
}

SampleMatrix filtfiltZeroPhase(const SosCascade& cascade, const SampleMatrix& in) {
    SampleMatrix out(in.rows(), in.cols());
    const Eigen::Index n = in.cols();
    if (n == 0) {
        return out;
    }
    const Eigen::Index pad = std::min<Eigen::Index>(
        3 * (2 * static_cast<Eigen::Index>(cascade.sections.size()) + 1), n - 1);
    std::vector<float> buf(static_cast<std::size_t>(n + 2 * pad));
    for (Eigen::Index r = 0; r < in.rows(); ++r) {
        const auto x = in.row(r);
        const float first = x(0);
        const float last = x(n - 1);
        for (Eigen::Index i = 0; i < pad; ++i) {
            buf[static_cast<std::size_t>(i)] = 2.0F * first - x(pad - i);
            buf[static_cast<std::size_t>(pad + n + i)] = 2.0F * last - x(n - 2 - i);
        }
        for (Eigen::Index i = 0; i < n; ++i) {
            buf[static_cast<std::size_t>(pad + i)] = x(i);
        }
        SosFilter f(cascade, 1);
        f.processChannel(0, buf.data(), static_cast<Eigen::Index>(buf.size()));
        std::reverse(buf.begin(), buf.end());
        f.reset();
        f.processChannel(0, buf.data(), static_cast<Eigen::Index>(buf.size()));
        std::reverse(buf.begin(), buf.end());
        for (Eigen::Index i = 0; i < n; ++i) {
            out(r, i) = buf[static_cast<std::size_t>(pad + i)];
        }
    }
    return out;
}

} // namespace neurohand::engine::dsp
