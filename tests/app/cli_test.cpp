// SPDX-License-Identifier: GPL-3.0-or-later
#include "process_helpers.h"
#include "shared_data.h"
#include "sqlite_rows.h"

#include <neurohand/engine/version.h>

#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QMap>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

namespace neurohand::test {
namespace {

const QString kCli = QStringLiteral(NEUROHAND_CLI_PATH);

QString version() {
    return QString::fromLatin1(versionString().data(),
                               static_cast<qsizetype>(versionString().size()));
}

TEST(Cli, VersionPrintsTheProjectVersion) {
    const auto r = runProcess(kCli, {QStringLiteral("--version")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.trimmed(), QStringLiteral("neurohand-cli ") + version());
}

TEST(Cli, HelpListsEverySubcommand) {
    const auto r = runProcess(kCli, {QStringLiteral("--help")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains(QStringLiteral("Commands:"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("  paths "))) << r.out.toStdString();
}

TEST(Cli, UnknownSubcommandExitsTwoWithOneLineOnStderr) {
    const auto r = runProcess(kCli, {QStringLiteral("frobnicate")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.out.isEmpty());
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.startsWith(QStringLiteral("neurohand-cli: unknown command 'frobnicate'")))
        << r.err.toStdString();
}

TEST(Cli, UnknownTopLevelOptionExitsTwo) {
    const auto r = runProcess(kCli, {QStringLiteral("--frobnicate")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
}

TEST(Cli, BadOptionOfASubcommandExitsTwo) {
    const auto r = runProcess(kCli, {QStringLiteral("paths"), QStringLiteral("--no-such-option")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("no-such-option"))) << r.err.toStdString();
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
}

TEST(Cli, PathsHonoursTheDataDirAndDatabaseOptions) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const auto r =
        runProcess(kCli, {QStringLiteral("paths"), QStringLiteral("--data-dir"), dir.path()});
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("database ") + dir.path() +
                               QStringLiteral("/neurohand.sqlite")))
        << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("log-file ") + dir.path() +
                               QStringLiteral("/logs/neurohand.log")))
        << r.out.toStdString();
}

#ifdef NEUROHAND_GUI_PATH
const QString kGui = QStringLiteral(NEUROHAND_GUI_PATH);

QProcessEnvironment withoutDisplay() {
    auto env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    return env;
}

TEST(Gui, VersionWorksWithoutADisplay) {
    const auto r = runProcess(kGui, {QStringLiteral("--version")}, withoutDisplay());
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.out.trimmed(), QStringLiteral("neurohand ") + version());
}

TEST(Gui, WithoutADisplayItSaysSoInOneLineInsteadOfAQtPlatformError) {
    const auto r = runProcess(kGui, {}, withoutDisplay());
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 3);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("no display"))) << r.err.toStdString();
    EXPECT_FALSE(r.err.contains(QStringLiteral("qt.qpa"))) << r.err.toStdString();
}

TEST(Gui, OffscreenKeepsRunningUntilKilledAndWritesItsLog) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    auto env = withoutDisplay();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    QProcess gui;
    gui.setProcessEnvironment(env);
    gui.start(kGui, {QStringLiteral("--data-dir"), dir.path(), QStringLiteral("--demo")});
    ASSERT_TRUE(gui.waitForStarted(10000));
    // Still running after three seconds: waitForFinished times out.
    EXPECT_FALSE(gui.waitForFinished(3000)) << gui.readAllStandardError().toStdString();
    EXPECT_EQ(gui.state(), QProcess::Running);
    gui.kill();
    gui.waitForFinished(10000);
    QFile log(dir.filePath(QStringLiteral("logs/neurohand.log")));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(log.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("neurohand.app: NeuroHand"))) << text.toStdString();
    // Demo mode logs the demo therapist in, with records of its own apart from the clinic's.
    EXPECT_TRUE(text.contains(QStringLiteral("logged in: \"demo\""))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("migrated to schema version"))) << text.toStdString();
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("demo.sqlite"))));
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("neurohand.sqlite"))));
}
#endif

} // namespace
} // namespace neurohand::test

