// SPDX-License-Identifier: GPL-3.0-or-later
// A labelled set of preprocessed windows as the model code sees it: independent of how the windows
// were produced (engine/src/data extracts them from recordings; tests build them synthetically).
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

namespace neurohand::engine::model {

/// Row-major feature matrix: one row per window, one column per feature.
using FeatureMatrix = Eigen::Matrix<float, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Windows with their labels and provenance. All vectors have the same length.
/// `groups[i]` identifies the block (trial) window i was cut from, unique within `files[i]`:
/// overlapping windows share a group, so grouped splits keep them on one side.
struct WindowDataset {
    std::vector<SampleMatrix> samples; ///< each channels × samples (12 × 250 for the CAE)
    std::vector<int> labels;           ///< class per window (0 rest, 1 move)
    std::vector<int> groups;           ///< block id within the file
    std::vector<std::string> files;    ///< source recording path
    std::vector<double> onsetSec;      ///< window start within the recording

    [[nodiscard]] std::size_t size() const noexcept { return samples.size(); }
    [[nodiscard]] bool empty() const noexcept { return samples.empty(); }

    /// Appends one window.
    void add(SampleMatrix window, int label, int group, std::string file, double onset);

    /// The windows at `indices`, in that order.
    [[nodiscard]] WindowDataset subset(std::span<const std::size_t> indices) const;

    /// Appends every window of `other`.
    void append(const WindowDataset& other);

    /// Number of windows per class, indexed by label (labels must be >= 0).
    [[nodiscard]] std::vector<std::size_t> classCounts() const;

    /// A key unique per (file, group): the unit that must never straddle train and test.
    [[nodiscard]] std::string blockKey(std::size_t index) const;
};

/// Labels of `dataset` at `indices`.
[[nodiscard]] std::vector<int> labelsAt(const WindowDataset& dataset,
                                        std::span<const std::size_t> indices);

} // namespace neurohand::engine::model
