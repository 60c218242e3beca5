// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/dsp/ica.h>
#include <neurohand/engine/dsp/montage.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/engine/model/window_decoder.h>
#include <neurohand/engine/model/windows_io.h>
#include <neurohand/engine/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <set>
#include <utility>

namespace neurohand::engine::calibration {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// DecisionPolicyConfig's default hysteresis band (engine/realtime, not linked here).
struct DecisionPolicyDefaults {
    double on = 0.6;
    double off = 0.4;
};

constexpr const char* kAccuracyMethod =
    "window level: every window predicted once by the model of the grouped k-fold whose test "
    "side holds its trial (overlapping windows of a trial never straddle train and test); 95 % "
    "percentile bootstrap resampling whole trials";

std::string trimmed(const std::string& s) {
    const auto a = s.find_first_not_of(" \t");
    if (a == std::string::npos) {
        return {};
    }
    const auto b = s.find_last_not_of(" \t");
    return s.substr(a, b - a + 1);
}

std::string where(const Recording& recording) {
    return "calibration: " + (recording.path.empty() ? std::string("recording") : recording.path);
}

Result<std::string> recordingHash(const Recording& recording) {
    std::error_code ec;
    if (!recording.path.empty() && fs::is_regular_file(recording.path, ec)) {
        return model::sha256OfFile(recording.path);
    }
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(recording.samplesUv.data());
    return model::sha256Hex(std::span<const std::uint8_t>(
        bytes, static_cast<std::size_t>(recording.samplesUv.size()) * sizeof(float)));
}

/// Cue blocks per class the rule finds among the events (before any window is cut).
std::pair<int, int> cueBlocks(const Recording& recording, const data::LabelRule& rule) {
    int rest = 0;
    int move = 0;
    if (rule.kind == data::LabelRule::Kind::WayEegGal) {
        for (const Event& e : recording.events) {
            move += e.label == "FirstDigitTouch" ? 1 : 0;
            rest += e.label == "BothReleased" ? 1 : 0;
        }
        return {rest, move};
    }
    for (const Event& e : recording.events) {
        const auto it = rule.classes.find(trimmed(e.label));
        if (it != rule.classes.end()) {
            (it->second == data::kLabelMove ? move : rest) += 1;
        }
    }
    return {rest, move};
}

std::string countsText(int rest, int move) {
    return std::to_string(rest) + " rest and " + std::to_string(move) + " move";
}

/// Rows of `features` at `indices`.
model::FeatureMatrix rowsAt(const model::FeatureMatrix& features,
                            const std::vector<std::size_t>& indices) {
    model::FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), features.cols());
    for (std::size_t k = 0; k < indices.size(); ++k) {
        out.row(static_cast<Eigen::Index>(k)) = features.row(static_cast<Eigen::Index>(indices[k]));
    }
    return out;
}

Result<std::unique_ptr<model::Classifier>> fitClassifier(const std::string& kind,
                                                         const model::FeatureMatrix& features,
                                                         const std::vector<int>& labels) {
    auto classifier = model::makeClassifier(kind);
    if (!classifier) {
        return std::unexpected(classifier.error());
    }
    if (auto fitted = (*classifier)->fit(features, labels); !fitted) {
        return std::unexpected(fitted.error());
    }
    return std::move(*classifier);
}

/// A decoder candidate resolved: the CAE latents (featureKind empty) or a window decoder.
struct Candidate {
    std::string name;
    std::string decoder;
    std::string classifierKind;
    std::string featureKind;
};

/// What the candidates are fitted on, the same windows in the same order: the CAE latents of
/// the normalised windows, and the µV windows for the window decoders.
struct CandidateData {
    const model::FeatureMatrix* latents = nullptr;
    const model::WindowDataset* microvolts = nullptr;
    const model::WindowDataset* normalised = nullptr;
};

struct FittedDecoder {
    std::unique_ptr<model::FeatureExtractor> features; ///< nullptr: the CAE latents
    std::unique_ptr<model::Classifier> classifier;
};

/// Classifier input of `rows` for `fitted`.
Result<model::FeatureMatrix> featuresOf(const FittedDecoder& fitted, const CandidateData& data,
                                        const std::vector<std::size_t>& rows) {
    if (!fitted.features) {
        return rowsAt(*data.latents, rows);
    }
    return fitted.features->transform(*data.microvolts, rows);
}

/// `candidate` fitted on the windows at `train` (extractor, then classifier with its default
/// parameters).
Result<FittedDecoder> fitCandidate(const Candidate& candidate, const CandidateData& data,
                                   const std::vector<std::size_t>& train) {
    FittedDecoder out;
    if (!candidate.featureKind.empty()) {
        auto extractor = model::makeFeatureExtractor(candidate.featureKind);
        if (!extractor) {
            return std::unexpected(extractor.error());
        }
        if (auto ok = (*extractor)->fit(*data.microvolts, train); !ok) {
            return fail(ErrorCode::InvalidInput, candidate.featureKind + ": " + ok.error().detail);
        }
        out.features = std::move(*extractor);
    }
    auto rows = featuresOf(out, data, train);
    if (!rows) {
        return fail(ErrorCode::InvalidInput, candidate.featureKind + ": " + rows.error().detail);
    }
    auto classifier =
        fitClassifier(candidate.classifierKind, *rows, model::labelsAt(*data.normalised, train));
    if (!classifier) {
        return std::unexpected(classifier.error());
    }
    out.classifier = std::move(*classifier);
    return out;
}

