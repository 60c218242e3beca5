// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli compare: every classifier on the same CAE latents and the same folds, plus the
// classical baselines (CSP+LDA, Riemannian tangent space, MDM) on the same windows.
//
// Leakage: by default a fresh CAE is trained for every fold by neurohand-train on that fold's
// training side only (same windows, same split code), so the encoder never sees test windows.
// With --bundle the given bundle's encoder is used for every fold and only the classifiers are
// re-fitted: if that bundle was trained on test windows the CAE rows leak, and compare says so.
#include "commands.h"
#include "trainer_process.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/projection.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/engine/model/windows_io.h>

#include <QCommandLineParser>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QProcess>
#include <QTemporaryDir>
#include <QTextStream>

#include <filesystem>
#include <memory>
#include <set>

namespace neurohand::cli {

namespace model = engine::model;

namespace {

QStringList listValues(const QStringList& values) {
    QStringList out;
    for (const QString& v : values) {
        for (const QString& part : v.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
            out << part.trimmed();
        }
    }
    return out;
}

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

int runCompare(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Compare decoders on the same windows and folds: the CAE latent with every classifier, "
        "CSP+LDA, Riemannian tangent space (+LR, +LDA) and MDM.\n"
        "Protocols: a = random stratified 70/15/15 window split (LEAKS across overlapping "
        "windows of one block), b = stratified k-fold over blocks, c = leave one file/run/subject "
        "out, d = train on --train-files, test on --test-files, e = pooled runs: train on all "
        "runs but one, test on the left-out run, for every run.\n"
        "By default a CAE is trained per fold by neurohand-train on that fold's training side."));
    parser.addHelpOption();
    const QCommandLineOption dataOpt(
        QStringLiteral("data"), QStringLiteral("Recordings (more may follow as plain arguments)."),
        QStringLiteral("FILE"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"), QStringLiteral("Label rule."),
                                       QStringLiteral("RULE"));
    const QCommandLineOption protocolOpt(QStringLiteral("protocol"),
                                         QStringLiteral("a, b, c, d or e."), QStringLiteral("P"),
                                         QStringLiteral("d"));
    const QCommandLineOption trainOpt(
        QStringLiteral("train-files"),
        QStringLiteral("Protocol d: files to train on (comma-separated or repeated)."),
        QStringLiteral("FILES"));
    const QCommandLineOption testOpt(QStringLiteral("test-files"),
                                     QStringLiteral("Protocol d: files to test on."),
                                     QStringLiteral("FILES"));
    const QCommandLineOption foldsOpt(QStringLiteral("folds"),
                                      QStringLiteral("Protocol b: number of folds (default 5)."),
                                      QStringLiteral("K"), QStringLiteral("5"));
    const QCommandLineOption groupOpt(QStringLiteral("group-by"),
                                      QStringLiteral("Protocol c: file, run or subject."),
                                      QStringLiteral("G"), QStringLiteral("file"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"),
                                     QStringLiteral("Seed for splits, training and bootstrap."),
                                     QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption hopOpt(
        QStringLiteral("hop"), QStringLiteral("Hop between windows in seconds (default 0.25)."),
        QStringLiteral("SEC"), QStringLiteral("0.25"));
    const QCommandLineOption cueOffsetOpt(
        QStringLiteral("cue-offset"),
        QStringLiteral("Windows start from block onset + SEC (default 0.5; the online trial "
                       "scorer's rule)."),
        QStringLiteral("SEC"), QStringLiteral("0.5"));
    const QCommandLineOption recentreOpt(
        QStringLiteral("recentre"),
        QStringLiteral("on|off: re-centre each recording by its own unlabelled reference "
                       "covariance (Euclidean alignment; default on)."),
        QStringLiteral("on|off"), QStringLiteral("on"));
    const QCommandLineOption bundleOpt(
        QStringLiteral("bundle"),
        QStringLiteral("Use this bundle's encoder for every fold (no per-fold training)."),
        QStringLiteral("BUNDLE"));
    const QCommandLineOption noCaeOpt(QStringLiteral("no-cae"), QStringLiteral("Baselines only."));
    const QCommandLineOption trainerArgsOpt(
        QStringLiteral("trainer-args"),
        QStringLiteral("Extra neurohand-train options, e.g. \"--epochs 40 --lambda 2\"."),
        QStringLiteral("ARGS"));
    const QCommandLineOption classifiersOpt(
        QStringLiteral("classifiers"),
        QStringLiteral("Latent classifiers (comma-separated; default all)."),
        QStringLiteral("LIST"));
    const QCommandLineOption jsonOpt(
        QStringLiteral("json"), QStringLiteral("Also write JSON here."), QStringLiteral("OUT"));
    const QCommandLineOption projectionOpt(
        QStringLiteral("projection"),
        QStringLiteral("Write an SVG of raw windows vs latents (t-SNE) here."),
        QStringLiteral("OUT.svg"));
    const QCommandLineOption bootstrapOpt(QStringLiteral("bootstrap"),
                                          QStringLiteral("Bootstrap resamples (default 1000)."),
                                          QStringLiteral("N"), QStringLiteral("1000"));
    parser.addOptions({dataOpt, labelsOpt, protocolOpt, trainOpt, testOpt, foldsOpt, groupOpt,
                       seedOpt, hopOpt, cueOffsetOpt, recentreOpt, bundleOpt, noCaeOpt,
                       trainerArgsOpt, classifiersOpt, jsonOpt, projectionOpt, bootstrapOpt});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    QTextStream out(stdout);
    auto protocol = model::parseProtocol(parser.value(protocolOpt).toStdString());
    if (!protocol) {
        return usageError(QStringLiteral("compare: %1").arg(q(protocol.error().detail)));
    }
    QStringList files = parser.values(dataOpt) + parser.positionalArguments();
    const QStringList trainFiles = listValues(parser.values(trainOpt));
    const QStringList testFiles = listValues(parser.values(testOpt));
    for (const QString& f : trainFiles + testFiles) {
        if (!files.contains(f)) {
            files << f;
        }
    }
    if (files.isEmpty() || !parser.isSet(labelsOpt)) {
        return usageError(QStringLiteral(
            "compare: --data (or --train-files/--test-files) and --labels are required"));
    }
    bool ok = false;
    const double hop = parser.value(hopOpt).toDouble(&ok);
    if (!ok || hop <= 0.0) {
        return usageError(QStringLiteral("compare: --hop must be a positive number"));
    }
    const auto seed = parser.value(seedOpt).toULongLong(&ok);
    if (!ok) {
        return usageError(QStringLiteral("compare: --seed must be a whole number"));
    }
    const double cueOffset = parser.value(cueOffsetOpt).toDouble(&ok);
    if (!ok || cueOffset < 0.0) {
        return usageError(QStringLiteral("compare: --cue-offset must be a number >= 0"));
    }
    const QString recentreText = parser.value(recentreOpt);
    if (recentreText != QStringLiteral("on") && recentreText != QStringLiteral("off")) {
        return usageError(QStringLiteral("compare: --recentre must be on or off"));
    }
    const int folds = parser.value(foldsOpt).toInt(&ok);
    if (!ok || folds < 2) {
        return usageError(QStringLiteral("compare: --folds must be 2 or more"));
    }
    const int bootstrap = parser.value(bootstrapOpt).toInt(&ok);
    if (!ok || bootstrap < 0) {
        return usageError(QStringLiteral("compare: --bootstrap must be a whole number"));
    }
    auto groupBy = model::parseGroupBy(parser.value(groupOpt).toStdString());
    if (!groupBy) {
        return usageError(QStringLiteral("compare: %1").arg(q(groupBy.error().detail)));
    }
    auto rule = engine::data::LabelRule::parse(parser.value(labelsOpt).toStdString());
    if (!rule) {
        return usageError(QStringLiteral("compare: --labels: %1").arg(q(rule.error().detail)));
    }
    model::CompareOptions compareOptions;
    compareOptions.seed = seed;
    compareOptions.bootstrapIterations = static_cast<std::size_t>(bootstrap);
    if (parser.isSet(classifiersOpt)) {
        compareOptions.latentClassifiers.clear();
        for (const QString& k : listValues(parser.values(classifiersOpt))) {
            if (!model::makeClassifier(k.toStdString())) {
                return usageError(QStringLiteral("compare: unknown classifier '%1'").arg(k));
            }
            compareOptions.latentClassifiers.push_back(k.toStdString());
        }
    }

    // The bundle (if any) fixes the preprocessing; otherwise the defaults neurohand-train uses.
    std::optional<model::ModelBundle> fixedBundle;
    engine::dsp::PreprocessConfig config;
    if (parser.isSet(bundleOpt)) {
        auto b = model::ModelBundle::load(parser.value(bundleOpt).toStdString());
        if (!b) {
            return usageError(QStringLiteral("compare: %1: %2")
                                  .arg(parser.value(bundleOpt), q(b.error().detail)));
        }
        fixedBundle = std::move(*b);
        config = fixedBundle->preprocess();
    }
    config.normMean.clear();
    config.normStd.clear();
    if (!fixedBundle) {
        config.recentre.enabled = recentreText == QStringLiteral("on");
    } else if (config.recentre.enabled != (recentreText == QStringLiteral("on")) &&
               parser.isSet(recentreOpt)) {
        return usageError(
            QStringLiteral("compare: --recentre %1 contradicts %2, whose "
                           "preprocess.json has re-centring %3")
                .arg(recentreText, parser.value(bundleOpt),
                     config.recentre.enabled ? QStringLiteral("on") : QStringLiteral("off")));
    }
    std::vector<std::filesystem::path> paths;
    for (const QString& f : files) {
        paths.emplace_back(f.toStdString());
    }
    engine::data::WindowOptions windowOptions;
    windowOptions.hopSec = hop;
    windowOptions.cueOffsetSec = cueOffset;
    auto windows = model::loadLabelledWindows(paths, *rule, config, windowOptions);
    if (!windows) {
        return usageError(QStringLiteral("compare: %1").arg(q(windows.error().detail)));
    }
    model::SplitOptions split;
    split.protocol = *protocol;
    split.folds = static_cast<std::size_t>(folds);
    split.groupBy = *groupBy;
    split.seed = seed;
    for (const QString& f : trainFiles) {
        split.trainFiles.push_back(f.toStdString());
    }
    for (const QString& f : testFiles) {
        split.testFiles.push_back(f.toStdString());
    }
    auto foldList = model::makeFolds(*windows, split);
    if (!foldList) {
        return usageError(QStringLiteral("compare: %1").arg(q(foldList.error().detail)));
    }
    const auto counts = windows->classCounts();
    out << "protocol " << q(std::string(model::toString(*protocol)))
        << (model::protocolLeaks(*protocol)
                ? "  ** LEAKS: overlapping windows of one block fall on both sides of the split **"
                : "  (grouped: no block straddles train and test)")
        << '\n'
        << "windows " << windows->size() << " (rest " << (counts.empty() ? 0 : counts[0])
        << ", move " << (counts.size() > 1 ? counts[1] : 0) << "), hop " << hop << " s, from cue + "
        << cueOffset << " s, re-centring "
        << (config.recentre.enabled ? "on (each recording by its own unlabelled reference)" : "off")
        << ", " << foldList->size() << " fold(s)\n";
    for (const model::Fold& f : *foldList) {
        out << "  " << q(f.name) << ": train " << f.train.size() << ", validation "
            << f.validation.size() << ", test " << f.test.size() << '\n';
    }
    out.flush();

    // Encoders: per-fold training, or the fixed bundle.
    std::vector<std::unique_ptr<model::ModelBundle>> foldBundles;
    std::vector<model::FoldEncoder> encoders;
    QString caeNote;
    QTemporaryDir scratch;
    if (parser.isSet(noCaeOpt)) {
        caeNote = QStringLiteral("CAE rows skipped (--no-cae)");
    } else if (fixedBundle && !fixedBundle->hasEncoder()) {
        caeNote = QStringLiteral("CAE rows skipped: %1 is a window decoder (%2) without an "
                                 "encoder; its preprocessing is used")
                      .arg(parser.value(bundleOpt), q(fixedBundle->info().decoder));
    } else if (fixedBundle) {
        bool leaks = false;
        std::set<std::string> trainedOn;
        for (const auto& t : fixedBundle->info().trainingFiles) {
            trainedOn.insert(t.sha256);
        }
        for (const model::Fold& f : *foldList) {
            std::set<std::string> testFilesOfFold;
            for (const std::size_t i : f.test) {
                testFilesOfFold.insert(windows->files[i]);
            }
            for (const auto& file : testFilesOfFold) {
                auto hash = model::sha256OfFile(file);
                leaks = leaks || (hash && trainedOn.contains(*hash));
            }
        }
        for (std::size_t k = 0; k < foldList->size(); ++k) {
            encoders.push_back({&fixedBundle->encoder(),
                                fixedBundle->preprocess().normMean,
                                fixedBundle->preprocess().normStd,
                                static_cast<std::size_t>(std::filesystem::file_size(
                                    std::filesystem::path(parser.value(bundleOpt).toStdString()) /
                                    model::kEncoderFile)),
                                {}});
        }
        caeNote =
            leaks
                ? QStringLiteral(
                      "CAE rows use the encoder of %1, which was TRAINED ON TEST FILES: they leak")
                      .arg(parser.value(bundleOpt))
                : QStringLiteral("CAE rows use the encoder of %1 (not trained on any test file); "
                                 "classifiers re-fitted per fold")
                      .arg(parser.value(bundleOpt));
    } else {
        const QString trainer = trainerExecutable();
        if (trainer.isEmpty()) {
            caeNote = QStringLiteral("CAE rows skipped: neurohand-train is not installed (give "
                                     "--bundle to use a trained encoder)");
        } else if (!scratch.isValid()) {
            return reportError(QStringLiteral("compare: cannot create a temporary folder"),
                               kExitFailure);
        } else {
            const QStringList extra =
                parser.value(trainerArgsOpt).split(QLatin1Char(' '), Qt::SkipEmptyParts);
            for (std::size_t k = 0; k < foldList->size(); ++k) {
                const QString outDir = scratch.filePath(QStringLiteral("fold%1").arg(k));
                QStringList args;
                args << QStringLiteral("--data") << files << QStringLiteral("--labels")
                     << parser.value(labelsOpt) << QStringLiteral("--out") << outDir
                     << QStringLiteral("--seed") << QString::number(seed) << QStringLiteral("--hop")
                     << QString::number(hop, 'g', 10) << QStringLiteral("--cue-offset")
                     << QString::number(cueOffset, 'g', 10) << QStringLiteral("--recentre")
                     << recentreText << QStringLiteral("--protocol") << parser.value(protocolOpt)
                     << QStringLiteral("--fold") << QString::number(k) << QStringLiteral("--folds")
                     << QString::number(folds) << QStringLiteral("--group-by")
                     << parser.value(groupOpt);
                if (!trainFiles.isEmpty()) {
                    args << QStringLiteral("--train-files") << trainFiles;
                }
                if (!testFiles.isEmpty()) {
                    args << QStringLiteral("--test-files") << testFiles;
                }
                args << extra;
                out << "training a CAE on " << q((*foldList)[k].name)
                    << " (training side only) ... ";
                out.flush();
                QElapsedTimer timer;
                timer.start();
                QProcess process;
                process.setProcessChannelMode(QProcess::MergedChannels);
                process.start(trainer, args);
                process.waitForFinished(-1);
                const QString log = QString::fromLocal8Bit(process.readAll());
                QFile logFile(scratch.filePath(QStringLiteral("fold%1.log").arg(k)));
                if (process.exitStatus() != QProcess::NormalExit || process.exitCode() != 0) {
                    out << "failed\n" << log;
                    out.flush();
                    return reportError(
                        QStringLiteral("compare: neurohand-train failed on fold %1").arg(k),
                        process.exitCode() == kExitUsage ? kExitUsage : kExitFailure);
                }
                auto b = model::ModelBundle::load(outDir.toStdString());
                if (!b) {
                    return reportError(QStringLiteral("compare: fold %1 bundle: %2")
                                           .arg(k)
                                           .arg(q(b.error().detail)),
                                       kExitFailure);
                }
                // The trainer must have cut exactly the same windows, or its fold is not ours.
                const auto trainerWindows =
                    b->info().training.value("windows_total", std::size_t{0});
                if (trainerWindows != windows->size()) {
                    return reportError(
                        QStringLiteral("compare: neurohand-train saw %1 windows, compare "
                                       "%2: the two programs are out of step (rebuild both)")
                            .arg(trainerWindows)
                            .arg(windows->size()),
                        kExitFailure);
                }
                foldBundles.push_back(std::make_unique<model::ModelBundle>(std::move(*b)));
                const auto& info = foldBundles.back()->info();
                out << "done in " << QString::number(timer.elapsed() / 1000.0, 'f', 1)
                    << " s (best epoch " << info.training.value("best_epoch", 0) << "/"
                    << info.training.value("epochs_run", 0) << ", ONNX vs libtorch max |diff| "
                    << QString::number(info.training.value("onnx_fp32_max_abs_diff", 0.0), 'g', 3)
                    << ")\n";
                out.flush();
                // The latent classifiers are fitted where the trainer fitted its own: on the
                // blocks its encoder never saw, when it held some out.
                auto classifierTrain =
                    model::latentClassifierWindows(info.training, *windows, (*foldList)[k].train);
                if (!classifierTrain) {
                    return reportError(QStringLiteral("compare: fold %1 bundle: %2")
                                           .arg(k)
                                           .arg(q(classifierTrain.error().detail)),
                                       kExitFailure);
                }
                encoders.push_back(
                    {&foldBundles.back()->encoder(), foldBundles.back()->preprocess().normMean,
                     foldBundles.back()->preprocess().normStd,
                     static_cast<std::size_t>(std::filesystem::file_size(
                         std::filesystem::path(outDir.toStdString()) / model::kEncoderFile)),
                     std::move(*classifierTrain)});
            }
            const bool heldOut = !encoders.empty() && !encoders.front().classifierTrain.empty();
            caeNote =
                QStringLiteral("CAE rows: a fresh CAE trained by neurohand-train per fold on that "
                               "fold's training side (%1); latent classifiers fitted on %2")
                    .arg(parser.value(trainerArgsOpt).isEmpty() ? QStringLiteral("default options")
                                                                : parser.value(trainerArgsOpt))
                    .arg(heldOut ? QStringLiteral("the training blocks each encoder never saw")
                                 : QStringLiteral("the encoder's own training windows"));
        }
    }
    out << q("") << caeNote << '\n';

    auto reports = model::compareDecoders(*windows, *foldList, encoders, compareOptions);
    if (!reports) {
        return reportError(QStringLiteral("compare: %1").arg(q(reports.error().detail)),
                           kExitFailure);
    }
    out << '\n'
        << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
               .arg(QStringLiteral("decoder"), -24)
               .arg(QStringLiteral("train"), 6)
               .arg(QStringLiteral("val"), 6)
               .arg(QStringLiteral("test accuracy [95% CI]"), -24)
               .arg(QStringLiteral("macro-F1 [95% CI]"), -24)
               .arg(QStringLiteral("trial acc [95% CI]"), -24)
               .arg(QStringLiteral("us/win"), 8)
               .arg(QStringLiteral("bytes"), 9);
    for (const model::DecoderReport& r : *reports) {
        if (!r.error.empty()) {
            out << QStringLiteral("%1 failed: %2\n").arg(q(r.name), -24).arg(q(r.error));
            continue;
        }
        out << QStringLiteral("%1 %2 %3 %4 %5 %6 %7 %8\n")
                   .arg(q(r.name), -24)
                   .arg(r.trainAccuracy, 6, 'f', 3)
                   .arg(r.validationAccuracy, 6, 'f', 3)
                   .arg(q(model::formatEstimate(r.window.accuracy)), -24)
                   .arg(q(model::formatEstimate(r.window.macroF1)), -24)
                   .arg(q(model::formatEstimate(r.trial.accuracy)), -24)
                   .arg(r.microsecondsPerWindow, 8, 'f', 1)
                   .arg(static_cast<qulonglong>(r.modelBytes), 9);
    }
    if (foldList->size() > 1) {
        out << "\nper fold (window accuracy [95% CI], trial accuracy):\n";
        for (const model::DecoderReport& r : *reports) {
            if (!r.error.empty()) {
                continue;
            }
            out << QStringLiteral("%1 mean %2")
                       .arg(q(r.name), -24)
                       .arg(r.meanFoldAccuracy, 0, 'f', 3);
            const bool autoRow = r.name == model::kAutoRow;
            for (std::size_t k = 0; k < r.perFold.size(); ++k) {
                const model::FoldReport& f = r.perFold[k];
                out << " | " << q(f.name) << ' ' << q(model::formatEstimate(f.window.accuracy))
                    << ' ' << QString::number(f.trial.accuracy.value, 'f', 3);
                if (k < r.chosenParams.size() &&
                    (autoRow ||
                     (k < r.chosenBy.size() && r.chosenBy[k] == model::kChosenByRecordings))) {
                    out << " (" << q(r.chosenParams[k]) << ')';
                }
            }
            out << '\n';
        }
    }
    out << "\n"
        << model::kAutoRow
        << ": in each fold one decoder chosen on the training side only (nested) — by "
           "leave-one-recording-out inside it when it holds two or more recordings (every row "
           "but the CAE's), else on the validation blocks: the figure for 'the best decoder' "
           "that is not picked on the test windows.\nclassifier parameters (the logistic "
           "regression's C, shown per fold) are chosen the same way: by leave-one-recording-out "
           "inside the training side when it holds two or more recordings, else on the "
           "validation blocks (the CAE rows always on the validation blocks).\nwindow-level "
           "intervals resample whole blocks; "
           "trial = majority vote per "
           "block."
        << (model::protocolLeaks(*protocol) ? " Protocol a LEAKS: do not read it as generalisation."
                                            : "")
        << '\n';
    out.flush();

    if (parser.isSet(projectionOpt) && !encoders.empty()) {
        const model::Fold& f = foldList->front();
        model::WindowDataset test = windows->subset(f.test);
        std::vector<std::size_t> all(test.size());
        for (std::size_t i = 0; i < all.size(); ++i) {
            all[i] = i;
        }
        const model::FeatureMatrix raw = model::flattenWindows(test, all);
        model::normalise(test, {encoders.front().normMean, encoders.front().normStd});
        auto latents = encoders.front().encoder->encodeAll(test.samples);
        if (latents) {
            const bool tsne = test.size() >= 91 && test.size() <= 2500;
            const auto project = [&](const model::FeatureMatrix& x) -> Eigen::MatrixX2d {
                if (tsne) {
                    if (auto y = model::tsne2d(x, 30.0, 750, seed)) {
                        return *y;
                    }
                }
                return model::pca2d(x);
            };
            const char* method = tsne ? "t-SNE" : "PCA";
            model::ScatterPanel panels[2] = {
                {std::string("raw windows (") + method + ")", project(raw), test.labels},
                {std::string("CAE latents (") + method + ")", project(*latents), test.labels}};
            const std::string caption =
                "test windows of " + f.name + "; encoder trained without them";
            if (auto written = model::writeScatterSvg(parser.value(projectionOpt).toStdString(),
                                                      panels, caption);
                !written) {
                return reportError(QStringLiteral("compare: %1").arg(q(written.error().detail)),
                                   kExitFailure);
            }
            out << "projection written to " << parser.value(projectionOpt) << '\n';
        }
    }
    if (parser.isSet(jsonOpt)) {
        nlohmann::json j;
        j["protocol"] = std::string(model::toString(*protocol));
        j["leaks"] = model::protocolLeaks(*protocol);
        j["windows"] = windows->size();
        j["hop_sec"] = hop;
        j["cue_offset_sec"] = cueOffset;
        j["recentre"] = config.recentre.enabled
                            ? "euclidean: each recording by its own unlabelled reference"
                            : "off";
        j["cae"] = caeNote.toStdString();
        j["folds"] = nlohmann::json::array();
        for (const model::Fold& f : *foldList) {
            std::set<std::string> tasks;
            for (const std::size_t i : f.test) {
                tasks.insert(model::runTask(windows->files[i]));
            }
            j["folds"].push_back(
                {{"name", f.name},
                 {"test_tasks", std::vector<std::string>(tasks.begin(), tasks.end())},
                 {"train", f.train.size()},
                 {"validation", f.validation.size()},
                 {"test", f.test.size()}});
        }
        j["decoders"] = nlohmann::json::array();
        for (const model::DecoderReport& r : *reports) {
            j["decoders"].push_back(model::toJson(r));
        }
        QFile file(parser.value(jsonOpt));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(QByteArray::fromStdString(j.dump(2) + '\n')) < 0) {
            return reportError(
                QStringLiteral("compare: cannot write %1").arg(parser.value(jsonOpt)),
                kExitFailure);
        }
    }
    return kExitOk;
}

} // namespace neurohand::cli
