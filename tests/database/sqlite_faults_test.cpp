// SPDX-License-Identifier: GPL-3.0-or-later
// Faults only SQLite has: a read-only file, a file locked by another program, a file that is not
// a database, and a writer killed in the middle of a session.
#include "records_fixture.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/schema.h>

#include <QFile>
#include <QProcess>

namespace neurohand::db::test {
namespace {

const Actor kActor = Actor::system(QStringLiteral("test"));

QByteArray fileHash(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return {};
    }
    return QCryptographicHash::hash(f.readAll(), QCryptographicHash::Sha256);
}

/// Creates records with one patient at `path` and closes them again.
void makeRecords(const QString& path, const QString& name) {
    auto c = openRecords(path, name);
    ASSERT_TRUE(c.has_value()) << c.error().message();
    ASSERT_TRUE(
        PatientRepository(*c).create(kActor, samplePatient(QStringLiteral("P-KEEP"))).has_value());
    *c = Connection();
    closeConnection(name);
}

TEST(SqliteFaults, ReadOnlyFileIsReadButNeverWritten) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("ro.sqlite"));
    makeRecords(path, QStringLiteral("ro_make"));
    ASSERT_TRUE(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::ReadGroup));
    const QByteArray before = fileHash(path);
    {
        auto c = openRecords(path, QStringLiteral("ro_open"));
        ASSERT_TRUE(c.has_value()) << c.error().message();
        EXPECT_TRUE(c->readOnly());
        PatientRepository repo(*c);
        auto list = repo.list();
        ASSERT_TRUE(list.has_value()) << list.error().message();
        ASSERT_EQ(list->size(), 1u);
        auto write = repo.create(kActor, samplePatient(QStringLiteral("P-NEW")));
        ASSERT_FALSE(write.has_value());
        EXPECT_EQ(write.error().code, ErrorCode::Database);
        EXPECT_NE(write.error().detail.find("read-only"), std::string::npos)
            << write.error().detail;
        EXPECT_NE(write.error().detail.find("ro.sqlite"), std::string::npos);
    }
    closeConnection(QStringLiteral("ro_open"));
    EXPECT_EQ(fileHash(path), before);
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

TEST(SqliteFaults, OutdatedReadOnlyFileIsNotMigrated) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("old.sqlite"));
    {
        auto c = openDatabase(path, QStringLiteral("old_make"));
        ASSERT_TRUE(c.has_value());
        ASSERT_TRUE(migrate(*c, 1).has_value());
    }
    closeConnection(QStringLiteral("old_make"));
    ASSERT_TRUE(QFile::setPermissions(path, QFileDevice::ReadOwner));
    auto c = openRecords(path, QStringLiteral("old_open"));
    ASSERT_FALSE(c.has_value());
    EXPECT_NE(c.error().detail.find("need an upgrade from schema version 1 to " +
                                    std::to_string(kSchemaVersion)),
              std::string::npos)
        << c.error().detail;
    QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner);
}

class LockedSqlite : public RecordsTest {
protected:
    OpenOptions options() const override {
        OpenOptions o;
        o.busyTimeoutMs = 100; // fail fast in the test; production waits 5 s
        return o;
    }
};

TEST_P(LockedSqlite, WriteWhileAnotherProgramHoldsTheLockFailsClearlyAndLosesNothing) {
    PatientRepository repo(m_connection);
    ASSERT_TRUE(repo.create(kActor, samplePatient(QStringLiteral("P-1"))).has_value());
    // Another program (its own connection) takes the write lock and keeps it.
    const QString otherName = m_connectionName + QStringLiteral(":other");
    {
        QSqlDatabase other = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), otherName);
        other.setDatabaseName(m_location);
        ASSERT_TRUE(other.open());
        QSqlQuery lock(other);
        ASSERT_TRUE(lock.exec(QStringLiteral("BEGIN IMMEDIATE")));
        auto blocked = repo.create(kActor, samplePatient(QStringLiteral("P-2")));
        ASSERT_FALSE(blocked.has_value());
        EXPECT_EQ(blocked.error().code, ErrorCode::Database);
        EXPECT_NE(blocked.error().detail.find("locked by another program"), std::string::npos)
            << blocked.error().detail;
        // Reading still works under WAL while the other writer holds its lock.
        EXPECT_EQ(repo.list().value().size(), 1u);
        ASSERT_TRUE(lock.exec(QStringLiteral("ROLLBACK")));
        other.close();
    }
    QSqlDatabase::removeDatabase(otherName);
    ASSERT_TRUE(repo.create(kActor, samplePatient(QStringLiteral("P-2"))).has_value());
    EXPECT_EQ(count(QStringLiteral("patients")), 2);
    EXPECT_EQ(integrityCheck(m_connection).value_or(QString()), QStringLiteral("ok"));
}