/// Windows of `processed` by `rule`, keyed by (trial, first sample) so that two chains over the
/// same recording can be matched window for window.
using WindowKey = std::pair<int, long long>;

std::map<WindowKey, data::Window> keyed(data::WindowSet&& set, double rateHz) {
    std::map<WindowKey, data::Window> out;
    for (auto& w : set.windows) {
        const WindowKey key{w.group, std::llround(w.onsetSec * rateHz)};
        out.emplace(key, std::move(w));
    }
    return out;
}

double balancedAccuracyAt(const std::vector<double>& p, const std::vector<int>& labels, double t,
                          double* tpr = nullptr, double* tnr = nullptr) {
    std::size_t pos = 0;
    std::size_t neg = 0;
    std::size_t tp = 0;
    std::size_t tn = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const bool move = p[i] >= t;
        if (labels[i] == data::kLabelMove) {
            ++pos;
            tp += move ? 1 : 0;
        } else {
            ++neg;
            tn += move ? 0 : 1;
        }
    }
    const double a = pos > 0 ? static_cast<double>(tp) / static_cast<double>(pos) : 0.0;
    const double b = neg > 0 ? static_cast<double>(tn) / static_cast<double>(neg) : 0.0;
    if (tpr != nullptr) {
        *tpr = a;
    }
    if (tnr != nullptr) {
        *tnr = b;
    }
    return 0.5 * (a + b);
}

/// The out-of-fold p(move) smoothed per trial in onset order with the policy's exponential
/// moving average (the first window of a trial starts the average, like the policy after a
/// reset); `hopSec` apart within a trial.
std::vector<double> smoothedPerTrial(const std::vector<double>& p, const model::WindowDataset& set,
                                     double smoothingSec) {
    if (!(smoothingSec > 0.0)) {
        return p;
    }
    std::map<std::string, std::vector<std::size_t>> byTrial;
    for (std::size_t i = 0; i < p.size(); ++i) {
        byTrial[set.blockKey(i)].push_back(i);
    }
    std::vector<double> out(p.size(), 0.0);
    for (auto& [trial, indices] : byTrial) {
        std::sort(indices.begin(), indices.end(), [&set](std::size_t a, std::size_t b) {
            return set.onsetSec[a] < set.onsetSec[b];
        });
        double smoothed = p[indices.front()];
        double last = set.onsetSec[indices.front()];
        for (const std::size_t i : indices) {
            const double dt = std::max(0.0, set.onsetSec[i] - last);
            smoothed += (p[i] - smoothed) * (1.0 - std::exp(-dt / smoothingSec));
            last = set.onsetSec[i];
            out[i] = smoothed;
        }
    }
    return out;
}

/// Exponential smoothing of one trial's sequence, like DecisionPolicy after a reset.
std::vector<double> smoothedSequence(const TrialSequence& trial, double smoothingSec) {
    std::vector<double> out(trial.probability.size(), 0.0);
    double smoothed = 0.0;
    double last = 0.0;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const double p = std::clamp(trial.probability[i], 0.0, 1.0);
        if (i == 0) {
            smoothed = p;
        } else {
            const double dt = std::max(0.0, trial.timeSec[i] - last);
            smoothed +=
                (p - smoothed) * (smoothingSec > 0.0 ? 1.0 - std::exp(-dt / smoothingSec) : 1.0);
        }
        last = trial.timeSec[i];
        out[i] = smoothed;
    }
    return out;
}

/// DecisionPolicy (no gates) replayed over `order` of `trials` without a reset; fired[k] when a
/// move decision falls in trial k at or after its onset + scoreDelaySec, as TrialTracker scores.
std::vector<bool> replayPolicy(const std::vector<TrialSequence>& trials,
                               const std::vector<std::size_t>& order, double on, double off,
                               const PolicyReplay& r) {
    std::vector<bool> fired(trials.size(), false);
    bool move = false;
    bool has = false;
    double smoothed = 0.0;
    double last = 0.0;
    bool candidate = false;
    double since = 0.0;
    double lastMoveEnd = -1e300;
    for (const std::size_t k : order) {
        const TrialSequence& trial = trials[k];
        for (std::size_t i = 0; i < trial.probability.size(); ++i) {
            const double time = trial.timeSec[i];
            const double p = std::clamp(trial.probability[i], 0.0, 1.0);
            if (!has) {
                smoothed = p;
                has = true;
            } else {
                const double dt = std::max(0.0, time - last);
                smoothed += (p - smoothed) *
                            (r.smoothingSec > 0.0 ? 1.0 - std::exp(-dt / r.smoothingSec) : 1.0);
            }
            last = time;
            bool wanted = move;
            if (!move && smoothed >= on) {
                wanted = true;
            } else if (move && smoothed <= off) {
                wanted = false;
            }
            if (wanted != move) {
                if (!candidate) {
                    candidate = true;
                    since = time;
                }
                if (time - since + 1e-9 >= r.dwellSec &&
                    !(wanted && time - lastMoveEnd < r.refractorySec)) {
                    move = wanted;
                    candidate = false;
                    if (!wanted) {
                        lastMoveEnd = time;
                    }
                }
            } else {
                candidate = false;
            }
            if (move && time + 1e-9 >= trial.onsetSec + r.scoreDelaySec) {
                fired[k] = true;
            }
        }
    }
    return fired;
}

} // namespace

