// SPDX-License-Identifier: GPL-3.0-or-later
#include "station_selftest.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/schema.h>
#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/dsp/preprocessor.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/bundle_scorer.h>
#include <neurohand/engine/realtime/decoder_engine.h>
#include <neurohand/engine/realtime/latency_stats.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/thread_priority.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QLoggingCategory>
#include <QSysInfo>
#include <QTemporaryDir>
#include <QTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <ctime>
#include <thread>
#include <vector>

Q_LOGGING_CATEGORY(lcSelfTest, "neurohand.selftest")

namespace neurohand::app {

namespace {

using Status = SelfTestItem::Status;
using Clock = std::chrono::steady_clock;

double msSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

/// CPU time of the calling thread, ms: the station is shared with acquisition and decoding,
/// so what a step costs is its CPU time, not its wall time.
double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) / 1e6;
}

Status against(double value, double budget) {
    return std::isfinite(value) && value <= budget ? Status::Pass : Status::Fail;
}

QString statusKey(Status status) {
    switch (status) {
    case Status::Pass:
        return QStringLiteral("pass");
    case Status::Fail:
        return QStringLiteral("fail");
    case Status::Skipped:
        return QStringLiteral("skipped");
    case Status::NotMeasured:
        break;
    }
    return QStringLiteral("not-measured");
}

engine::Recording simulatedEeg(double seconds) {
    engine::SimulatedHeadsetConfig config;
    config.seed = 19;
    config.script = engine::IntentScript::Alternate;
    config.background = engine::SimulatedBackground::Measured;
    return engine::simulatedRecording(config, seconds);
}

/// Blocks of `n` samples, as the headset delivers them (EPOC+: 16 samples per read).
std::vector<engine::SampleBlock> blocksOf(const engine::Recording& recording, Eigen::Index n) {
    std::vector<engine::SampleBlock> blocks;
    for (Eigen::Index first = 0; first < recording.sampleCount(); first += n) {
        const Eigen::Index count = std::min(n, recording.sampleCount() - first);
        engine::SampleBlock block;
        block.samplesUv = recording.samplesUv.middleCols(first, count);
        for (Eigen::Index i = 0; i < count; ++i) {
            block.counter.push_back(static_cast<std::uint64_t>(first + i));
            block.timestampNs.push_back(0);
        }
        blocks.push_back(std::move(block));
    }
    return blocks;
}

SelfTestItem measurePreprocessing(const engine::model::ModelBundle& bundle,
                                  const engine::Recording& eeg) {
    SelfTestItem item;
    item.key = QStringLiteral("preprocessing");
    item.unit = QStringLiteral("ms/s");
    item.budget = kPreprocessBudgetMsPerSec;
    auto pre =
        engine::dsp::Preprocessor::create(bundle.preprocess(), eeg.channelLabels, eeg.sampleRateHz);
    if (!pre) {
        item.status = Status::Fail;
        item.detail = QString::fromStdString(pre.error().message());
        return item;
    }
    const auto blocks = blocksOf(eeg, 16);
    engine::SampleMatrix out;
    const double cpuStart = threadCpuMs();
    for (const auto& block : blocks) {
        if (auto pushed = pre->push(block.samplesUv, out); !pushed) {
            item.status = Status::Fail;
            item.detail = QString::fromStdString(pushed.error().message());
            return item;
        }
    }
    const double cpuMs = threadCpuMs() - cpuStart;
    item.value = cpuMs / eeg.durationSec();
    item.p50 = item.value;
    item.samples = static_cast<int>(blocks.size());
    item.status = against(item.value, item.budget);
    item.detail = QStringLiteral("%1 s of simulated EPOC+ EEG (%2 channels, %3 Hz) in blocks of 16 "
                                 "samples: %4 ms of CPU per second of EEG, %5x real time")
                      .arg(eeg.durationSec(), 0, 'f', 0)
                      .arg(eeg.channelCount())
                      .arg(eeg.sampleRateHz, 0, 'f', 0)
                      .arg(item.value, 0, 'f', 2)
                      .arg(item.value > 0 ? 1000.0 / item.value : 0.0, 0, 'f', 0);
    return item;
}

