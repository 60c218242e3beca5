// SPDX-License-Identifier: GPL-3.0-or-later
// The real-data ICA check on eegmmidb S001 (R01 eyes open, R02 eyes closed, R03 task):
// fit on the 12 model channels, print which components are removed and why, and show that the
// cleaning matrix lowers frontal power below 4 Hz while occipital alpha changes by < 10 %.
#include "neurohand/engine/data/reader.h"
#include "neurohand/engine/dsp/ica.h"
#include "neurohand/engine/dsp/iir_filter.h"
#include "neurohand/engine/dsp/montage.h"
#include "neurohand/engine/dsp/spectrum.h"
#include "shared_data.h"

#include <gtest/gtest.h>

#include <cstdio>

namespace neurohand::engine::data {
namespace {

double bandPowerSum(const SampleMatrix& x, const std::vector<int>& rows, double rate, double lo,
                    double hi) {
    double sum = 0.0;
    for (const int r : rows) {
        sum += dsp::welchPsd(x.row(r), rate, static_cast<std::size_t>(2 * rate)).bandPower(lo, hi);
    }
    return sum;
}

TEST(IcaRealData, EegmmidbS001EyeComponentsRemovedAlphaKept) {
    const char* runs[] = {"eegmmidb/S001/S001R01.edf", "eegmmidb/S001/S001R02.edf",
                          "eegmmidb/S001/S001R03.edf"};
    for (const char* r : runs) {
        NEUROHAND_REQUIRE_DATA(r);
    }
    std::vector<SampleMatrix> parts;
    Eigen::Index total = 0;
    double rate = 0.0;
    for (const char* r : runs) {
        const auto rec = readRecording(test::sharedDataFile(r));
        ASSERT_TRUE(rec) << rec.error().message();
        const auto montage = dsp::Montage::fromLabels(rec->channelLabels);
        ASSERT_TRUE(montage) << montage.error().message();
        SampleMatrix m;
        ASSERT_TRUE(montage->apply(rec->samplesUv, m));
        total += m.cols();
        rate = rec->sampleRateHz;
        parts.push_back(std::move(m));
    }
    SampleMatrix data(12, total);
    Eigen::Index at = 0;
    for (const auto& p : parts) {
        data.middleCols(at, p.cols()) = p;
        at += p.cols();
    }
    const auto model = dsp::fitIca(data, dsp::kModelChannels, rate);
    ASSERT_TRUE(model) << model.error().message();
    std::printf("ICA on eegmmidb S001 R01+R02+R03, 12 channels, %.0f s at %.0f Hz: %d iterations,"
                " converged %s\n",
                static_cast<double>(total) / rate, rate, model->iterations,
                model->converged ? "yes" : "no");
    for (std::size_t i = 0; i < model->components.size(); ++i) {
        const auto& c = model->components[i];
        std::printf("  IC%02zu %-13s var %.3f | %s\n", i, dsp::toString(c.kind), c.varianceShare,
                    c.reason.c_str());
    }
    const auto removed = model->artifactComponents();
    bool eye = false;
    for (const int i : removed) {
        eye = eye || model->components[static_cast<std::size_t>(i)].kind == dsp::ComponentKind::Eye;
    }
    EXPECT_TRUE(eye) << "no eye component found";
    const Eigen::MatrixXf cleaning = model->cleaningMatrix();
    ASSERT_EQ(cleaning.rows(), 12);

    auto band = dsp::designButterworthBandPass(0.5, 45.0, 2, rate);
    ASSERT_TRUE(band);
    const SampleMatrix before = dsp::filtfiltZeroPhase(*band, data);
    const SampleMatrix after = cleaning * before;
    const std::vector<int> frontal = {0, 1, 10, 11}; // F7 F3 F4 F8
    const std::vector<int> occipital = {5, 6};       // O1 O2
    const double lowBefore = bandPowerSum(before, frontal, rate, 0.5, 4.0);
    const double lowAfter = bandPowerSum(after, frontal, rate, 0.5, 4.0);
    const double alphaBefore = bandPowerSum(before, occipital, rate, 8.0, 13.0);
    const double alphaAfter = bandPowerSum(after, occipital, rate, 8.0, 13.0);
    const double alphaChange = (alphaAfter - alphaBefore) / alphaBefore;
    std::printf("  removed %zu components; frontal (F7 F3 F4 F8) 0.5-4 Hz power %.1f -> %.1f uV^2 "
                "(%.1f %%); occipital (O1 O2) 8-13 Hz power %.1f -> %.1f uV^2 (%+.2f %%)\n",
                removed.size(), lowBefore, lowAfter, 100.0 * (lowAfter - lowBefore) / lowBefore,
                alphaBefore, alphaAfter, 100.0 * alphaChange);
    EXPECT_LT(lowAfter, 0.8 * lowBefore);
    EXPECT_LT(std::abs(alphaChange), 0.10);
}

} // namespace
} // namespace neurohand::engine::data
