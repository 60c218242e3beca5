// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli calibrate: per-patient calibration of a model bundle on a cue-driven recording
// (ICA re-fitted; the decoder chosen among candidates by grouped CV: the CAE encoder kept with a
// re-fitted classifier, or a window decoder), with the calibrated and the base accuracy on the
// same windows.
#include "commands.h"

#include <neurohand/engine/calibration/calibration.h>
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>

#include <QCommandLineParser>
#include <QFile>
#include <QFileInfo>
#include <QTextStream>

namespace neurohand::cli {

namespace {

QString q(const std::string& s) {
    return QString::fromStdString(s);
}

} // namespace

int runCalibrate(const QStringList& arguments) {
    namespace cal = engine::calibration;
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Calibrate a model bundle for one patient: fit the ICA on a cue-driven recording, "
        "cross-validate the decoder candidates (grouped k-fold over trials, the same folds for "
        "each: the CAE encoder with a fresh classifier, tangent space + logistic regression, "
        "MDM, ...), keep the best, measure it beside the base bundle on the same windows, and "
        "write the calibrated bundle."));
    parser.addHelpOption();
    const QCommandLineOption bundleOpt(QStringLiteral("bundle"),
                                       QStringLiteral("Base model bundle folder."),
                                       QStringLiteral("BUNDLE"));
    const QCommandLineOption dataOpt(QStringLiteral("data"),
                                     QStringLiteral("Calibration recording (EDF/BDF/GDF/...)."),
                                     QStringLiteral("FILE"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"),
                                       QStringLiteral("Label rule: eegmmidb, rest=rest,move=move, "
                                                      "T0=rest,T1=move,..."),
                                       QStringLiteral("RULE"));
    const QCommandLineOption outOpt(QStringLiteral("out"),
                                    QStringLiteral("Calibrated bundle folder to write."),
                                    QStringLiteral("BUNDLE"));
    const QCommandLineOption jsonOpt(QStringLiteral("json"),
                                     QStringLiteral("Also write the result as JSON here."),
                                     QStringLiteral("OUT"));
    const QCommandLineOption noIcaOpt(QStringLiteral("no-ica"),
                                      QStringLiteral("Keep the base bundle's ICA matrix."));
    const QCommandLineOption classifierOpt(
        QStringLiteral("classifier"),
        QStringLiteral("Classifier kind of the \"base\" candidate (default: the base bundle's)."),
        QStringLiteral("KIND"));
    const QCommandLineOption decodersOpt(
        QStringLiteral("decoders"),
        QStringLiteral("Comma-separated decoder candidates: auto (= base,base-no-ica,ts+logreg,"
                       "mdm,fbcsp+lda-shrinkage,fbts+logreg), base (the base decoder re-fitted on "
                       "this recording's ICA chain), base-no-ica (on the base's own chain), mdm, "
                       "ts+<classifier>, csp+<classifier>, fbcsp+<classifier>, "
                       "fbts+<classifier> (auto)."),
        QStringLiteral("LIST"), QStringLiteral("auto"));
    const QCommandLineOption hopOpt(QStringLiteral("hop"),
                                    QStringLiteral("Hop between windows in seconds (0.125)."),
                                    QStringLiteral("SEC"), QStringLiteral("0.125"));
    const QCommandLineOption foldsOpt(QStringLiteral("folds"),
                                      QStringLiteral("Cross-validation folds (5)."),
                                      QStringLiteral("K"), QStringLiteral("5"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"),
                                     QStringLiteral("Fold and bootstrap seed (1)."),
                                     QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption overwriteOpt(QStringLiteral("overwrite"),
                                          QStringLiteral("Replace an existing --out bundle."));
    parser.addOptions({bundleOpt, dataOpt, labelsOpt, outOpt, jsonOpt, noIcaOpt, classifierOpt,
                       decodersOpt, hopOpt, foldsOpt, seedOpt, overwriteOpt});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (!parser.isSet(bundleOpt) || !parser.isSet(dataOpt) || !parser.isSet(labelsOpt) ||
        !parser.isSet(outOpt)) {
        return usageError(
            QStringLiteral("calibrate: --bundle, --data, --labels and --out are required"));
    }
    cal::CalibrationOptions options;
    bool ok1 = false;
    bool ok2 = false;
    bool ok3 = false;
    options.hopSec = parser.value(hopOpt).toDouble(&ok1);
    options.folds = parser.value(foldsOpt).toInt(&ok2);
    options.seed = parser.value(seedOpt).toULongLong(&ok3);
    if (!ok1 || !(options.hopSec > 0.0) || !ok2 || options.folds < 2 || !ok3) {
        return usageError(QStringLiteral(
            "calibrate: --hop must be > 0, --folds >= 2, --seed a whole number >= 0"));
    }
    options.refitIca = !parser.isSet(noIcaOpt);
    options.classifierKind = parser.value(classifierOpt).toStdString();
    options.overwrite = parser.isSet(overwriteOpt);
    options.decoders.clear();
    for (const QString& name : parser.value(decodersOpt).split(QLatin1Char(','))) {
        options.decoders.push_back(name.trimmed().toStdString());
    }
    if (auto resolved = cal::resolveCandidates(options.decoders); !resolved) {
        return usageError(
            QStringLiteral("calibrate: --decoders: %1").arg(q(resolved.error().detail)));
    }

    if (!options.overwrite && QFileInfo::exists(parser.value(outOpt))) {
        return usageError(QStringLiteral("calibrate: %1 already exists (--overwrite replaces it)")
                              .arg(parser.value(outOpt)));
    }
    auto rule = engine::data::LabelRule::parse(parser.value(labelsOpt).toStdString());
    if (!rule) {
        return usageError(QStringLiteral("calibrate: --labels: %1").arg(q(rule.error().detail)));
    }
    auto base = engine::model::ModelBundle::load(parser.value(bundleOpt).toStdString());
    if (!base) {
        return usageError(QStringLiteral("calibrate: %1: %2")
                              .arg(parser.value(bundleOpt), q(base.error().detail)));
    }
    options.windowSec = base->info().samples / base->preprocess().targetRateHz;
    auto recording = engine::data::readRecording(parser.value(dataOpt).toStdString());
    if (!recording) {
        return usageError(QStringLiteral("calibrate: %1").arg(q(recording.error().message())));
    }
    auto result =
        cal::calibrateBundle(*base, *recording, *rule, options, parser.value(outOpt).toStdString());
    if (!result) {
        return reportError(QStringLiteral("calibrate: %1").arg(q(result.error().detail)),
                           result.error().code == ErrorCode::InvalidInput ? kExitUsage
                                                                          : kExitFailure);
    }
    QTextStream out(stdout);
    const auto& r = *result;
    out << "calibrated bundle " << parser.value(outOpt) << ": decoder " << q(r.chosen) << " ("
        << q(r.decoder) << ", " << q(r.classifierKind) << ")\n"
        << "recording " << q(r.recordingPath) << " (sha256 " << q(r.recordingSha256.substr(0, 16))
        << "...), label rule " << q(r.labelRule) << '\n'
        << "trials rest " << r.trialsRest << ", move " << r.trialsMove << "; windows rest "
        << r.windowsRest << ", move " << r.windowsMove << ", gated " << r.windowsGated << " ("
        << r.windowSec << " s, hop " << r.hopSec << " s)\n";
    if (r.icaRefitted) {
        out << "ICA refitted: " << r.icaComponentsRemoved.size() << " components removed\n";
        for (std::size_t i = 0; i < r.icaComponentsRemoved.size(); ++i) {
            out << "  IC" << r.icaComponentsRemoved[i] << ": " << q(r.icaComponentReasons[i])
                << '\n';
        }
    } else {
        out << "ICA: the base bundle's matrix kept\n";
    }
    out << "decoder candidates (window level, grouped " << r.folds
        << "-fold over trials, the same folds; 95 % bootstrap over trials; each candidate's "
           "own CV, not corrected for the choice)\n";
    for (const auto& c : r.candidates) {
        out << "  " << q(c.name).leftJustified(12) << ' '
            << q(engine::model::formatEstimate(c.accuracy)) << "  trial "
            << q(engine::model::formatEstimate(c.trialAccuracy))
            << (c.name == r.chosen ? QStringLiteral("  <- chosen") : QString()) << '\n';
    }
    out << "chosen in the outer folds of the nested CV:";
    for (const auto& [name, count] : r.nestedChoices) {
        out << ' ' << q(name) << " x" << count;
    }
    out << "\naccuracy (NESTED: window level, outer grouped " << r.folds
        << "-fold over trials, decoder and thresholds chosen on inner folds; 95 % bootstrap "
           "over trials)\n"
        << "  calibrated " << q(engine::model::formatEstimate(r.calibratedAccuracy)) << '\n'
        << "  base       " << q(engine::model::formatEstimate(r.baseAccuracy)) << '\n'
        << "trial accuracy (majority vote per trial)\n"
        << "  calibrated " << q(engine::model::formatEstimate(r.calibratedTrialAccuracy)) << '\n'
        << "  base       " << q(engine::model::formatEstimate(r.baseTrialAccuracy)) << '\n'
        << "online policy (nested: thresholds from inner folds, replayed with the cue reset on "
           "held-out trials): trial balanced accuracy "
        << QString::number(r.decision.trialBalancedAccuracyCv, 'f', 3) << " (TPR "
        << QString::number(r.decision.trialTruePositiveRateCv, 'f', 3) << ", FPR "
        << QString::number(r.decision.trialFalsePositiveRateCv, 'f', 3) << "; at 0.6/0.4 "
        << QString::number(r.decision.trialBalancedAccuracyAtDefault, 'f', 3)
        << "); written on/off " << QString::number(r.decision.onThreshold, 'f', 2) << '/'
        << QString::number(r.decision.offThreshold, 'f', 2) << '\n'
        << "took " << QString::number(r.seconds, 'f', 1) << " s\n";
    if (parser.isSet(jsonOpt)) {
        QFile file(parser.value(jsonOpt));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
            file.write(QByteArray::fromStdString(r.toJson().dump(2) + '\n')) < 0) {
            return reportError(
                QStringLiteral("calibrate: cannot write %1").arg(parser.value(jsonOpt)),
                kExitFailure);
        }
    }
    return kExitOk;
}

} // namespace neurohand::cli
