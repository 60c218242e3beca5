// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli train: an encoder bundle (the CAE, or ShallowConvNet with --encoder shallow)
// through neurohand-train (the only program linking libtorch, installed next to neurohand-cli
// when built with NEUROHAND_WITH_TRAINER), or — with
// --classifier mdm | csp+<classifier> | ts+<classifier> — a window-decoder bundle trained here,
// without libtorch.
#include "commands.h"
#include "trainer_process.h"

#include <neurohand/engine/model/window_decoder.h>

#include <QCommandLineParser>
#include <QFileInfo>
#include <QProcess>
#include <QTextStream>

#include <iostream>

namespace neurohand::cli {

namespace model = engine::model;

namespace {

QString classifierArgument(const QStringList& arguments) {
    for (qsizetype i = 1; i + 1 < arguments.size(); ++i) {
        if (arguments[i] == QLatin1String("--classifier")) {
            return arguments[i + 1];
        }
        if (arguments[i].startsWith(QLatin1String("--classifier="))) {
            return arguments[i].mid(13);
        }
    }
    return {};
}

int trainWindowDecoder(const QStringList& arguments, const model::WindowDecoderSpec& spec) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Train a window decoder (no libtorch): mdm, csp+<classifier> or ts+<classifier> on the "
        "preprocessed windows, written as a model bundle with features.xml instead of "
        "encoder.onnx."));
    parser.addHelpOption();
    const QCommandLineOption dataOpt(QStringLiteral("data"),
                                     QStringLiteral("Labelled recording(s); more may follow as "
                                                    "plain arguments."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"),
                                       QStringLiteral("eegmmidb, way-eeg-gal or T0=rest,..."),
                                       QStringLiteral("RULE"), QStringLiteral("eegmmidb"));
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Bundle folder."),
                                    QStringLiteral("BUNDLE"));
    const QCommandLineOption overwriteOpt(QStringLiteral("overwrite"),
                                          QStringLiteral("Replace an existing bundle."));
    const QCommandLineOption seedOpt(QStringLiteral("seed"), QStringLiteral("Split seed."),
                                     QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption hopOpt(QStringLiteral("hop"),
                                    QStringLiteral("Hop between windows, s (default 0.25)."),
                                    QStringLiteral("SEC"), QStringLiteral("0.25"));
    const QCommandLineOption notchOpt(QStringLiteral("notch"),
                                      QStringLiteral("Mains notch, Hz (default none)."),
                                      QStringLiteral("HZ"), QStringLiteral("0"));
    const QCommandLineOption validationOpt(
        QStringLiteral("validation"),
        QStringLiteral("Share of blocks held out to choose parameters (default 0.15)."),
        QStringLiteral("F"), QStringLiteral("0.15"));
    const QCommandLineOption classifierOpt(
        QStringLiteral("classifier"),
        QStringLiteral("mdm, csp+KIND, ts+KIND, fbcsp+KIND or fbts+KIND."), QStringLiteral("KIND"));
    const QCommandLineOption cueOffsetOpt(
        QStringLiteral("cue-offset"),
        QStringLiteral("Windows start from block onset + SEC (default 0.5)."),
        QStringLiteral("SEC"), QStringLiteral("0.5"));
    const QCommandLineOption recentreOpt(
        QStringLiteral("recentre"),
        QStringLiteral("on|off: re-centre each recording by its own reference (default on)."),
        QStringLiteral("on|off"), QStringLiteral("on"));
    parser.addOptions({dataOpt, labelsOpt, outOpt, overwriteOpt, seedOpt, hopOpt, notchOpt,
                       validationOpt, classifierOpt, cueOffsetOpt, recentreOpt});
    if (!parser.parse(arguments)) {
        return usageError(QStringLiteral("train: %1 (window decoder %2 takes --data, --labels, "
                                         "--out, --overwrite, --seed, --hop, --notch, "
                                         "--validation, --cue-offset, --recentre)")
                              .arg(parser.errorText(), QString::fromStdString(spec.name)));
    }
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return kExitOk;
    }
    const QStringList files = parser.values(dataOpt) + parser.positionalArguments();
    if (files.isEmpty() || !parser.isSet(outOpt)) {
        return usageError(QStringLiteral("train: --data and --out are required"));
    }
    model::WindowDecoderTraining training;
    for (const QString& f : files) {
        if (!QFileInfo(f).isFile()) {
            return usageError(QStringLiteral("train: %1: no such file").arg(f));
        }
        training.data.emplace_back(f.toStdString());
    }
    training.labels = parser.value(labelsOpt).toStdString();
    training.out = parser.value(outOpt).toStdString();
    training.overwrite = parser.isSet(overwriteOpt);
    training.decoder = spec;
    bool ok = false;
    training.seed = parser.value(seedOpt).toULongLong(&ok);
    if (!ok) {
        return usageError(QStringLiteral("train: --seed must be a whole number"));
    }
    training.hopSec = parser.value(hopOpt).toDouble(&ok);
    if (!ok || !(training.hopSec >= 0.01) || training.hopSec > 10.0) {
        return usageError(QStringLiteral("train: --hop must be in [0.01, 10] seconds"));
    }
    training.cueOffsetSec = parser.value(cueOffsetOpt).toDouble(&ok);
    if (!ok || training.cueOffsetSec < 0.0 || training.cueOffsetSec > 10.0) {
        return usageError(QStringLiteral("train: --cue-offset must be in [0, 10] seconds"));
    }
    if (parser.value(recentreOpt) != QStringLiteral("on") &&
        parser.value(recentreOpt) != QStringLiteral("off")) {
        return usageError(QStringLiteral("train: --recentre must be on or off"));
    }
    training.recentre = parser.value(recentreOpt) == QStringLiteral("on");
    training.notchHz = parser.value(notchOpt).toDouble(&ok);
    if (!ok || training.notchHz < 0.0) {
        return usageError(QStringLiteral("train: --notch must be 0 (none) or a frequency"));
    }
    training.validationFraction = parser.value(validationOpt).toDouble(&ok);
    if (!ok || training.validationFraction < 0.0 || training.validationFraction > 0.5) {
        return usageError(QStringLiteral("train: --validation must be in [0, 0.5]"));
    }
    auto report = model::trainWindowDecoderBundle(training, std::cout);
    std::cout.flush();
    if (!report) {
        const bool badInput = report.error().code == ErrorCode::InvalidInput ||
                              report.error().code == ErrorCode::ModelInvalid;
        return reportError(
            QStringLiteral("train: %1").arg(QString::fromStdString(report.error().detail)),
            badInput ? kExitUsage : kExitFailure);
    }
    return kExitOk;
}

} // namespace