SelfTestItem measureDecisions(const engine::model::ModelBundle& bundle,
                              const engine::Recording& eeg) {
    SelfTestItem item;
    item.key = QStringLiteral("decision");
    item.unit = QStringLiteral("ms");
    item.budget = kDecisionP95BudgetMs;
    engine::SourceInfo info;
    info.kind = "simulated";
    info.channelLabels = eeg.channelLabels;
    info.sampleRateHz = eeg.sampleRateHz;
    auto decoder =
        engine::DecoderEngine::create(bundle.preprocess(), info, engine::makeBundleScorer(bundle),
                                      engine::decoderConfigFor(bundle));
    if (!decoder) {
        item.status = Status::Fail;
        item.detail = QString::fromStdString(decoder.error().message());
        return item;
    }
    // The time from a block's arrival to its decision: the block's preprocessing, the window,
    // the gates, the encoder and the classifier, as the session thread does it.
    engine::LatencyStats latency;
    std::vector<engine::WindowDecision> decisions;
    for (auto& block : blocksOf(eeg, 16)) {
        decisions.clear();
        // The block "arrives" now, as from the headset's acquisition thread.
        const auto arrivedNs =
            std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now().time_since_epoch())
                .count();
        std::fill(block.timestampNs.begin(), block.timestampNs.end(), arrivedNs);
        const auto start = Clock::now();
        if (auto done = decoder->process(block, {}, decisions); !done) {
            item.status = Status::Fail;
            item.detail = QString::fromStdString(done.error().message());
            return item;
        }
        if (!decisions.empty()) {
            latency.add(msSince(start));
        }
    }
    const auto summary = latency.summary();
    item.samples = static_cast<int>(latency.count());
    item.value = summary.p95Ms;
    item.p50 = summary.p50Ms;
    item.status = item.samples > 0 ? against(item.value, item.budget) : Status::Fail;
    item.detail = QStringLiteral("%1 decisions of the configured bundle (%2) on simulated EEG: "
                                 "P50 %3 ms, P95 %4 ms, max %5 ms")
                      .arg(item.samples)
                      .arg(QString::fromStdString(bundle.info().classifierKind))
                      .arg(summary.p50Ms, 0, 'f', 2)
                      .arg(summary.p95Ms, 0, 'f', 2)
                      .arg(summary.maxMs, 0, 'f', 2);
    return item;
}

SelfTestItem measureWrites(int writes) {
    SelfTestItem item;
    item.key = QStringLiteral("database-write");
    item.unit = QStringLiteral("ms");
    item.budget = kWriteP95BudgetMs;
    QTemporaryDir dir;
    if (!dir.isValid()) {
        item.status = Status::Fail;
        item.detail = QStringLiteral("no temporary folder: %1").arg(dir.errorString());
        return item;
    }
    static std::atomic<int> runs{0};
    const QString name = QStringLiteral("neurohand.selftest.%1").arg(runs.fetch_add(1));
    {
        auto connection = db::openRecords(dir.filePath(QStringLiteral("selftest.sqlite")), name);
        if (!connection) {
            item.status = Status::Fail;
            item.detail = QString::fromStdString(connection.error().message());
            return item;
        }
        const db::Actor actor = db::Actor::system(QStringLiteral("selftest"));
        db::PatientInput input;
        input.code = QStringLiteral("SELFTEST");
        input.name = QStringLiteral("Self-test");
        input.birthYear = 1960;
        auto patient = db::PatientRepository(*connection).create(actor, input);
        db::SessionRepository sessions(*connection, QStringLiteral("selftest"));
        Result<db::Session> session = fail(ErrorCode::Database, "no patient");
        if (patient) {
            db::SessionStart start;
            start.patientId = patient->id;
            start.eegDevice = QStringLiteral("simulated");
            session = sessions.begin(actor, start);
        }
        if (!session) {
            item.status = Status::Fail;
            item.detail = QString::fromStdString(session.error().message());
        } else {
            engine::LatencyStats latency;
            for (int i = 0; i < writes; ++i) {
                db::TrialRecord trial;
                trial.sessionId = session->id;
                trial.index = i;
                trial.cue = i % 2 == 0 ? db::Intent::Rest : db::Intent::Move;
                trial.decoded = trial.cue;
                trial.probabilityMean = 0.5;
                trial.windows = 8;
                trial.latencyMs = 250;
                trial.correct = true;
                const auto start = Clock::now();
                auto stored = sessions.addTrial(actor, trial);
                latency.add(msSince(start));
                if (!stored) {
                    item.status = Status::Fail;
                    item.detail = QString::fromStdString(stored.error().message());
                    break;
                }
            }
            if (item.detail.isEmpty()) {
                const auto summary = latency.summary();
                item.samples = static_cast<int>(latency.count());
                item.value = summary.p95Ms;
                item.p50 = summary.p50Ms;
                item.status = against(item.value, item.budget);
                item.detail = QStringLiteral("%1 trials, each in its own transaction with its "
                                             "audit row, to a new SQLite file in %2: P50 %3 ms, "
                                             "P95 %4 ms")
                                  .arg(item.samples)
                                  .arg(QDir::tempPath())
                                  .arg(summary.p50Ms, 0, 'f', 2)
                                  .arg(summary.p95Ms, 0, 'f', 2);
            }
        }
    }
    db::closeConnection(name);
    return item;
}

