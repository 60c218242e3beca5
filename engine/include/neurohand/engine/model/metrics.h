// SPDX-License-Identifier: GPL-3.0-or-later
// Classification metrics with bootstrap confidence intervals, at window and trial level.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace neurohand::engine::model {

/// Confusion matrix: `counts[truth][predicted]`, classes 0..classCount-1.
struct ConfusionMatrix {
    std::vector<std::vector<std::size_t>> counts;

    [[nodiscard]] std::size_t classCount() const noexcept { return counts.size(); }
    [[nodiscard]] std::size_t total() const noexcept;
};

/// Point estimates. `f1` is the F1 of class 1 (movement); `macroF1` averages F1 over classes.
struct Metrics {
    double accuracy = 0.0;
    double f1 = 0.0;
    double macroF1 = 0.0;
    ConfusionMatrix confusion;
};

/// A value with its percentile-bootstrap 95 % interval.
struct Estimate {
    double value = 0.0;
    double low = 0.0;
    double high = 0.0;
};

/// Metrics with bootstrap confidence intervals.
struct MetricsWithCi {
    Estimate accuracy;
    Estimate f1;
    Estimate macroF1;
    ConfusionMatrix confusion;
    std::size_t n = 0; ///< number of decisions the metrics are over
};

/// Confusion matrix of `truth` vs `predicted` (same length, labels in [0, classCount)).
[[nodiscard]] ConfusionMatrix confusionMatrix(std::span<const int> truth,
                                              std::span<const int> predicted,
                                              std::size_t classCount = 2);

/// Accuracy, F1 (class 1) and macro-F1 from a confusion matrix. A class never predicted nor
/// present contributes F1 = 0 to the macro average (scikit-learn's zero_division=0).
[[nodiscard]] Metrics metricsFrom(const ConfusionMatrix& confusion);

/// Metrics with 95 % percentile-bootstrap intervals: `iterations` resamples with replacement of
/// the (truth, predicted) pairs, deterministic for `seed`. When `clusters` is not empty, whole
/// clusters (e.g. blocks of overlapping windows) are resampled instead of single decisions, which
/// keeps the interval honest when decisions are correlated.
[[nodiscard]] MetricsWithCi bootstrapMetrics(std::span<const int> truth,
                                             std::span<const int> predicted,
                                             std::span<const std::string> clusters = {},
                                             std::size_t iterations = 1000, std::uint64_t seed = 1,
                                             std::size_t classCount = 2);

/// Trial-level decisions: one per distinct key, by majority vote of the window predictions
/// (ties go to class 1), with the key's majority true label. Output in order of first appearance.
struct TrialDecisions {
    std::vector<int> truth;
    std::vector<int> predicted;
    std::vector<std::string> keys;
};
[[nodiscard]] TrialDecisions trialLevel(std::span<const int> truth, std::span<const int> predicted,
                                        std::span<const std::string> keys);

} // namespace neurohand::engine::model