namespace neurohand::test {
namespace {

TEST(CliDemo, RecordsItsSessionAndEveryTrialInTheDatabase) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("demo.sqlite"));
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    const auto r = runProcess(kCli,
                              {QStringLiteral("demo"), QStringLiteral("--minutes"),
                               QStringLiteral("0.25"), QStringLiteral("--db"), db},
                              env, 120000);
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString() << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("exoskeleton connected"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("session ended"))) << r.out.toStdString();
    const auto printedTrials = r.out.count(QStringLiteral(" trial "));
    ASSERT_GE(printedTrials, 2) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(
        QStringLiteral("records: %1 trials stored; session completed").arg(printedTrials)))
        << r.out.toStdString();

    const auto sessions = neurohand::test::rowsOf(
        db,
        QStringLiteral(
            "SELECT s.status, COUNT(t.id) FROM sessions s JOIN patients p ON p.id = s.patient_id "
            "LEFT JOIN trials t ON t.session_id = s.id WHERE p.code = 'DEMO-001' "
            "GROUP BY s.id"));
    ASSERT_TRUE(sessions.has_value()) << sessions.error().toStdString();
    ASSERT_EQ(sessions->size(), 1U); // one session
    EXPECT_EQ(sessions->front().at(0).toString(), QStringLiteral("completed"));
    EXPECT_EQ(sessions->front().at(1).toInt(), printedTrials);
}

/// Starts `neurohand-cli demo ARGS` in `process` and reads its output into `out` until it
/// contains `marker` (at most 90 s); false when it never did.
bool startDemoUntil(QProcess& process, const QStringList& args, const QProcessEnvironment& env,
                    const QString& marker, QString& out) {
    process.setProcessEnvironment(env);
    process.setProcessChannelMode(QProcess::MergedChannels);
    process.start(kCli, QStringList{QStringLiteral("demo")} + args);
    if (!process.waitForStarted(10000)) {
        return false;
    }
    QElapsedTimer waited;
    waited.start();
    while (!out.contains(marker) && waited.elapsed() < 90000) {
        process.waitForReadyRead(200);
        out += QString::fromUtf8(process.readAll());
    }
    return out.contains(marker);
}

TEST(CliDemo, ASecondDemoOnRecordsWithALiveSessionSaysItDidNotStartAndLeavesItAlone) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("demo.sqlite"));
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    QProcess first;
    QString firstOut;
    ASSERT_TRUE(startDemoUntil(
        first, {QStringLiteral("--minutes"), QStringLiteral("2"), QStringLiteral("--db"), db}, env,
        QStringLiteral("cue 1/"), firstOut))
        << firstOut.toStdString();
    const auto second = runProcess(kCli,
                                   {QStringLiteral("demo"), QStringLiteral("--minutes"),
                                    QStringLiteral("0.25"), QStringLiteral("--db"), db},
                                   env, 60000);
    first.terminate(); // SIGTERM: the first ends cleanly
    ASSERT_TRUE(first.waitForFinished(30000));
    firstOut += QString::fromUtf8(first.readAll());
    ASSERT_TRUE(second.finished);
    EXPECT_EQ(second.exitCode, 1) << second.out.toStdString();
    EXPECT_TRUE(second.out.contains(QStringLiteral("session did not start")))
        << second.out.toStdString();
    EXPECT_FALSE(second.out.contains(QStringLiteral("session ended"))) << second.out.toStdString();
    EXPECT_EQ(first.exitCode(), 0) << firstOut.toStdString();
    EXPECT_TRUE(firstOut.contains(QStringLiteral("trials stored"))) << firstOut.toStdString();
}