/// Runs a local event loop until `done` or `timeoutMs`; false on timeout.
template <class Pred>
bool waitFor(Pred&& done, int timeoutMs) {
    QEventLoop loop;
    QTimer poll;
    QTimer deadline;
    deadline.setSingleShot(true);
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done()) {
            loop.quit();
        }
    });
    QObject::connect(&deadline, &QTimer::timeout, &loop, &QEventLoop::quit);
    if (done()) {
        return true;
    }
    poll.start(1);
    deadline.start(timeoutMs);
    loop.exec();
    return done();
}

SelfTestItem measureHand(const SelfTestOptions& options) {
    SelfTestItem item;
    item.key = QStringLiteral("hand-round-trip");
    item.unit = QStringLiteral("ms");
    item.budget = kHandRoundTripP95BudgetMs;
    if (options.exoPort.isEmpty()) {
        item.status = Status::Skipped;
        item.detail = QStringLiteral("skipped: no hand connected (give --exo PORT, e.g. "
                                     "/dev/ttyACM0, or choose the hand's port in Settings)");
        return item;
    }
    engine::ExoControllerOptions exoOptions;
    exoOptions.autoReconnect = false;
    engine::ExoController controller(engine::makeExoLink(options.exoPort), exoOptions);
    std::optional<QString> failure;
    QObject::connect(&controller, &engine::ExoController::connectionFailed, &controller,
                     [&](const Error& e) { failure = QString::fromStdString(e.message()); });
    if (auto started = controller.start(); !started) {
        failure = QString::fromStdString(started.error().message());
    } else if (!waitFor([&] { return controller.lastStatus().has_value() || failure; },
                        options.exoTimeoutMs) &&
               !failure) {
        failure = QStringLiteral("no reply within %1 ms").arg(options.exoTimeoutMs);
    }
    // SET_MODE idle → its ACK: a full round trip through the port and the firmware that moves
    // nothing (idle relaxes the hand, which it already is after the connection).
    engine::LatencyStats latency;
    std::optional<Clock::time_point> sent;
    bool acked = false;
    QObject::connect(&controller, &engine::ExoController::commandAcknowledged, &controller,
                     [&](engine::exo::Command command, std::uint8_t) {
                         if (command == engine::exo::Command::SetMode) {
                             acked = true;
                         }
                     });
    QObject::connect(&controller, &engine::ExoController::commandFailed, &controller,
                     [&](engine::exo::Command, const Error& e) {
                         failure = QString::fromStdString(e.message());
                     });
    for (int i = 0; i < options.roundTrips && !failure; ++i) {
        acked = false;
        const auto start = Clock::now();
        if (auto queued = controller.setMode(engine::exo::DeviceMode::Idle); !queued) {
            failure = QString::fromStdString(queued.error().message());
        } else if (!waitFor([&] { return acked || failure; }, options.exoTimeoutMs)) {
            failure = QStringLiteral("no acknowledgement within %1 ms").arg(options.exoTimeoutMs);
        } else if (acked) {
            latency.add(msSince(start));
        }
    }
    const QString link = controller.link().description();
    controller.stop();
    if (failure) {
        item.status = Status::Fail;
        item.detail = QStringLiteral("%1: %2").arg(link, *failure);
        return item;
    }
    const auto summary = latency.summary();
    item.samples = static_cast<int>(latency.count());
    item.value = summary.p95Ms;
    item.p50 = summary.p50Ms;
    item.status = against(item.value, item.budget);
    item.detail =
        QStringLiteral("%1 SET_MODE idle commands to %2, each to its acknowledgement: P50 %3 ms, "
                       "P95 %4 ms")
            .arg(item.samples)
            .arg(link)
            .arg(summary.p50Ms, 0, 'f', 2)
            .arg(summary.p95Ms, 0, 'f', 2);
    return item;
}

