// SPDX-License-Identifier: GPL-3.0-or-later
// Writes the CAE encoder as an ONNX graph of 2-D operators (Conv [1,k] with batch normalisation
// folded in, LeakyRelu, MaxPool [1,p], Flatten, Gemm) that OpenCV 4.6 dnn imports.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/trainer/cae.h>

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

} // namespace neurohand::trainer
