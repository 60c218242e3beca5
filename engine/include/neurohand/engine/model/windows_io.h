// SPDX-License-Identifier: GPL-3.0-or-later
// From recordings to a WindowDataset with the signal path of engine/src/dsp and engine/src/data.
#pragma once

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/dsp/preprocess_config.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <filesystem>
#include <vector>

namespace neurohand::engine::model {

/// Per-channel normalisation statistics.
struct Normalisation {
    std::vector<float> mean;
    std::vector<float> std;
};

/// Reads each file, runs the Preprocessor over it (config without its normalisation, so that the
/// artifact gate sees µV), cuts labelled windows, re-centres them when config.recentre.enabled
/// (each file by its own unlabelled reference, recordingReference() with options' window,
/// skipStartSec and gate, and config.recentre.shrinkage) and — when `config` carries
/// normalisation — normalises them afterwards ((x − mean) / std, applied here after gating).
/// `references`, when given, receives each file's reference in file order (empty matrices when
/// re-centring is off). Errors name the file: unreadable, montage channels missing, a file with
/// no window of some class of the rule (InvalidInput "…: no 'move' windows for rule eegmmidb").
[[nodiscard]] Result<WindowDataset>
loadLabelledWindows(const std::vector<std::filesystem::path>& files, const data::LabelRule& rule,
                    const dsp::PreprocessConfig& config, const data::WindowOptions& options,
                    bool requireBothClasses = true,
                    std::vector<Eigen::MatrixXd>* references = nullptr);

/// The start reference a bundle stores for the online decoder: the arithmetic mean of its
/// training recordings' references (each already shrunk).
[[nodiscard]] Eigen::MatrixXd pooledReference(const std::vector<Eigen::MatrixXd>& references);

/// Mean and standard deviation per channel over every sample of the windows at `indices`
/// (std floored at 1e-6).
[[nodiscard]] Normalisation computeNormalisation(const WindowDataset& dataset,
                                                 const std::vector<std::size_t>& indices);

/// Applies (x − mean) / std to every window in place.
void normalise(WindowDataset& dataset, const Normalisation& norm);

} // namespace neurohand::engine::model
