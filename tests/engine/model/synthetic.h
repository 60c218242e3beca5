// SPDX-License-Identifier: GPL-3.0-or-later
// Synthetic windows with a known answer for the model tests.
#pragma once

#include <neurohand/engine/model/dataset.h>

#include <cmath>
#include <cstdint>
#include <random>
#include <string>

namespace neurohand::test {

/// `blocks` blocks per class per file, `perBlock` windows each; class 1 windows have `gain`
/// times the amplitude on channel `moveChannel`, class 0 on channel `restChannel`.
inline engine::model::WindowDataset makeVarianceDataset(int files, int blocks, int perBlock,
                                                        int channels, int samples, double gain,
                                                        int moveChannel, int restChannel,
                                                        std::uint32_t seed) {
    engine::model::WindowDataset d;
    std::mt19937 rng(seed);
    std::normal_distribution<float> gauss(0.0F, 1.0F);
    for (int f = 0; f < files; ++f) {
        const std::string file = "S001R0" + std::to_string(3 + f) + ".edf";
        int group = 0;
        for (int b = 0; b < blocks; ++b) {
            for (int label = 0; label < 2; ++label) {
                for (int w = 0; w < perBlock; ++w) {
                    engine::SampleMatrix m(channels, samples);
                    for (int c = 0; c < channels; ++c) {
                        const bool boosted =
                            (label == 1 && c == moveChannel) || (label == 0 && c == restChannel);
                        const float scale = boosted ? static_cast<float>(gain) : 1.0F;
                        for (int t = 0; t < samples; ++t) {
                            m(c, t) = scale * gauss(rng);
                        }
                    }
                    d.add(std::move(m), label, group, file, group * 4.0 + w * 0.25);
                }
                ++group;
            }
        }
    }
    return d;
}

} // namespace neurohand::test
