// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces shared by the CAE and the ShallowConvNet training loops (private to the trainer).
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/trainer/cae.h>

#include <torch/torch.h>

#include <algorithm>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace neurohand::trainer::detail {

/// Portable deterministic shuffling (the same order on every platform).
class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed)
        : m_state(seed) {}
    std::uint64_t next() {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31U);
    }
    void shuffle(std::vector<std::int64_t>& v) {
        for (std::size_t i = v.size(); i > 1; --i) {
            std::swap(v[i - 1], v[static_cast<std::size_t>(next() % i)]);
        }
    }

private:
    std::uint64_t m_state;
};

/// Labels at `indices` as an int64 tensor.
inline torch::Tensor labelTensor(const engine::model::WindowDataset& dataset,
                                 const std::vector<std::size_t>& indices) {
    torch::Tensor y = torch::empty({static_cast<std::int64_t>(indices.size())}, torch::kInt64);
    auto* out = y.data_ptr<std::int64_t>();
    for (std::size_t k = 0; k < indices.size(); ++k) {
        out[k] = dataset.labels[indices[k]];
    }
    return y;
}

/// InvalidInput naming the file and the window's onset when a window of `train` or `validation`
/// is not channels × samples, the shape `encoder` (e.g. "the CAE") was built for.
inline Result<void> checkWindowShapes(const engine::model::WindowDataset& dataset,
                                      const std::vector<std::size_t>& train,
                                      const std::vector<std::size_t>& validation,
                                      std::int64_t channels, std::int64_t samples,
                                      std::string_view encoder) {
    for (const auto* set : {&train, &validation}) {
        for (const std::size_t i : *set) {
            const auto& w = dataset.samples[i];
            if (w.rows() != channels || w.cols() != samples) {
                return fail(ErrorCode::InvalidInput,
                            dataset.files[i] + ": window at " +
                                std::to_string(dataset.onsetSec[i]) + " s is " +
                                std::to_string(w.rows()) + "x" + std::to_string(w.cols()) + ", " +
                                std::string(encoder) + " needs " + std::to_string(channels) + "x" +
                                std::to_string(samples));
            }
        }
    }
    return {};
}

/// Copy of every parameter and buffer (the best epoch, restored after early stopping).
struct Snapshot {
    std::vector<torch::Tensor> values;

    void take(torch::nn::Module& module) {
        values.clear();
        for (const auto& p : module.parameters()) {
            values.push_back(p.detach().clone());
        }
        for (const auto& b : module.buffers()) {
            values.push_back(b.detach().clone());
        }
    }
    void restore(torch::nn::Module& module) const {
        torch::NoGradGuard noGrad;
        std::size_t k = 0;
        for (auto& p : module.parameters()) {
            p.copy_(values[k++]);
        }
        for (auto& b : module.buffers()) {
            b.copy_(values[k++]);
        }
    }
};

/// Balanced cross-entropy weights n / (2 n_k) for the 0/1 labels `y` (an empty class counts as
/// one window, so both weights stay finite).
inline torch::Tensor balancedClassWeights(const torch::Tensor& y) {
    const double ones = y.sum().item<double>();
    const double n = static_cast<double>(y.size(0));
    return torch::tensor({n / (2.0 * std::max(1.0, n - ones)), n / (2.0 * std::max(1.0, ones))},
                         torch::kFloat32);
}

/// A training batch as the encoder sees it: Gaussian noise of `options.noiseStd`, then each
/// channel of each window zeroed with probability `options.channelDropout`. Both encoders draw
/// in this order, so a seed gives the same run.
inline torch::Tensor augmentBatch(const torch::Tensor& clean, const TrainOptions& options) {
    torch::Tensor noisy = clean;
    if (options.noiseStd > 0.0) {
        noisy = noisy + options.noiseStd * torch::randn_like(clean);
    }
    if (options.channelDropout > 0.0) {
        const torch::Tensor keep =
            (torch::rand({clean.size(0), clean.size(1), 1, 1}) >= options.channelDropout)
                .to(torch::kFloat32);
        noisy = noisy * keep;
    }
    return noisy;
}

/// One epoch's minibatches: the indices 0..count-1 in `rng`'s shuffled order, cut into batches
/// of `batchSize`; a last batch of one window is left out (BatchNorm needs two).
inline std::vector<torch::Tensor> shuffledBatches(std::int64_t count, std::int64_t batchSize,
                                                  SplitMix64& rng) {
    std::vector<std::int64_t> order(static_cast<std::size_t>(count));
    for (std::int64_t i = 0; i < count; ++i) {
        order[static_cast<std::size_t>(i)] = i;
    }
    rng.shuffle(order);
    std::vector<torch::Tensor> batches;
    for (std::int64_t first = 0; first < count; first += batchSize) {
        const std::int64_t size = std::min<std::int64_t>(batchSize, count - first);
        if (size < 2) {
            break;
        }
        batches.push_back(torch::from_blob(order.data() + first, {size}, torch::kInt64).clone());
    }
    return batches;
}

/// The best epoch by validation loss, kept as a snapshot, and the epochs since it (patience).
class BestEpoch {
public:
    explicit BestEpoch(torch::nn::Module& module) { m_best.take(module); }

    /// Epoch `epoch` (1-based) ended with validation loss `loss`: kept when it beats the best by
    /// more than 1e-6. Returns whether it was kept.
    bool offer(torch::nn::Module& module, int epoch, double loss) {
        if (loss < m_loss - 1e-6) {
            m_loss = loss;
            keep(module, epoch);
            return true;
        }
        ++m_since;
        return false;
    }
    /// Without validation windows every epoch is kept.
    void keep(torch::nn::Module& module, int epoch) {
        m_best.take(module);
        m_epoch = epoch;
        m_since = 0;
    }
    void restore(torch::nn::Module& module) const { m_best.restore(module); }

    [[nodiscard]] int epoch() const noexcept { return m_epoch; }
    [[nodiscard]] double loss() const noexcept { return m_loss; }
    [[nodiscard]] int sinceBest() const noexcept { return m_since; }

private:
    Snapshot m_best;
    double m_loss = std::numeric_limits<double>::infinity();
    int m_epoch = 0;
    int m_since = 0;
};

} // namespace neurohand::trainer::detail
