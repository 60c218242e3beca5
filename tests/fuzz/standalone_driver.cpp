// SPDX-License-Identifier: GPL-3.0-or-later
// Runs a libFuzzer entry point without libFuzzer (GCC builds): every file of the seed corpus
// folders named on the command line, then a fixed number of deterministic mutations of each
// (bit flips, truncations, insertions, splices). A crash or sanitizer report fails the test.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <random>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

constexpr int kMutationsPerSeed = 400;

std::vector<std::vector<std::uint8_t>> loadSeeds(int argc, char** argv) {
    std::vector<std::vector<std::uint8_t>> seeds;
    for (int i = 1; i < argc; ++i) {
        const std::filesystem::path root(argv[i]);
        if (!std::filesystem::exists(root)) {
            continue;
        }
        std::vector<std::filesystem::path> files;
        if (std::filesystem::is_directory(root)) {
            for (const auto& entry : std::filesystem::recursive_directory_iterator(root)) {
                if (entry.is_regular_file()) {
                    files.push_back(entry.path());
                }
            }
        } else {
            files.push_back(root);
        }
        std::sort(files.begin(), files.end());
        for (const auto& file : files) {
            std::ifstream in(file, std::ios::binary);
            seeds.emplace_back(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
        }
    }
    seeds.emplace_back(); // the empty input
    return seeds;
}

std::vector<std::uint8_t> mutate(const std::vector<std::uint8_t>& seed,
                                 const std::vector<std::uint8_t>& other, std::mt19937& rng) {
    std::vector<std::uint8_t> out = seed;
    const int steps = 1 + static_cast<int>(rng() % 4);
    for (int s = 0; s < steps; ++s) {
        const auto pick = [&](std::size_t n) { return n == 0 ? 0 : rng() % n; };
        switch (rng() % 6) {
        case 0: // flip a bit
            if (!out.empty()) {
                out[pick(out.size())] ^= static_cast<std::uint8_t>(1U << (rng() % 8));
            }
            break;
        case 1: // truncate
            out.resize(pick(out.size() + 1));
            break;
        case 2: // insert random bytes
        {
            const auto at = static_cast<std::ptrdiff_t>(pick(out.size() + 1));
            std::vector<std::uint8_t> bytes(1 + rng() % 16);
            for (auto& b : bytes) {
                b = static_cast<std::uint8_t>(rng());
            }
            out.insert(out.begin() + at, bytes.begin(), bytes.end());
            break;
        }
        case 3: // overwrite with an interesting byte
            if (!out.empty()) {
                const std::uint8_t interesting[] = {0, 0xff, 0x7f, 0x80, ',', '\n', '-', '.'};
                out[pick(out.size())] = interesting[rng() % std::size(interesting)];
            }
            break;
        case 4: // splice with another seed
            if (!other.empty()) {
                const auto from = pick(other.size());
                out.resize(pick(out.size() + 1));
                out.insert(out.end(), other.begin() + static_cast<std::ptrdiff_t>(from),
                           other.end());
            }
            break;
        default: // duplicate a chunk
            if (!out.empty()) {
                const auto from = pick(out.size());
                const auto len = std::min<std::size_t>(out.size() - from, 1 + rng() % 64);
                std::vector<std::uint8_t> chunk(out.begin() + static_cast<std::ptrdiff_t>(from),
                                                out.begin() +
                                                    static_cast<std::ptrdiff_t>(from + len));
                out.insert(out.begin() + static_cast<std::ptrdiff_t>(pick(out.size())),
                           chunk.begin(), chunk.end());
            }
            break;
        }
    }
    return out;
}

} // namespace

int main(int argc, char** argv) {
    const auto seeds = loadSeeds(argc, argv);
    std::mt19937 rng(20261214U);
    std::size_t runs = 0;
    for (std::size_t i = 0; i < seeds.size(); ++i) {
        LLVMFuzzerTestOneInput(seeds[i].data(), seeds[i].size());
        ++runs;
        for (int m = 0; m < kMutationsPerSeed; ++m) {
            const auto input = mutate(seeds[i], seeds[rng() % seeds.size()], rng);
            LLVMFuzzerTestOneInput(input.data(), input.size());
            ++runs;
        }
    }
    std::printf("standalone fuzz driver: %zu seeds, %zu runs, no crash\n", seeds.size(), runs);
    return 0;
}
