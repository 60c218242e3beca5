// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the file-open path (readRecording: our header checks, then BioSig or libxdf). The
// first byte picks the file name extension, the rest is the file content.
#include "neurohand/engine/data/reader.h"

#include <unistd.h>

#include <array>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::filesystem::path dir = [] {
        auto d = std::filesystem::temp_directory_path() /
                 ("neurohand_fuzz_open_" + std::to_string(::getpid()));
        std::filesystem::create_directories(d);
        return d;
    }();
    static const bool removedAtExit = [] {
        return std::atexit([] {
                   std::error_code ec;
                   std::filesystem::remove_all(dir, ec);
               }) == 0;
    }();
    static_cast<void>(removedAtExit);
    static constexpr std::array<const char*, 6> kNames = {"f.edf", "f.bdf",  "f.gdf",
                                                          "f.xdf", "f.vhdr", "s1_series1_data.csv"};
    if (size == 0) {
        return 0;
    }
    const auto path = dir / kNames[data[0] % kNames.size()];
    {
        std::ofstream out(path, std::ios::binary | std::ios::trunc);
        out.write(reinterpret_cast<const char*>(data + 1), static_cast<std::streamsize>(size - 1));
    }
    const auto rec = neurohand::engine::data::readRecording(path);
    if (rec && (rec->sampleRateHz <= 0.0 ||
                rec->samplesUv.rows() != static_cast<Eigen::Index>(rec->channelLabels.size()))) {
        __builtin_trap(); // invariants of a successful read
    }
    std::error_code ec;
    std::filesystem::remove(path, ec);
    return 0;
}