TEST(CliDemo, ARecordsFileReplacedWhileTheSessionRunsIsNeverReportedAsHoldingItsTrials) {
    // Another program moves the live file away and copies it back (a restore, a sync tool):
    // what the first part of the session stored is no longer at the path, and nothing later
    // may be counted as saved there.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("demo.sqlite"));
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    // The file at the path before the session: an empty set of records of the same schema.
    const auto seeded =
        runProcess(kCli,
                   {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("1"),
                    QStringLiteral("--db"), dir.filePath(QStringLiteral("other.sqlite"))},
                   env, 120000);
    ASSERT_TRUE(seeded.finished);
    ASSERT_EQ(seeded.exitCode, 0) << seeded.out.toStdString();
    QProcess demo;
    QString out;
    ASSERT_TRUE(startDemoUntil(
        demo, {QStringLiteral("--trials"), QStringLiteral("8"), QStringLiteral("--db"), db}, env,
        QStringLiteral(" trial 2 "), out))
        << out.toStdString();
    ASSERT_TRUE(QFile::rename(db, dir.filePath(QStringLiteral("moved-away.sqlite"))));
    QFile::remove(db + QStringLiteral("-wal"));
    QFile::remove(db + QStringLiteral("-shm"));
    ASSERT_TRUE(QFile::copy(dir.filePath(QStringLiteral("other.sqlite")), db));
    ASSERT_TRUE(demo.waitForFinished(90000));
    out += QString::fromUtf8(demo.readAll());
    EXPECT_EQ(demo.exitCode(), 1) << out.toStdString();
    EXPECT_TRUE(out.contains(QStringLiteral("moved, replaced or deleted"))) << out.toStdString();
    EXPECT_TRUE(out.contains(QStringLiteral("now holds 0 of the"))) << out.toStdString();
}

