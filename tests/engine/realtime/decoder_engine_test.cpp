// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/decoder_engine.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <thread>

namespace neurohand::engine {
namespace {

SimulatedHeadsetConfig quietUnpaced(IntentScript script = IntentScript::External) {
    SimulatedHeadsetConfig c;
    c.paced = false;
    c.samplesPerReadUnpaced = 32;
    c.script = script;
    c.background = SimulatedBackground::Parametric; // the sinusoidal rhythms set below
    c.blinksPerMinute = 0.0;
    c.muscleBurstsPerMinute = 0.0;
    // A clear rhythm over a quiet background, so that the band-power rule below has an answer.
    c.backgroundUv = 9.0;
    c.alphaUv = 14.0;
    c.muUv = 9.0;
    c.betaUv = 5.0;
    return c;
}

// Runs `seconds` of the headset through the engine; `tweak` may alter each block first.
template <class Tweak>
std::vector<WindowDecision> run(SimulatedHeadset& headset, DecoderEngine& engine, double seconds,
                                Tweak tweak, std::vector<ContactQuality> contact = {}) {
    std::vector<WindowDecision> decisions;
    SampleBlock block;
    const auto total = static_cast<std::uint64_t>(seconds * headset.info().sampleRateHz);
    std::uint64_t seen = 0;
    int index = 0;
    while (seen < total) {
        const auto n = headset.read(block, std::chrono::milliseconds(10));
        EXPECT_TRUE(n.has_value());
        if (!n) {
            break;
        }
        seen += *n;
        tweak(block, index++);
        EXPECT_TRUE(engine.process(block, contact, decisions).has_value());
    }
    return decisions;
}

std::vector<WindowDecision> run(SimulatedHeadset& headset, DecoderEngine& engine, double seconds,
                                std::vector<ContactQuality> contact = {}) {
    return run(
        headset, engine, seconds, [](SampleBlock&, int) {}, std::move(contact));
}

DecoderEngine makeEngine(const SimulatedHeadset& headset, WindowScorer scorer,
                         DecoderConfig config = {}) {
    auto engine =
        DecoderEngine::create(dsp::PreprocessConfig{}, headset.info(), std::move(scorer), config);
    EXPECT_TRUE(engine.has_value()) << engine.error().message();
    return std::move(*engine);
}

WindowScorer constantScorer(double p) {
    return [p](const SampleMatrix&) -> Result<double> { return p; };
}

TEST(DecoderEngine, DecidesEveryHopAfterTheWarmUp) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    auto engine = makeEngine(headset, constantScorer(0.2));
    const auto decisions = run(headset, engine, 10.0);
    // 10 s at 128 Hz → 1250 output samples at 250 Hz (± resampler rounding); the first window
    // ends at 500 (1 s warm-up + 1 s window), then one every 31.25 samples.
    ASSERT_GE(decisions.size(), 23U);
    EXPECT_EQ(decisions.front().windowEndSample, 500);
    for (std::size_t i = 1; i < decisions.size(); ++i) {
        const auto step = decisions[i].windowEndSample - decisions[i - 1].windowEndSample;
        EXPECT_TRUE(step == 31 || step == 32) << step;
    }
    EXPECT_EQ(decisions[4].windowEndSample - decisions[0].windowEndSample, 125); // 4 hops = 0.5 s
    EXPECT_NEAR(decisions.front().streamTimeSec, 2.0, 1e-9);
    EXPECT_EQ(engine.stats().windows, decisions.size());
    EXPECT_EQ(engine.stats().latency.count(), decisions.size());
    for (const auto& d : decisions) {
        EXPECT_TRUE(d.decision.usable());
        EXPECT_DOUBLE_EQ(d.rawProbability, 0.2);
        EXPECT_FALSE(d.decision.move);
        EXPECT_GE(d.latencyMs, 0.0);
    }
}

TEST(DecoderEngine, BandPowerDecoderFollowsTheSimulatedIntent) {
    // A real two-class rule on the simulator: mu/beta (8–30 Hz) power over FC5 drops with intent.
    auto config = quietUnpaced(IntentScript::Alternate);
    config.restSec = 4.0;
    config.moveSec = 4.0;
    SimulatedHeadset headset(config);
    ASSERT_TRUE(headset.start().has_value());
    const int fc5 = 2; // model row order: F7 F3 FC5 ...
    double restLogPower = 0.0;
    bool calibrated = false;
    WindowScorer scorer = [&](const SampleMatrix& w) -> Result<double> {
        const auto row = w.row(fc5).array();
        const double logPower = std::log((row - row.mean()).square().mean());
        if (!calibrated) {
            restLogPower = logPower; // first window lies in the initial rest period
            calibrated = true;
        }
        // ERD of 60 % amplitude lowers log power by up to ~1.8; 0.6 below rest is the midpoint.
        return 1.0 / (1.0 + std::exp(6.0 * (logPower - (restLogPower - 0.6))));
    };
    DecoderConfig decoder;
    decoder.policy.minDwellSec = 0.25;
    decoder.policy.refractorySec = 0.5;
    auto engine = makeEngine(headset, scorer, decoder);
    const auto decisions = run(headset, engine, 64.0);
    int correct = 0;
    int counted = 0;
    for (const auto& d : decisions) {
        // Ground truth at the window's centre; skip windows straddling a change of intent.
        const double centre = d.streamTimeSec - 0.5;
        const double phase = std::fmod(centre, 8.0);
        if (std::abs(phase - 4.0) < 1.0 || phase < 1.0 || phase > 7.0) {
            continue;
        }
        const bool truth = phase >= 4.0;
        correct += d.decision.move == truth ? 1 : 0;
        ++counted;
    }
    ASSERT_GT(counted, 100);
    EXPECT_GT(static_cast<double>(correct) / counted, 0.8) << correct << "/" << counted;
}

TEST(DecoderEngine, BadContactOnAModelElectrodeGatesEveryWindow) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    auto engine = makeEngine(headset, constantScorer(0.9));
    std::vector<ContactQuality> contact(14, ContactQuality::Good);
    contact[3] = ContactQuality::Bad; // FC5 in EPOC order
    const auto gated = run(headset, engine, 4.0, contact);
    ASSERT_FALSE(gated.empty());
    for (const auto& d : gated) {
        ASSERT_EQ(d.decision.gateReasons, std::vector<std::string>{kGateContact});
        EXPECT_FALSE(d.decision.move);
        EXPECT_TRUE(std::isnan(d.rawProbability));
    }
    // AF3 is not a model electrode: its contact does not matter.
    contact[3] = ContactQuality::Good;
    contact[0] = ContactQuality::None;
    const auto ok = run(headset, engine, 2.0, contact);
    ASSERT_FALSE(ok.empty());
    EXPECT_TRUE(ok.back().decision.usable());
    EXPECT_TRUE(ok.back().decision.move);
    EXPECT_EQ(engine.stats().gated.at(kGateContact), gated.size());
}

