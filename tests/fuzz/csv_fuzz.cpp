// SPDX-License-Identifier: GPL-3.0-or-later
// Fuzzes the WAY-EEG-GAL CSV parser. Input: data CSV, then optionally a 0x1E byte and the events
// CSV. Without 0x1E the input is read as a plain "id,…" table by CsvRowReader.
#include "neurohand/engine/data/way_eeg_gal.h"

#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view input(reinterpret_cast<const char*>(data), size);
    const auto split = input.find('\x1e');
    if (split == std::string_view::npos) {
        std::istringstream in{std::string(input)};
        neurohand::engine::data::CsvRowReader reader(in, "fuzz.csv");
        if (!reader.readHeader()) {
            return 0;
        }
        std::string id;
        std::vector<float> values;
        for (int rows = 0; rows < 100000; ++rows) {
            const auto more = reader.next(id, values);
            if (!more || !*more) {
                break;
            }
        }
        return 0;
    }
    std::istringstream dataIn{std::string(input.substr(0, split))};
    std::istringstream eventsIn{std::string(input.substr(split + 1))};
    const auto rec = neurohand::engine::data::readWayEegGal(dataIn, "fuzz_data.csv", eventsIn,
                                                            "fuzz_events.csv");
    if (rec && rec->samplesUv.rows() != static_cast<Eigen::Index>(rec->channelLabels.size())) {
        __builtin_trap(); // invariant: one label per row
    }
    return 0;
}