/// A thread set up like the session's hand link thread (the same real-time priority asked for)
/// sleeps to 10-ms deadlines for `seconds`; how late it wakes is how late a heartbeat can be.
SelfTestItem measureLinkTimer(double seconds) {
    SelfTestItem item;
    item.key = QStringLiteral("link-timer");
    item.unit = QStringLiteral("ms");
    item.budget = kLinkTimerWorstBudgetMs;
    const int priority = engine::kLinkRealtimePriority;
    engine::RealtimePriority granted;
    engine::LatencyStats lateMs;
    std::thread probe([&] {
        if (priority > 0) {
            granted = engine::requestRealtimePriority(priority);
        }
        constexpr auto kPeriod = std::chrono::milliseconds(10);
        const auto count = static_cast<int>(std::max(1.0, seconds * 100.0));
        auto deadline = Clock::now() + kPeriod;
        for (int i = 0; i < count; ++i) {
            std::this_thread::sleep_until(deadline);
            lateMs.add(msSince(deadline));
            deadline += kPeriod;
            if (deadline < Clock::now()) {
                deadline = Clock::now() + kPeriod; // like a timer: no burst to catch up
            }
        }
    });
    probe.join();
    const auto summary = lateMs.summary();
    item.samples = static_cast<int>(summary.count);
    item.value = summary.maxMs;
    item.p50 = summary.p50Ms;
    item.status = against(item.value, item.budget);
    const QString scheduling =
        priority <= 0 ? QStringLiteral("normal scheduling (no real-time priority configured)")
        : granted.granted
            ? QStringLiteral("SCHED_RR %1 granted, as a session's link thread gets it")
                  .arg(priority)
            : QStringLiteral("SCHED_RR %1 refused, so a session's link thread runs at normal "
                             "priority: %2")
                  .arg(priority)
                  .arg(QString::fromStdString(granted.detail));
    item.detail = QStringLiteral("%1 wake-ups of a 10-ms timer on a thread like the hand's link "
                                 "thread (%2): median %3 ms late, P95 %4 ms, worst %5 ms")
                      .arg(item.samples)
                      .arg(scheduling)
                      .arg(item.p50, 0, 'f', 2)
                      .arg(summary.p95Ms, 0, 'f', 2)
                      .arg(item.value, 0, 'f', 2);
    return item;
}

SelfTestItem screenItem(const SelfTestOptions& options) {
    SelfTestItem item;
    item.key = QStringLiteral("gui");
    item.unit = QStringLiteral("%");
    item.budget = kGuiCpuBudgetPercent;
    if (!options.screen) {
        item.status = Status::NotMeasured;
        item.detail = options.screenNote;
        return item;
    }
    const auto& s = *options.screen;
    item.value = s.cpuPercent;
    item.p50 = s.cpuPercent;
    item.samples = s.frames;
    item.status = against(item.value, item.budget);
    item.detail = QStringLiteral("%1: %2 % of one core over %3 s, %4 frames, frame time P50 %5 ms, "
                                 "P95 %6 ms")
                      .arg(s.how)
                      .arg(s.cpuPercent, 0, 'f', 1)
                      .arg(s.seconds, 0, 'f', 1)
                      .arg(s.frames)
                      .arg(s.frameP50Ms, 0, 'f', 2)
                      .arg(s.frameP95Ms, 0, 'f', 2);
    return item;
}

QString itemName(const QString& key) {
    if (key == QLatin1String("preprocessing")) {
        return QStringLiteral("preprocessing");
    }
    if (key == QLatin1String("decision")) {
        return QStringLiteral("decision latency P95");
    }
    if (key == QLatin1String("database-write")) {
        return QStringLiteral("database write P95");
    }
    if (key == QLatin1String("hand-round-trip")) {
        return QStringLiteral("hand round trip P95");
    }
    if (key == QLatin1String("link-timer")) {
        return QStringLiteral("hand link timer, worst lateness");
    }
    return QStringLiteral("therapy screen CPU");
}

} // namespace

bool SelfTestReport::passed() const {
    return std::none_of(items.begin(), items.end(),
                        [](const SelfTestItem& i) { return i.status == Status::Fail; });
}

const SelfTestItem* SelfTestReport::item(const QString& key) const {
    for (const auto& i : items) {
        if (i.key == key) {
            return &i;
        }
    }
    return nullptr;
}

QJsonObject SelfTestReport::toJson() const {
    QJsonArray list;
    for (const auto& i : items) {
        const bool measured = i.status == Status::Pass || i.status == Status::Fail;
        list.append(
            QJsonObject{{QStringLiteral("key"), i.key},
                        {QStringLiteral("unit"), i.unit},
                        {QStringLiteral("value"), measured ? QJsonValue(i.value) : QJsonValue()},
                        {QStringLiteral("p50"), measured ? QJsonValue(i.p50) : QJsonValue()},
                        {QStringLiteral("budget"), i.budget},
                        {QStringLiteral("samples"), i.samples},
                        {QStringLiteral("status"), statusKey(i.status)},
                        {QStringLiteral("pass"),
                         measured ? QJsonValue(i.status == Status::Pass) : QJsonValue()},
                        {QStringLiteral("detail"), i.detail}});
    }
    return {{QStringLiteral("started_utc"), startedUtc}, {QStringLiteral("host"), host},
            {QStringLiteral("version"), version},        {QStringLiteral("bundle"), bundle},
            {QStringLiteral("passed"), passed()},        {QStringLiteral("items"), list}};
}

