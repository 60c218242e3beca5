// SPDX-License-Identifier: GPL-3.0-or-later
#include "random.h"

#include <neurohand/engine/model/metrics.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace neurohand::engine::model {

std::size_t ConfusionMatrix::total() const noexcept {
    std::size_t sum = 0;
    for (const auto& row : counts) {
        sum = std::accumulate(row.begin(), row.end(), sum);
    }
    return sum;
}

ConfusionMatrix confusionMatrix(std::span<const int> truth, std::span<const int> predicted,
                                std::size_t classCount) {
    ConfusionMatrix cm;
    cm.counts.assign(classCount, std::vector<std::size_t>(classCount, 0));
    const std::size_t n = std::min(truth.size(), predicted.size());
    for (std::size_t i = 0; i < n; ++i) {
        const auto t = static_cast<std::size_t>(truth[i]);
        const auto p = static_cast<std::size_t>(predicted[i]);
        if (t < classCount && p < classCount) {
            ++cm.counts[t][p];
        }
    }
    return cm;
}

namespace {

double f1Of(const ConfusionMatrix& cm, std::size_t k) {
    const std::size_t tp = cm.counts[k][k];
    std::size_t predictedK = 0;
    std::size_t actualK = 0;
    for (std::size_t j = 0; j < cm.classCount(); ++j) {
        predictedK += cm.counts[j][k];
        actualK += cm.counts[k][j];
    }
    const std::size_t denominator = predictedK + actualK;
    return denominator == 0 ? 0.0
                            : 2.0 * static_cast<double>(tp) / static_cast<double>(denominator);
}

double percentile(std::vector<double> values, double q) {
    if (values.empty()) {
        return 0.0;
    }
    std::sort(values.begin(), values.end());
    // Linear interpolation between closest ranks (NumPy's default).
    const double pos = q * static_cast<double>(values.size() - 1);
    const auto lo = static_cast<std::size_t>(std::floor(pos));
    const std::size_t hi = std::min(lo + 1, values.size() - 1);
    const double frac = pos - static_cast<double>(lo);
    return values[lo] * (1.0 - frac) + values[hi] * frac;
}

} // namespace

Metrics metricsFrom(const ConfusionMatrix& confusion) {
    Metrics m;
    m.confusion = confusion;
    const std::size_t total = confusion.total();
    if (total == 0 || confusion.classCount() == 0) {
        return m;
    }
    std::size_t correct = 0;
    double f1Sum = 0.0;
    for (std::size_t k = 0; k < confusion.classCount(); ++k) {
        correct += confusion.counts[k][k];
        f1Sum += f1Of(confusion, k);
    }
    m.accuracy = static_cast<double>(correct) / static_cast<double>(total);
    m.f1 = confusion.classCount() > 1 ? f1Of(confusion, 1) : 0.0;
    m.macroF1 = f1Sum / static_cast<double>(confusion.classCount());
    return m;
}

MetricsWithCi bootstrapMetrics(std::span<const int> truth, std::span<const int> predicted,
                               std::span<const std::string> clusters, std::size_t iterations,
                               std::uint64_t seed, std::size_t classCount) {
    MetricsWithCi out;
    const std::size_t n = std::min(truth.size(), predicted.size());
    out.n = n;
    const ConfusionMatrix full = confusionMatrix(truth, predicted, classCount);
    const Metrics point = metricsFrom(full);
    out.confusion = full;
    out.accuracy.value = point.accuracy;
    out.f1.value = point.f1;
    out.macroF1.value = point.macroF1;
    if (n == 0 || iterations == 0) {
        return out;
    }
    // Resampling units: single decisions, or clusters of decisions.
    std::vector<std::vector<std::size_t>> units;
    if (clusters.size() == n) {
        std::map<std::string, std::size_t> index;
        for (std::size_t i = 0; i < n; ++i) {
            const auto [it, inserted] = index.try_emplace(clusters[i], units.size());
            if (inserted) {
                units.emplace_back();
            }
            units[it->second].push_back(i);
        }
    } else {
        units.resize(n);
        for (std::size_t i = 0; i < n; ++i) {
            units[i] = {i};
        }
    }
    detail::SplitMix64 rng(seed);
    std::vector<double> acc;
    std::vector<double> f1;
    std::vector<double> macro;
    acc.reserve(iterations);
    f1.reserve(iterations);
    macro.reserve(iterations);
    ConfusionMatrix cm;
    for (std::size_t it = 0; it < iterations; ++it) {
        cm.counts.assign(classCount, std::vector<std::size_t>(classCount, 0));
        for (std::size_t u = 0; u < units.size(); ++u) {
            for (const std::size_t i : units[rng.below(units.size())]) {
                const auto t = static_cast<std::size_t>(truth[i]);
                const auto p = static_cast<std::size_t>(predicted[i]);
                if (t < classCount && p < classCount) {
                    ++cm.counts[t][p];
                }
            }
        }
        const Metrics m = metricsFrom(cm);
        acc.push_back(m.accuracy);
        f1.push_back(m.f1);
        macro.push_back(m.macroF1);
    }
    out.accuracy.low = percentile(acc, 0.025);
    out.accuracy.high = percentile(acc, 0.975);
    out.f1.low = percentile(f1, 0.025);
    out.f1.high = percentile(f1, 0.975);
    out.macroF1.low = percentile(macro, 0.025);
    out.macroF1.high = percentile(macro, 0.975);
    return out;
}

TrialDecisions trialLevel(std::span<const int> truth, std::span<const int> predicted,
                          std::span<const std::string> keys) {
    struct Votes {
        std::size_t truthOnes = 0;
        std::size_t predictedOnes = 0;
        std::size_t count = 0;
    };
    std::vector<std::string> order;
    std::map<std::string, Votes> votes;
    const std::size_t n = std::min({truth.size(), predicted.size(), keys.size()});
    for (std::size_t i = 0; i < n; ++i) {
        auto [it, inserted] = votes.try_emplace(keys[i]);
        if (inserted) {
            order.push_back(keys[i]);
        }
        it->second.truthOnes += truth[i] == 1 ? 1U : 0U;
        it->second.predictedOnes += predicted[i] == 1 ? 1U : 0U;
        ++it->second.count;
    }
    TrialDecisions out;
    for (const auto& key : order) {
        const Votes& v = votes[key];
        out.keys.push_back(key);
        out.truth.push_back(2 * v.truthOnes >= v.count ? 1 : 0);
        out.predicted.push_back(2 * v.predictedOnes >= v.count ? 1 : 0);
    }
    return out;
}

} // namespace neurohand::engine::model