// The self-test's JSON: every measurement with its budget and its verdict. Whether this
// machine meets the budgets is not the test's business (it may be busy): the exit code must
// only agree with the verdict.
TEST(CliSelfTest, WritesEveryMeasurementWithItsBudgetAndVerdictToJsonAndTheAuditLog) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString json = dir.filePath(QStringLiteral("selftest.json"));
    const QString db = dir.filePath(QStringLiteral("records.sqlite"));
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    for (const bool withHand : {false, true}) {
        QStringList args = {QStringLiteral("selftest"),
                            QStringLiteral("--json"),
                            json,
                            QStringLiteral("--data-dir"),
                            dir.path(),
                            QStringLiteral("--db"),
                            db,
                            QStringLiteral("--eeg-seconds"),
                            QStringLiteral("20")};
        if (withHand) {
            args << QStringLiteral("--exo") << QStringLiteral("simulated");
        }
        const auto r = runProcess(kCli, args, env, 180000);
        ASSERT_TRUE(r.finished);
        ASSERT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err.toStdString();
        QFile file(json);
        ASSERT_TRUE(file.open(QIODevice::ReadOnly));
        const QJsonObject report = QJsonDocument::fromJson(file.readAll()).object();
        file.remove();
        EXPECT_EQ(report.value(QStringLiteral("passed")).toBool(), r.exitCode == 0)
            << r.out.toStdString();
        QMap<QString, QJsonObject> items;
        for (const auto& value : report.value(QStringLiteral("items")).toArray()) {
            items.insert(value.toObject().value(QStringLiteral("key")).toString(),
                         value.toObject());
        }
        for (const char* key : {"preprocessing", "decision", "database-write", "hand-round-trip",
                                "link-timer", "gui"}) {
            SCOPED_TRACE(key);
            ASSERT_TRUE(items.contains(QString::fromLatin1(key))) << r.out.toStdString();
            const QJsonObject item = items.value(QString::fromLatin1(key));
            EXPECT_GT(item.value(QStringLiteral("budget")).toDouble(), 0.0);
            EXPECT_FALSE(item.value(QStringLiteral("unit")).toString().isEmpty());
            EXPECT_FALSE(item.value(QStringLiteral("detail")).toString().isEmpty());
            const QString status = item.value(QStringLiteral("status")).toString();
            if (status == QLatin1String("pass") || status == QLatin1String("fail")) {
                EXPECT_TRUE(item.value(QStringLiteral("pass")).isBool());
                EXPECT_EQ(item.value(QStringLiteral("pass")).toBool(),
                          status == QLatin1String("pass"));
                EXPECT_GE(item.value(QStringLiteral("value")).toDouble(), 0.0);
                EXPECT_GT(item.value(QStringLiteral("samples")).toInt(), 0);
            } else {
                EXPECT_TRUE(item.value(QStringLiteral("pass")).isNull()) << status.toStdString();
            }
        }
        // Measured wherever the machine allows it; the hand only when one is given; the
        // screen never headless.
        for (const char* key : {"preprocessing", "decision", "database-write", "link-timer"}) {
            const QString status =
                items.value(QString::fromLatin1(key)).value(QStringLiteral("status")).toString();
            EXPECT_TRUE(status == QLatin1String("pass") || status == QLatin1String("fail")) << key;
        }
        const QString hand = items.value(QStringLiteral("hand-round-trip"))
                                 .value(QStringLiteral("status"))
                                 .toString();
        if (withHand) {
            EXPECT_TRUE(hand == QLatin1String("pass") || hand == QLatin1String("fail"))
                << r.out.toStdString();
        } else {
            EXPECT_EQ(hand, QStringLiteral("skipped"));
            EXPECT_TRUE(r.out.contains(QStringLiteral("skipped: no hand connected")))
                << r.out.toStdString();
        }
        EXPECT_EQ(items.value(QStringLiteral("gui")).value(QStringLiteral("status")).toString(),
                  QStringLiteral("not-measured"));
        EXPECT_TRUE(r.out.contains(QStringLiteral("decision latency P95"))) << r.out.toStdString();
        EXPECT_TRUE(r.out.contains(QStringLiteral("audit log: written"))) << r.out.toStdString();
    }
    // Both runs are in the audit log and the log file.
    const auto runs = neurohand::test::rowsOf(
        db, QStringLiteral("SELECT COUNT(*) FROM audit_log WHERE action = 'station-selftest'"));
    ASSERT_TRUE(runs.has_value()) << runs.error().toStdString();
    ASSERT_EQ(runs->size(), 1U);
    EXPECT_EQ(runs->front().at(0).toInt(), 2);
    QFile log(dir.filePath(QStringLiteral("logs/neurohand.log")));
    ASSERT_TRUE(log.open(QIODevice::ReadOnly));
    EXPECT_TRUE(log.readAll().contains("decision latency P95"));
}

TEST(CliDemo, TheOperatorKeepsACalibrationOnlyWhenItIsBetterIfAskedTo) {
    // --calibration-choice better: accepted exactly when the calibration's nested accuracy is at
    // least the base model's on the same trials, and the records say which.
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString db = dir.filePath(QStringLiteral("demo.sqlite"));
    auto env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("XDG_CONFIG_HOME"), dir.filePath(QStringLiteral("config")));
    const auto r =
        runProcess(kCli,
                   {QStringLiteral("demo"), QStringLiteral("--calibrate"), QStringLiteral("3"),
                    QStringLiteral("--calibration-choice"), QStringLiteral("better"),
                    QStringLiteral("--calibration-decoders"), QStringLiteral("mdm"),
                    QStringLiteral("--trials"), QStringLiteral("2"), QStringLiteral("--rest"),
                    QStringLiteral("3"), QStringLiteral("--move"), QStringLiteral("3"),
                    QStringLiteral("--db"), db},
                   env, 240000);
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString() << r.out.toStdString();
    const QRegularExpression said(QStringLiteral(
        R"(calibration (accepted|discarded) \(--calibration-choice better: calibrated ([0-9.]+) )"
        R"((>=|<) base ([0-9.]+)\))"));
    const auto match = said.match(r.out);
    ASSERT_TRUE(match.hasMatch()) << r.out.toStdString();
    const bool accepted = match.captured(1) == QStringLiteral("accepted");
    EXPECT_EQ(accepted, match.captured(2).toDouble() >= match.captured(4).toDouble())
        << match.captured(0).toStdString();
    EXPECT_EQ(accepted, match.captured(3) == QStringLiteral(">="));
    const auto calibrations = neurohand::test::rowsOf(
        db, QStringLiteral("SELECT accepted, bundle_hash FROM calibrations"));
    ASSERT_TRUE(calibrations.has_value()) << calibrations.error().toStdString();
    ASSERT_EQ(calibrations->size(), 1U);
    EXPECT_EQ(calibrations->front().at(0).toInt(), accepted ? 1 : 0);
    // Accepted or not, the calibration keeps the fingerprint of the bundle it produced.
    EXPECT_EQ(calibrations->front().at(1).toString().size(), 64);
    // A choice that is not one is bad usage.
    const auto bad =
        runProcess(kCli, {QStringLiteral("demo"), QStringLiteral("--calibration-choice"),
                          QStringLiteral("maybe")});
    ASSERT_TRUE(bad.finished);
    EXPECT_EQ(bad.exitCode, 2);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("--calibration-choice"))) << bad.err.toStdString();
}

