// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli replay: the online decoder (the same engine the session uses) over a recording,
// paced at 1×, N× or as fast as possible, judged against the file's events.
#include "app_paths.h"
#include "commands.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/replay_session.h>

#include <QCommandLineParser>
#include <QFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

namespace neurohand::cli {

namespace {

using engine::model::formatEstimate;
using engine::model::toJson;

QString q(const std::string& text) {
    return QString::fromStdString(text);
}

double median(std::vector<double> v) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const auto mid = v.size() / 2;
    return v.size() % 2 == 1 ? v[mid] : (v[mid - 1] + v[mid]) / 2.0;
}

} // namespace

int runReplay(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Run the online decoder on a recording and score its decisions against "
                       "the file's events. The same engine as the therapy session: causal "
                       "preprocessing, a window every hop, gates, smoothing, hysteresis."));
    parser.addHelpOption();
    const QCommandLineOption bundleOpt(QStringLiteral("bundle"),
                                       QStringLiteral("Model bundle (default: the bundled one)."),
                                       QStringLiteral("BUNDLE"));
    const QCommandLineOption inputOpt(QStringLiteral("input"),
                                      QStringLiteral("Recording to replay (EDF, BDF, GDF, ...)."),
                                      QStringLiteral("FILE"));
    const QCommandLineOption speedOpt(QStringLiteral("speed"),
                                      QStringLiteral("1 (real time), N (N× faster) or max."),
                                      QStringLiteral("SPEED"), QStringLiteral("max"));
    const QCommandLineOption labelsOpt(QStringLiteral("labels"),
                                       QStringLiteral("Label rule for the truth (default: the "
                                                      "bundle's)."),
                                       QStringLiteral("RULE"));
    const QCommandLineOption hopOpt(QStringLiteral("hop"),
                                    QStringLiteral("Seconds between decisions (default 0.125)."),
                                    QStringLiteral("SEC"), QStringLiteral("0.125"));
    const QCommandLineOption jsonOpt(QStringLiteral("json"),
                                     QStringLiteral("Also write the report as JSON to OUT."),
                                     QStringLiteral("OUT"));
    parser.addOptions({bundleOpt, inputOpt, speedOpt, labelsOpt, hopOpt, jsonOpt});
    if (!parser.parse(arguments)) {
        return usageError(parser.errorText());
    }
    if (parser.isSet(QStringLiteral("help"))) {
        QTextStream(stdout) << parser.helpText();
        return kExitOk;
    }
    if (!parser.isSet(inputOpt)) {
        return usageError(QStringLiteral("replay: --input FILE is required"));
    }
    double speed = 0.0;
    if (parser.value(speedOpt) != QLatin1String("max")) {
        bool ok = false;
        speed = parser.value(speedOpt).toDouble(&ok);
        if (!ok || !(speed > 0.0)) {
            return usageError(QStringLiteral("replay: --speed must be 1, a number > 0, or max"));
        }
    }
    bool hopOk = false;
    const double hop = parser.value(hopOpt).toDouble(&hopOk);
    if (!hopOk || !(hop > 0.0) || hop > 1.0) {
        return usageError(QStringLiteral("replay: --hop must be in (0, 1] seconds"));
    }

    const QString bundlePath =
        parser.isSet(bundleOpt) ? parser.value(bundleOpt) : app::defaultBundlePath();
    auto bundle = engine::model::ModelBundle::load(bundlePath.toStdString());
    if (!bundle) {
        return usageError(QStringLiteral("replay: %1: %2")
                              .arg(bundlePath, QString::fromStdString(bundle.error().message())));
    }
    const std::string ruleText =
        parser.isSet(labelsOpt) ? parser.value(labelsOpt).toStdString() : bundle->info().labelRule;
    auto rule = engine::data::LabelRule::parse(ruleText.empty() ? "eegmmidb" : ruleText);
    if (!rule) {
        return usageError(
            QStringLiteral("replay: %1").arg(QString::fromStdString(rule.error().message())));
    }
    auto source = engine::ReplaySource::open(parser.value(inputOpt).toStdString(), speed);
    if (!source) {
        return usageError(
            QStringLiteral("replay: %1").arg(QString::fromStdString(source.error().message())));
    }
    engine::DecoderConfig config = engine::decoderConfigFor(*bundle);
    config.hopSec = hop;
    auto decoder = engine::DecoderEngine::create(bundle->preprocess(), (*source)->info(),
                                                 engine::makeBundleScorer(*bundle), config);
    if (!decoder) {
        return usageError(
            QStringLiteral("replay: %1").arg(QString::fromStdString(decoder.error().message())));
    }
    auto report = engine::runReplay(**source, *decoder, *rule);
    if (!report) {
        return reportError(
            QStringLiteral("replay: %1").arg(QString::fromStdString(report.error().message())),
            kExitFailure);
    }

    const auto latency = report->stats.latency.summary();
    const double factor = report->wallSec > 0 ? report->recordingSec / report->wallSec : 0.0;
    std::size_t gatedTotal = 0;
    for (const auto& [reason, count] : report->stats.gated) {
        gatedTotal += count;
    }
    QTextStream out(stdout);
    out << "replay " << parser.value(inputOpt) << "\n"
        << "  bundle            " << bundlePath << " ("
        << QString::fromStdString(bundle->info().classifierKind) << ")\n"
        << "  recording         " << QString::number(report->recordingSec, 'f', 1) << " s, "
        << (*source)->info().channelLabels.size() << " channels at "
        << (*source)->info().sampleRateHz << " Hz, labels " << QString::fromStdString(rule->name)
        << "\n"
        << "  decisions         " << report->decisions.size() << " (hop " << hop << " s), gated "
        << gatedTotal;
    for (const auto& [reason, count] : report->stats.gated) {
        out << ", " << QString::fromStdString(reason) << ' ' << count;
    }
    out << "\n  dropped packets   " << report->stats.droppedPackets << ", non-finite samples "
        << report->stats.nonFiniteSamples << "\n";
    if (report->decided.n > 0) {
        out << "  windows (classifier, n=" << report->windows.n << ")  accuracy "
            << q(formatEstimate(report->windows.accuracy)) << "  F1 "
            << q(formatEstimate(report->windows.f1)) << "  macro-F1 "
            << q(formatEstimate(report->windows.macroF1)) << "\n"
            << "  decisions (policy, n=" << report->decided.n << ")  accuracy "
            << q(formatEstimate(report->decided.accuracy)) << "  F1 "
            << q(formatEstimate(report->decided.f1)) << "  macro-F1 "
            << q(formatEstimate(report->decided.macroF1)) << "\n";
    } else {
        out << "  no labelled, ungated decision to score\n";
    }
    out << "  movement blocks   " << report->detectedBlocks << " of " << report->moveBlocks
        << " detected; onset → first movement decision median "
        << QString::number(median(report->detectionDelaySec), 'f', 2) << " s\n"
        << "  latency (ms)      mean " << QString::number(latency.meanMs, 'f', 3) << "  P50 "
        << QString::number(latency.p50Ms, 'f', 3) << "  P95 "
        << QString::number(latency.p95Ms, 'f', 3) << "  max "
        << QString::number(latency.maxMs, 'f', 3) << "\n"
        << "  speed             " << QString::number(factor, 'f', 1) << "× real time ("
        << QString::number(report->wallSec, 'f', 2) << " s wall)\n"
        << "  95 % CIs: bootstrap over labelled blocks (overlapping windows stay together)\n";

    if (parser.isSet(jsonOpt)) {
        nlohmann::json j;
        j["input"] = parser.value(inputOpt).toStdString();
        j["bundle"] = bundlePath.toStdString();
        j["labels"] = rule->name;
        j["hop_sec"] = hop;
        j["recording_sec"] = report->recordingSec;
        j["wall_sec"] = report->wallSec;
        j["real_time_factor"] = factor;
        j["decisions"] = report->decisions.size();
        j["gated"] = report->stats.gated;
        j["dropped_packets"] = report->stats.droppedPackets;
        j["windows"] = toJson(report->windows);
        j["decided"] = toJson(report->decided);
        j["accuracy"] = toJson(report->decided.accuracy);
        j["f1"] = toJson(report->decided.f1);
        j["move_blocks"] = report->moveBlocks;
        j["detected_blocks"] = report->detectedBlocks;
        j["detection_delay_sec"] = report->detectionDelaySec;
        j["latency_ms"] = {{"mean", latency.meanMs},
                           {"p50", latency.p50Ms},
                           {"p95", latency.p95Ms},
                           {"max", latency.maxMs}};
        nlohmann::json perWindow = nlohmann::json::array();
        for (std::size_t i = 0; i < report->decisions.size(); ++i) {
            const auto& d = report->decisions[i];
            perWindow.push_back({{"end_sample", d.windowEndSample},
                                 {"time_sec", d.streamTimeSec},
                                 {"raw", report->rawPrediction[i]},
                                 {"move", d.decision.move},
                                 {"truth", report->truth[i]},
                                 {"gates", d.decision.gateReasons}});
        }
        j["per_window"] = std::move(perWindow);
        QFile file(parser.value(jsonOpt));
        if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            return reportError(QStringLiteral("replay: cannot write %1: %2")
                                   .arg(parser.value(jsonOpt), file.errorString()),
                               kExitFailure);
        }
        file.write(QByteArray::fromStdString(j.dump(2)));
    }
    return kExitOk;
}

} // namespace neurohand::cli
