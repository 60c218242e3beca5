// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/windows_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>
#include <numeric>
#include <set>
#include <string>

namespace neurohand::engine::model {

namespace {

double accuracyOf(const std::vector<int>& predicted, const std::vector<int>& truth) {
    if (truth.empty()) {
        return 0.0;
    }
    std::size_t correct = 0;
    for (std::size_t i = 0; i < truth.size(); ++i) {
        correct += predicted[i] == truth[i] ? 1U : 0U;
    }
    return static_cast<double>(correct) / static_cast<double>(truth.size());
}

/// The recordings among `windows`, in order of first appearance.
std::vector<std::string> recordingsOf(const WindowDataset& dataset,
                                      std::span<const std::size_t> windows) {
    std::vector<std::string> files;
    for (const std::size_t i : windows) {
        if (std::find(files.begin(), files.end(), dataset.files[i]) == files.end()) {
            files.push_back(dataset.files[i]);
        }
    }
    return files;
}

/// A fold's training side: its train and validation windows.
std::vector<std::size_t> trainingSide(const Fold& fold) {
    std::vector<std::size_t> side = fold.train;
    side.insert(side.end(), fold.validation.begin(), fold.validation.end());
    return side;
}

/// Leave-one-recording-out inside `outer`'s training side: one fold per recording of it (in
/// order of first appearance, named by the file) whose test holds that recording's train and
/// validation windows and whose train and validation hold the others'. Empty when the side spans
/// fewer than two recordings.
std::vector<Fold> innerRecordingFolds(const WindowDataset& dataset, const Fold& outer) {
    const std::vector<std::string> files = recordingsOf(dataset, trainingSide(outer));
    std::vector<Fold> inner;
    if (files.size() < 2) {
        return inner;
    }
    for (const std::string& file : files) {
        Fold fold;
        fold.name = file;
        for (const std::size_t i : outer.train) {
            (dataset.files[i] == file ? fold.test : fold.train).push_back(i);
        }
        for (const std::size_t i : outer.validation) {
            (dataset.files[i] == file ? fold.test : fold.validation).push_back(i);
        }
        inner.push_back(std::move(fold));
    }
    return inner;
}

} // namespace

Result<GridFit> fitOnGrid(const std::string& kind, const FeatureMatrix& trainX,
                          const std::vector<int>& trainY, const FeatureMatrix& valX,
                          const std::vector<int>& valY, const std::optional<Params>& fixed) {
    std::vector<Params> grid = parameterGrid(kind);
    if (grid.empty()) {
        return fail(ErrorCode::InvalidInput, "unknown classifier '" + kind + "'");
    }
    GridFit fit;
    fit.chosenBy = kChosenByValidation;
    if (fixed) {
        grid = {*fixed};
        fit.chosenBy = kChosenByRecordings;
    } else if (valY.empty() || grid.size() == 1) {
        fit.chosenBy = kChosenByDefault; // nothing to choose on, or nothing to choose
    }
    const bool choose = fit.chosenBy == kChosenByValidation;
    double bestVal = -1.0;
    std::string lastError;
    for (const Params& p : grid) {
        auto model = makeClassifier(kind, p);
        if (!model) {
            return std::unexpected(model.error());
        }
        if (auto ok = (*model)->fit(trainX, trainY); !ok) {
            lastError = ok.error().detail;
            continue;
        }
        const double val = valY.empty() ? 0.0 : accuracyOf((*model)->predictAll(valX), valY);
        if (val > bestVal) {
            bestVal = val;
            fit.validationAccuracy = val;
            fit.model = std::move(*model);
        }
        if (!choose) {
            break; // the first entry that trains
        }
    }
    if (!fit.model) {
        return fail(ErrorCode::InvalidInput, kind + ": " + lastError);
    }
    return fit;
}

Result<FoldOutcome> runClassifierOnFold(const std::string& kind, const WindowDataset& dataset,
                                        const Fold& fold, const FoldFeatures& features,
                                        const std::optional<Params>& fixed) {
    const std::vector<int> yTrain = labelsAt(dataset, fold.train);
    const std::vector<int> yVal = labelsAt(dataset, fold.validation);
    const auto start = std::chrono::steady_clock::now();
    auto fit = fitOnGrid(kind, features.train, yTrain, features.validation, yVal, fixed);
    if (!fit) {
        return std::unexpected(fit.error());
    }
    FoldOutcome best;
    best.chosenBy = fit->chosenBy;
    best.chosen = fit->model->params();
    best.validationAccuracy = fit->validationAccuracy;
    const std::unique_ptr<Classifier>& bestModel = fit->model;
    best.fitSeconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    best.trainAccuracy = accuracyOf(bestModel->predictAll(features.train), yTrain);
    const auto predictStart = std::chrono::steady_clock::now();
    best.testPredicted = bestModel->predictAll(features.test);
    best.predictSecondsPerWindow =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - predictStart).count() /
        static_cast<double>(std::max<std::size_t>(1, fold.test.size()));
    const auto file =
        std::filesystem::temp_directory_path() /
        ("neurohand-size-" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()) + ".xml");
    if (bestModel->save(file)) {
        std::error_code ec;
        best.modelBytes = static_cast<std::size_t>(std::filesystem::file_size(file, ec));
        std::filesystem::remove(file, ec);
    }
    return best;
}