TEST(CliDemo, BadOptionsExitTwo) {
    const auto r = runProcess(
        kCli, {QStringLiteral("demo"), QStringLiteral("--minutes"), QStringLiteral("-3")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("--minutes"))) << r.err.toStdString();
}

TEST(CliDemo, AHeadsetLostBeforeTheTherapyEndsTheDemoInsteadOfAWaitWithoutEnd) {
    // No EPOC+ dongle on this machine: the headset is lost before the first cue. Headless,
    // nothing can bring it back, so the demo ends as interrupted (exit 1).
    const auto r =
        runProcess(kCli,
                   {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("2"),
                    QStringLiteral("--headset"), QStringLiteral("epoc-hid")},
                   QProcessEnvironment::systemEnvironment(), 30000);
    ASSERT_TRUE(r.finished) << "still waiting after 30 s: " << r.out.toStdString();
    EXPECT_EQ(r.exitCode, 1) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("headset lost"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("0 trials"))) << r.out.toStdString();
}

TEST(CliDemo, ARecordingAsTheHeadsetIsDecodedNotGatedForContactItCannotMeasure) {
    // A replayed recording has no contact measurement: every channel reads "none", which gated
    // every window ("no usable decision" in every trial) until the gate asked the source first.
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    const QString edf =
        QString::fromStdString(sharedDataFile("eegmmidb/S001/S001R04.edf").string());
    const auto r =
        runProcess(kCli,
                   {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("3"),
                    QStringLiteral("--headset"), QStringLiteral("replay:") + edf},
                   QProcessEnvironment::systemEnvironment(), 90000);
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.out.toStdString();
    EXPECT_EQ(r.out.count(QRegularExpression(QStringLiteral("trial \\d \\("))), 3)
        << r.out.toStdString();
    EXPECT_LE(r.out.count(QStringLiteral("no usable decision")), 1) << r.out.toStdString();
    EXPECT_FALSE(r.out.contains(QStringLiteral("[contact]"))) << r.out.toStdString();
}

TEST(CliDemo, AHandThatNeverConnectsEndsTheDemoAfterFifteenSeconds) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString port = dir.filePath(QStringLiteral("no-such-port"));
    const auto r =
        runProcess(kCli,
                   {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("2"),
                    QStringLiteral("--exo"), port, QStringLiteral("--hand-open-confirmed")},
                   QProcessEnvironment::systemEnvironment(), 40000);
    ASSERT_TRUE(r.finished) << "still waiting after 40 s: " << r.out.toStdString();
    EXPECT_EQ(r.exitCode, 1) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("the exoskeleton did not connect within 15 s")))
        << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("no such device"))) << r.out.toStdString();
}