DecisionThresholds chooseTrialDecisionThreshold(const std::vector<TrialSequence>& trials,
                                                const PolicyReplay& replay) {
    std::vector<std::size_t> order(trials.size());
    for (std::size_t k = 0; k < order.size(); ++k) {
        order[k] = k;
    }
    std::sort(order.begin(), order.end(), [&trials](std::size_t a, std::size_t b) {
        return trials[a].onsetSec < trials[b].onsetSec;
    });
    std::vector<double> flat;
    std::vector<int> flatLabels;
    int moveTrials = 0;
    int restTrials = 0;
    for (const std::size_t k : order) {
        const auto s = smoothedSequence(trials[k], replay.smoothingSec);
        flat.insert(flat.end(), s.begin(), s.end());
        flatLabels.insert(flatLabels.end(), s.size(), trials[k].label);
        (trials[k].label == data::kLabelMove ? moveTrials : restTrials) += 1;
    }
    struct Score {
        double ba = 0.0;
        double tpr = 0.0;
        double fpr = 0.0;
    };
    const auto trialScore = [&](double on, double off) {
        const std::vector<bool> fired = replayPolicy(trials, order, on, off, replay);
        int tp = 0;
        int fp = 0;
        for (std::size_t k = 0; k < trials.size(); ++k) {
            (trials[k].label == data::kLabelMove ? tp : fp) += fired[k] ? 1 : 0;
        }
        Score s;
        s.tpr = moveTrials > 0 ? static_cast<double>(tp) / moveTrials : 0.0;
        s.fpr = restTrials > 0 ? static_cast<double>(fp) / restTrials : 0.0;
        s.ba = 0.5 * (s.tpr + 1.0 - s.fpr);
        return s;
    };
    const DecisionPolicyDefaults defaults;
    double bestOn = defaults.on;
    double bestOff = defaults.off;
    if (moveTrials > 0 && restTrials > 0) {
        Score bestScore = trialScore(bestOn, bestOff);
        const auto distance = [&defaults](double on, double off) {
            return std::hypot(on - defaults.on, off - defaults.off);
        };
        for (int i = 0; i <= 90; ++i) {
            const double on = (5 + i) / 100.0;
            for (int j = 0; j <= i; ++j) {
                const double off = (5 + j) / 100.0;
                if (off > on - replay.minBand + 1e-9) {
                    continue;
                }
                const Score s = trialScore(on, off);
                const bool better = s.ba > bestScore.ba + 1e-12 ||
                                    (std::abs(s.ba - bestScore.ba) <= 1e-12 &&
                                     distance(on, off) < distance(bestOn, bestOff) - 1e-12);
                if (better) {
                    bestOn = on;
                    bestOff = off;
                    bestScore = s;
                }
            }
        }
    }
    DecisionThresholds out;
    out.objective = "trial";
    out.smoothingSec = replay.smoothingSec;
    out.onThreshold = bestOn;
    out.offThreshold = bestOff;
    out.threshold = 0.5 * (bestOn + bestOff);
    out.margin = 0.5 * (bestOn - bestOff);
    if (!flat.empty()) {
        out.balancedAccuracyCv = balancedAccuracyAt(
            flat, flatLabels, out.threshold, &out.truePositiveRateCv, &out.trueNegativeRateCv);
        out.balancedAccuracyAtHalf = balancedAccuracyAt(flat, flatLabels, 0.5);
    }
    if (moveTrials > 0 && restTrials > 0) {
        const Score at = trialScore(out.onThreshold, out.offThreshold);
        out.trialBalancedAccuracyCv = at.ba;
        out.trialTruePositiveRateCv = at.tpr;
        out.trialFalsePositiveRateCv = at.fpr;
        out.trialBalancedAccuracyAtDefault = trialScore(defaults.on, defaults.off).ba;
    }
    return out;
}

