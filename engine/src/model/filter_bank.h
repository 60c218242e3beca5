// SPDX-License-Identifier: GPL-3.0-or-later
// Loading the filter-bank extractors (features.cpp's loadFeatureExtractor dispatches here).
#pragma once

#include <neurohand/engine/model/features.h>

#include <memory>
#include <opencv2/core/mat.hpp>
#include <opencv2/core/persistence.hpp>
#include <string>

namespace neurohand::engine::model {

/// OpenCV's own Eigen bridge (opencv2/core/eigen.hpp): copies the values, CV_64F.
[[nodiscard]] cv::Mat toMat(const Eigen::MatrixXd& m);
/// Any depth to double.
[[nodiscard]] Eigen::MatrixXd fromMat(const cv::Mat& m);

/// "fbcsp" or "fb-tangent-space" from an open FileStorage; ModelInvalid naming `name`.
[[nodiscard]] Result<std::unique_ptr<FeatureExtractor>>
loadFilterBankExtractor(const cv::FileStorage& fs, const std::string& kind, int channels,
                        const std::string& name);

} // namespace neurohand::engine::model
