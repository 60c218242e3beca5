// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/spectrum.h"

#include <cmath>
#include <complex>
#include <numbers>

namespace neurohand::engine::dsp {

namespace {

void fft(std::vector<std::complex<double>>& a) {
    const std::size_t n = a.size();
    for (std::size_t i = 1, j = 0; i < n; ++i) {
        std::size_t bit = n >> 1U;
        for (; (j & bit) != 0U; bit >>= 1U) {
            j ^= bit;
        }
        j ^= bit;
        if (i < j) {
            std::swap(a[i], a[j]);
        }
    }
    for (std::size_t len = 2; len <= n; len <<= 1U) {
        const double angle = -2.0 * std::numbers::pi / static_cast<double>(len);
        const std::complex<double> wl(std::cos(angle), std::sin(angle));
        for (std::size_t i = 0; i < n; i += len) {
            std::complex<double> w(1.0, 0.0);
            for (std::size_t k = 0; k < len / 2; ++k) {
                const auto u = a[i + k];
                const auto v = a[i + k + len / 2] * w;
                a[i + k] = u + v;
                a[i + k + len / 2] = u - v;
                w *= wl;
            }
        }
    }
}

} // namespace

double Psd::bandPower(double lowHz, double highHz) const {
    if (frequencyHz.size() < 2) {
        return 0.0;
    }
    const double df = frequencyHz[1] - frequencyHz[0];
    double sum = 0.0;
    for (std::size_t i = 0; i < frequencyHz.size(); ++i) {
        if (frequencyHz[i] >= lowHz && frequencyHz[i] < highHz) {
            sum += power[i];
        }
    }
    return sum * df;
}

Psd welchPsd(const float* samples, std::size_t count, double sampleRateHz,
             std::size_t segmentLength) {
    std::size_t len = 8;
    while (len < segmentLength) {
        len <<= 1U;
    }
    std::vector<double> window(len);
    double windowPower = 0.0;
    for (std::size_t i = 0; i < len; ++i) {
        window[i] = 0.5 - 0.5 * std::cos(2.0 * std::numbers::pi * static_cast<double>(i) /
                                         static_cast<double>(len));
        windowPower += window[i] * window[i];
    }
    Psd psd;
    const std::size_t bins = len / 2 + 1;
    psd.frequencyHz.resize(bins);
    psd.power.assign(bins, 0.0);
    for (std::size_t k = 0; k < bins; ++k) {
        psd.frequencyHz[k] = static_cast<double>(k) * sampleRateHz / static_cast<double>(len);
    }
    std::vector<std::complex<double>> buf(len);
    std::size_t segments = 0;
    const std::size_t hop = len / 2;
    for (std::size_t start = 0; start == 0 || start + len <= count; start += hop) {
        double mean = 0.0;
        const std::size_t avail = std::min(len, count - std::min(start, count));
        for (std::size_t i = 0; i < avail; ++i) {
            mean += samples[start + i];
        }
        mean = avail > 0 ? mean / static_cast<double>(avail) : 0.0;
        for (std::size_t i = 0; i < len; ++i) {
            const double x = i < avail ? samples[start + i] - mean : 0.0;
            buf[i] = {x * window[i], 0.0};
        }
        fft(buf);
        for (std::size_t k = 0; k < bins; ++k) {
            const double scale = (k == 0 || k == len / 2) ? 1.0 : 2.0;
            psd.power[k] += scale * std::norm(buf[k]) / (sampleRateHz * windowPower);
        }
        ++segments;
        if (count < len) {
            break;
        }
    }
    for (double& p : psd.power) {
        p /= static_cast<double>(std::max<std::size_t>(segments, 1));
    }
    return psd;
}

Psd welchPsd(const Eigen::Ref<const Eigen::RowVectorXf>& row, double sampleRateHz,
             std::size_t segmentLength) {
    const Eigen::RowVectorXf copy = row;
    return welchPsd(copy.data(), static_cast<std::size_t>(copy.size()), sampleRateHz,
                    segmentLength);
}

} // namespace neurohand::engine::dsp