TEST(DecoderEngine, DroppedPacketsGateTheWindowsThatSpanTheGapThenRecover) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    auto engine = makeEngine(headset, constantScorer(0.2));
    (void)run(headset, engine, 4.0);
    headset.injectDroppedPackets(10);
    const auto after = run(headset, engine, 3.0);
    EXPECT_EQ(engine.stats().droppedPackets, 10U);
    ASSERT_GT(after.size(), 12U);
    EXPECT_EQ(after.front().decision.gateReasons, std::vector<std::string>{kGateDropped});
    EXPECT_TRUE(after.back().decision.usable());
    // Gated for about one window length (8 decisions of 0.125 s), not longer.
    const auto gatedCount = engine.stats().gated.at(kGateDropped);
    EXPECT_GE(gatedCount, 7U);
    EXPECT_LE(gatedCount, 9U);
}

TEST(DecoderEngine, NonFiniteSamplesAreGatedAndDoNotPoisonTheFilters) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    auto engine = makeEngine(headset, constantScorer(0.2));
    const auto decisions = run(headset, engine, 8.0, [](SampleBlock& block, int index) {
        if (index == 10) { // ~2.5 s in
            block.samplesUv(5, 3) = std::numeric_limits<float>::quiet_NaN();
            block.samplesUv(6, 4) = std::numeric_limits<float>::infinity();
        }
    });
    EXPECT_EQ(engine.stats().nonFiniteSamples, 2U);
    ASSERT_GT(engine.stats().gated.count(kGateNonFinite), 0U);
    ASSERT_FALSE(decisions.empty());
    EXPECT_TRUE(decisions.back().decision.usable());
    EXPECT_DOUBLE_EQ(decisions.back().rawProbability, 0.2);
}

TEST(DecoderEngine, FlatChannelIsGated) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    ASSERT_TRUE(headset.injectFlatChannel("O1").has_value());
    auto engine = makeEngine(headset, constantScorer(0.9));
    const auto decisions = run(headset, engine, 4.0);
    ASSERT_FALSE(decisions.empty());
    EXPECT_EQ(decisions.back().decision.gateReasons, std::vector<std::string>{kGateFlat});
    EXPECT_FALSE(decisions.back().decision.move);
}