DecisionThresholds chooseDecisionThreshold(const std::vector<double>& probabilities,
                                           const std::vector<int>& labels, double margin) {
    DecisionThresholds out;
    out.margin = margin;
    const auto clampP = [](double v) { return std::clamp(v, 0.01, 0.99); };
    const auto finish = [&](double t) {
        out.threshold = t;
        out.onThreshold = clampP(t + margin);
        out.offThreshold = clampP(t - margin);
        if (probabilities.size() == labels.size() && !probabilities.empty()) {
            out.balancedAccuracyCv = balancedAccuracyAt(
                probabilities, labels, t, &out.truePositiveRateCv, &out.trueNegativeRateCv);
            out.balancedAccuracyAtHalf = balancedAccuracyAt(probabilities, labels, 0.5);
        }
        return out;
    };
    const bool usable = probabilities.size() == labels.size() &&
                        std::count(labels.begin(), labels.end(), data::kLabelMove) > 0 &&
                        std::count(labels.begin(), labels.end(), data::kLabelMove) <
                            static_cast<std::ptrdiff_t>(labels.size());
    if (!usable) {
        return finish(0.5);
    }
    double best = 0.5;
    double bestBa = balancedAccuracyAt(probabilities, labels, 0.5);
    for (int k = 0; k <= 180; ++k) {
        const double t = 0.05 + 0.005 * k;
        const double ba = balancedAccuracyAt(probabilities, labels, t);
        if (ba > bestBa + 1e-12 ||
            (std::abs(ba - bestBa) <= 1e-12 && std::abs(t - 0.5) < std::abs(best - 0.5))) {
            best = t;
            bestBa = ba;
        }
    }
    return finish(best);
}

std::vector<std::string> autoCandidates() {
    return {kBaseCandidate, "ts+logreg", "mdm"};
}

Result<std::vector<std::string>> resolveCandidates(const std::vector<std::string>& decoders) {
    if (decoders.empty()) {
        return fail(ErrorCode::InvalidInput,
                    "calibration: no decoder candidate (use \"base\", \"auto\" or window "
                    "decoders such as \"mdm\", \"ts+logreg\")");
    }
    std::vector<std::string> out;
    const auto add = [&out](const std::string& name) {
        if (std::find(out.begin(), out.end(), name) == out.end()) {
            out.push_back(name);
        }
    };
    for (const std::string& raw : decoders) {
        const std::string name = trimmed(raw);
        if (name == kAutoCandidate) {
            for (const std::string& c : autoCandidates()) {
                add(c);
            }
            continue;
        }
        if (name == kBaseCandidate) {
            add(name);
            continue;
        }
        auto spec = model::parseWindowDecoder(name);
        if (!spec) {
            return fail(ErrorCode::InvalidInput,
                        "calibration: decoder candidate: " + spec.error().detail);
        }
        if (!spec->has_value()) {
            return fail(ErrorCode::InvalidInput,
                        "calibration: decoder candidate '" + name +
                            "' is not one of base, auto, mdm, ts+<classifier>, csp+<classifier>");
        }
        add(name);
    }
    const auto base = std::find(out.begin(), out.end(), std::string(kBaseCandidate));
    if (base != out.end()) {
        std::rotate(out.begin(), base, base + 1);
    }
    return out;
}

json CalibrationResult::toJson() const {
    json removed = json::array();
    for (std::size_t i = 0; i < icaComponentsRemoved.size(); ++i) {
        removed.push_back(
            {{"index", icaComponentsRemoved[i]},
             {"reason", i < icaComponentReasons.size() ? icaComponentReasons[i] : std::string()}});
    }
    json scored = json::array();
    for (const CandidateScore& c : candidates) {
        scored.push_back({{"name", c.name},
                          {"decoder", c.decoder},
                          {"classifier", c.classifierKind},
                          {"accuracy", model::toJson(c.accuracy)},
                          {"trial_accuracy", model::toJson(c.trialAccuracy)},
                          {"macro_f1", model::toJson(c.window.macroF1)}});
    }
    return {{"recording", recordingPath},
            {"recording_sha256", recordingSha256},
            {"decoder", decoder},
            {"decoder_selection",
             {{"candidates", scored},
              {"chosen", chosen},
              {"criterion", "highest window-level grouped k-fold CV accuracy, the same folds and "
                            "windows for every candidate; ties to the earlier candidate (base "
                            "first); window decoders use their default classifier parameters"}}},
            {"label_rule", labelRule},
            {"trials", {{"rest", trialsRest}, {"move", trialsMove}}},
            {"windows", {{"rest", windowsRest}, {"move", windowsMove}, {"gated", windowsGated}}},
            {"window_sec", windowSec},
            {"hop_sec", hopSec},
            {"folds", folds},
            {"classifier", classifierKind},
            {"ica", {{"refitted", icaRefitted}, {"components_removed", removed}}},
            {"accuracy_method", kAccuracyMethod},
            {"calibrated_accuracy", model::toJson(calibratedAccuracy)},
            {"base_accuracy", model::toJson(baseAccuracy)},
            {"calibrated_trial_accuracy", model::toJson(calibratedTrialAccuracy)},
            {"base_trial_accuracy", model::toJson(baseTrialAccuracy)},
            {"calibrated_window_metrics", model::toJson(calibratedWindow)},
            {"base_window_metrics", model::toJson(baseWindow)},
            {"decision",
             {{"threshold", decision.threshold},
              {"on_threshold", decision.onThreshold},
              {"off_threshold", decision.offThreshold},
              {"balanced_accuracy_cv", decision.balancedAccuracyCv},
              {"balanced_accuracy_at_0_5_cv", decision.balancedAccuracyAtHalf},
              {"true_positive_rate_cv", decision.truePositiveRateCv},
              {"true_negative_rate_cv", decision.trueNegativeRateCv},
              {"smoothing_sec", decision.smoothingSec},
              {"margin", decision.margin},
              {"objective", decision.objective},
              {"trial_balanced_accuracy_cv", decision.trialBalancedAccuracyCv},
              {"trial_balanced_accuracy_at_default_cv", decision.trialBalancedAccuracyAtDefault},
              {"trial_true_positive_rate_cv", decision.trialTruePositiveRateCv},
              {"trial_false_positive_rate_cv", decision.trialFalsePositiveRateCv},
              {"method",
               decision.objective == "trial"
                   ? "out-of-fold p(move) of every window; the online policy (smoothing_sec, "
                     "on/off hysteresis, dwell, refractory) replayed over all calibration trials "
                     "in order without a reset; a trial fires on a move decision from onset + "
                     "score delay; on and off searched on the grid 0.05..0.95 step 0.01 "
                     "(off <= on - 0.05) maximising the balanced accuracy of firing vs cue (ties: "
                     "closest to the default 0.6/0.4); threshold = (on+off)/2, margin = (on-off)/2"
                   : "out-of-fold p(move) of every window, exponentially smoothed per trial "
                     "with smoothing_sec; threshold maximising window balanced accuracy on the "
                     "grid 0.05..0.95 step 0.005 (ties: closest to 0.5); on/off = threshold "
                     "+/- margin"}}},
            {"base_model_json_sha256", baseModelJsonSha256},
            {"created_utc", createdUtc},
            {"seconds", seconds}};
}

