// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli evaluate: tests a trained bundle on other recordings (protocol d) with the
// bundle's own preprocessing; accuracy, F1, macro-F1 with bootstrap 95 % intervals.
#include "commands.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/windows_io.h>

#include <QCommandLineParser>
#include <QFile>
#include <QTextStream>

#include <chrono>
#include <filesystem>

namespace neurohand::cli {

namespace model = engine::model;

int runEvaluate(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Test a trained model bundle on recordings it was not trained on (protocol d).\n"
        "Windows come from the bundle's own preprocessing; metrics at window level (bootstrap "
        "over blocks) and trial level (majority vote per block), with 95 % intervals."));
    parser.addHelpOption();
    const QCommandLineOption bundleOpt(
        QStringLiteral("bundle"), QStringLiteral("Model bundle folder."), QStringLiteral("BUNDLE"));
    const QCommandLineOption dataOpt(QStringLiteral("data"),
                                     QStringLiteral("Recording(s) to test on (more may follow as "
                                                    "plain arguments)."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"),
                                       QStringLiteral("Label rule: eegmmidb, way-eeg-gal or "
                                                      "T0=rest,T1=move,..."),
                                       QStringLiteral("RULE"));
    const QCommandLineOption jsonOpt(
        QStringLiteral("json"), QStringLiteral("Also write JSON here."), QStringLiteral("OUT"));
    const QCommandLineOption hopOpt(
        QStringLiteral("hop"), QStringLiteral("Hop between windows in seconds (default 0.25)."),
        QStringLiteral("SEC"), QStringLiteral("0.25"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("Bootstrap seed."),
                                     QStringLiteral("S"), QStringLiteral("1"));
    parser.addOptions({bundleOpt, dataOpt, labelsOpt, jsonOpt, hopOpt, seedOpt});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    QStringList files = parser.values(dataOpt) + parser.positionalArguments();
    if (!parser.isSet(bundleOpt) || files.isEmpty() || !parser.isSet(labelsOpt)) {
        return usageError(QStringLiteral("evaluate: --bundle, --data and --labels are required"));
    }
    bool ok = false;
    const double hop = parser.value(hopOpt).toDouble(&ok);
    if (!ok || hop <= 0.0) {
        return usageError(QStringLiteral("evaluate: --hop must be a positive number"));
    }
    const auto seed = parser.value(seedOpt).toULongLong(&ok);
    if (!ok) {
        return usageError(QStringLiteral("evaluate: --seed must be a whole number"));
    }
    auto rule = engine::data::LabelRule::parse(parser.value(labelsOpt).toStdString());
    if (!rule) {
        return usageError(QStringLiteral("evaluate: --labels: %1")
                              .arg(QString::fromStdString(rule.error().detail)));
    }
    auto bundle = model::ModelBundle::load(parser.value(bundleOpt).toStdString());
    if (!bundle) {
        return usageError(
            QStringLiteral("evaluate: %1: %2")
                .arg(parser.value(bundleOpt), QString::fromStdString(bundle.error().detail)));
    }
    std::vector<std::filesystem::path> paths;
    for (const QString& f : files) {
        paths.emplace_back(f.toStdString());
    }
    engine::data::WindowOptions windowOptions;
    windowOptions.windowSec = bundle->info().samples / bundle->preprocess().targetRateHz;
    windowOptions.hopSec = hop;
    auto windows = model::loadLabelledWindows(paths, *rule, bundle->preprocess(), windowOptions);
    if (!windows) {
        return usageError(
            QStringLiteral("evaluate: %1").arg(QString::fromStdString(windows.error().detail)));
    }
    const auto counts = windows->classCounts();
    if (counts.size() < 2 || counts[0] < 5 || counts[1] < 5) {
        return usageError(QStringLiteral("evaluate: too few windows per class to evaluate "
                                         "(need at least 5 rest and 5 move)"));
    }
    std::vector<int> predicted;
    std::vector<std::string> blocks;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i < windows->size(); ++i) {
        auto label = bundle->predict(windows->samples[i]);
        if (!label) {
            return reportError(
                QStringLiteral("evaluate: %1").arg(QString::fromStdString(label.error().detail)),
                kExitFailure);
        }
        predicted.push_back(*label);
        blocks.push_back(windows->blockKey(i));
    }
    const double usPerWindow =
        1e6 * std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() /
        static_cast<double>(windows->size());
    const model::MetricsWithCi window =
        model::bootstrapMetrics(windows->labels, predicted, blocks, 1000, seed);
    const model::TrialDecisions trials = model::trialLevel(windows->labels, predicted, blocks);
    const model::MetricsWithCi trial =
        model::bootstrapMetrics(trials.truth, trials.predicted, {}, 1000, seed);

    // Overlap between the test files and the training files (by content hash) is leakage.
    bool overlaps = false;
    for (const auto& p : paths) {
        if (auto hash = model::sha256OfFile(p)) {
            for (const auto& t : bundle->info().trainingFiles) {
                overlaps = overlaps || t.sha256 == *hash;
            }
        }
    }
    QTextStream out(stdout);
    const auto q = [](const std::string& s) { return QString::fromStdString(s); };
    out << "bundle " << parser.value(bundleOpt) << " (" << q(bundle->info().classifierKind)
        << " on " << bundle->info().latentDims
        << (bundle->hasEncoder() ? QStringLiteral("-d CAE latent")
                                 : QStringLiteral(" values of %1").arg(q(bundle->info().decoder)))
        << ")\n"
        << "protocol d-train-test: test files " << files.join(QLatin1Char(' ')) << '\n';
    if (overlaps) {
        out << "WARNING: a test file is one of the bundle's training files: these numbers leak\n";
    }
    out << "windows " << windows->size() << " (rest " << counts[0] << ", move " << counts[1]
        << "), trials " << trials.keys.size() << '\n'
        << "accuracy " << q(model::formatEstimate(window.accuracy)) << '\n'
        << "f1 " << q(model::formatEstimate(window.f1)) << '\n'
        << "macro_f1 " << q(model::formatEstimate(window.macroF1)) << '\n'
        << "confusion rest->rest " << window.confusion.counts[0][0] << " rest->move "
        << window.confusion.counts[0][1] << " move->rest " << window.confusion.counts[1][0]
        << " move->move " << window.confusion.counts[1][1] << '\n'
        << "trial_accuracy " << q(model::formatEstimate(trial.accuracy)) << '\n'
        << "trial_macro_f1 " << q(model::formatEstimate(trial.macroF1)) << '\n'
        << "microseconds_per_window " << QString::number(usPerWindow, 'f', 1) << '\n';
    if (parser.isSet(jsonOpt)) {
        nlohmann::json j = {{"bundle", parser.value(bundleOpt).toStdString()},
                            {"protocol", "d-train-test"},
                            {"decoder", bundle->info().decoder},
                            {"classifier", bundle->info().classifierKind},
                            {"test_files_overlap_training", overlaps},
                            {"windows", windows->size()},
                            {"window", model::toJson(window)},
                            {"trial", model::toJson(trial)},
                            {"accuracy", model::toJson(window.accuracy)},
                            {"f1", model::toJson(window.f1)},
                            {"macro_f1", model::toJson(window.macroF1)},
                            {"microseconds_per_window", usPerWindow}};
        QFile file(parser.value(jsonOpt));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(QByteArray::fromStdString(j.dump(2) + '\n')) < 0) {
            return reportError(
                QStringLiteral("evaluate: cannot write %1").arg(parser.value(jsonOpt)),
                kExitFailure);
        }
    }
    return kExitOk;
}

} // namespace neurohand::cli
