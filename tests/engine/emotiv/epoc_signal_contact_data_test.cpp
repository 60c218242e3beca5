// SPDX-License-Identifier: GPL-3.0-or-later
// The signal-derived contact estimate of the 16-bit EPOC models (epocSignalContact) on real scalp
// EEG with good contact: eegmmidb S001 (PhysioNet EEG Motor Movement/Imagery Dataset, Schalk et
// al. 2004; Goldberger et al. 2000), the 14 EPOC electrodes, every whole second of the baseline
// and a task run, shifted to the EPOC+ DC level of 4200 µV. Real EEG must not be called bad.
#include "shared_data.h"

#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/devices/emotiv/epoc_protocol.h>
#include <neurohand/engine/dsp/iir_filter.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <iostream>
#include <string>
#include <vector>

namespace {

using namespace neurohand::engine;
using namespace neurohand::engine::emotiv;

std::string bare(const std::string& label) {
    std::string out;
    for (const char c : label) {
        if (c != '.') {
            out.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
        }
    }
    return out;
}

struct Counts {
    int good = 0, fair = 0, bad = 0, none = 0;
    [[nodiscard]] int total() const { return good + fair + bad + none; }
};

// The recording as the EPOC+ would deliver it: its 0.16–43 Hz band (Butterworth order 2,
// causal) and a 60 Hz notch (eegmmidb was recorded in the USA), the first 5 s of filter
// transient dropped. `bandLimit` false keeps the file's own (wider) band.
SampleMatrix asEpocPlus(const Recording& rec, bool bandLimit) {
    SampleMatrix x = rec.samplesUv;
    if (!bandLimit) {
        return x;
    }
    dsp::SosFilter band(dsp::designButterworthBandPass(0.16, 43.0, 2, rec.sampleRateHz).value(),
                        static_cast<int>(x.rows()));
    dsp::SosFilter notch(dsp::designNotch(60.0, 30.0, rec.sampleRateHz).value(),
                         static_cast<int>(x.rows()));
    band.process(x);
    notch.process(x);
    const auto skip = static_cast<Eigen::Index>(5.0 * rec.sampleRateHz);
    return x.rightCols(x.cols() - skip);
}

Counts classify(const std::string& run, bool bandLimit, std::vector<double>* stds = nullptr) {
    const auto rec = data::readRecording(neurohand::test::sharedDataFile(run)).value();
    const SampleMatrix x = asEpocPlus(rec, bandLimit);
    const double scale = 1.0;
    const auto window = static_cast<Eigen::Index>(std::lround(rec.sampleRateHz)); // 1 s
    Counts counts;
    for (const auto& wanted : epocChannelLabels()) {
        const auto it = std::find_if(rec.channelLabels.begin(), rec.channelLabels.end(),
                                     [&](const std::string& l) { return bare(l) == wanted; });
        EXPECT_NE(it, rec.channelLabels.end()) << wanted << " missing in " << run;
        if (it == rec.channelLabels.end()) {
            continue;
        }
        const auto row = static_cast<Eigen::Index>(it - rec.channelLabels.begin());
        std::vector<float> buf(static_cast<std::size_t>(window));
        for (Eigen::Index start = 0; start + window <= x.cols(); start += window) {
            double sum = 0.0, sq = 0.0;
            for (Eigen::Index i = 0; i < window; ++i) {
                const double v = scale * static_cast<double>(x(row, start + i));
                buf[static_cast<std::size_t>(i)] = static_cast<float>(4200.0 + v);
                sum += v;
                sq += v * v;
            }
            if (stds != nullptr) {
                const double n = static_cast<double>(window);
                stds->push_back(std::sqrt((sq - sum * sum / n) / (n - 1)));
            }
            switch (epocSignalContact(buf, kEpocSixteenBitFullScaleUv)) {
            case ContactQuality::Good:
                ++counts.good;
                break;
            case ContactQuality::Fair:
                ++counts.fair;
                break;
            case ContactQuality::Bad:
                ++counts.bad;
                break;
            case ContactQuality::None:
                ++counts.none;
                break;
            }
        }
    }
    std::cout << run << (bandLimit ? " (0.16–43 Hz, 60 Hz notch)" : " (as recorded)") << ": "
              << counts.total() << " electrode-seconds, good " << counts.good << ", fair "
              << counts.fair << ", bad " << counts.bad << ", none " << counts.none << "\n";
    return counts;
}

TEST(EpocSignalContactData, RealScalpEegIsNotCalledBad) {
    for (const char* run : {"eegmmidb/S001/S001R01.edf", "eegmmidb/S001/S001R02.edf",
                            "eegmmidb/S001/S001R03.edf", "eegmmidb/S001/S001R04.edf"}) {
        NEUROHAND_REQUIRE_DATA(run);
        std::vector<double> stds;
        const auto raw = classify(run, false);
        const auto c = classify(run, true, &stds);
        std::sort(stds.begin(), stds.end());
        std::cout << "  std percentiles 1/5/50/95/99: " << stds[stds.size() / 100] << " "
                  << stds[stds.size() / 20] << " " << stds[stds.size() / 2] << " "
                  << stds[stds.size() * 95 / 100] << " " << stds[stds.size() * 99 / 100] << "\n";
        ASSERT_GT(c.total(), 0);
        EXPECT_EQ(c.none, 0);
        EXPECT_EQ(raw.none, 0);
        // Measured: band-limited 714/770, 704/770, 1525/1680, 1618/1680 good and 6, 0, 18, 3
        // bad (all four runs: 93.1 % good, 0.55 % bad, 95 % Wilson CI 0.38–0.80 %).
        EXPECT_GE(c.good, c.total() * 85 / 100) << run;
        EXPECT_LE(c.bad, c.total() * 2 / 100) << run;
        EXPECT_LE(raw.bad, raw.total() * 2 / 100) << run;
    }
}

} // namespace
