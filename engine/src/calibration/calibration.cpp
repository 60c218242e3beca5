// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/dsp/ica.h>
#include <neurohand/engine/dsp/montage.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/dataset.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/engine/model/window_decoder.h>
#include <neurohand/engine/model/windows_io.h>
#include <neurohand/engine/realtime/decision_policy.h>
#include <neurohand/engine/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <utility>

namespace neurohand::engine::calibration {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kAccuracyMethod =
    "nested cross-validation, window level: every window predicted once by the model of the "
    "outer grouped k-fold whose test side holds its trial (overlapping windows of a trial never "
    "straddle train and test); in each outer fold the decoder and the decision thresholds were "
    "chosen on inner grouped folds of its training side only; 95 % percentile bootstrap "
    "resampling whole trials";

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

/// A decoder candidate resolved: the CAE latents (featureKind empty) or a window decoder, on
/// the calibrated chain (this recording's ICA) or, for "base-no-ica", the base bundle's chain.
struct Candidate {
    std::string name;
    std::string decoder;
    std::string classifierKind;
    std::string featureKind;
    bool baseChain = false;
};

/// One preprocessing chain's inputs, the same windows in the same order: the CAE latents of
/// the normalised windows (empty without an encoder), and the re-centred µV windows.
struct ChainData {
    const model::FeatureMatrix* latents = nullptr;
    const model::WindowDataset* microvolts = nullptr;
};

struct CandidateData {
    ChainData calibrated;
    ChainData base;
    const model::WindowDataset* labelled = nullptr;
};

struct FittedDecoder {
    std::unique_ptr<model::FeatureExtractor> features; ///< nullptr: the CAE latents
    std::unique_ptr<model::Classifier> classifier;
};

const ChainData& chainOf(const Candidate& c, const CandidateData& data) {
    return c.baseChain ? data.base : data.calibrated;
}

/// Classifier input of `rows` for `fitted`.
Result<model::FeatureMatrix> featuresOf(const FittedDecoder& fitted, const Candidate& candidate,
                                        const CandidateData& data,
                                        const std::vector<std::size_t>& rows) {
    const ChainData& chain = chainOf(candidate, data);
    if (!fitted.features) {
        if (chain.latents == nullptr || chain.latents->rows() == 0) {
            return fail(ErrorCode::InvalidInput,
                        candidate.name + ": the base bundle has no encoder");
        }
        return rowsAt(*chain.latents, rows);
    }
    return fitted.features->transform(*chain.microvolts, rows);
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
        if (auto ok = (*extractor)->fit(*chainOf(candidate, data).microvolts, train); !ok) {
            return fail(ErrorCode::InvalidInput, candidate.featureKind + ": " + ok.error().detail);
        }
        out.features = std::move(*extractor);
    }
    auto rows = featuresOf(out, candidate, data, train);
    if (!rows) {
        return fail(ErrorCode::InvalidInput, candidate.featureKind + ": " + rows.error().detail);
    }
    auto classifier =
        fitClassifier(candidate.classifierKind, *rows, model::labelsAt(*data.labelled, train));
    if (!classifier) {
        return std::unexpected(classifier.error());
    }
    out.classifier = std::move(*classifier);
    return out;
}

/// A candidate's cross-validated predictions, indexed by dataset row (rows outside the folds'
/// test sides keep predicted -1, probability 0.5).
struct OutOfFold {
    std::vector<int> predicted;
    std::vector<double> probability;
};