Result<std::optional<RecordingChoice>>
chooseParamsByRecordings(const WindowDataset& dataset, std::span<const std::size_t> windows,
                         const std::string& featureKind, const std::string& classifierKind) {
    const std::vector<Params> grid = parameterGrid(classifierKind);
    if (grid.empty()) {
        return fail(ErrorCode::InvalidInput, "unknown classifier '" + classifierKind + "'");
    }
    if (grid.size() < 2) {
        return std::optional<RecordingChoice>();
    }
    Fold side;
    side.train.assign(windows.begin(), windows.end());
    const std::vector<Fold> inner = innerRecordingFolds(dataset, side);
    if (inner.empty()) {
        return std::optional<RecordingChoice>();
    }
    std::vector<double> sums(grid.size(), 0.0);
    std::vector<std::size_t> scored(grid.size(), 0);
    for (const Fold& fold : inner) {
        const std::string& file = fold.name;
        const std::vector<std::size_t>& train = fold.train;
        const std::vector<std::size_t>& test = fold.test;
        auto extractor = makeFeatureExtractor(featureKind);
        if (!extractor) {
            return std::unexpected(extractor.error());
        }
        if (auto ok = (*extractor)->fit(dataset, train); !ok) {
            return fail(ok.error().code, "leaving out " + file + ": " + ok.error().detail);
        }
        auto trainX = (*extractor)->transform(dataset, train);
        auto testX = (*extractor)->transform(dataset, test);
        if (!trainX || !testX) {
            return fail(ErrorCode::InvalidInput,
                        "leaving out " + file + ": " + (!trainX ? trainX : testX).error().detail);
        }
        const std::vector<int> yTrain = labelsAt(dataset, train);
        const std::vector<int> yTest = labelsAt(dataset, test);
        for (std::size_t g = 0; g < grid.size(); ++g) {
            auto model = makeClassifier(classifierKind, grid[g]);
            if (!model) {
                return std::unexpected(model.error());
            }
            if ((*model)->fit(*trainX, yTrain)) {
                sums[g] += accuracyOf((*model)->predictAll(*testX), yTest);
                ++scored[g];
            }
        }
    }
    std::optional<RecordingChoice> best;
    for (std::size_t g = 0; g < grid.size(); ++g) {
        if (scored[g] != inner.size()) {
            continue; // failed to train on some inner fold: not a candidate
        }
        const double mean = sums[g] / static_cast<double>(inner.size());
        if (!best || mean > best->meanAccuracy + 1e-12) {
            auto model = makeClassifier(classifierKind, grid[g]);
            best = RecordingChoice{(*model)->params(), mean, inner.size()};
        }
    }
    if (!best) {
        return fail(ErrorCode::InvalidInput,
                    classifierKind + ": no parameter set trains on every left-out recording");
    }
    return best;
}

