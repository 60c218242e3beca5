// SPDX-License-Identifier: GPL-3.0-or-later
// A small portable deterministic generator (SplitMix64): the same sequence on every standard
// library, unlike std::uniform_int_distribution.
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace neurohand::engine::model::detail {

class SplitMix64 {
public:
    explicit SplitMix64(std::uint64_t seed) noexcept
        : m_state(seed) {}

    std::uint64_t next() noexcept {
        std::uint64_t z = (m_state += 0x9E3779B97F4A7C15ULL);
        z = (z ^ (z >> 30U)) * 0xBF58476D1CE4E5B9ULL;
        z = (z ^ (z >> 27U)) * 0x94D049BB133111EBULL;
        return z ^ (z >> 31U);
    }

    /// Uniform in [0, n) (n > 0); the modulo bias is below 2^-40 for the sizes used here.
    std::size_t below(std::size_t n) noexcept { return static_cast<std::size_t>(next() % n); }

    /// Uniform in [0, 1).
    double uniform() noexcept { return static_cast<double>(next() >> 11U) * 0x1.0p-53; }

    template <class T>
    void shuffle(std::vector<T>& values) noexcept {
        for (std::size_t i = values.size(); i > 1; --i) {
            std::swap(values[i - 1], values[below(i)]);
        }
    }

private:
    std::uint64_t m_state;
};

} // namespace neurohand::engine::model::detail