int runTrain(const QStringList& arguments) {
    const QString classifier = classifierArgument(arguments);
    if (!classifier.isEmpty()) {
        auto spec = model::parseWindowDecoder(classifier.toStdString());
        if (!spec) {
            return usageError(QStringLiteral("train: --classifier: %1")
                                  .arg(QString::fromStdString(spec.error().detail)));
        }
        if (spec->has_value()) {
            return trainWindowDecoder(arguments, **spec);
        }
    }
    const QString trainer = trainerExecutable();
    if (trainer.isEmpty()) {
        if (arguments.contains(QStringLiteral("--help"))) {
            QTextStream(stdout) << "Usage: neurohand-cli train --data FILE... --labels RULE --out "
                                   "BUNDLE [--encoder cae|shallow] [--seed S] [--epochs N] ...\n"
                                   "(the CAE trainer is not installed on this machine; window "
                                   "decoders train without it: --classifier mdm, "
                                   "csp+lda-shrinkage, ts+logreg, ...)\n";
            return kExitOk;
        }
        return reportError(QStringLiteral("train: the trainer (neurohand-train) is not installed "
                                          "next to neurohand-cli; build with "
                                          "-DNEUROHAND_WITH_TRAINER=ON (needs libtorch-dev and "
                                          "libonnx-dev), use a trained model bundle, or train a "
                                          "window decoder (--classifier mdm, csp+lda-shrinkage, "
                                          "ts+logreg, ...)"),
                           kExitFailure);
    }
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedChannels);
    process.start(trainer, arguments.mid(1));
    if (!process.waitForStarted(10000)) {
        return reportError(
            QStringLiteral("train: cannot start %1: %2").arg(trainer, process.errorString()),
            kExitFailure);
    }
    process.waitForFinished(-1);
    if (process.exitStatus() != QProcess::NormalExit) {
        return reportError(QStringLiteral("train: %1 crashed").arg(trainer), kExitFailure);
    }
    return process.exitCode();
}

} // namespace neurohand::cli