TEST(DecoderEngine, ClassifierFailureIsAGateNotACrash) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    auto engine = makeEngine(headset, [](const SampleMatrix&) -> Result<double> {
        return fail(ErrorCode::ModelInvalid, "encoder.onnx: forward failed");
    });
    const auto decisions = run(headset, engine, 3.0);
    ASSERT_FALSE(decisions.empty());
    EXPECT_EQ(decisions.back().decision.gateReasons, std::vector<std::string>{kGateScorer});
}

TEST(DecoderEngine, SourceFaultRelaxesToRestWithTheReason) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    DecoderConfig config;
    config.policy.smoothingSec = 0.0;
    auto engine = makeEngine(headset, constantScorer(0.95), config);
    const auto decisions = run(headset, engine, 4.0);
    ASSERT_TRUE(decisions.back().decision.move);
    const auto fault = engine.fault(kGateDisconnected, 42);
    EXPECT_FALSE(fault.decision.move);
    EXPECT_TRUE(fault.changed);
    EXPECT_EQ(fault.decision.gateReasons, std::vector<std::string>{kGateDisconnected});
    EXPECT_EQ(fault.decision.newestSampleNs, 42);
    EXPECT_EQ(engine.stats().gated.at(kGateDisconnected), 1U);
}

TEST(DecoderEngine, RefusesASourceWithoutTheModelChannels) {
    SourceInfo info;
    info.channelLabels = {"C3", "Cz", "C4"};
    info.sampleRateHz = 128.0;
    const auto engine =
        DecoderEngine::create(dsp::PreprocessConfig{}, info, constantScorer(0.5), {});
    ASSERT_FALSE(engine.has_value());
    EXPECT_EQ(engine.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(engine.error().detail.find("F7"), std::string::npos) << engine.error().detail;
}

// The demo and the GUI signal each new cue: a movement latched at the end of a movement trial
// must not be held into the following rest trial.
TEST(DecoderEngine, CueSignalRestartsThePolicyFromRest) {
    SimulatedHeadset headset(quietUnpaced());
    ASSERT_TRUE(headset.start().has_value());
    // p(move) 0.9 for the first 6 s of windows, then 0.5: between the hysteresis thresholds,
    // so without a reset the latched movement is held for ever.
    double clockSec = 0.0;
    WindowScorer scorer = [&clockSec](const SampleMatrix&) -> Result<double> {
        return clockSec < 6.0 ? 0.9 : 0.5;
    };
    auto engine = makeEngine(headset, scorer);
    const CueSignal cue = engine.cueSignal();
    std::vector<WindowDecision> decisions;
    SampleBlock block;
    bool signalled = false;
    std::size_t firstAfterCue = 0;
    while (clockSec < 12.0) {
        ASSERT_TRUE(headset.read(block, std::chrono::milliseconds(10)).has_value());
        clockSec = static_cast<double>(headset.samplesGenerated()) / headset.info().sampleRateHz;
        if (!signalled && clockSec >= 7.0) {
            ASSERT_TRUE(decisions.back().decision.move);  // latched, held at p = 0.5
            std::thread([&cue] { cue.notify(); }).join(); // from another thread
            signalled = true;
            firstAfterCue = decisions.size();
        }
        ASSERT_TRUE(engine.process(block, {}, decisions).has_value());
    }
    ASSERT_GT(decisions.size(), firstAfterCue + 8);
    const auto& reset = decisions[firstAfterCue];
    EXPECT_TRUE(reset.cueReset);
    EXPECT_FALSE(reset.decision.move);
    EXPECT_TRUE(reset.changed); // the hand opens
    // The windows that end within the cue hold are marked as not used, and only those.
    const double cueSec = reset.streamTimeSec;
    std::size_t held = 0;
    for (std::size_t i = firstAfterCue; i < decisions.size(); ++i) {
        EXPECT_FALSE(decisions[i].decision.move) << "window " << i;
        EXPECT_EQ(decisions[i].cueReset, i == firstAfterCue);
        const bool inHold =
            decisions[i].streamTimeSec < cueSec + DecisionPolicyConfig{}.cueHoldSec - 1e-9;
        EXPECT_EQ(decisions[i].cueHold, inHold) << "window " << i;
        held += decisions[i].cueHold ? 1U : 0U;
    }
    EXPECT_GE(held, 2U);
    for (std::size_t i = 0; i < firstAfterCue; ++i) {
        EXPECT_FALSE(decisions[i].cueHold) << "window " << i << " (no cue yet)";
    }
}

} // namespace
} // namespace neurohand::engine
