// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces shared by the CAE and the ShallowConvNet training loops (private to the trainer).
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/engine/model/dataset.h>

#include <torch/torch.h>

#include <cstdint>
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

} // namespace neurohand::trainer::detail
