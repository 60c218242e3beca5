// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli report / backup / restore, run as processes on records made here.
#include "records_fixture.h"

#include <neurohand/db/repositories.h>

#include <QFile>
#include <QProcess>

namespace neurohand::db::test {
namespace {

const QString kCli = QStringLiteral(NEUROHAND_CLI_PATH);

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run cli(const QStringList& arguments) {
    QProcess p;
    auto env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM")); // the CLI must pick offscreen itself
    p.setProcessEnvironment(env);
    p.start(kCli, arguments);
    Run r;
    if (!p.waitForFinished(60000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

class CliRecords : public ::testing::Test {
protected:
    void SetUp() override {
        ASSERT_TRUE(dir.isValid());
        db = dir.filePath(QStringLiteral("records.sqlite"));
        const QString name = QStringLiteral("cli_records_setup");
        auto c = openRecords(db, name);
        ASSERT_TRUE(c.has_value()) << c.error().message();
        const Actor actor = Actor::system(QStringLiteral("test"));
        auto patient = PatientRepository(*c).create(actor, samplePatient(QStringLiteral("P-CLI")));
        ASSERT_TRUE(patient.has_value());
        SessionRepository sessions(*c, QStringLiteral("s"));
        for (int day = 0; day < 3; ++day) {
            SessionStart start;
            start.patientId = patient->id;
            start.eegDevice = QStringLiteral("simulated");
            start.startedAt = QDateTime(QDate(2026, 11, 1 + day), QTime(9, 0), QTimeZone::utc());
            auto session = sessions.begin(actor, start);
            ASSERT_TRUE(session.has_value());
            for (int i = 0; i < 10; ++i) {
                TrialRecord t;
                t.sessionId = session->id;
                t.index = i;
                t.cue = i % 2 == 0 ? Intent::Move : Intent::Rest;
                t.decoded =
                    i < 6 + day ? t.cue : (t.cue == Intent::Move ? Intent::Rest : Intent::Move);
                t.latencyMs = 250;
                t.onsetAt = start.startedAt.addSecs(30 * i);
                ASSERT_TRUE(sessions.addTrial(actor, t).has_value());
            }
            ASSERT_TRUE(sessions
                            .finish(actor, session->id, SessionStatus::Completed,
                                    start.startedAt.addSecs(600))
                            .has_value());
        }
        *c = Connection();
        closeConnection(name);
    }
    QTemporaryDir dir;
    QString db;
};

TEST_F(CliRecords, ReportWritesAPdfWithPagesAndACsv) {
    const QString pdf = dir.filePath(QStringLiteral("report.pdf"));
    const QString csv = dir.filePath(QStringLiteral("report.csv"));
    const auto r =
        cli({QStringLiteral("report"), QStringLiteral("--db"), db, QStringLiteral("--patient"),
             QStringLiteral("P-CLI"), QStringLiteral("--out"), pdf, QStringLiteral("--csv"), csv});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("3 sessions, 30 trials"))) << r.out.toStdString();
    QFile f(pdf);
    ASSERT_TRUE(f.open(QIODevice::ReadOnly));
    const QByteArray bytes = f.readAll();
    EXPECT_TRUE(bytes.startsWith("%PDF-"));
    EXPECT_EQ(bytes.count("/Type /Page") - bytes.count("/Type /Pages"), 2) << "page objects";
    QFile c(csv);
    ASSERT_TRUE(c.open(QIODevice::ReadOnly));
    const auto lines = QString::fromUtf8(c.readAll()).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 4);
    EXPECT_TRUE(lines[1].contains(QStringLiteral(",10,10,6,0.6000,"))) << lines[1].toStdString();
    EXPECT_TRUE(lines[3].contains(QStringLiteral(",10,10,8,0.8000,"))) << lines[3].toStdString();
}

TEST_F(CliRecords, ReportOfAnUnknownPatientExitsTwoWithOneLine) {
    const auto r = cli({QStringLiteral("report"), QStringLiteral("--db"), db,
                        QStringLiteral("--patient"), QStringLiteral("NOBODY"),
                        QStringLiteral("--out"), dir.filePath(QStringLiteral("x.pdf"))});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("no patient with code 'NOBODY'")))
        << r.err.toStdString();
    EXPECT_EQ(cli({QStringLiteral("report"), QStringLiteral("--db"), db}).exitCode, 2);
}

TEST_F(CliRecords, BackupAndRestoreRoundTrip) {
    const QString backup = dir.filePath(QStringLiteral("b/backup.sqlite"));
    const auto b = cli(
        {QStringLiteral("backup"), QStringLiteral("--db"), db, QStringLiteral("--out"), backup});
    ASSERT_EQ(b.exitCode, 0) << b.err.toStdString();
    EXPECT_TRUE(b.out.contains(QStringLiteral("1 patients, 3 sessions, 30 trials, integrity ok")))
        << b.out.toStdString();

    const QString fresh = dir.filePath(QStringLiteral("fresh.sqlite"));
    const auto r = cli({QStringLiteral("restore"), QStringLiteral("--db"), fresh,
                        QStringLiteral("--from"), backup});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("30 trials"))) << r.out.toStdString();

    const auto refused = cli(
        {QStringLiteral("restore"), QStringLiteral("--db"), db, QStringLiteral("--from"), backup});
    EXPECT_EQ(refused.exitCode, 2);
    EXPECT_TRUE(refused.err.contains(QStringLiteral("--force"))) << refused.err.toStdString();
    EXPECT_EQ(refused.err.count(QLatin1Char('\n')), 1);

    const auto forced = cli({QStringLiteral("restore"), QStringLiteral("--db"), db,
                             QStringLiteral("--from"), backup, QStringLiteral("--force")});
    ASSERT_EQ(forced.exitCode, 0) << forced.err.toStdString();
    EXPECT_TRUE(forced.out.contains(QStringLiteral("previous records saved as")))
        << forced.out.toStdString();
}

TEST_F(CliRecords, RestoreOfAFileThatIsNotABackupExitsTwo) {
    const QString junk = dir.filePath(QStringLiteral("junk.sqlite"));
    {
        QFile f(junk);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write("not a database at all, just some text that is long enough to look like a file");
    }
    const auto r = cli({QStringLiteral("restore"), QStringLiteral("--db"),
                        dir.filePath(QStringLiteral("n.sqlite")), QStringLiteral("--from"), junk});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("junk.sqlite"))) << r.err.toStdString();
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("n.sqlite"))));
    const auto missing = cli({QStringLiteral("backup"), QStringLiteral("--db"),
                              dir.filePath(QStringLiteral("none.sqlite")), QStringLiteral("--out"),
                              dir.filePath(QStringLiteral("o.sqlite"))});
    EXPECT_EQ(missing.exitCode, 2);
}

} // namespace
} // namespace neurohand::db::test