QStringList SelfTestReport::lines() const {
    QStringList out;
    for (const auto& i : items) {
        const QString budget = QStringLiteral("budget <= %1 %2").arg(i.budget).arg(i.unit);
        switch (i.status) {
        case Status::Pass:
        case Status::Fail:
            out << QStringLiteral("%1: %2 %3 (%4): %5 - %6")
                       .arg(itemName(i.key))
                       .arg(i.value, 0, 'f', 2)
                       .arg(i.unit, budget, statusKey(i.status), i.detail);
            break;
        case Status::Skipped:
        case Status::NotMeasured:
            out << QStringLiteral("%1 (%2): %3").arg(itemName(i.key), budget, i.detail);
            break;
        }
    }
    return out;
}

SelfTestReport runStationSelfTest(const SelfTestOptions& options) {
    SelfTestReport report;
    report.startedUtc = QDateTime::currentDateTimeUtc().toString(Qt::ISODate);
    report.host = QSysInfo::machineHostName();
    report.version = QCoreApplication::applicationVersion();
    report.bundle = options.bundlePath;
    try {
        auto bundle = engine::model::ModelBundle::load(options.bundlePath.toStdString());
        if (bundle) {
            const engine::Recording eeg = simulatedEeg(options.eegSec);
            report.items.push_back(measurePreprocessing(*bundle, eeg));
            report.items.push_back(measureDecisions(*bundle, eeg));
        } else {
            for (const char* key : {"preprocessing", "decision"}) {
                SelfTestItem item;
                item.key = QString::fromLatin1(key);
                item.unit = item.key == QLatin1String("decision") ? QStringLiteral("ms")
                                                                  : QStringLiteral("ms/s");
                item.budget = item.key == QLatin1String("decision") ? kDecisionP95BudgetMs
                                                                    : kPreprocessBudgetMsPerSec;
                item.status = Status::Fail;
                item.detail =
                    QStringLiteral("the model bundle %1 does not load: %2")
                        .arg(options.bundlePath, QString::fromStdString(bundle.error().message()));
                report.items.push_back(item);
            }
        }
        report.items.push_back(measureWrites(std::max(1, options.writes)));
        report.items.push_back(measureHand(options));
        report.items.push_back(measureLinkTimer(options.linkTimerSec));
    } catch (const std::exception& e) {
        SelfTestItem item;
        item.key = QStringLiteral("internal");
        item.status = Status::Fail;
        item.detail = QString::fromUtf8(e.what());
        report.items.push_back(item);
    }
    report.items.push_back(screenItem(options));
    return report;
}

void logSelfTest(const SelfTestReport& report) {
    for (const QString& line : report.lines()) {
        qCInfo(lcSelfTest).noquote() << line;
    }
    if (report.passed()) {
        qCInfo(lcSelfTest) << "station self-test passed";
    } else {
        qCWarning(lcSelfTest) << "station self-test: a budget is not met";
    }
}

Result<void> auditSelfTest(const db::Connection& connection, const SelfTestReport& report,
                           const db::Actor& actor) {
    return db::AuditLogRepository(connection)
        .record(actor, QStringLiteral("station-selftest"), QStringLiteral("station"),
                report.toJson());
}

std::optional<QString> recordSelfTest(const SelfTestReport& report, const QString& database,
                                      const db::Actor& actor) {
    logSelfTest(report);
    static std::atomic<int> runs{0};
    const QString name = QStringLiteral("neurohand.selftest.audit.%1").arg(runs.fetch_add(1));
    std::optional<QString> error;
    {
        auto connection = db::openRecords(database, name);
        if (!connection) {
            error = QString::fromStdString(connection.error().message());
        } else if (auto recorded = auditSelfTest(*connection, report, actor); !recorded) {
            error = QString::fromStdString(recorded.error().message());
        }
    }
    db::closeConnection(name);
    if (error) {
        qCWarning(lcSelfTest) << "self-test not in the audit log:" << *error;
    }
    return error;
}

} // namespace neurohand::app
