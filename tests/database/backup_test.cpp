// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/backup.h>
#include <neurohand/db/repositories.h>

#include <QDir>
#include <QFile>
#include <QSqlError>

namespace neurohand::db::test {
namespace {

const Actor kActor = Actor::system(QStringLiteral("test"));

class Backup : public RecordsTest {
protected:
    /// A patient and a session with `trials` trials; the session stays running (with a live
    /// lease) only with `keepRunning`.
    void fill(int trials, bool keepRunning = false) {
        auto patient =
            PatientRepository(m_connection).create(kActor, samplePatient(QStringLiteral("P-B")));
        ASSERT_TRUE(patient.has_value());
        SessionRepository sessions(m_connection, QStringLiteral("s"));
        SessionStart start;
        start.patientId = patient->id;
        start.eegDevice = QStringLiteral("simulated");
        auto session = sessions.begin(kActor, start);
        ASSERT_TRUE(session.has_value());
        for (int i = 0; i < trials; ++i) {
            TrialRecord t;
            t.sessionId = session->id;
            t.index = i;
            t.cue = Intent::Move;
            ASSERT_TRUE(sessions.addTrial(kActor, t).has_value());
        }
        if (!keepRunning) {
            ASSERT_TRUE(sessions.finish(kActor, session->id, SessionStatus::Completed).has_value());
        }
    }
};

TEST_P(Backup, OnlineBackupHoldsEveryRowAndRestoresIntoANewFile) {
    fill(25);
    const QString out = m_dir.filePath(QStringLiteral("copies/backup.sqlite"));
    auto info = backupDatabase(m_connection, out); // the connection stays open meanwhile
    ASSERT_TRUE(info.has_value()) << info.error().message();
    EXPECT_EQ(info->integrity, QStringLiteral("ok"));
    EXPECT_EQ(info->schemaVersion, kSchemaVersion);
    EXPECT_EQ(info->patients, 1);
    EXPECT_EQ(info->sessions, 1);
    EXPECT_EQ(info->trials, 25);
    EXPECT_FALSE(QFile::exists(out + QStringLiteral(".partial")));
    EXPECT_FALSE(QFile::exists(out + QStringLiteral("-wal")));

    const QString target = m_dir.filePath(QStringLiteral("restored.sqlite"));
    auto restored = restoreDatabase(out, target, false);
    ASSERT_TRUE(restored.has_value()) << restored.error().message();
    EXPECT_EQ(restored->trials, 25);
    auto c = openRecords(target, QStringLiteral("backup_restored"));
    ASSERT_TRUE(c.has_value()) << c.error().message();
    EXPECT_TRUE(PatientRepository(*c).findByCode(QStringLiteral("P-B")).value().has_value());
    *c = Connection();
    closeConnection(QStringLiteral("backup_restored"));
}

TEST_P(Backup, RestoreRefusesToOverwriteWithoutForceAndKeepsACopyWithIt) {
    fill(3);
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    // Add more work after the backup; restoring must not silently discard it.
    auto second =
        PatientRepository(m_connection).create(kActor, samplePatient(QStringLiteral("P-LATER")));
    ASSERT_TRUE(second.has_value());
    m_connection = Connection();
    closeConnection(m_connectionName);

    auto refused = restoreDatabase(out, m_location, false);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(refused.error().detail.find("--force"), std::string::npos);

    QString saved;
    auto forced = restoreDatabase(out, m_location, true, &saved);
    ASSERT_TRUE(forced.has_value()) << forced.error().message();
    EXPECT_EQ(forced->patients, 1);
    ASSERT_FALSE(saved.isEmpty());
    auto copy = inspectBackup(saved);
    ASSERT_TRUE(copy.has_value()) << copy.error().message();
    EXPECT_EQ(copy->patients, 2); // the state before the restore, P-LATER included

    auto reopened = openRecords(m_location, m_connectionName);
    ASSERT_TRUE(reopened.has_value());
    m_connection = *reopened;
    EXPECT_FALSE(
        PatientRepository(m_connection).findByCode(QStringLiteral("P-LATER")).value().has_value());
    EXPECT_EQ(count(QStringLiteral("trials")), 3);
}

TEST_P(Backup, DamagedBackupIsRefusedAndTheTargetIsUntouched) {
    fill(2);
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    {
        QFile f(out);
        ASSERT_TRUE(f.open(QIODevice::ReadWrite));
        ASSERT_TRUE(f.resize(f.size() / 2)); // cut in half
    }
    const QString target = m_dir.filePath(QStringLiteral("target.sqlite"));
    auto result = restoreDatabase(out, target, true);
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(result.error().detail.find("backup.sqlite"), std::string::npos)
        << result.error().detail;
    EXPECT_FALSE(QFile::exists(target));
    auto notSqlite = inspectBackup(m_dir.filePath(QStringLiteral("missing.sqlite")));
    ASSERT_FALSE(notSqlite.has_value());
    EXPECT_NE(notSqlite.error().detail.find("no such file"), std::string::npos);
}

TEST_P(Backup, BackupOfTheDatabaseOntoItselfIsRefused) {
    auto self = backupDatabase(m_connection, m_location);
    ASSERT_FALSE(self.has_value());
    EXPECT_EQ(self.error().code, ErrorCode::InvalidInput);
    EXPECT_EQ(integrityCheck(m_connection).value_or(QString()), QStringLiteral("ok"));
}

QByteArray fileHash(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

TEST_P(Backup, BackupInterruptedMidWriteLeavesThePreviousBackupIntact) {
    fill(3);
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    const QByteArray previous = fileHash(out);
    {
        // Several megabytes more, so that the next backup takes several steps.
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(q.exec(QStringLiteral(
            "WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < 20000) "
            "INSERT INTO exo_events (session_id, at, kind, detail) SELECT (SELECT min(id) FROM "
            "sessions), '2026-12-01T09:00:00.000Z', 'close', printf('%0200d', i) FROM n")))
            << q.lastError().text().toStdString();
    }
    int calls = 0;
    int lastDone = 0;
    int lastTotal = 0;
    auto interrupted = backupDatabase(m_connection, out, [&](int done, int total) {
        ++calls;
        lastDone = done;
        lastTotal = total;
        return false; // the power goes after the first step
    });
    ASSERT_FALSE(interrupted.has_value());
    EXPECT_EQ(interrupted.error().code, ErrorCode::Io);
    EXPECT_EQ(calls, 1);
    EXPECT_LT(lastDone, lastTotal) << "cancelled mid-write, not after the last page";
    EXPECT_EQ(fileHash(out), previous);
    EXPECT_FALSE(QFile::exists(out + QStringLiteral(".partial")));
    auto kept = inspectBackup(out);
    ASSERT_TRUE(kept.has_value()) << kept.error().message();
    EXPECT_EQ(kept->trials, 3);

    // A full backup then replaces it in one step.
    int steps = 0;
    auto full = backupDatabase(m_connection, out, [&](int, int) { return ++steps > 0; });
    ASSERT_TRUE(full.has_value()) << full.error().message();
    EXPECT_GT(steps, 1);
    EXPECT_NE(fileHash(out), previous);
}

TEST_P(Backup, RestoreWhileASessionLeaseIsLiveIsRefusedAndNothingChanges) {
    fill(2, true); // its session stays running, with a live lease
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    // The session's program is on another station: this one has the file closed.
    m_connection = Connection();
    closeConnection(m_connectionName);
    const QByteArray before = fileHash(m_location);
    const auto filesBefore = QDir(m_dir.path()).entryList(QDir::Files);

    auto refused = restoreDatabase(out, m_location, true);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::Database);
    EXPECT_NE(refused.error().detail.find("a session is running on these records"),
              std::string::npos)
        << refused.error().detail;
    EXPECT_NE(refused.error().detail.find("station s"), std::string::npos);
    EXPECT_EQ(fileHash(m_location), before);
    EXPECT_EQ(QDir(m_dir.path()).entryList(QDir::Files), filesBefore);

    // Once the lease is stale (its program gone), the restore goes ahead.
    {
        auto c = openDatabase(m_location, m_connectionName);
        ASSERT_TRUE(c.has_value());
        QSqlQuery q(c->sql());
        ASSERT_TRUE(q.exec(
            QStringLiteral("UPDATE sessions SET lease_renewed_at = '2000-01-01T00:00:00.000Z'")));
    }
    closeConnection(m_connectionName);
    QString saved;
    auto restored = restoreDatabase(out, m_location, true, &saved);
    ASSERT_TRUE(restored.has_value()) << restored.error().message();
    EXPECT_FALSE(saved.isEmpty());
    auto reopened = openRecords(m_location, m_connectionName);
    ASSERT_TRUE(reopened.has_value());
    m_connection = *reopened;
}

TEST_P(Backup, RestoreWhileAnotherProgramHasTheRecordsOpenIsRefused) {
    fill(1);
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    // No live lease: only the file open in this program stands in the way.
    ASSERT_TRUE(PatientRepository(m_connection)
                    .create(kActor, samplePatient(QStringLiteral("P-OPEN")))
                    .has_value());
    auto refused = restoreDatabase(out, m_location, true);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::Database);
    EXPECT_NE(refused.error().detail.find("another program has the records open"),
              std::string::npos)
        << refused.error().detail;
    // The open connection still works, and nothing was replaced.
    EXPECT_TRUE(
        PatientRepository(m_connection).findByCode(QStringLiteral("P-OPEN")).value().has_value());
    EXPECT_TRUE(PatientRepository(m_connection)
                    .create(kActor, samplePatient(QStringLiteral("P-MORE")))
                    .has_value());
    EXPECT_TRUE(QDir(m_dir.path())
                    .entryList({QStringLiteral("*.before-restore-*")}, QDir::Files)
                    .isEmpty());
}

TEST_P(Backup, RestoreIsAuditedInTheRestoredRecords) {
    fill(2);
    const QString out = m_dir.filePath(QStringLiteral("backup.sqlite"));
    ASSERT_TRUE(backupDatabase(m_connection, out).has_value());
    m_connection = Connection();
    closeConnection(m_connectionName);
    const QString target = m_dir.filePath(QStringLiteral("restored.sqlite"));
    const Actor admin{std::nullopt, QStringLiteral("system:cli"), Role::Administrator};
    auto restored = restoreDatabase(out, target, false, nullptr, admin);
    ASSERT_TRUE(restored.has_value()) << restored.error().message();
    EXPECT_FALSE(QFile::exists(target + QStringLiteral(".restore-partial")));
    auto c = openRecords(target, QStringLiteral("backup_audited"));
    ASSERT_TRUE(c.has_value()) << c.error().message();
    auto audit = AuditLogRepository(*c).recent(1, QStringLiteral("database"));
    ASSERT_TRUE(audit.has_value() && !audit->empty());
    EXPECT_EQ(audit->front().action, QStringLiteral("restore"));
    EXPECT_EQ(audit->front().actor, QStringLiteral("system:cli"));
    EXPECT_TRUE(audit->front().afterJson.contains(QStringLiteral("backup.sqlite")))
        << audit->front().afterJson.toStdString();
    *c = Connection();
    closeConnection(QStringLiteral("backup_audited"));
    auto reopened = openRecords(m_location, m_connectionName);
    ASSERT_TRUE(reopened.has_value());
    m_connection = *reopened;
}

INSTANTIATE_TEST_SUITE_P(Backends, Backup, ::testing::Values(TestBackend::Sqlite), backendName);

TEST(BackupPostgres, IsLeftToTheServer) {
    // No server needed: the backend is decided before any SQL.
    Connection pg(QStringLiteral("unused"), Backend::Postgres, QStringLiteral("postgresql://h/db"),
                  false);
    auto result = backupDatabase(pg, QStringLiteral("/tmp/never-written.sqlite"));
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().detail.find("pg_dump"), std::string::npos);
}

} // namespace
} // namespace neurohand::db::test
