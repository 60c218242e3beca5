// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/replay_session.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

namespace neurohand::engine {

namespace {

std::string trim(const std::string& text) {
    const auto first = text.find_first_not_of(" \t");
    if (first == std::string::npos) {
        return {};
    }
    const auto last = text.find_last_not_of(" \t");
    return text.substr(first, last - first + 1);
}

int blockClass(const data::LabelRule& rule, const Event& e) {
    const auto it = rule.classes.find(trim(e.label));
    return it == rule.classes.end() ? -1 : it->second;
}

} // namespace

int windowTruth(const std::vector<Event>& events, const data::LabelRule& rule, double endSec,
                double windowSec, double guardSec) {
    const double startSec = endSec - windowSec;
    if (rule.kind == data::LabelRule::Kind::Blocks) {
        for (const auto& e : events) {
            const int cls = blockClass(rule, e);
            if (cls < 0 || e.durationSec <= 0.0) {
                continue;
            }
            if (startSec >= e.onsetSec - 1e-9 && endSec <= e.onsetSec + e.durationSec + 1e-9) {
                return cls;
            }
        }
        return -1;
    }
    // WAY-EEG-GAL: grasp moments and inter-trial rest.
    const double centre = (startSec + endSec) / 2.0;
    double lastRelease = -1e300;
    for (const auto& e : events) {
        const auto label = trim(e.label);
        const double moment = e.onsetSec + e.durationSec / 2.0;
        if (label == "FirstDigitTouch" && std::abs(centre - moment) <= windowSec / 4.0) {
            return data::kLabelMove;
        }
        if (label == "BothReleased" && moment < startSec) {
            lastRelease = std::max(lastRelease, moment);
        }
    }
    if (lastRelease < -1e299) {
        return -1;
    }
    for (const auto& e : events) {
        const double from = e.onsetSec - guardSec;
        const double to = e.onsetSec + e.durationSec + guardSec;
        if (to > startSec && from < endSec) {
            return -1; // too close to an event
        }
        if (trim(e.label) == "HandStart" && e.onsetSec > lastRelease && e.onsetSec < startSec) {
            return -1; // a trial has begun since the last release
        }
    }
    return data::kLabelRest;
}

Result<ReplayReport> runReplay(ReplaySource& source, DecoderEngine& engine,
                               const data::LabelRule& rule, std::uint64_t bootstrapSeed) {
    ReplayOptions options;
    options.bootstrapSeed = bootstrapSeed;
    return runReplay(source, engine, rule, options);
}

Result<ReplayReport> runReplay(ReplaySource& source, DecoderEngine& engine,
                               const data::LabelRule& rule, const ReplayOptions& options) {
    const std::uint64_t bootstrapSeed = options.bootstrapSeed;
    ReplayReport report;
    if (auto started = source.start(); !started) {
        return std::unexpected(started.error());
    }
    const auto begin = std::chrono::steady_clock::now();
    SampleBlock block;
    const auto& recording = source.recording();
    const auto maxBlocks = static_cast<std::uint64_t>(recording.sampleCount()) + 16;
    for (std::uint64_t i = 0; i < maxBlocks && !source.atEnd(); ++i) {
        auto n = source.read(block, std::chrono::milliseconds(1000));
        if (!n) {
            if (source.atEnd()) {
                break;
            }
            return std::unexpected(n.error());
        }
        if (options.cueReset && rule.kind == data::LabelRule::Kind::Blocks) {
            for (const auto& e : block.events) {
                if (blockClass(rule, e) >= 0) {
                    engine.resetPolicyAtCue(); // a new cue: the next window restarts the policy
                    break;
                }
            }
        }
        if (auto processed = engine.process(block, {}, report.decisions); !processed) {
            return std::unexpected(processed.error());
        }
    }
    source.stop();
    report.wallSec =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
    report.recordingSec = recording.durationSec();
    report.stats = engine.stats();

    // Score the decisions that are labelled and ungated; clusters keep the windows of one
    // labelled block together in the bootstrap (they overlap, so they are not independent).
    const double windowSec = engine.config().windowSec;
    std::vector<int> truthDecided;
    std::vector<int> predDecided;
    std::vector<std::string> clustersDecided;
    std::vector<int> truthWindows;
    std::vector<int> predWindows;
    std::vector<std::string> clustersWindows;
    for (const auto& d : report.decisions) {
        const int truth = windowTruth(recording.events, rule, d.streamTimeSec, windowSec);
        report.truth.push_back(truth);
        const int raw = std::isnan(d.rawProbability) ? -1 : (d.rawProbability >= 0.5 ? 1 : 0);
        report.rawPrediction.push_back(raw);
        if (truth < 0 || !d.decision.usable()) {
            continue;
        }
        // The block a window belongs to: its label and the block's onset, as text.
        std::string cluster = std::to_string(truth);
        for (const auto& e : recording.events) {
            if (d.streamTimeSec - windowSec >= e.onsetSec - 1e-9 &&
                d.streamTimeSec <= e.onsetSec + e.durationSec + 1e-9) {
                cluster = e.label + "@" + std::to_string(e.onsetSec);
                break;
            }
        }
        truthDecided.push_back(truth);
        predDecided.push_back(d.decision.move ? 1 : 0);
        clustersDecided.push_back(cluster);
        truthWindows.push_back(truth);
        predWindows.push_back(raw);
        clustersWindows.push_back(cluster);
    }
    if (!truthDecided.empty()) {
        report.decided = model::bootstrapMetrics(truthDecided, predDecided, clustersDecided, 1000,
                                                 bootstrapSeed);
        report.windows = model::bootstrapMetrics(truthWindows, predWindows, clustersWindows, 1000,
                                                 bootstrapSeed);
    }

    // Trial-level scoring, block by block, as the therapy session scores its cue trials.
    if (rule.kind == data::LabelRule::Kind::Blocks) {
        TrialTracker tracker(options.trialScoreDelaySec);
        for (const auto& e : recording.events) {
            const int cls = blockClass(rule, e);
            if (cls < 0 || e.durationSec <= 0.0) {
                continue;
            }
            (void)tracker.begin(cls == data::kLabelMove ? Cue::Move : Cue::Rest, e.onsetSec);
            for (const auto& d : report.decisions) {
                if (d.streamTimeSec >= e.onsetSec && d.streamTimeSec < e.onsetSec + e.durationSec) {
                    tracker.add(d, d.streamTimeSec);
                }
            }
            (void)tracker.end(e.onsetSec + e.durationSec);
        }
        report.trials = tracker.results();
    }

    // Detection delay per movement block.
    if (rule.kind == data::LabelRule::Kind::Blocks) {
        for (const auto& e : recording.events) {
            if (blockClass(rule, e) != data::kLabelMove || e.durationSec <= 0.0) {
                continue;
            }
            ++report.moveBlocks;
            for (const auto& d : report.decisions) {
                if (d.streamTimeSec >= e.onsetSec &&
                    d.streamTimeSec <= e.onsetSec + e.durationSec && d.decision.move &&
                    d.decision.usable()) {
                    ++report.detectedBlocks;
                    report.detectionDelaySec.push_back(d.streamTimeSec - e.onsetSec);
                    break;
                }
            }
        }
    }
    return report;
}

} // namespace neurohand::engine