DecoderReport poolOutcomes(const std::string& name, const WindowDataset& dataset,
                           const std::vector<Fold>& folds, const std::vector<FoldOutcome>& outcomes,
                           std::size_t bootstrapIterations, std::uint64_t seed) {
    DecoderReport report;
    report.name = name;
    std::vector<int> truth;
    std::vector<int> predicted;
    std::vector<std::string> blocks;
    for (std::size_t f = 0; f < folds.size() && f < outcomes.size(); ++f) {
        report.trainAccuracy += outcomes[f].trainAccuracy;
        report.validationAccuracy += outcomes[f].validationAccuracy;
        report.chosenParams.push_back(toString(outcomes[f].chosen));
        report.chosenBy.push_back(outcomes[f].chosenBy);
        for (std::size_t k = 0; k < folds[f].test.size(); ++k) {
            const std::size_t i = folds[f].test[k];
            truth.push_back(dataset.labels[i]);
            predicted.push_back(outcomes[f].testPredicted[k]);
            // Folds of protocol (a) may reuse blocks on both sides; keys stay per fold.
            blocks.push_back(std::to_string(f) + ':' + dataset.blockKey(i));
        }
    }
    const auto n = static_cast<double>(std::max<std::size_t>(1, outcomes.size()));
    report.trainAccuracy /= n;
    report.validationAccuracy /= n;
    report.window = bootstrapMetrics(truth, predicted, blocks, bootstrapIterations, seed);
    const TrialDecisions trials = trialLevel(truth, predicted, blocks);
    report.trial = bootstrapMetrics(trials.truth, trials.predicted, {}, bootstrapIterations, seed);
    double predictSeconds = 0.0;
    for (const FoldOutcome& o : outcomes) {
        predictSeconds += o.predictSecondsPerWindow;
        report.modelBytes = std::max(report.modelBytes, o.modelBytes);
    }
    report.microsecondsPerWindow = 1e6 * predictSeconds / n;
    for (std::size_t f = 0; f < folds.size() && f < outcomes.size(); ++f) {
        std::vector<int> foldTruth;
        std::vector<std::string> foldBlocks;
        for (const std::size_t i : folds[f].test) {
            foldTruth.push_back(dataset.labels[i]);
            foldBlocks.push_back(dataset.blockKey(i));
        }
        FoldReport fr;
        fr.name = folds[f].name;
        fr.window = bootstrapMetrics(foldTruth, outcomes[f].testPredicted, foldBlocks,
                                     bootstrapIterations, seed);
        const TrialDecisions foldTrials =
            trialLevel(foldTruth, outcomes[f].testPredicted, foldBlocks);
        fr.trial =
            bootstrapMetrics(foldTrials.truth, foldTrials.predicted, {}, bootstrapIterations, seed);
        report.meanFoldAccuracy += fr.window.accuracy.value / n;
        report.perFold.push_back(std::move(fr));
    }
    return report;
}

namespace {

FeatureMatrix rowsOf(const FeatureMatrix& all, const std::vector<std::size_t>& indices) {
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), all.cols());
    for (std::size_t r = 0; r < indices.size(); ++r) {
        out.row(static_cast<Eigen::Index>(r)) = all.row(static_cast<Eigen::Index>(indices[r]));
    }
    return out;
}

struct Accumulator {
    std::vector<FoldOutcome> outcomes;
    std::string error;
    std::vector<std::string> chosenRows; // the auto row: the decoder chosen in each fold
    double extraSecondsPerWindow = 0.0;  // feature extraction, summed over folds
    std::size_t extraBytes = 0;
};

Result<FoldFeatures> extract(FeatureExtractor& extractor, const WindowDataset& data,
                             const Fold& fold, double& secondsPerTestWindow) {
    if (auto ok = extractor.fit(data, fold.train); !ok) {
        return std::unexpected(ok.error());
    }
    FoldFeatures f;
    auto train = extractor.transform(data, fold.train);
    auto validation = extractor.transform(data, fold.validation);
    const auto start = std::chrono::steady_clock::now();
    auto test = extractor.transform(data, fold.test);
    secondsPerTestWindow =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
        static_cast<double>(std::max<std::size_t>(1, fold.test.size()));
    if (!train || !validation || !test) {
        return fail(ErrorCode::InvalidInput, "feature extraction failed");
    }
    f.train = std::move(*train);
    f.validation = std::move(*validation);
    f.test = std::move(*test);
    return f;
}

} // namespace

Result<std::vector<std::size_t>>
latentClassifierWindows(const nlohmann::json& training, const WindowDataset& dataset,
                        const std::vector<std::size_t>& candidates) {
    std::vector<std::size_t> out;
    const auto fit = training.find("latent_fit");
    if (fit == training.end() || !fit->is_object() ||
        fit->value("mode", std::string()) != "held-out-blocks") {
        return out;
    }
    std::set<std::string> keys;
    const auto listed = fit->find("classifier_blocks");
    if (listed == fit->end() || !listed->is_object()) {
        return fail(ErrorCode::InvalidInput, "latent_fit: classifier_blocks is missing");
    }
    for (const auto& [file, blocks] : listed->items()) {
        for (const auto& block : blocks) {
            keys.insert(file + '#' + std::to_string(block.get<int>()));
        }
    }
    for (const std::size_t i : candidates) {
        if (keys.contains(dataset.blockKey(i))) {
            out.push_back(i);
        }
    }
    if (out.empty()) {
        return fail(ErrorCode::InvalidInput, "latent_fit.classifier_blocks: none of the " +
                                                 std::to_string(keys.size()) +
                                                 " listed blocks is among these training windows");
    }
    return out;
}

