// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/engine/model/window_decoder.h>
#include <neurohand/engine/model/windows_io.h>
#include <neurohand/engine/version.h>

#include <chrono>
#include <iomanip>
#include <ostream>

namespace neurohand::engine::model {

Result<std::optional<WindowDecoderSpec>> parseWindowDecoder(std::string_view name) {
    WindowDecoderSpec spec;
    spec.name = std::string(name);
    if (name == "mdm") {
        spec.featureKind = "covariance";
        spec.classifier = "mdm";
        return spec;
    }
    static constexpr std::pair<std::string_view, std::string_view> kPrefixes[] = {
        {"csp+", "csp"},
        {"ts+", "tangent-space"},
        {"fbcsp+", "fbcsp"},
        {"fbts+", "fb-tangent-space"},
    };
    std::string_view rest;
    for (const auto& [prefix, kind] : kPrefixes) {
        if (name.starts_with(prefix)) {
            spec.featureKind = std::string(kind);
            rest = name.substr(prefix.size());
        }
    }
    if (spec.featureKind.empty()) {
        return std::nullopt;
    }
    if (rest == "mdm" || !makeClassifier(rest)) {
        return fail(ErrorCode::InvalidInput, "decoder '" + std::string(name) + "': '" +
                                                 std::string(rest) + "' is not a classifier for " +
                                                 spec.featureKind + " features");
    }
    spec.classifier = std::string(rest);
    return spec;
}

Result<WindowDecoderReport> trainWindowDecoderBundle(const WindowDecoderTraining& training,
                                                     std::ostream& log) {
    const auto start = std::chrono::steady_clock::now();
    WindowDecoderReport report;
    auto rule = data::LabelRule::parse(training.labels);
    if (!rule) {
        return fail(ErrorCode::InvalidInput, "--labels: " + rule.error().detail);
    }
    std::error_code ec;
    if (std::filesystem::exists(training.out, ec) && !training.overwrite) {
        return fail(ErrorCode::InvalidInput,
                    training.out.string() + ": already exists (use --overwrite to replace it)");
    }
    if (training.data.empty()) {
        return fail(ErrorCode::InvalidInput, "--data: at least one recording is needed");
    }
    dsp::PreprocessConfig config;
    config.notchHz = training.notchHz;
    data::WindowOptions windowOptions;
    windowOptions.windowSec = 250.0 / config.targetRateHz;
    windowOptions.hopSec = training.hopSec;
    windowOptions.cueOffsetSec = training.cueOffsetSec;
    config.recentre.enabled = training.recentre;
    std::vector<Eigen::MatrixXd> references;
    auto loaded =
        loadLabelledWindows(training.data, *rule, config, windowOptions, true, &references);
    if (!loaded) {
        return std::unexpected(loaded.error());
    }
    const WindowDataset& dataset = *loaded;
    report.windows = dataset.size();
    std::vector<std::size_t> all(dataset.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
    }
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    splitBlocks(dataset, all, training.validationFraction, training.seed, train, validation);
    std::size_t perClass[2] = {0, 0};
    for (const std::size_t i : train) {
        ++perClass[dataset.labels[i] == 1 ? 1 : 0];
    }
    if (perClass[0] < 10 || perClass[1] < 10) {
        return fail(ErrorCode::InvalidInput,
                    "too few training windows per class (rest " + std::to_string(perClass[0]) +
                        ", move " + std::to_string(perClass[1]) + "; at least 10 each are needed)");
    }
    report.trainWindows = train.size();
    report.validationWindows = validation.size();
    log << "window decoder " << training.decoder.name << ": " << dataset.size() << " windows from "
        << training.data.size() << " file(s); training on " << train.size() << " (rest "
        << perClass[0] << ", move " << perClass[1] << "), validating on " << validation.size()
        << '\n';
    log.flush();

    auto extractor = makeFeatureExtractor(training.decoder.featureKind);
    if (!extractor) {
        return std::unexpected(extractor.error());
    }
    if (auto ok = (*extractor)->fit(dataset, train); !ok) {
        return std::unexpected(ok.error());
    }
    auto trainX = (*extractor)->transform(dataset, train);
    auto valX = (*extractor)->transform(dataset, validation);
    if (!trainX || !valX) {
        return fail(ErrorCode::InvalidInput, training.decoder.featureKind + ": " +
                                                 (!trainX ? trainX.error() : valX.error()).detail);
    }
    const std::vector<int> trainY = labelsAt(dataset, train);
    const std::vector<int> valY = labelsAt(dataset, validation);
    // The same rules as compareDecoders: with two or more recordings the parameters are the
    // best by leave-one-recording-out over all windows; otherwise the first grid entry with the
    // best validation accuracy; only the default without a validation side.
    auto byRecordings = chooseParamsByRecordings(dataset, all, training.decoder.featureKind,
                                                 training.decoder.classifier);
    if (!byRecordings) {
        return std::unexpected(byRecordings.error());
    }
    std::optional<Params> fixed;
    if (*byRecordings) {
        fixed = (*byRecordings)->params;
        log << "window decoder " << training.decoder.name << ": parameters " << toString(*fixed)
            << " chosen by leaving out each of " << (*byRecordings)->recordings
            << " recordings (mean accuracy " << std::fixed << std::setprecision(3)
            << (*byRecordings)->meanAccuracy << ")\n";
    }
    auto fit = fitOnGrid(training.decoder.classifier, *trainX, trainY, *valX, valY, fixed);
    if (!fit) {
        return std::unexpected(fit.error());
    }
    report.chosenBy = fit->chosenBy;
    const std::unique_ptr<Classifier>& best = fit->model;
    report.chosenParams = toString(best->params());
    report.trainAccuracy = metricsFrom(confusionMatrix(trainY, best->predictAll(*trainX))).accuracy;
    std::vector<std::string> valBlocks;
    for (const std::size_t i : validation) {
        valBlocks.push_back(dataset.blockKey(i));
    }
    if (!validation.empty()) {
        report.validation =
            bootstrapMetrics(valY, best->predictAll(*valX), valBlocks, 1000, training.seed);
    }
    log << "window decoder " << training.decoder.name << " (" << report.chosenParams
        << "): train accuracy " << std::fixed << std::setprecision(3) << report.trainAccuracy
        << ", validation accuracy " << report.validation.accuracy.value << " ["
        << report.validation.accuracy.low << ", " << report.validation.accuracy.high << "]\n";

    BundleParts parts;
    parts.classifier = best.get();
    parts.features = extractor->get();
    config.inputRateHz = 0.0;
    if (config.recentre.enabled) {
        config.recentre.reference = pooledReference(references);
    }
    config.normMean.assign(config.channelLabels.size(), 0.0F);
    config.normStd.assign(config.channelLabels.size(), 1.0F);
    parts.preprocess = config;
    ModelInfo& info = parts.info;
    info.createdUtc = utcNow();
    info.generator = std::string("neurohand-cli train ") + std::string(versionString());
    info.classifierKind = training.decoder.classifier;
    info.decoder = kFeaturesDecoderPrefix + training.decoder.featureKind;
    info.labelRule = training.labels;
    info.channels = (*extractor)->channels();
    info.samples = static_cast<int>(dataset.samples.front().cols());
    info.latentDims = (*extractor)->dims();
    for (const auto& file : training.data) {
        auto hash = sha256OfFile(file);
        if (!hash) {
            return std::unexpected(hash.error());
        }
        std::size_t windows = 0;
        for (std::size_t i = 0; i < dataset.size(); ++i) {
            windows += dataset.files[i] == file.string() ? 1U : 0U;
        }
        info.trainingFiles.push_back({file.string(), *hash, windows});
    }
    info.windowsPerClass = {{"rest", perClass[0]}, {"move", perClass[1]}};
    info.training = {
        {"decoder", training.decoder.name},
        {"side",
         "all windows; " +
             std::to_string(static_cast<int>(100.0 * training.validationFraction + 0.5)) +
             " % of blocks held out for the validation figure" +
             (report.chosenBy == kChosenByValidation ? " and the classifier parameters" : "")},
        {"windows_total", dataset.size()},
        {"seed", training.seed},
        {"hop_sec", training.hopSec},
        {"cue_offset_sec", training.cueOffsetSec},
        {"recentre", training.recentre ? "euclidean: each recording by its own unlabelled "
                                         "reference; stored reference = mean of theirs"
                                       : "off"},
        {"notch_hz", training.notchHz},
        {"classifier_params", report.chosenParams},
        {"classifier_params_chosen_by", report.chosenBy},
        {"normalisation", training.recentre ? "identity: features of re-centred band-passed windows"
                                            : "identity: features of band-passed µV windows"}};
    info.metrics = {{"protocol", "validation = held-out blocks of the training files (grouped; "
                                 "not an independent test)"},
                    {"train_accuracy", report.trainAccuracy},
                    {"validation_windows", validation.size()},
                    {"validation_accuracy",
                     {{"value", report.validation.accuracy.value},
                      {"ci95", {report.validation.accuracy.low, report.validation.accuracy.high}}}},
                    {"validation_macro_f1",
                     {{"value", report.validation.macroF1.value},
                      {"ci95", {report.validation.macroF1.low, report.validation.macroF1.high}}}},
                    {"validation_confusion", report.validation.confusion.counts}};
    if (auto ok = writeBundle(training.out, parts, training.overwrite); !ok) {
        return std::unexpected(ok.error());
    }
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    log << "window decoder: wrote " << training.out.string() << " in " << std::setprecision(1)
        << report.seconds << " s\n";
    return report;
}

} // namespace neurohand::engine::model
