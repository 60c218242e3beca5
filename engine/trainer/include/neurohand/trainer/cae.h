// SPDX-License-Identifier: GPL-3.0-or-later
// The supervised convolutional autoencoder (CAE) of the method, in libtorch, written directly
// in the 2-D form that OpenCV 4.6 dnn imports: input (N, channels, 1, samples), Conv [1, k],
// MaxPool [1, p]. Used by neurohand-train only: the clinical station never links libtorch.
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <torch/torch.h>

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace neurohand::trainer {

/// Shape and regularisation of the network.
struct CaeOptions {
    int channels = 12;
    int samples = 250;
    int latentDims = 64;
    std::vector<int> filters = {32, 64, 128}; ///< one convolution block per entry
    std::vector<int> kernels = {7, 5, 5};     ///< temporal kernel per block (odd)
    int pool = 4;                             ///< temporal max-pool per block
    double leakySlope = 0.1;
    double dropout = 0.5; ///< before the latent layer and in the auxiliary head
    /// Average the last block over time before the latent layer (time-shift invariant, far
    /// fewer weights) instead of flattening every time step.
    bool globalPool = false;
};

/// Encoder: blocks of Conv2d[1,k] → BatchNorm2d → LeakyReLU → MaxPool2d[1,pool], then
/// flatten → dropout → Linear → latent. Decoder: Linear → (128, 1, t) → two upsample + conv
/// stages → (channels, 1, samples). Auxiliary head: dropout → Linear(latent → 2).
class CaeImpl : public torch::nn::Module {
public:
    explicit CaeImpl(const CaeOptions& options);

    /// Latent (N, latentDims) of x (N, channels, 1, samples).
    torch::Tensor encode(const torch::Tensor& x);
    /// Reconstruction (N, channels, 1, samples) of a latent.
    torch::Tensor decode(const torch::Tensor& latent);
    /// Class logits (N, 2) of a latent.
    torch::Tensor classify(const torch::Tensor& latent);

    [[nodiscard]] const CaeOptions& options() const noexcept { return m_options; }
    /// Temporal length after the encoder's pooling stages.
    [[nodiscard]] int encodedLength() const noexcept { return m_encodedLength; }

    // Encoder layers, public for the ONNX exporter.
    std::vector<torch::nn::Conv2d> convs;
    std::vector<torch::nn::BatchNorm2d> norms;
    torch::nn::Dropout latentDropout{nullptr};
    torch::nn::Linear toLatent{nullptr};

private:
    CaeOptions m_options;
    int m_encodedLength = 0;
    torch::nn::Linear m_fromLatent{nullptr};
    torch::nn::Conv2d m_up1{nullptr};
    torch::nn::Conv2d m_up2{nullptr};
    torch::nn::Conv2d m_out{nullptr};
    torch::nn::Dropout m_headDropout{nullptr};
    torch::nn::Linear m_head{nullptr};
};
TORCH_MODULE(Cae);

/// Optimisation, augmentation and stopping.
struct TrainOptions {
    int epochs = 60;
    int batchSize = 64;
    double learningRate = 1e-3;
    double weightDecay = 1e-2;   ///< AdamW
    double lambda = 1.0;         ///< loss = MSE + lambda · CE
    int patience = 10;           ///< early stopping on validation loss
    double noiseStd = 0.1;       ///< Gaussian noise added to (normalised) training inputs
    double channelDropout = 0.1; ///< probability of zeroing each channel of a training window
    int pretrainEpochs = 0;      ///< reconstruction-only epochs on the unlabelled windows
    std::uint64_t seed = 1;
    int threads = 2;
};

/// One line of progress.
struct EpochReport {
    int epoch = 0; ///< 1-based
    int epochs = 0;
    bool pretraining = false;
    double trainMse = 0.0;
    double trainCe = 0.0;
    double validationMse = 0.0;
    double validationCe = 0.0;
    double validationAccuracy = 0.0; ///< auxiliary head on the validation windows
    double elapsedSec = 0.0;
    double remainingSec = 0.0; ///< estimate at the current pace
    bool improved = false;
};

/// What training produced.
struct TrainOutcome {
    Cae model{nullptr};
    int bestEpoch = 0;
    int epochsRun = 0;
    double bestValidationLoss = 0.0;
    double seconds = 0.0;
};

/// Progress callback: called after each epoch; `batchFraction` calls (0..1) during an epoch
/// for a progress bar when `onBatch` is set.
struct Progress {
    std::function<void(const EpochReport&)> onEpoch;
    std::function<void(double batchFraction)> onBatch;
};

/// Trains a CAE on `dataset` windows at `train` (labelled), early-stopping on `validation`
/// (labelled; if empty, runs all epochs). `unlabelled` windows (may be empty) are used first for
/// `pretrainEpochs` of reconstruction-only training. Windows must be normalised already.
/// Deterministic for a given seed and thread count. InvalidInput on bad shapes or empty data.
[[nodiscard]] Result<TrainOutcome>
trainCae(const engine::model::WindowDataset& dataset, const std::vector<std::size_t>& train,
         const std::vector<std::size_t>& validation, const engine::model::WindowDataset& unlabelled,
         const CaeOptions& cae, const TrainOptions& options, const Progress& progress = {});

/// Latents (rows) of windows through the libtorch encoder in eval mode (reference for the ONNX
/// export test).
[[nodiscard]] engine::model::FeatureMatrix
encodeWithTorch(Cae& model, const engine::model::WindowDataset& dataset,
                const std::vector<std::size_t>& indices);

/// Stacks windows at `indices` into a (N, channels, 1, samples) float tensor.
[[nodiscard]] torch::Tensor toTensor(const engine::model::WindowDataset& dataset,
                                     const std::vector<std::size_t>& indices);

} // namespace neurohand::trainer
