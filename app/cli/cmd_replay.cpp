// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli replay: the online decoder (the same engine the session uses) over a recording,
// paced at 1×, N× or as fast as possible, judged against the file's events.
#include "app_paths.h"
#include "commands.h"

#include <neurohand/db/progress.h>
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/replay_session.h>
#include <neurohand/engine/realtime/simulated_headset.h>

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
    const QCommandLineOption simulateOpt(
        QStringLiteral("simulate"),
        QStringLiteral("Instead of --input: SEC seconds of the simulated EPOC+ with alternating "
                       "rest / move cues (the simulated patient follows them), labels "
                       "rest=rest,move=move."),
        QStringLiteral("SEC"));
    const QCommandLineOption seedOpt(QStringLiteral("seed"),
                                     QStringLiteral("Simulated headset seed (default 1)."),
                                     QStringLiteral("S"), QStringLiteral("1"));
    const QCommandLineOption cueSecOpt(QStringLiteral("cue-sec"),
                                       QStringLiteral("Simulated cue length (default 4)."),
                                       QStringLiteral("SEC"), QStringLiteral("4"));
    const QCommandLineOption simErdOpt(
        QStringLiteral("sim-erd"),
        QStringLiteral("Simulated mu-band power decrease at FC5 while moving (default 0.30; beta "
                       "gets two thirds of it)."),
        QStringLiteral("F"), QStringLiteral("0.30"));
    const QCommandLineOption cueResetOpt(
        QStringLiteral("cue-reset"),
        QStringLiteral("Restart the decision policy at every labelled block onset, as a "
                       "therapy session does at each cue."));
    const QCommandLineOption scoreDelayOpt(
        QStringLiteral("score-delay"),
        QStringLiteral("Trials are scored on the decisions from SEC after their onset "
                       "(default 1.5, as the demo)."),
        QStringLiteral("SEC"), QStringLiteral("1.5"));
    parser.addOptions({bundleOpt, inputOpt, speedOpt, labelsOpt, hopOpt, jsonOpt, simulateOpt,
                       seedOpt, cueSecOpt, simErdOpt, cueResetOpt, scoreDelayOpt});
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    if (parser.isSet(inputOpt) == parser.isSet(simulateOpt)) {
        return usageError(QStringLiteral("replay: give either --input FILE or --simulate SEC"));
    }
    const bool simulate = parser.isSet(simulateOpt);
    bool simOk = true;
    double simulateSec = 0.0;
    double cueSec = 4.0;
    double simErd = 0.3;
    std::uint64_t seed = 1;
    if (simulate) {
        bool a = false;
        bool b = false;
        bool c = false;
        simulateSec = parser.value(simulateOpt).toDouble(&a);
        cueSec = parser.value(cueSecOpt).toDouble(&b);
        seed = parser.value(seedOpt).toULongLong(&c);
        bool d = false;
        simErd = parser.value(simErdOpt).toDouble(&d);
        simOk = a && b && c && d && simulateSec >= 10.0 && simulateSec <= 36000.0 &&
                cueSec >= 1.0 && simErd >= 0.0 && simErd <= 0.9;
    }
    if (!simOk) {
        return usageError(QStringLiteral("replay: --simulate must be 10..36000 s, --cue-sec >= 1, "
                                         "--sim-erd 0..0.9, --seed a whole number"));
    }
    bool delayOk = false;
    const double scoreDelay = parser.value(scoreDelayOpt).toDouble(&delayOk);
    if (!delayOk || !(scoreDelay >= 0.0)) {
        return usageError(QStringLiteral("replay: --score-delay must be >= 0"));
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
    const std::string ruleText = parser.isSet(labelsOpt) ? parser.value(labelsOpt).toStdString()
                                 : simulate              ? std::string("rest=rest,move=move")
                                                         : bundle->info().labelRule;
    auto rule = engine::data::LabelRule::parse(ruleText.empty() ? "eegmmidb" : ruleText);
    if (!rule) {
        return usageError(
            QStringLiteral("replay: %1").arg(QString::fromStdString(rule.error().message())));
    }
    Result<std::unique_ptr<engine::ReplaySource>> source =
        fail(ErrorCode::InvalidInput, "no source");
    QString inputName = parser.value(inputOpt);
    if (simulate) {
        engine::SimulatedHeadsetConfig config;
        config.seed = seed;
        config.script = engine::IntentScript::Alternate;
        config.background = engine::SimulatedBackground::Measured;
        config.restSec = cueSec;
        config.moveSec = cueSec;
        config.muErdPower = simErd;
        config.betaErdPower = simErd * 2.0 / 3.0;
        auto recording = engine::simulatedRecording(config, simulateSec);
        inputName = QString::fromStdString(recording.path);
        source = std::make_unique<engine::ReplaySource>(std::move(recording), speed, 0);
    } else {
        source = engine::ReplaySource::open(parser.value(inputOpt).toStdString(), speed);
    }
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
    engine::ReplayOptions replayOptions;
    replayOptions.cueReset = parser.isSet(cueResetOpt);
    replayOptions.trialScoreDelaySec = scoreDelay;
    auto report = engine::runReplay(**source, *decoder, *rule, replayOptions);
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
    out << "replay " << inputName << "\n"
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
    const auto& trials = report->trials;
    int trialsCorrect = 0;
    int moveTrials = 0;
    int moveDetected = 0;
    int restTrials = 0;
    int restMoved = 0;
    for (const auto& t : trials) {
        trialsCorrect += t.correct ? 1 : 0;
        if (t.cue == engine::Cue::Move) {
            ++moveTrials;
            moveDetected += t.decodedMove ? 1 : 0;
        } else {
            ++restTrials;
            restMoved += t.decodedMove ? 1 : 0;
        }
    }
    const db::Proportion trialCi =
        db::wilsonInterval(trialsCorrect, static_cast<int>(trials.size()));
    if (!trials.empty()) {
        out << "  trials (from " << scoreDelay << " s after onset"
            << (replayOptions.cueReset ? ", policy reset at each onset" : "") << ")  success "
            << trialsCorrect << "/" << trials.size() << " = "
            << QString::number(100.0 * trialsCorrect / static_cast<double>(trials.size()), 'f', 1)
            << " % (95 % Wilson CI " << QString::number(100.0 * trialCi.low, 'f', 1) << "-"
            << QString::number(100.0 * trialCi.high, 'f', 1) << " %), TPR "
            << QString::number(moveTrials > 0 ? double(moveDetected) / moveTrials : 0.0, 'f', 2)
            << ", FPR "
            << QString::number(restTrials > 0 ? double(restMoved) / restTrials : 0.0, 'f', 2)
            << "\n";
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
        j["input"] = inputName.toStdString();
        j["cue_reset"] = replayOptions.cueReset;
        j["trials"] = {{"n", trials.size()},
                       {"correct", trialsCorrect},
                       {"ci95", {trialCi.low, trialCi.high}},
                       {"move_trials", moveTrials},
                       {"move_detected", moveDetected},
                       {"rest_trials", restTrials},
                       {"rest_moved", restMoved},
                       {"score_delay_sec", scoreDelay}};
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