Result<OutOfFold> crossValidate(const Candidate& candidate, const CandidateData& data,
                                const std::vector<model::Fold>& folds, std::size_t size) {
    OutOfFold out;
    out.predicted.assign(size, -1);
    out.probability.assign(size, 0.5);
    const std::string label =
        candidate.name == kBaseCandidate ? std::string() : "candidate " + candidate.name + ": ";
    for (const model::Fold& fold : folds) {
        std::vector<std::size_t> train = fold.train;
        train.insert(train.end(), fold.validation.begin(), fold.validation.end());
        auto fitted = fitCandidate(candidate, data, train);
        if (!fitted) {
            return fail(ErrorCode::InvalidInput, label + fold.name + ": " + fitted.error().detail);
        }
        auto testRows = featuresOf(*fitted, candidate, data, fold.test);
        if (!testRows) {
            return fail(ErrorCode::InvalidInput,
                        label + fold.name + ": " + testRows.error().detail);
        }
        const auto predicted = fitted->classifier->predictAll(*testRows);
        const auto probability = fitted->classifier->probabilityAll(*testRows);
        for (std::size_t k = 0; k < fold.test.size(); ++k) {
            out.predicted[fold.test[k]] = predicted[k];
            out.probability[fold.test[k]] = probability[k];
        }
    }
    return out;
}

/// The candidate with the highest window accuracy over `rows`; ties to the earlier one (base
/// first).
std::size_t bestCandidate(const std::vector<OutOfFold>& scored, const std::vector<int>& labels,
                          const std::vector<std::size_t>& rows) {
    std::size_t best = 0;
    double bestAccuracy = -1.0;
    for (std::size_t c = 0; c < scored.size(); ++c) {
        std::size_t correct = 0;
        for (const std::size_t i : rows) {
            correct += scored[c].predicted[i] == labels[i] ? 1U : 0U;
        }
        const double accuracy = static_cast<double>(correct) /
                                static_cast<double>(std::max<std::size_t>(1, rows.size()));
        if (accuracy > bestAccuracy + 1e-12) {
            best = c;
            bestAccuracy = accuracy;
        }
    }
    return best;
}

/// Grouped k-fold over the trials of `rows` only (k lowered to the trials of the smaller class
/// there, never below 2), as indices into the whole dataset.
Result<std::vector<model::Fold>> innerFolds(const model::WindowDataset& dataset,
                                            const std::vector<std::size_t>& rows, int folds,
                                            std::uint64_t seed) {
    const model::WindowDataset side = dataset.subset(rows);
    std::set<int> rest;
    std::set<int> move;
    for (std::size_t i = 0; i < side.size(); ++i) {
        (side.labels[i] == data::kLabelMove ? move : rest).insert(side.groups[i]);
    }
    const int k = std::min({folds, static_cast<int>(rest.size()), static_cast<int>(move.size())});
    if (k < 2) {
        return fail(ErrorCode::InvalidInput,
                    "the training side of a fold has fewer than 2 trials of a class (" +
                        countsText(static_cast<int>(rest.size()), static_cast<int>(move.size())) +
                        "); record more calibration trials");
    }
    model::SplitOptions split;
    split.protocol = model::Protocol::KFold;
    split.folds = static_cast<std::size_t>(k);
    split.seed = seed + 7919;
    split.validationFraction = 0.0;
    split.minPerClass = 1;
    auto local = model::makeFolds(side, split);
    if (!local) {
        return std::unexpected(local.error());
    }
    for (model::Fold& f : *local) {
        for (auto* list : {&f.train, &f.validation, &f.test}) {
            for (std::size_t& i : *list) {
                i = rows[i];
            }
        }
    }
    return local;
}

/// The trials of `rows` in onset order, each with its windows' decision times (window end) and
/// p(move) from `probability` (indexed by dataset row).
std::vector<TrialSequence> trialSequences(const model::WindowDataset& dataset,
                                          const std::vector<std::size_t>& rows,
                                          const std::vector<double>& probability,
                                          double windowSec) {
    std::map<std::string, std::vector<std::size_t>> byTrial;
    for (const std::size_t i : rows) {
        byTrial[dataset.blockKey(i)].push_back(i);
    }
    std::vector<TrialSequence> out;
    for (auto& [trial, indices] : byTrial) {
        std::sort(indices.begin(), indices.end(), [&dataset](std::size_t a, std::size_t b) {
            return dataset.onsetSec[a] < dataset.onsetSec[b];
        });
        TrialSequence seq;
        seq.label = dataset.labels[indices.front()];
        seq.onsetSec = dataset.onsetSec[indices.front()];
        for (const std::size_t i : indices) {
            seq.timeSec.push_back(dataset.onsetSec[i] + windowSec);
            seq.probability.push_back(probability[i]);
        }
        out.push_back(std::move(seq));
    }
    std::sort(out.begin(), out.end(), [](const TrialSequence& a, const TrialSequence& b) {
        return a.onsetSec < b.onsetSec;
    });
    return out;
}

