// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/backup.h>
#include <neurohand/db/repositories.h>

#include <QFile>

namespace neurohand::db::test {
namespace {

const Actor kActor = Actor::system(QStringLiteral("test"));

class Backup : public RecordsTest {
protected:
    void fill(int trials) {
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
