// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/ica.h"

#include "neurohand/engine/dsp/iir_filter.h"
#include "neurohand/engine/dsp/montage.h"
#include "neurohand/engine/dsp/spectrum.h"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numeric>
#include <random>

namespace neurohand::engine::dsp {

namespace {

constexpr double kMinFitSeconds = 20.0;
constexpr double kRankTolerance = 1e-9;

using MatrixXd = Eigen::MatrixXd;

std::string fmt(const char* format, double a, double b = 0.0, double c = 0.0) {
    char buf[160];
    std::snprintf(buf, sizeof buf, format, a, b, c);
    return buf;
}

bool isFrontal(const std::string& label) {
    const std::string c = canonicalLabel(label);
    if (c.starts_with("FP") || c.starts_with("AF")) {
        return true;
    }
    return c.starts_with("F") && !c.starts_with("FC") && !c.starts_with("FT");
}

/// (W Wᵀ)^(-1/2) W: rows orthonormal, the closest such matrix to W.
MatrixXd symmetricDecorrelation(const MatrixXd& w) {
    const Eigen::SelfAdjointEigenSolver<MatrixXd> eig(w * w.transpose());
    const Eigen::VectorXd inv = eig.eigenvalues().cwiseMax(1e-300).cwiseSqrt().cwiseInverse();
    return eig.eigenvectors() * inv.asDiagonal() * eig.eigenvectors().transpose() * w;
}

double slope(const Psd& psd, double lowHz, double highHz) {
    double sx = 0;
    double sy = 0;
    double sxx = 0;
    double sxy = 0;
    int n = 0;
    for (std::size_t i = 0; i < psd.frequencyHz.size(); ++i) {
        const double f = psd.frequencyHz[i];
        if (f < lowHz || f > highHz || psd.power[i] <= 0.0) {
            continue;
        }
        const double x = std::log10(f);
        const double y = std::log10(psd.power[i]);
        sx += x;
        sy += y;
        sxx += x * x;
        sxy += x * y;
        ++n;
    }
    const double den = n * sxx - sx * sx;
    return n >= 2 && den > 0.0 ? (n * sxy - sx * sy) / den : 0.0;
}

double maxAutocorrelation(const Eigen::VectorXd& s, double rate, double fromSec, double toSec) {
    const auto n = s.size();
    const double energy = s.squaredNorm();
    if (energy <= 0.0) {
        return 0.0;
    }
    const auto from = static_cast<Eigen::Index>(fromSec * rate);
    const auto to = std::min<Eigen::Index>(static_cast<Eigen::Index>(toSec * rate), n - 1);
    double best = 0.0;
    for (Eigen::Index lag = from; lag <= to; ++lag) {
        const double r = s.head(n - lag).dot(s.tail(n - lag)) / energy * static_cast<double>(n) /
                         static_cast<double>(n - lag);
        best = std::max(best, r);
    }
    return best;
}

} // namespace

const char* toString(ComponentKind kind) noexcept {
    switch (kind) {
    case ComponentKind::Brain:
        return "brain";
    case ComponentKind::Eye:
        return "eye";
    case ComponentKind::Muscle:
        return "muscle";
    case ComponentKind::Cardiac:
        return "cardiac";
    case ComponentKind::FlatOrNoisy:
        return "flat-or-noisy";
    }
    return "brain";
}

std::vector<int> IcaModel::artifactComponents() const {
    std::vector<int> out;
    for (std::size_t i = 0; i < components.size(); ++i) {
        if (components[i].kind != ComponentKind::Brain) {
            out.push_back(static_cast<int>(i));
        }
    }
    return out;
}

Eigen::MatrixXf IcaModel::cleaningMatrix(const std::vector<int>& removed) const {
    const auto channels = mixing.rows();
    Eigen::MatrixXd c = Eigen::MatrixXd::Identity(channels, channels);
    for (const int i : removed) {
        if (i >= 0 && i < mixing.cols()) {
            c -= mixing.col(i).cast<double>() * unmixing.row(i).cast<double>();
        }
    }
    return c.cast<float>();
}

Eigen::MatrixXf IcaModel::cleaningMatrix() const {
    return cleaningMatrix(artifactComponents());
}

Result<IcaModel> fitIca(const SampleMatrix& data, const std::vector<std::string>& channelLabels,
                        double sampleRateHz, const IcaOptions& options) {
    const Eigen::Index k = data.rows();
    if (k < 2) {
        return fail(ErrorCode::InvalidInput, "ICA: needs at least 2 channels");
    }
    if (static_cast<Eigen::Index>(channelLabels.size()) != k) {
        return fail(ErrorCode::InvalidInput, "ICA: channel labels do not match the data rows");
    }
    if (!std::isfinite(sampleRateHz) || sampleRateHz <= 0.0) {
        return fail(ErrorCode::InvalidInput, "ICA: sample rate must be > 0");
    }
    if (static_cast<double>(data.cols()) < kMinFitSeconds * sampleRateHz) {
        return fail(ErrorCode::InvalidInput,
                    "ICA: needs at least 20 s of data, got " +
                        std::to_string(static_cast<double>(data.cols()) / sampleRateHz) + " s");
    }
    if (!data.allFinite()) {
        return fail(ErrorCode::InvalidInput, "ICA: data contain NaN or Inf");
    }
    const double high = std::min(options.fitHighHz, 0.45 * sampleRateHz);
    auto band = designButterworthBandPass(options.fitLowHz, high, 2, sampleRateHz);
    if (!band) {
        return std::unexpected(band.error());
    }
    const SampleMatrix filtered = filtfiltZeroPhase(*band, data);
    const MatrixXd full = filtered.cast<double>();
    const Eigen::VectorXd mean = full.rowwise().mean();
    const MatrixXd centred = full.colwise() - mean;

    const int step = std::max(options.decimate, 1);
    const Eigen::Index n = (centred.cols() + step - 1) / step;
    MatrixXd x(k, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        x.col(i) = centred.col(i * step);
    }
    const MatrixXd cov = x * x.transpose() / static_cast<double>(n);
    const Eigen::SelfAdjointEigenSolver<MatrixXd> pca(cov);
    const Eigen::VectorXd ev = pca.eigenvalues();
    if (ev.minCoeff() <= kRankTolerance * ev.maxCoeff()) {
        return fail(ErrorCode::InvalidInput,
                    "ICA: data are rank-deficient (a channel is flat or a combination of others; "
                    "smallest/largest covariance eigenvalue " +
                        fmt("%.3g", ev.minCoeff() / ev.maxCoeff()) + ")");
    }
    const MatrixXd whitening =
        ev.cwiseSqrt().cwiseInverse().asDiagonal() * pca.eigenvectors().transpose();
    const MatrixXd dewhitening = pca.eigenvectors() * ev.cwiseSqrt().asDiagonal();
    const MatrixXd z = whitening * x;

    std::mt19937 rng(options.seed);
    std::normal_distribution<double> normal(0.0, 1.0);
    MatrixXd w(k, k);
    for (Eigen::Index r = 0; r < k; ++r) {
        for (Eigen::Index c = 0; c < k; ++c) {
            w(r, c) = normal(rng);
        }
    }
    w = symmetricDecorrelation(w);
    IcaModel model;
    MatrixXd g(k, n);
    for (int it = 1; it <= options.maxIterations; ++it) {
        const MatrixXd y = w * z;
        g = y.array().tanh().matrix();
        const Eigen::VectorXd gPrimeMean = (1.0 - g.array().square()).matrix().rowwise().mean();
        MatrixXd wNew = g * z.transpose() / static_cast<double>(n) - gPrimeMean.asDiagonal() * w;
        wNew = symmetricDecorrelation(wNew);
        const double lim =
            (1.0 - (wNew * w.transpose()).diagonal().cwiseAbs().array()).abs().maxCoeff();
        w = wNew;
        model.iterations = it;
        if (lim < options.tolerance) {
            model.converged = true;
            break;
        }
    }
    const MatrixXd unmixing = w * whitening;
    const MatrixXd mixing = dewhitening * w.transpose();

    // Features on the full-rate band-passed sources.
    const MatrixXd sources = unmixing * centred;
    std::vector<IcaComponent> comps(static_cast<std::size_t>(k));
    std::vector<double> backVariance(static_cast<std::size_t>(k));
    double totalVariance = 0.0;
    for (Eigen::Index i = 0; i < k; ++i) {
        const double var = sources.row(i).squaredNorm() / static_cast<double>(sources.cols());
        backVariance[static_cast<std::size_t>(i)] = mixing.col(i).squaredNorm() * var;
        totalVariance += backVariance[static_cast<std::size_t>(i)];
    }
    auto segment = static_cast<std::size_t>(2.0 * sampleRateHz);
    for (Eigen::Index i = 0; i < k; ++i) {
        IcaComponent& c = comps[static_cast<std::size_t>(i)];
        c.topography = mixing.col(i).cast<float>();
        const Eigen::VectorXd a2 = mixing.col(i).array().square();
        double frontal = 0.0;
        for (Eigen::Index ch = 0; ch < k; ++ch) {
            if (isFrontal(channelLabels[static_cast<std::size_t>(ch)])) {
                frontal += a2(ch);
            }
        }
        c.frontalShare = frontal / a2.sum();
        c.maxChannelShare = a2.maxCoeff() / a2.sum();
        c.varianceShare = backVariance[static_cast<std::size_t>(i)] / totalVariance;
        const Eigen::RowVectorXf s = sources.row(i).cast<float>();
        const Psd psd =
            welchPsd(s.data(), static_cast<std::size_t>(s.size()), sampleRateHz, segment);
        const double broad = psd.bandPower(1.0, high);
        c.lowFraction = broad > 0 ? psd.bandPower(1.0, 4.0) / broad : 0.0;
        c.highFraction = broad > 0 ? psd.bandPower(20.0, high) / broad : 0.0;
        c.highSlope = slope(psd, 20.0, high);
        const Eigen::VectorXd sd = sources.row(i).transpose();
        const double var = sd.squaredNorm() / static_cast<double>(sd.size());
        const double m4 = sd.array().pow(4).mean();
        c.kurtosis = var > 0 ? m4 / (var * var) - 3.0 : 0.0;
        // Cardiac periodicity on a 1 s-scale: autocorrelation of the rectified source, so QRS
        // spikes (either polarity) add up.
        Eigen::VectorXd envelope = sd.cwiseAbs();
        envelope.array() -= envelope.mean();
        c.cardiacAutocorr = maxAutocorrelation(envelope, sampleRateHz, 0.5, 1.5);

        if (c.varianceShare < options.flatMaxVarianceShare) {
            c.kind = ComponentKind::FlatOrNoisy;
            c.reason = fmt("flat: variance share %.2g below %.2g", c.varianceShare,
                           options.flatMaxVarianceShare);
        } else if (c.kurtosis > options.noisyMinKurtosis) {
            c.kind = ComponentKind::FlatOrNoisy;
            c.reason =
                fmt("noisy: excess kurtosis %.1f above %.1f", c.kurtosis, options.noisyMinKurtosis);
        } else if (c.maxChannelShare >= options.singleChannelShare) {
            c.kind = ComponentKind::FlatOrNoisy;
            Eigen::Index top = 0;
            a2.maxCoeff(&top);
            c.reason = "noisy: channel " + channelLabels[static_cast<std::size_t>(top)] +
                       fmt(" holds %.2f of the topography (limit %.2f)", c.maxChannelShare,
                           options.singleChannelShare);
        } else if (c.frontalShare >= options.eyeMinFrontalShare &&
                   c.lowFraction >= options.eyeMinLowFraction) {
            c.kind = ComponentKind::Eye;
            c.reason = fmt("eye: frontal share %.2f, power below 4 Hz %.2f of 1-45 Hz, "
                           "variance share %.3f",
                           c.frontalShare, c.lowFraction, c.varianceShare);
        } else if (c.cardiacAutocorr >= options.cardiacMinAutocorr &&
                   c.kurtosis >= options.cardiacMinKurtosis) {
            c.kind = ComponentKind::Cardiac;
            c.reason = fmt("cardiac: autocorrelation %.2f at 0.5-1.5 s, excess kurtosis %.1f",
                           c.cardiacAutocorr, c.kurtosis);
        } else if (c.highSlope >= options.muscleMinSlope &&
                   c.highFraction >= options.muscleMinHighFraction) {
            c.kind = ComponentKind::Muscle;
            c.reason = fmt("muscle: 20-45 Hz slope %.2f, power above 20 Hz %.2f of 1-45 Hz",
                           c.highSlope, c.highFraction);
        } else {
            c.kind = ComponentKind::Brain;
            c.reason = fmt("brain: frontal share %.2f, low fraction %.2f, 20-45 Hz slope %.2f",
                           c.frontalShare, c.lowFraction, c.highSlope);
        }
    }
    std::vector<int> order(static_cast<std::size_t>(k));
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
        return comps[static_cast<std::size_t>(a)].varianceShare >
               comps[static_cast<std::size_t>(b)].varianceShare;
    });
    model.channelLabels = channelLabels;
    model.channelMean = mean.cast<float>();
    model.unmixing.resize(k, k);
    model.mixing.resize(k, k);
    for (Eigen::Index j = 0; j < k; ++j) {
        const int src = order[static_cast<std::size_t>(j)];
        model.unmixing.row(j) = unmixing.row(src).cast<float>();
        model.mixing.col(j) = mixing.col(src).cast<float>();
        model.components.push_back(std::move(comps[static_cast<std::size_t>(src)]));
    }
    return model;
}

} // namespace neurohand::engine::dsp