INSTANTIATE_TEST_SUITE_P(Backends, LockedSqlite, ::testing::Values(TestBackend::Sqlite),
                         backendName);

TEST(SqliteFaults, FileThatIsNotADatabaseIsRefusedUntouched) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("notes.txt"));
    {
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(QByteArray("these are a therapist's notes, not a database\n").repeated(100));
    }
    const QByteArray before = fileHash(path);
    auto c = openRecords(path, QStringLiteral("not_a_db"));
    ASSERT_FALSE(c.has_value());
    EXPECT_EQ(c.error().code, ErrorCode::Database);
    EXPECT_NE(c.error().detail.find("notes.txt"), std::string::npos) << c.error().detail;
    EXPECT_FALSE(QSqlDatabase::contains(QStringLiteral("not_a_db")));
    EXPECT_EQ(fileHash(path), before);
}

TEST(CrashSafety, KilledWriterLosesNoCommittedTrialAndTheSessionIsMarkedInterrupted) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("crash.sqlite"));
    QProcess writer;
    writer.setProcessChannelMode(QProcess::SeparateChannels);
    writer.start(QStringLiteral(NEUROHAND_CRASH_WRITER_PATH), {path});
    ASSERT_TRUE(writer.waitForStarted(10000));
    // Read committed ids until enough are in, then kill mid-stream (SIGKILL: no clean-up).
    QByteArray out;
    while (out.count("trial ") < 60 && writer.state() == QProcess::Running) {
        writer.waitForReadyRead(2000);
        out += writer.readAllStandardOutput();
    }
    ASSERT_EQ(writer.state(), QProcess::Running)
        << "the writer stopped by itself: " << writer.readAllStandardError().toStdString();
    writer.kill();
    ASSERT_TRUE(writer.waitForFinished(10000));
    out += writer.readAllStandardOutput();
    ASSERT_EQ(writer.exitStatus(), QProcess::CrashExit)
        << writer.readAllStandardError().toStdString();

    std::vector<long long> committed;
    long long sessionId = -1;
    // Only complete lines count: a line is written and flushed after its commit returned.
    const auto lines = out.left(out.lastIndexOf('\n') + 1).split('\n');
    for (const auto& line : lines) {
        if (line.startsWith("session ")) {
            sessionId = line.mid(8).toLongLong();
        } else if (line.startsWith("trial ")) {
            committed.push_back(line.mid(6).toLongLong());
        }
    }
    ASSERT_GT(sessionId, 0);
    ASSERT_GE(committed.size(), 60u);

    auto c = openRecords(path, QStringLiteral("crash_check"));
    ASSERT_TRUE(c.has_value()) << c.error().message();
    EXPECT_EQ(integrityCheck(*c).value_or(QString()), QStringLiteral("ok"));
    SessionRepository sessions(*c, QStringLiteral("crash-station"));
    auto trials = sessions.trialsOf(sessionId);
    ASSERT_TRUE(trials.has_value());
    std::set<long long> stored;
    for (const auto& t : *trials) {
        stored.insert(t.id);
    }
    for (long long id : committed) {
        EXPECT_TRUE(stored.contains(id)) << "committed trial " << id << " is missing";
    }
    // At most the one trial in flight when the kill came may be stored without a report.
    EXPECT_LE(stored.size(), committed.size() + 1);
    EXPECT_EQ(sessions.find(sessionId).value()->status, SessionStatus::Running);

    // The next start leaves the session alone while its lease is live (nothing tells a crash
    // from a busy writer), and marks it interrupted once the lease is stale.
    EXPECT_EQ(sessions.markInterrupted(Actor::system(QStringLiteral("startup"))).value_or(-1), 0);
    {
        QSqlQuery stale(c->sql());
        ASSERT_TRUE(stale.exec(
            QStringLiteral("UPDATE sessions SET lease_renewed_at = '2000-01-01T00:00:00.000Z'")));
    }
    auto marked = sessions.markInterrupted(Actor::system(QStringLiteral("startup")));
    ASSERT_TRUE(marked.has_value()) << marked.error().message();
    EXPECT_EQ(*marked, 1);
    EXPECT_EQ(sessions.find(sessionId).value()->status, SessionStatus::Interrupted);
    *c = Connection();
    closeConnection(QStringLiteral("crash_check"));
}

} // namespace
} // namespace neurohand::db::test