namespace {

/// The auto row's choice for one fold by leave-one-recording-out inside its training side
/// (train + validation windows): among `candidates` that are not CAE rows, the one with the best
/// mean accuracy over the left-out recordings (ties: the earlier). Empty when the side holds
/// fewer than two recordings or no candidate can be scored that way.
Result<std::string> chooseByInnerRecordings(const WindowDataset& raw, const Fold& outer,
                                            const CompareOptions& options,
                                            const std::vector<std::string>& candidates) {
    const std::vector<Fold> inner = innerRecordingFolds(raw, outer);
    if (inner.empty()) {
        return std::string();
    }
    CompareOptions innerOptions = options;
    innerOptions.latentClassifiers.clear();
    innerOptions.autoRow = false;
    innerOptions.bootstrapIterations = 0;
    auto reports = compareDecoders(raw, inner, {}, innerOptions);
    if (!reports) {
        return std::unexpected(reports.error());
    }
    std::string best;
    double bestAccuracy = -1.0;
    for (const std::string& name : candidates) {
        const auto r = std::find_if(reports->begin(), reports->end(),
                                    [&name](const DecoderReport& d) { return d.name == name; });
        if (r != reports->end() && r->error.empty() && r->meanFoldAccuracy > bestAccuracy + 1e-12) {
            best = name;
            bestAccuracy = r->meanFoldAccuracy;
        }
    }
    return best;
}

} // namespace

Result<std::vector<DecoderReport>> compareDecoders(const WindowDataset& raw,
                                                   const std::vector<Fold>& folds,
                                                   const std::vector<FoldEncoder>& encoders,
                                                   const CompareOptions& options) {
    if (!encoders.empty() && encoders.size() != folds.size()) {
        return fail(ErrorCode::InvalidInput, "one encoder per fold is needed");
    }
    std::vector<std::string> names;
    std::map<std::string, Accumulator> acc;
    const auto row = [&](const std::string& name) -> Accumulator& {
        if (!acc.contains(name)) {
            names.push_back(name);
        }
        return acc[name];
    };
    const auto record = [&](Accumulator& a, Result<FoldOutcome> outcome, double extraSeconds,
                            std::size_t extraBytes) {
        if (!outcome) {
            a.error = outcome.error().detail;
            return;
        }
        outcome->predictSecondsPerWindow += extraSeconds;
        outcome->modelBytes += extraBytes;
        a.outcomes.push_back(std::move(*outcome));
    };
    for (std::size_t f = 0; f < folds.size(); ++f) {
        const Fold& fold = folds[f];
        if (!encoders.empty()) {
            const FoldEncoder& e = encoders[f];
            WindowDataset normalised = raw;
            normalise(normalised, {e.normMean, e.normStd});
            const auto start = std::chrono::steady_clock::now();
            auto latents = e.encoder->encodeAll(normalised.samples);
            const double perWindow =
                std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
                static_cast<double>(std::max<std::size_t>(1, raw.size()));
            if (!latents) {
                return std::unexpected(latents.error());
            }
            Fold latentFold = fold;
            if (!e.classifierTrain.empty()) {
                latentFold.train = e.classifierTrain;
            }
            FoldFeatures features{rowsOf(*latents, latentFold.train),
                                  rowsOf(*latents, fold.validation), rowsOf(*latents, fold.test)};
            for (const std::string& kind : options.latentClassifiers) {
                record(row("cae+" + kind), runClassifierOnFold(kind, raw, latentFold, features),
                       perWindow, e.bytes);
            }
        }
        if (!options.baselines) {
            continue;
        }
        struct Baseline {
            std::unique_ptr<FeatureExtractor> extractor;
            std::vector<std::pair<std::string, std::string>> rows; // name, classifier
            std::size_t bytes;
        };
        std::vector<Baseline> baselines;
        baselines.push_back({std::make_unique<CspExtractor>(6),
                             {{"csp+lda-shrinkage", "lda-shrinkage"}},
                             6 * 12 * sizeof(double)});
        baselines.push_back({std::make_unique<TangentSpaceExtractor>(),
                             {{"ts+logreg", "logreg"}, {"ts+lda-shrinkage", "lda-shrinkage"}},
                             12 * 12 * sizeof(double)});
        baselines.push_back({std::make_unique<CovarianceExtractor>(), {{"mdm", "mdm"}}, 0});
        baselines.push_back({std::make_unique<FbcspExtractor>(),
                             {{"fbcsp+lda-shrinkage", "lda-shrinkage"}},
                             6 * 4 * 12 * sizeof(double)});
        baselines.push_back({std::make_unique<FbTangentSpaceExtractor>(),
                             {{"fbts+logreg", "logreg"}},
                             6 * 12 * 12 * sizeof(double)});
        const std::vector<std::size_t> side = trainingSide(fold);
        for (Baseline& b : baselines) {
            double seconds = 0.0;
            auto features = extract(*b.extractor, raw, fold, seconds);
            for (const auto& [name, kind] : b.rows) {
                if (!features) {
                    row(name).error = features.error().detail;
                    continue;
                }
                std::optional<Params> fixed;
                if (options.paramsByRecordings) {
                    auto choice = chooseParamsByRecordings(raw, side, b.extractor->kind(), kind);
                    if (!choice) {
                        row(name).error = choice.error().detail;
                        continue;
                    }
                    if (*choice) {
                        fixed = (*choice)->params;
                    }
                }
                record(row(name), runClassifierOnFold(kind, raw, fold, *features, fixed), seconds,
                       b.bytes);
            }
        }
    }
    // The nested figure for "the best decoder": per fold, a complete row chosen on that fold's
    // training side only, scored on its test windows.
    std::vector<std::string> candidates;
    for (const std::string& name : names) {
        if (acc[name].error.empty() && acc[name].outcomes.size() == folds.size()) {
            candidates.push_back(name);
        }
    }
    if (options.autoRow && candidates.size() > 1) {
        Accumulator autoRow;
        for (std::size_t f = 0; f < folds.size(); ++f) {
            auto inner = chooseByInnerRecordings(raw, folds[f], options, candidates);
            if (!inner) {
                return std::unexpected(inner.error());
            }
            const std::string* chosen = &candidates.front();
            if (!inner->empty()) {
                chosen = &*std::find(candidates.begin(), candidates.end(), *inner);
            } else {
                for (const std::string& name : candidates) {
                    if (acc[name].outcomes[f].validationAccuracy >
                        acc[*chosen].outcomes[f].validationAccuracy + 1e-12) {
                        chosen = &name;
                    }
                }
            }
            FoldOutcome o = acc[*chosen].outcomes[f];
            o.chosen = {};
            autoRow.outcomes.push_back(std::move(o));
            autoRow.chosenRows.push_back(*chosen);
        }
        names.push_back(kAutoRow);
        acc[kAutoRow] = std::move(autoRow);
    }
    std::vector<DecoderReport> reports;
    for (const std::string& name : names) {
        const Accumulator& a = acc[name];
        if (!a.error.empty() || a.outcomes.size() != folds.size()) {
            DecoderReport failed;
            failed.name = name;
            failed.error = a.error.empty() ? "failed on a fold" : a.error;
            reports.push_back(failed);
            continue;
        }
        reports.push_back(
            poolOutcomes(name, raw, folds, a.outcomes, options.bootstrapIterations, options.seed));
        if (!a.chosenRows.empty()) {
            reports.back().chosenParams = a.chosenRows; // which decoder each fold chose
        }
    }
    return reports;
}