/// The realtime DecisionPolicy itself, replayed over `trials` in onset order with the live
/// session's cue reset at every trial (DecisionPolicy::resetAtCue at the trial's onset, taken as
/// its first window's start minus the cue offset); fired[k] when a move decision falls in trial
/// k at or after onset + scoreDelaySec, as TrialTracker scores.
std::vector<bool> replayPolicy(const std::vector<TrialSequence>& trials, double on, double off,
                               const PolicyReplay& r) {
    DecisionPolicyConfig config;
    config.smoothingSec = r.smoothingSec;
    config.onThreshold = on;
    config.offThreshold = off;
    config.minDwellSec = r.dwellSec;
    config.refractorySec = r.refractorySec;
    config.cueHoldSec = r.cueHoldSec;
    DecisionPolicy policy(config);
    std::vector<bool> fired(trials.size(), false);
    for (std::size_t k = 0; k < trials.size(); ++k) {
        const TrialSequence& trial = trials[k];
        const double cue = trial.onsetSec - r.cueOffsetSec;
        policy.resetAtCue(cue);
        for (std::size_t i = 0; i < trial.probability.size(); ++i) {
            const double p = std::clamp(trial.probability[i], 0.0, 1.0);
            const PolicyOutput o = policy.update(p, trial.timeSec[i], false);
            if (o.move && trial.timeSec[i] + 1e-9 >= cue + r.scoreDelaySec) {
                fired[k] = true;
            }
        }
    }
    return fired;
}

/// Trial outcomes of a replay, added over folds.
struct TrialTally {
    int moveTrials = 0;
    int restTrials = 0;
    int truePositives = 0;
    int falsePositives = 0;

    void add(const std::vector<TrialSequence>& trials, const std::vector<bool>& fired) {
        for (std::size_t k = 0; k < trials.size(); ++k) {
            if (trials[k].label == data::kLabelMove) {
                ++moveTrials;
                truePositives += fired[k] ? 1 : 0;
            } else {
                ++restTrials;
                falsePositives += fired[k] ? 1 : 0;
            }
        }
    }
    [[nodiscard]] double truePositiveRate() const {
        return moveTrials > 0 ? static_cast<double>(truePositives) / moveTrials : 0.0;
    }
    [[nodiscard]] double falsePositiveRate() const {
        return restTrials > 0 ? static_cast<double>(falsePositives) / restTrials : 0.0;
    }
    [[nodiscard]] double balancedAccuracy() const {
        return 0.5 * (truePositiveRate() + 1.0 - falsePositiveRate());
    }
};

PolicyReplay replayOf(const CalibrationOptions& options) {
    PolicyReplay replay;
    replay.smoothingSec = options.decisionSmoothingSec;
    replay.dwellSec = options.decisionDwellSec;
    replay.refractorySec = options.decisionRefractorySec;
    replay.scoreDelaySec = options.decisionScoreDelaySec;
    replay.cueOffsetSec = options.cueOffsetSec;
    return replay;
}