Result<CalibrationResult> calibrateBundle(const model::ModelBundle& base,
                                          const Recording& recording, const data::LabelRule& rule,
                                          const CalibrationOptions& options,
                                          const fs::path& outBundle) {
    const auto started = std::chrono::steady_clock::now();
    const std::string at = where(recording);
    const dsp::PreprocessConfig& baseConfig = base.preprocess();
    const double windowSec = base.info().samples / baseConfig.targetRateHz;
    if (std::abs(options.windowSec - windowSec) > 1e-6) {
        return fail(ErrorCode::InvalidInput, at + ": window " + std::to_string(options.windowSec) +
                                                 " s differs from the bundle's " +
                                                 std::to_string(windowSec) + " s");
    }
    if (!(options.hopSec > 0.0) || options.folds < 2 || options.bootstrap < 1) {
        return fail(ErrorCode::InvalidInput,
                    at + ": hop must be > 0 s, folds >= 2 and bootstrap >= 1");
    }
    if (!(options.decisionMargin >= 0.0 && options.decisionMargin < 0.5) ||
        !(options.decisionSmoothingSec >= 0.0 && std::isfinite(options.decisionSmoothingSec))) {
        return fail(ErrorCode::InvalidInput,
                    at + ": decision margin must be in [0, 0.5) and smoothing >= 0 s");
    }
    if (base.info().decoder != model::kCaeDecoder) {
        return fail(ErrorCode::InvalidInput,
                    at + ": the base bundle's decoder is '" + base.info().decoder +
                        "'; calibration re-fits the classifier on a CAE encoder's latent and "
                        "needs a '" +
                        model::kCaeDecoder + "' bundle");
    }
    const std::string kind =
        options.classifierKind.empty() ? base.info().classifierKind : options.classifierKind;
    if (auto probe = model::makeClassifier(kind); !probe) {
        return fail(ErrorCode::InvalidInput, at + ": " + probe.error().detail);
    }
    auto candidateNames = resolveCandidates(options.decoders);
    if (!candidateNames) {
        return fail(ErrorCode::InvalidInput, at + ": " + candidateNames.error().detail);
    }
    // Cheap checks first: the montage, then the cue blocks.
    auto montage = dsp::Montage::fromLabels(recording.channelLabels, baseConfig.channelLabels);
    if (!montage) {
        return fail(ErrorCode::InvalidInput, at + ": " + montage.error().detail);
    }
    const auto [blocksRest, blocksMove] = cueBlocks(recording, rule);
    if (blocksRest < 2 || blocksMove < 2) {
        return fail(ErrorCode::InvalidInput,
                    at + ": " + countsText(blocksRest, blocksMove) + " cue blocks for label rule " +
                        rule.name + "; calibration needs at least 2 trials of each class");
    }

    CalibrationResult result;
    result.recordingPath = recording.path;
    result.labelRule = rule.name;
    result.windowSec = windowSec;
    result.hopSec = options.hopSec;
    result.classifierKind = kind;
    result.createdUtc = model::utcNow();

    // The calibrated chain: the base preprocessing, with this recording's ICA when asked.
    dsp::PreprocessConfig baseRaw = baseConfig;
    baseRaw.normMean.clear();
    baseRaw.normStd.clear();
    dsp::PreprocessConfig calibratedRaw = baseRaw;
    if (options.refitIca) {
        SampleMatrix montaged;
        if (auto ok = montage->apply(recording.samplesUv, montaged); !ok) {
            return fail(ErrorCode::InvalidInput, at + ": " + ok.error().detail);
        }
        auto ica = dsp::fitIca(montaged, baseConfig.channelLabels, recording.sampleRateHz);
        if (!ica) {
            return fail(ErrorCode::InvalidInput, at + ": ICA: " + ica.error().detail);
        }
        result.icaComponentsRemoved = ica->artifactComponents();
        for (const int c : result.icaComponentsRemoved) {
            result.icaComponentReasons.push_back(
                ica->components[static_cast<std::size_t>(c)].reason);
        }
        calibratedRaw.icaCleaning = ica->cleaningMatrix(result.icaComponentsRemoved);
        result.icaRefitted = true;
    }

    data::WindowOptions windowOptions;
    windowOptions.windowSec = windowSec;
    windowOptions.hopSec = options.hopSec;
    const auto cut = [&](const dsp::PreprocessConfig& config) -> Result<data::WindowSet> {
        auto pre =
            dsp::Preprocessor::create(config, recording.channelLabels, recording.sampleRateHz);
        if (!pre) {
            return fail(ErrorCode::InvalidInput, at + ": " + pre.error().detail);
        }
        auto processed = pre->processRecording(recording);
        if (!processed) {
            return fail(ErrorCode::InvalidInput, at + ": " + processed.error().detail);
        }
        auto set = data::extractWindows(*processed, rule, windowOptions);
        if (!set) {
            return fail(ErrorCode::InvalidInput, at + ": " + set.error().detail);
        }
        return set;
    };
    auto calibratedSet = cut(calibratedRaw);
    if (!calibratedSet) {
        return std::unexpected(calibratedSet.error());
    }
    const std::size_t candidates = calibratedSet->candidates;
    const double rate = baseConfig.targetRateHz;
    auto calibratedWindows = keyed(std::move(*calibratedSet), rate);
    std::map<WindowKey, data::Window> baseWindows;
    if (options.refitIca) {
        auto baseSet = cut(baseRaw);
        if (!baseSet) {
            return std::unexpected(baseSet.error());
        }
        baseWindows = keyed(std::move(*baseSet), rate);
    }

    // The same windows for both decoders: those that pass the gate in both chains.
    const std::string file = recording.path.empty() ? std::string("calibration") : recording.path;
    model::WindowDataset calibrated;
    model::WindowDataset baseline;
    for (auto& [key, w] : calibratedWindows) {
        if (options.refitIca) {
            const auto it = baseWindows.find(key);
            if (it == baseWindows.end()) {
                continue;
            }
            baseline.add(std::move(it->second.samples), w.label, w.group, file, w.onsetSec);
        }
        calibrated.add(std::move(w.samples), w.label, w.group, file, w.onsetSec);
    }
    if (!options.refitIca) {
        baseline = calibrated;
    }
    result.windowsGated = candidates - calibrated.size();
    std::set<int> restTrials;
    std::set<int> moveTrials;
    for (std::size_t i = 0; i < calibrated.size(); ++i) {
        (calibrated.labels[i] == data::kLabelMove ? moveTrials : restTrials)
            .insert(calibrated.groups[i]);
        (calibrated.labels[i] == data::kLabelMove ? result.windowsMove : result.windowsRest) += 1;
    }
    result.trialsRest = static_cast<int>(restTrials.size());
    result.trialsMove = static_cast<int>(moveTrials.size());
    if (result.trialsRest < 2 || result.trialsMove < 2) {
        return fail(ErrorCode::InvalidInput,
                    at + ": " + countsText(result.trialsRest, result.trialsMove) +
                        " trials with usable windows (of " + countsText(blocksRest, blocksMove) +
                        " cue blocks; " + std::to_string(result.windowsGated) +
                        " windows gated); calibration needs at least 2 trials of each class");
    }

    // Window decoders see the µV windows (identity normalisation), the CAE the base's.
    const bool anyWindowDecoder =
        std::any_of(candidateNames->begin(), candidateNames->end(),
                    [](const std::string& n) { return n != kBaseCandidate; });
    model::WindowDataset microvolts;
    if (anyWindowDecoder) {
        microvolts = calibrated;
    }
    const model::Normalisation norm{baseConfig.normMean, baseConfig.normStd};
    model::normalise(calibrated, norm);
    model::normalise(baseline, norm);
    auto latents = base.encoder().encodeAll(calibrated.samples);
    if (!latents) {
        return std::unexpected(latents.error());
    }
    auto baseLatents = options.refitIca ? base.encoder().encodeAll(baseline.samples)
                                        : Result<model::FeatureMatrix>(*latents);
    if (!baseLatents) {
        return std::unexpected(baseLatents.error());
    }

    // Grouped k-fold over trials: the same folds for every candidate.
    model::SplitOptions split;
    split.protocol = model::Protocol::KFold;
    split.folds = static_cast<std::size_t>(
        std::max(2, std::min({options.folds, result.trialsRest, result.trialsMove})));
    split.seed = options.seed;
    split.validationFraction = 0.0;
    split.minPerClass = 1;
    auto folds = model::makeFolds(calibrated, split);
    if (!folds) {
        return fail(ErrorCode::InvalidInput, at + ": windows too few for " +
                                                 std::to_string(split.folds) +
                                                 " folds: " + folds.error().detail);
    }
    result.folds = static_cast<int>(split.folds);

    std::vector<Candidate> resolved;
    for (const std::string& name : *candidateNames) {
        Candidate c;
        c.name = name;
        if (name == kBaseCandidate) {
            c.decoder = model::kCaeDecoder;
            c.classifierKind = kind;
        } else {
            auto spec = model::parseWindowDecoder(name);
            if (!spec || !spec->has_value()) {
                return fail(ErrorCode::InvalidInput, at + ": decoder candidate '" + name + "'");
            }
            c.featureKind = (*spec)->featureKind;
            c.classifierKind = (*spec)->classifier;
            c.decoder = model::kFeaturesDecoderPrefix + c.featureKind;
        }
        resolved.push_back(std::move(c));
    }
    const CandidateData data{&*latents, &microvolts, &calibrated};

    std::vector<std::string> trials;
    trials.reserve(calibrated.size());
    for (std::size_t i = 0; i < calibrated.size(); ++i) {
        trials.push_back(calibrated.blockKey(i));
    }
    const auto iterations = static_cast<std::size_t>(options.bootstrap);

    std::size_t best = 0;
    // Each candidate's out-of-fold p(move); the winner's feeds the decision thresholds.
    std::vector<std::vector<double>> outOfFoldBy(resolved.size());
    for (std::size_t c = 0; c < resolved.size(); ++c) {
        std::vector<int> predicted(calibrated.size(), -1);
        std::vector<double>& outOfFold = outOfFoldBy[c];
        outOfFold.assign(calibrated.size(), 0.5);
        const std::string label = resolved[c].name == kBaseCandidate
                                      ? std::string()
                                      : "candidate " + resolved[c].name + ": ";
        for (const model::Fold& fold : *folds) {
            std::vector<std::size_t> train = fold.train;
            train.insert(train.end(), fold.validation.begin(), fold.validation.end());
            auto fitted = fitCandidate(resolved[c], data, train);
            if (!fitted) {
                return fail(ErrorCode::InvalidInput,
                            at + ": " + label + fold.name + ": " + fitted.error().detail);
            }
            auto testRows = featuresOf(*fitted, data, fold.test);
            if (!testRows) {
                return fail(ErrorCode::InvalidInput,
                            at + ": " + label + fold.name + ": " + testRows.error().detail);
            }
            const auto out = fitted->classifier->predictAll(*testRows);
            const auto prob = fitted->classifier->probabilityAll(*testRows);
            for (std::size_t k = 0; k < fold.test.size(); ++k) {
                predicted[fold.test[k]] = out[k];
                outOfFold[fold.test[k]] = prob[k];
            }
        }
        if (std::count(predicted.begin(), predicted.end(), -1) != 0) {
            return fail(ErrorCode::InvalidInput, at + ": the folds left windows untested");
        }
        CandidateScore score;
        score.name = resolved[c].name;
        score.decoder = resolved[c].decoder;
        score.classifierKind = resolved[c].classifierKind;
        score.window =
            model::bootstrapMetrics(calibrated.labels, predicted, trials, iterations, options.seed);
        score.accuracy = score.window.accuracy;
        const auto votes = model::trialLevel(calibrated.labels, predicted, trials);
        score.trialAccuracy =
            model::bootstrapMetrics(votes.truth, votes.predicted, {}, iterations, options.seed)
                .accuracy;
        // Strictly better to replace an earlier candidate: ties go to the earlier (base first).
        if (c > 0 && score.accuracy.value > result.candidates[best].accuracy.value + 1e-12) {
            best = c;
        }
        result.candidates.push_back(std::move(score));
    }
    const Candidate& winner = resolved[best];
    const std::vector<double>& outOfFold = outOfFoldBy[best];
    result.chosen = winner.name;
    result.decoder = winner.decoder;
    result.classifierKind = winner.classifierKind;

    const std::vector<int> basePredicted = base.classifier().predictAll(*baseLatents);
    if (options.decisionObjective == CalibrationOptions::DecisionObjective::Trial) {
        std::map<std::string, std::vector<std::size_t>> byTrial;
        for (std::size_t i = 0; i < calibrated.size(); ++i) {
            byTrial[calibrated.blockKey(i)].push_back(i);
        }
        std::vector<TrialSequence> sequences;
        for (auto& [trial, indices] : byTrial) {
            std::sort(indices.begin(), indices.end(), [&calibrated](std::size_t a, std::size_t b) {
                return calibrated.onsetSec[a] < calibrated.onsetSec[b];
            });
            TrialSequence seq;
            seq.label = calibrated.labels[indices.front()];
            // Windows start at the block onset (if gated ones are missing: the first kept one).
            seq.onsetSec = calibrated.onsetSec[indices.front()];
            for (const std::size_t i : indices) {
                seq.timeSec.push_back(calibrated.onsetSec[i] + windowSec);
                seq.probability.push_back(outOfFold[i]);
            }
            sequences.push_back(std::move(seq));
        }
        PolicyReplay replay;
        replay.smoothingSec = options.decisionSmoothingSec;
        replay.dwellSec = options.decisionDwellSec;
        replay.refractorySec = options.decisionRefractorySec;
        replay.scoreDelaySec = options.decisionScoreDelaySec;
        result.decision = chooseTrialDecisionThreshold(sequences, replay);
    } else {
        result.decision = chooseDecisionThreshold(
            smoothedPerTrial(outOfFold, calibrated, options.decisionSmoothingSec),
            calibrated.labels, options.decisionMargin);
        result.decision.smoothingSec = std::max(0.0, options.decisionSmoothingSec);
    }

    result.calibratedWindow = result.candidates[best].window;
    result.baseWindow =
        model::bootstrapMetrics(calibrated.labels, basePredicted, trials, iterations, options.seed);
    result.calibratedAccuracy = result.calibratedWindow.accuracy;
    result.baseAccuracy = result.baseWindow.accuracy;
    result.calibratedTrialAccuracy = result.candidates[best].trialAccuracy;
    const auto baseTrials = model::trialLevel(calibrated.labels, basePredicted, trials);
    result.baseTrialAccuracy = model::bootstrapMetrics(baseTrials.truth, baseTrials.predicted, {},
                                                       iterations, options.seed)
                                   .accuracy;

    // The calibrated model: the winner fitted on every window.
    std::vector<std::size_t> all(calibrated.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
    }
    auto fitted = fitCandidate(winner, data, all);
    if (!fitted) {
        return fail(ErrorCode::InvalidInput, at + ": " + fitted.error().detail);
    }
    auto allRows = featuresOf(*fitted, data, all);
    if (!allRows) {
        return fail(ErrorCode::InvalidInput, at + ": " + allRows.error().detail);
    }
    const std::vector<double> fittedP = fitted->classifier->probabilityAll(*allRows);
    result.windows.reserve(calibrated.size());
    for (std::size_t i = 0; i < calibrated.size(); ++i) {
        result.windows.push_back({calibrated.groups[i], calibrated.onsetSec[i],
                                  calibrated.labels[i], outOfFold[i], fittedP[i]});
    }
    auto hash = recordingHash(recording);
    if (!hash) {
        return std::unexpected(hash.error());
    }
    result.recordingSha256 = *hash;
    if (auto baseHash = model::sha256OfFile(base.folder() / model::kModelFile)) {
        result.baseModelJsonSha256 = *baseHash;
    }
    result.bundle = outBundle;

    model::BundleParts parts;
    parts.classifier = fitted->classifier.get();
    parts.preprocess = baseConfig;
    parts.preprocess.icaCleaning = calibratedRaw.icaCleaning;
    parts.info = base.info();
    if (fitted->features) {
        // A window decoder, written like neurohand-cli train writes one.
        parts.features = fitted->features.get();
        parts.preprocess.normMean.assign(baseConfig.channelLabels.size(), 0.0F);
        parts.preprocess.normStd.assign(baseConfig.channelLabels.size(), 1.0F);
        parts.info.decoder = winner.decoder;
        parts.info.channels = fitted->features->channels();
        parts.info.latentDims = fitted->features->dims();
        parts.info.training = {{"decoder", winner.name},
                               {"normalisation", "identity: features of band-passed µV windows"},
                               {"classifier_params", model::toString(fitted->classifier->params())},
                               {"base_training", base.info().training}};
    } else {
        parts.encoderOnnx = base.folder() / model::kEncoderFile;
        std::error_code ec;
        if (fs::is_regular_file(base.folder() / model::kEncoderFp16File, ec)) {
            parts.encoderFp16Onnx = base.folder() / model::kEncoderFp16File;
        }
    }
    parts.info.createdUtc = result.createdUtc;
    parts.info.generator = "neurohand-calibrate " + std::string(versionString());
    parts.info.classifierKind = winner.classifierKind;
    parts.info.trainingFiles.push_back({file, result.recordingSha256, calibrated.size()});
    parts.info.windowsPerClass = {{"rest", result.windowsRest}, {"move", result.windowsMove}};
    result.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    json calibration = result.toJson();
    calibration["base_windows_per_class"] = base.info().windowsPerClass;
    calibration["base_classifier"] = base.info().classifierKind;
    calibration["base_decoder"] = base.info().decoder;
    parts.info.training["calibration"] = calibration;
    parts.info.metrics = {{"protocol", std::string("calibration: ") + kAccuracyMethod},
                          {"calibrated_accuracy", model::toJson(result.calibratedAccuracy)},
                          {"base_accuracy", model::toJson(result.baseAccuracy)},
                          {"base_metrics", base.info().metrics}};
    if (auto written = model::writeBundle(outBundle, parts, options.overwrite); !written) {
        return std::unexpected(written.error());
    }
    return result;
}

} // namespace neurohand::engine::calibration
