// SPDX-License-Identifier: GPL-3.0-or-later
// The CAE encoder at run time: an ONNX graph on OpenCV dnn, no libtorch.
#pragma once

#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <span>

namespace neurohand::engine::model {

/// Runs an encoder exported by neurohand-train: input (N, channels, 1, samples) float32 of
/// normalised windows, output (N, latentDims). One object per thread (cv::dnn::Net is not
/// re-entrant); loading is the only fallible step.
class OnnxEncoder {
public:
    OnnxEncoder();
    ~OnnxEncoder();
    OnnxEncoder(OnnxEncoder&&) noexcept;
    OnnxEncoder& operator=(OnnxEncoder&&) noexcept;
    OnnxEncoder(const OnnxEncoder&) = delete;
    OnnxEncoder& operator=(const OnnxEncoder&) = delete;

    /// Loads `path` and probes it with a zero window of channels × samples to learn the latent
    /// size. ModelInvalid naming the file when it cannot be parsed or the shapes do not fit.
    [[nodiscard]] static Result<OnnxEncoder> load(const std::filesystem::path& path, int channels,
                                                  int samples);

    [[nodiscard]] int channels() const noexcept;
    [[nodiscard]] int samples() const noexcept;
    [[nodiscard]] int latentDims() const noexcept;

    /// Latent vector of one window (channels × samples, already normalised).
    [[nodiscard]] Result<Eigen::VectorXf> encode(const SampleMatrix& window) const;

    /// Latents of `windows` (all channels × samples), one row each, in batches of `batch`.
    [[nodiscard]] Result<FeatureMatrix> encodeAll(std::span<const SampleMatrix> windows,
                                                  int batch = 64) const;

private:
    struct Impl;
    std::unique_ptr<Impl> m_impl;
};

} // namespace neurohand::engine::model