/// Resolves one candidate name against the base bundle.
Result<Candidate> resolveCandidate(const std::string& name, const model::ModelBundle& base,
                                   const std::string& kind, bool refitIca) {
    Candidate c;
    c.name = name;
    if (name == kBaseCandidate || name == kBaseNoIcaCandidate) {
        c.baseChain = name == kBaseNoIcaCandidate;
        if (name == kBaseNoIcaCandidate && !refitIca) {
            c.baseChain = false;
        }
        c.decoder = base.info().decoder;
        c.classifierKind = kind;
        if (!base.hasEncoder()) {
            c.featureKind =
                base.info().decoder.substr(std::string(model::kFeaturesDecoderPrefix).size());
        }
        return c;
    }
    auto spec = model::parseWindowDecoder(name);
    if (!spec || !spec->has_value()) {
        return fail(ErrorCode::InvalidInput, "decoder candidate '" + name + "'");
    }
    c.featureKind = (*spec)->featureKind;
    c.classifierKind = (*spec)->classifier;
    c.decoder = model::kFeaturesDecoderPrefix + c.featureKind;
    return c;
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

} // namespace

DecisionThresholds chooseTrialDecisionThreshold(const std::vector<TrialSequence>& trials,
                                                const PolicyReplay& replay) {
    std::vector<TrialSequence> sorted = trials;
    std::stable_sort(
        sorted.begin(), sorted.end(),
        [](const TrialSequence& a, const TrialSequence& b) { return a.onsetSec < b.onsetSec; });
    std::vector<double> flat;
    std::vector<int> flatLabels;
    int moveTrials = 0;
    int restTrials = 0;
    for (const TrialSequence& trial : sorted) {
        const auto s = smoothedSequence(trial, replay.smoothingSec);
        flat.insert(flat.end(), s.begin(), s.end());
        flatLabels.insert(flatLabels.end(), s.size(), trial.label);
        (trial.label == data::kLabelMove ? moveTrials : restTrials) += 1;
    }
    struct Score {
        double ba = 0.0;
        double tpr = 0.0;
        double fpr = 0.0;
    };
    const auto trialScore = [&](double on, double off) {
        const std::vector<bool> fired = replayPolicy(sorted, on, off, replay);
        int tp = 0;
        int fp = 0;
        for (std::size_t k = 0; k < sorted.size(); ++k) {
            (sorted[k].label == data::kLabelMove ? tp : fp) += fired[k] ? 1 : 0;
        }
        Score s;
        s.tpr = moveTrials > 0 ? static_cast<double>(tp) / moveTrials : 0.0;
        s.fpr = restTrials > 0 ? static_cast<double>(fp) / restTrials : 0.0;
        s.ba = 0.5 * (s.tpr + 1.0 - s.fpr);
        return s;
    };
    const DecisionPolicyConfig defaults;
    double bestOn = defaults.onThreshold;
    double bestOff = defaults.offThreshold;
    if (moveTrials > 0 && restTrials > 0) {
        // Every pair of the grid (on, off in hundredths, 5..95, off <= on - minBand) scored.
        constexpr int kSteps = 91;
        const auto valueOf = [](int step) { return (5 + step) / 100.0; };
        std::vector<double> ba(static_cast<std::size_t>(kSteps * kSteps), -1.0);
        const auto at = [&ba](int i, int j) -> double& {
            return ba[static_cast<std::size_t>(i * kSteps + j)];
        };
        double best = -1.0;
        for (int i = 0; i < kSteps; ++i) {
            for (int j = 0; j <= i; ++j) {
                if (valueOf(j) > valueOf(i) - replay.minBand + 1e-9) {
                    continue;
                }
                at(i, j) = trialScore(valueOf(i), valueOf(j)).ba;
                best = std::max(best, at(i, j));
            }
        }
        // Among the best pairs, the one deepest inside the best region: the largest distance
        // (Chebyshev, in grid steps) to a scored pair that is worse. With few calibration
        // trials many pairs tie, and the edge of the region is where new trials start to fail;
        // its centre is the choice least tied to these trials. Ties: closest to the default.
        const auto distanceToDefault = [&defaults](double on, double off) {
            return std::hypot(on - defaults.onThreshold, off - defaults.offThreshold);
        };
        int bestDepth = -1;
        for (int i = 0; i < kSteps; ++i) {
            for (int j = 0; j <= i; ++j) {
                if (at(i, j) < best - 1e-12) {
                    continue;
                }
                int depth = kSteps;
                for (int a = 0; a < kSteps && depth > 0; ++a) {
                    for (int b = 0; b <= a; ++b) {
                        const double v = at(a, b);
                        if (v >= 0.0 && v < best - 1e-12) {
                            depth = std::min(depth, std::max(std::abs(a - i), std::abs(b - j)));
                        }
                    }
                }
                const double on = valueOf(i);
                const double off = valueOf(j);
                if (depth > bestDepth ||
                    (depth == bestDepth &&
                     distanceToDefault(on, off) < distanceToDefault(bestOn, bestOff) - 1e-12)) {
                    bestDepth = depth;
                    bestOn = on;
                    bestOff = off;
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
        out.trialBalancedAccuracyAtDefault =
            trialScore(defaults.onThreshold, defaults.offThreshold).ba;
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
    return {kBaseCandidate, kBaseNoIcaCandidate,   "ts+logreg",
            "mdm",          "fbcsp+lda-shrinkage", "fbts+logreg"};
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
        if (name == kBaseCandidate || name == kBaseNoIcaCandidate) {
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
                            "' is not one of base, base-no-ica, auto, mdm, ts+<classifier>, "
                            "csp+<classifier>, fbcsp+<classifier>, fbts+<classifier>");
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
                            "first); window decoders use their default classifier parameters"},
              {"candidate_figures", "each candidate's plain grouped k-fold CV: not corrected "
                                    "for the choice among them"},
              {"nested_choices", nestedChoices}}},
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
                   ? "the realtime DecisionPolicy (smoothing_sec, on/off hysteresis, dwell, "
                     "refractory, cue hold) replayed with its reset at every cue over out-of-fold "
                     "p(move); a trial fires on a move decision from cue + score delay; on and off "
                     "searched on the grid 0.05..0.95 step 0.01 (off <= on - 0.05) maximising the "
                     "balanced accuracy of firing vs cue (of the pairs reaching it, the one "
                     "deepest inside that region, i.e. farthest in grid steps from a pair that "
                     "does worse; then closest to the default 0.6/0.4); "
                     "threshold = (on+off)/2, margin = (on-off)/2. The written thresholds are "
                     "chosen on all trials; trial_*_cv are NESTED: thresholds chosen on the inner "
                     "folds of each outer fold, scored on its held-out trials"
                   : "out-of-fold p(move) of every window, exponentially smoothed per trial "
                     "with smoothing_sec; threshold maximising window balanced accuracy on the "
                     "grid 0.05..0.95 step 0.005 (ties: closest to 0.5); on/off = threshold "
                     "+/- margin"}}},
            {"base_model_json_sha256", baseModelJsonSha256},
            {"created_utc", createdUtc},
            {"seconds", seconds}};
}