TEST(CliReplay, MissingInputFileExitsTwoNamingIt) {
    const auto r = runProcess(kCli, {QStringLiteral("replay"), QStringLiteral("--input"),
                                     QStringLiteral("/nonexistent/rec.edf")});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("/nonexistent/rec.edf"))) << r.err.toStdString();
}

} // namespace
} // namespace neurohand::test

#include "shared_data.h"

#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

namespace neurohand::test {
namespace {

TEST(CliReplay, ScoresARealRecordingAndWritesJson) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString json = dir.filePath(QStringLiteral("replay.json"));
    const auto r = runProcess(
        kCli, {QStringLiteral("replay"), QStringLiteral("--input"),
               QString::fromStdString(sharedDataFile("eegmmidb/S001/S001R04.edf").string()),
               QStringLiteral("--speed"), QStringLiteral("max"), QStringLiteral("--json"), json});
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("latency (ms)"))) << r.out.toStdString();
    QFile file(json);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const auto doc = QJsonDocument::fromJson(file.readAll()).object();
    // 125 s at 250 Hz: windows end from 2 s on, one every 0.125 s → 985 decisions.
    EXPECT_EQ(doc.value(QStringLiteral("decisions")).toInt(), 985);
    EXPECT_EQ(doc.value(QStringLiteral("move_blocks")).toInt(), 15);
    const double accuracy =
        doc.value(QStringLiteral("accuracy")).toObject().value(QStringLiteral("value")).toDouble();
    EXPECT_GE(accuracy, 0.0);
    EXPECT_LE(accuracy, 1.0);
    EXPECT_GT(doc.value(QStringLiteral("real_time_factor")).toDouble(), 1.0);
}

} // namespace
} // namespace neurohand::test

namespace neurohand::test {
namespace {

TEST(CliCalibrate, RecordingWithoutAModelChannelExitsTwoInOneLineNamingIt) {
    NEUROHAND_REQUIRE_DATA("formats/MI128.gdf");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const auto r =
        runProcess(kCli, {QStringLiteral("calibrate"), QStringLiteral("--bundle"),
                          QStringLiteral(NEUROHAND_SOURCE_DIR "/resources/models/default"),
                          QStringLiteral("--data"),
                          QString::fromStdString(sharedDataFile("formats/MI128.gdf").string()),
                          QStringLiteral("--labels"), QStringLiteral("eegmmidb"),
                          QStringLiteral("--out"), dir.filePath(QStringLiteral("cal"))});
    ASSERT_TRUE(r.finished);
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("F7"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("cal"))));
}

TEST(CliCalibrate, CalibratesOnARealRunAndPrintsBothAccuracies) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R04.edf");
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString json = dir.filePath(QStringLiteral("cal.json"));
    const auto r = runProcess(
        kCli,
        {QStringLiteral("calibrate"), QStringLiteral("--bundle"),
         QStringLiteral(NEUROHAND_SOURCE_DIR "/resources/models/default"), QStringLiteral("--data"),
         QString::fromStdString(sharedDataFile("eegmmidb/S001/S001R04.edf").string()),
         QStringLiteral("--labels"), QStringLiteral("eegmmidb"), QStringLiteral("--out"),
         dir.filePath(QStringLiteral("cal")), QStringLiteral("--json"), json},
        QProcessEnvironment::systemEnvironment(), 240000); // ~25 s alone, slower under load
    ASSERT_TRUE(r.finished);
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("calibrated "))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("base "))) << r.out.toStdString();
    EXPECT_TRUE(QFile::exists(dir.filePath(QStringLiteral("cal/model.json"))));
    QFile file(json);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const auto doc = QJsonDocument::fromJson(file.readAll()).object();
    EXPECT_EQ(doc.value(QStringLiteral("trials")).toObject().value(QStringLiteral("rest")).toInt(),
              15);
    EXPECT_EQ(doc.value(QStringLiteral("trials")).toObject().value(QStringLiteral("move")).toInt(),
              15);
}

} // namespace
} // namespace neurohand::test