nlohmann::json toJson(const Estimate& e) {
    return {{"value", e.value}, {"ci95", {e.low, e.high}}};
}

nlohmann::json toJson(const MetricsWithCi& m) {
    return {{"accuracy", toJson(m.accuracy)},
            {"f1", toJson(m.f1)},
            {"macro_f1", toJson(m.macroF1)},
            {"confusion", m.confusion.counts},
            {"n", m.n}};
}

nlohmann::json toJson(const DecoderReport& r) {
    nlohmann::json j = {{"name", r.name}};
    if (!r.error.empty()) {
        j["error"] = r.error;
        return j;
    }
    j["train_accuracy"] = r.trainAccuracy;
    j["validation_accuracy"] = r.validationAccuracy;
    j["test_window"] = toJson(r.window);
    j["test_trial"] = toJson(r.trial);
    j["chosen_params"] = r.chosenParams;
    j["chosen_by"] = r.chosenBy;
    j["microseconds_per_window"] = r.microsecondsPerWindow;
    j["model_bytes"] = r.modelBytes;
    nlohmann::json folds = nlohmann::json::array();
    for (const FoldReport& f : r.perFold) {
        folds.push_back(
            {{"fold", f.name}, {"test_window", toJson(f.window)}, {"test_trial", toJson(f.trial)}});
    }
    j["per_fold"] = std::move(folds);
    j["mean_fold_accuracy"] = r.meanFoldAccuracy;
    return j;
}

std::string formatEstimate(const Estimate& e) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.3f [%.3f, %.3f]", e.value, e.low, e.high);
    return buffer;
}

} // namespace neurohand::engine::model
