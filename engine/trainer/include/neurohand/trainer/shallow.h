// SPDX-License-Identifier: GPL-3.0-or-later
// A ShallowConvNet-style encoder (Schirrmeister et al., Human Brain Mapping 38(11) 2017): temporal
// convolution → spatial convolution across the electrodes (no nonlinearity between) → batch
// normalisation → square → mean-pool → log. Trained with a linear classifier head
// (cross-entropy); its log-power features are the latent the bundle's classifier is fitted on,
// as for the CAE. Used by neurohand-train only.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/trainer/cae.h>

#include <torch/torch.h>

#include <vector>

namespace neurohand::trainer {

/// Shape of the network. Defaults: the published ShallowConvNet at 250 Hz (40 temporal filters
/// of 25 samples = 100 ms, 40 spatial filters, mean-pool 75 samples = 300 ms every 15 = 60 ms).
struct ShallowOptions {
    int channels = 12;
    int samples = 250;
    int temporalFilters = 40;
    int temporalKernel = 25; ///< samples, no padding ("valid")
    int spatialFilters = 40;
    int poolKernel = 75; ///< samples
    int poolStride = 15; ///< samples
    /// log(x + logEpsilon): x is a mean of squares (≥ 0), so the log is always finite.
    double logEpsilon = 1e-6;
    double dropout = 0.5; ///< before the classifier head (training only)
    /// Train the published factorised pair (temporal conv, then spatial conv) instead of the one
    /// folded Conv (channels → spatialFilters, [1, temporalKernel]) it equals; with
    /// temporalFilters ≥ temporalKernel both express the same filters. The folded form needs
    /// 2.7 M instead of 7 M multiply-adds per window.
    bool factorised = false;
};

/// Temporal positions after the convolution and pooling.
[[nodiscard]] int shallowPooledLength(const ShallowOptions& options) noexcept;

/// Input x (N, channels, 1, samples) → Conv2d [1, k] (channels → spatialFilters, no bias; or,
/// factorised, x viewed as (N, 1, channels, samples) → Conv2d [1, k] (1 → temporalFilters, bias)
/// → Conv2d [channels, 1] (→ spatialFilters, no bias)) → BatchNorm2d → square → AvgPool2d
/// [1, poolKernel] stride [1, poolStride] → log(· + ε) → flatten: latent (N, spatialFilters ·
/// pooledLength). Head: dropout → Linear(latent → 2).
class ShallowNetImpl : public torch::nn::Module {
public:
    explicit ShallowNetImpl(const ShallowOptions& options);

    /// Latent (N, latentDims()) of x (N, channels, 1, samples): the log-power features.
    torch::Tensor encode(const torch::Tensor& x);
    /// Class logits (N, 2) of a latent.
    torch::Tensor classify(const torch::Tensor& latent);

    [[nodiscard]] const ShallowOptions& options() const noexcept { return m_options; }
    [[nodiscard]] int latentDims() const noexcept { return m_latentDims; }

    // Encoder layers, public for the ONNX exporter (which folds them into one Conv): `folded`,
    // or `temporal` and `spatial` when factorised; the others stay null.
    torch::nn::Conv2d folded{nullptr};
    torch::nn::Conv2d temporal{nullptr};
    torch::nn::Conv2d spatial{nullptr};
    torch::nn::BatchNorm2d norm{nullptr};

private:
    ShallowOptions m_options;
    int m_latentDims = 0;
    torch::nn::Dropout m_dropout{nullptr};
    torch::nn::Linear m_head{nullptr};
};
TORCH_MODULE(ShallowNet);

/// What training produced.
struct ShallowOutcome {
    ShallowNet model{nullptr};
    int bestEpoch = 0;
    int epochsRun = 0;
    double bestValidationLoss = 0.0; ///< balanced cross-entropy on the validation windows
    double seconds = 0.0;
};

/// Trains the network on `dataset` windows at `train` with balanced cross-entropy (AdamW, the
/// same noise and channel-dropout augmentation as the CAE), early-stopping on the validation
/// cross-entropy (if `validation` is empty, runs all epochs). `options.lambda` and
/// `options.pretrainEpochs` do not apply. Windows must be normalised already. Deterministic for a
/// given seed and thread count. InvalidInput on bad shapes, empty data or a window too short for
/// the convolution and one pooling step.
[[nodiscard]] Result<ShallowOutcome>
trainShallow(const engine::model::WindowDataset& dataset, const std::vector<std::size_t>& train,
             const std::vector<std::size_t>& validation, const ShallowOptions& shallow,
             const TrainOptions& options, const Progress& progress = {});

/// Latents (rows) through the libtorch network in eval mode (reference for the ONNX export).
[[nodiscard]] engine::model::FeatureMatrix
encodeWithTorch(ShallowNet& model, const engine::model::WindowDataset& dataset,
                const std::vector<std::size_t>& indices);

} // namespace neurohand::trainer
