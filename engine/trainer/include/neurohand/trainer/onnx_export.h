// SPDX-License-Identifier: GPL-3.0-or-later
// Writes an encoder as an ONNX graph of 2-D operators that OpenCV 4.6 dnn imports: the CAE as
// Conv [1,k] with batch normalisation folded in, LeakyRelu, MaxPool [1,p], Flatten, Gemm; the
// ShallowConvNet as one Conv [1,k] (both convolutions and the batch normalisation folded), Mul
// (square), AveragePool [1,p], Add (ε), Log, Flatten.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/trainer/cae.h>
#include <neurohand/trainer/shallow.h>

#include <filesystem>

namespace neurohand::trainer {

/// Precision of the written weights.
enum class OnnxPrecision {
    Float32, ///< weights and activations float32
    Float16, ///< weights stored as float16, cast to float32 inside the graph (half the size;
             ///< the arithmetic stays float32, the weights are rounded to half precision)
};

/// Exports `model`'s encoder (eval-mode semantics: dropout off, BatchNorm running statistics
/// folded into the preceding convolution) to `path`. Input "window" (N, channels, 1, samples),
/// output "latent" (N, latentDims), N dynamic. Io when the file cannot be written.
[[nodiscard]] Result<void> exportEncoderOnnx(Cae& model, const std::filesystem::path& path,
                                             OnnxPrecision precision = OnnxPrecision::Float32);

/// Exports `model`'s encoder (eval mode; the temporal and spatial convolutions and the batch
/// normalisation folded into one Conv [1, temporalKernel]) to `path`. Input "window"
/// (N, channels, 1, samples), output "latent" (N, latentDims()): the log mean-power features,
/// filter-major (f · pooledLength + t), as libtorch's flatten. In FP16 mode only the learned
/// weights are float16; the log ε stays float32. Io when the file cannot be written.
[[nodiscard]] Result<void> exportEncoderOnnx(ShallowNet& model, const std::filesystem::path& path,
                                             OnnxPrecision precision = OnnxPrecision::Float32);

} // namespace neurohand::trainer