namespace {

/// The on/off thresholds from out-of-fold p(move) of the windows at `rows`, by the objective
/// of `options`.
DecisionThresholds chooseThresholds(const CalibrationOptions& options,
                                    const model::WindowDataset& dataset,
                                    const std::vector<std::size_t>& rows,
                                    const std::vector<double>& probability, double windowSec) {
    if (options.decisionObjective == CalibrationOptions::DecisionObjective::Trial) {
        return chooseTrialDecisionThreshold(trialSequences(dataset, rows, probability, windowSec),
                                            replayOf(options));
    }
    const model::WindowDataset side = dataset.subset(rows);
    std::vector<double> p;
    for (const std::size_t i : rows) {
        p.push_back(probability[i]);
    }
    DecisionThresholds out =
        chooseDecisionThreshold(smoothedPerTrial(p, side, options.decisionSmoothingSec),
                                side.labels, options.decisionMargin);
    out.smoothingSec = std::max(0.0, options.decisionSmoothingSec);
    return out;
}

[[nodiscard]] bool cancelled(const CalibrationOptions& options) {
    return options.cancel != nullptr && options.cancel->load();
}

Error cancelledError(const std::string& at) {
    return {ErrorCode::Cancelled, at + ": the calibration was stopped; nothing was written"};
}

} // namespace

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
    windowOptions.cueOffsetSec = options.cueOffsetSec;
    const bool recentre = baseConfig.recentre.enabled;
    // Each chain's windows, re-centred (when the bundle re-centres) by that chain's own
    // unlabelled reference of this recording, which `reference` receives.
    const auto cut = [&](const dsp::PreprocessConfig& config,
                         Eigen::MatrixXd& reference) -> Result<data::WindowSet> {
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
        if (recentre) {
            auto r = model::recordingReference(processed->samplesUv, processed->sampleRateHz,
                                               windowSec, windowOptions.skipStartSec,
                                               windowOptions.gate, baseConfig.recentre.shrinkage);
            if (!r) {
                return fail(ErrorCode::InvalidInput, at + ": " + r.error().detail);
            }
            reference = std::move(*r);
            const Eigen::MatrixXf m = model::recentringMatrix(reference);
            for (auto& w : set->windows) {
                model::applyRecentring(w.samples, m);
            }
        }
        return set;
    };
    Eigen::MatrixXd calibratedReference;
    Eigen::MatrixXd baseReference;
    auto calibratedSet = cut(calibratedRaw, calibratedReference);
    if (!calibratedSet) {
        return std::unexpected(calibratedSet.error());
    }
    const std::size_t candidates = calibratedSet->candidates;
    const double rate = baseConfig.targetRateHz;
    auto calibratedWindows = keyed(std::move(*calibratedSet), rate);
    std::map<WindowKey, data::Window> baseWindows;
    if (options.refitIca) {
        auto baseSet = cut(baseRaw, baseReference);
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

    // Window decoders see the (re-centred) µV windows with identity normalisation, the CAE the
    // base's normalisation; each chain keeps both forms.
    model::WindowDataset microvolts = calibrated;
    model::WindowDataset baselineMicrovolts = baseline;
    const model::Normalisation norm{baseConfig.normMean, baseConfig.normStd};
    model::normalise(calibrated, norm);
    model::normalise(baseline, norm);
    model::FeatureMatrix latents;
    model::FeatureMatrix baseLatents;
    if (base.hasEncoder()) {
        auto l = base.encoder().encodeAll(calibrated.samples);
        if (!l) {
            return std::unexpected(l.error());
        }
        latents = std::move(*l);
        if (options.refitIca) {
            auto bl = base.encoder().encodeAll(baseline.samples);
            if (!bl) {
                return std::unexpected(bl.error());
            }
            baseLatents = std::move(*bl);
        } else {
            baseLatents = latents;
        }
    }

    // Grouped k-fold over trials: the same outer folds for every candidate.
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
        auto c = resolveCandidate(name, base, kind, options.refitIca);
        if (!c) {
            return fail(ErrorCode::InvalidInput, at + ": " + c.error().detail);
        }
        resolved.push_back(std::move(*c));
    }
    const CandidateData data{
        {&latents, &microvolts}, {&baseLatents, &baselineMicrovolts}, &calibrated};
    std::vector<std::string> trials;
    trials.reserve(calibrated.size());
    for (std::size_t i = 0; i < calibrated.size(); ++i) {
        trials.push_back(calibrated.blockKey(i));
    }
    const auto iterations = static_cast<std::size_t>(options.bootstrap);
    std::vector<std::size_t> all(calibrated.size());
    std::iota(all.begin(), all.end(), std::size_t{0});

    // 1. Every candidate cross-validated on the outer folds (per-candidate figures, not corrected
    //    for the choice) — the choice and the thresholds of the model that is written.
    std::vector<OutOfFold> fullOof;
    for (const Candidate& c : resolved) {
        if (cancelled(options)) {
            return std::unexpected(cancelledError(at));
        }
        auto oof = crossValidate(c, data, *folds, calibrated.size());
        if (!oof) {
            return fail(ErrorCode::InvalidInput, at + ": " + oof.error().detail);
        }
        CandidateScore score;
        score.name = c.name;
        score.decoder = c.decoder;
        score.classifierKind = c.classifierKind;
        score.window = model::bootstrapMetrics(calibrated.labels, oof->predicted, trials,
                                               iterations, options.seed);
        score.accuracy = score.window.accuracy;
        const auto votes = model::trialLevel(calibrated.labels, oof->predicted, trials);
        score.trialAccuracy =
            model::bootstrapMetrics(votes.truth, votes.predicted, {}, iterations, options.seed)
                .accuracy;
        result.candidates.push_back(std::move(score));
        fullOof.push_back(std::move(*oof));
    }
    const std::size_t best = bestCandidate(fullOof, calibrated.labels, all);
    const Candidate& winner = resolved[best];
    const std::vector<double>& outOfFold = fullOof[best].probability;
    result.chosen = winner.name;
    result.decoder = winner.decoder;
    result.classifierKind = winner.classifierKind;
    result.decision = chooseThresholds(options, calibrated, all, outOfFold, windowSec);

    // 2. The reported figures: nested cross-validation of the whole procedure. In each outer
    //    fold the candidate and the thresholds are chosen on inner folds of its training side
    //    only; the chosen candidate, fitted on that training side, predicts the outer test
    //    trials, and the policy with those thresholds is replayed over them.
    std::vector<int> nestedPredicted(calibrated.size(), -1);
    TrialTally nestedTrials;
    TrialTally nestedTrialsAtDefault;
    for (const model::Fold& outer : *folds) {
        std::vector<std::size_t> trainSide = outer.train;
        trainSide.insert(trainSide.end(), outer.validation.begin(), outer.validation.end());
        std::sort(trainSide.begin(), trainSide.end());
        auto inner = innerFolds(calibrated, trainSide, options.folds, options.seed);
        if (!inner) {
            return fail(ErrorCode::InvalidInput,
                        at + ": " + outer.name + ": " + inner.error().detail);
        }
        std::vector<OutOfFold> innerOof;
        for (const Candidate& c : resolved) {
            if (cancelled(options)) {
                return std::unexpected(cancelledError(at));
            }
            auto oof = crossValidate(c, data, *inner, calibrated.size());
            if (!oof) {
                return fail(ErrorCode::InvalidInput,
                            at + ": " + outer.name + ": " + oof.error().detail);
            }
            innerOof.push_back(std::move(*oof));
        }
        const std::size_t chosen = bestCandidate(innerOof, calibrated.labels, trainSide);
        result.nestedChoices[resolved[chosen].name] += 1;
        const DecisionThresholds thresholds = chooseThresholds(
            options, calibrated, trainSide, innerOof[chosen].probability, windowSec);
        auto fitted = fitCandidate(resolved[chosen], data, trainSide);
        if (!fitted) {
            return fail(ErrorCode::InvalidInput,
                        at + ": " + outer.name + ": " + fitted.error().detail);
        }
        auto rows = featuresOf(*fitted, resolved[chosen], data, outer.test);
        if (!rows) {
            return fail(ErrorCode::InvalidInput,
                        at + ": " + outer.name + ": " + rows.error().detail);
        }
        const auto predicted = fitted->classifier->predictAll(*rows);
        const auto probability = fitted->classifier->probabilityAll(*rows);
        std::vector<double> testP(calibrated.size(), 0.5);
        for (std::size_t k = 0; k < outer.test.size(); ++k) {
            nestedPredicted[outer.test[k]] = predicted[k];
            testP[outer.test[k]] = probability[k];
        }
        const auto sequences = trialSequences(calibrated, outer.test, testP, windowSec);
        const PolicyReplay replay = replayOf(options);
        nestedTrials.add(sequences, replayPolicy(sequences, thresholds.onThreshold,
                                                 thresholds.offThreshold, replay));
        nestedTrialsAtDefault.add(sequences,
                                  replayPolicy(sequences, DecisionPolicyConfig{}.onThreshold,
                                               DecisionPolicyConfig{}.offThreshold, replay));
    }
    if (std::count(nestedPredicted.begin(), nestedPredicted.end(), -1) != 0) {
        return fail(ErrorCode::InvalidInput, at + ": the folds left windows untested");
    }
    result.calibratedWindow = model::bootstrapMetrics(calibrated.labels, nestedPredicted, trials,
                                                      iterations, options.seed);
    result.calibratedAccuracy = result.calibratedWindow.accuracy;
    const auto nestedVotes = model::trialLevel(calibrated.labels, nestedPredicted, trials);
    result.calibratedTrialAccuracy =
        model::bootstrapMetrics(nestedVotes.truth, nestedVotes.predicted, {}, iterations,
                                options.seed)
            .accuracy;
    result.decision.trialBalancedAccuracyCv = nestedTrials.balancedAccuracy();
    result.decision.trialTruePositiveRateCv = nestedTrials.truePositiveRate();
    result.decision.trialFalsePositiveRateCv = nestedTrials.falsePositiveRate();
    result.decision.trialBalancedAccuracyAtDefault = nestedTrialsAtDefault.balancedAccuracy();

    // The base bundle unchanged on the same windows (its own chain).
    std::vector<int> basePredicted;
    if (base.hasEncoder()) {
        basePredicted = base.classifier().predictAll(baseLatents);
    } else {
        auto baseRows = base.features()->transform(baselineMicrovolts, all);
        if (!baseRows) {
            return fail(ErrorCode::InvalidInput, at + ": base: " + baseRows.error().detail);
        }
        basePredicted = base.classifier().predictAll(*baseRows);
    }
    result.baseWindow =
        model::bootstrapMetrics(calibrated.labels, basePredicted, trials, iterations, options.seed);
    result.baseAccuracy = result.baseWindow.accuracy;
    const auto baseTrials = model::trialLevel(calibrated.labels, basePredicted, trials);
    result.baseTrialAccuracy = model::bootstrapMetrics(baseTrials.truth, baseTrials.predicted, {},
                                                       iterations, options.seed)
                                   .accuracy;

    // The calibrated model: the winner fitted on every window.
    if (cancelled(options)) {
        return std::unexpected(cancelledError(at));
    }
    auto fitted = fitCandidate(winner, data, all);
    if (!fitted) {
        return fail(ErrorCode::InvalidInput, at + ": " + fitted.error().detail);
    }
    auto allRows = featuresOf(*fitted, winner, data, all);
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
    result.baseModelJsonSha256 = base.fingerprint(); // the bytes the base was loaded from
    result.bundle = outBundle;

    model::BundleParts parts;
    parts.classifier = fitted->classifier.get();
    parts.preprocess = baseConfig;
    parts.preprocess.icaCleaning =
        winner.baseChain ? baseConfig.icaCleaning : calibratedRaw.icaCleaning;
    if (recentre) {
        // The online decoder starts from this recording's reference and follows the session.
        parts.preprocess.recentre.reference =
            winner.baseChain && options.refitIca ? baseReference : calibratedReference;
    }
    parts.info = base.info();
    if (fitted->features) {
        // A window decoder, written like neurohand-cli train writes one.
        parts.features = fitted->features.get();
        parts.preprocess.normMean.assign(baseConfig.channelLabels.size(), 0.0F);
        parts.preprocess.normStd.assign(baseConfig.channelLabels.size(), 1.0F);
        parts.info.decoder = winner.decoder;
        parts.info.channels = fitted->features->channels();
        parts.info.latentDims = fitted->features->dims();
        parts.info.training = {
            {"decoder", winner.name},
            {"normalisation", recentre ? "identity: features of re-centred band-passed windows"
                                       : "identity: features of band-passed µV windows"},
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
    if (cancelled(options)) {
        return std::unexpected(cancelledError(at));
    }
    if (auto written = model::writeBundle(outBundle, parts, options.overwrite); !written) {
        return std::unexpected(written.error());
    }
    return result;
}

} // namespace neurohand::engine::calibration
