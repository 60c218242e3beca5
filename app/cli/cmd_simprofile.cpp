// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli sim-profile --out FILE [--rest LABELS] RECORDING...: measures the per-band
// spatial covariance of resting EEG at the 14 EPOC+ electrodes on real recordings, the profile
// the simulated headset synthesises its background from (resources/simulator/).
#include "commands.h"

#include <neurohand/engine/data/reader.h>
#include <neurohand/engine/realtime/eeg_profile.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <QCommandLineParser>
#include <QFile>
#include <QTextStream>

#include <cmath>

namespace neurohand::cli {

int runSimProfile(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Measure the resting-EEG profile (per-band spatial covariance at the 14 "
                       "EPOC+ electrodes) of real recordings for the simulated headset."));
    parser.addHelpOption();
    const QCommandLineOption outOpt(QStringLiteral("out"), QStringLiteral("Profile JSON to write."),
                                    QStringLiteral("FILE"));
    const QCommandLineOption restOpt(
        QStringLiteral("rest"),
        QStringLiteral("Comma-separated event labels of the rest intervals to use (default T0; "
                       "a recording without them is used whole)."),
        QStringLiteral("LABELS"), QStringLiteral("T0"));
    parser.addOptions({outOpt, restOpt});
    parser.addPositionalArgument(QStringLiteral("recordings"),
                                 QStringLiteral("EEG files (EDF, BDF, GDF, ...)."));
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    const QStringList files = parser.positionalArguments();
    if (!parser.isSet(outOpt) || files.isEmpty()) {
        return usageError(QStringLiteral("sim-profile: --out FILE and at least one recording "
                                         "are required"));
    }
    std::vector<engine::Recording> recordings;
    for (const QString& file : files) {
        auto recording = engine::data::readRecording(file.toStdString());
        if (!recording) {
            return usageError(QStringLiteral("sim-profile: %1")
                                  .arg(QString::fromStdString(recording.error().message())));
        }
        recordings.push_back(std::move(*recording));
    }
    engine::EegProfileOptions options;
    options.channels = engine::kEpocChannels;
    for (const QString& label : parser.value(restOpt).split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        options.restLabels.insert(label.trimmed().toStdString());
    }
    auto profile = engine::estimateEegProfile(recordings, options);
    if (!profile) {
        return reportError(QStringLiteral("sim-profile: %1")
                               .arg(QString::fromStdString(profile.error().message())),
                           kExitFailure);
    }
    QFile out(parser.value(outOpt));
    const std::string json = engine::eegProfileToJson(*profile);
    if (!out.open(QIODevice::WriteOnly | QIODevice::Truncate) ||
        out.write(json.data(), static_cast<qint64>(json.size())) !=
            static_cast<qint64>(json.size())) {
        return reportError(QStringLiteral("sim-profile: cannot write %1").arg(out.fileName()),
                           kExitFailure);
    }
    QTextStream text(stdout);
    text << "profile of " << QString::number(profile->seconds, 'f', 1) << " s of EEG from "
         << QString::fromStdString(profile->source) << " -> " << out.fileName() << "\n";
    text << "band RMS (µV) per electrode:\n      ";
    for (const auto& label : profile->channels) {
        text << QString::fromStdString(label).rightJustified(6);
    }
    text << "\n";
    for (const auto& band : profile->bands) {
        text << QStringLiteral("%1-%2 Hz").arg(band.lowHz).arg(band.highHz).leftJustified(10);
        for (Eigen::Index c = 0; c < band.covarianceUv2.rows(); ++c) {
            text << QString::number(std::sqrt(band.covarianceUv2(c, c)), 'f', 1).rightJustified(6);
        }
        text << "\n";
    }
    return kExitOk;
}

} // namespace neurohand::cli
