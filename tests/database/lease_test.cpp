// SPDX-License-Identifier: GPL-3.0-or-later
// The session lease: one live session per database; a second program (a real second process,
// session_holder.cpp) leaves a live session alone; only a stale lease is recovered.
#include "records_fixture.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>

#include <QCoreApplication>
#include <QProcess>
#include <QSqlError>
#include <QSqlQuery>

namespace neurohand::db::test {
namespace {

const Actor kActor = Actor::system(QStringLiteral("test"));
/// A renewal time far older than kLeaseStaleAfter: what a crashed holder leaves behind.
const QString kLongAgo = QStringLiteral("2000-01-01T00:00:00.000Z");

class Leases : public RecordsTest {
protected:
    void SetUp() override {
        RecordsTest::SetUp();
        if (IsSkipped() || HasFatalFailure()) {
            return;
        }
        auto patient =
            PatientRepository(m_connection).create(kActor, samplePatient(QStringLiteral("P-L")));
        ASSERT_TRUE(patient.has_value()) << patient.error().message();
        patientId = patient->id;
    }

    [[nodiscard]] SessionStart startOf(const QString& holder = {}) const {
        SessionStart s;
        s.patientId = patientId;
        s.eegDevice = QStringLiteral("simulated");
        s.leaseHolder = holder;
        return s;
    }

    /// Sets the lease of `sessionId` back in time, as if its holder had stopped renewing.
    void ageLease(RowId sessionId) {
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(
            q.prepare(QStringLiteral("UPDATE sessions SET lease_renewed_at = ? WHERE id = ?")));
        q.addBindValue(kLongAgo);
        q.addBindValue(static_cast<qlonglong>(sessionId));
        ASSERT_TRUE(q.exec()) << q.lastError().text().toStdString();
        ASSERT_EQ(q.numRowsAffected(), 1);
    }

    [[nodiscard]] SessionStatus statusOf(RowId sessionId) const {
        auto s = SessionRepository(m_connection).find(sessionId);
        return s && *s ? (*s)->status : SessionStatus::Completed;
    }

    RowId patientId = 0;
};

/// One line from the helper process (waits for it; empty when the helper died or timed out).
QString readLine(QProcess& process) {
    while (!process.canReadLine()) {
        if (!process.waitForReadyRead(20000)) {
            return {};
        }
    }
    return QString::fromUtf8(process.readLine()).trimmed();
}

QString ask(QProcess& process, const QByteArray& command) {
    process.write(command + '\n');
    return readLine(process);
}

TEST_P(Leases, BeginTakesALeaseUnderTheGivenHolderAtServerTime) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(kActor, startOf(QStringLiteral("station-a:1:feed")));
    ASSERT_TRUE(session.has_value()) << session.error().message();
    EXPECT_EQ(session->start.leaseHolder, QStringLiteral("station-a:1:feed"));
    const auto read = repo.find(session->id).value().value();
    EXPECT_EQ(read.start.leaseHolder, QStringLiteral("station-a:1:feed"));
    ASSERT_TRUE(read.leaseRenewedAt.isValid());
    // Server time (PostgreSQL's clock) and this machine's clock agree here within seconds.
    EXPECT_LT(std::abs(read.leaseRenewedAt.secsTo(QDateTime::currentDateTimeUtc())), 5);

    auto live = repo.liveSession();
    ASSERT_TRUE(live.has_value()) << live.error().message();
    ASSERT_TRUE(live->has_value());
    EXPECT_EQ((*live)->sessionId, session->id);
    EXPECT_EQ((*live)->patientId, patientId);
    EXPECT_EQ((*live)->station, QStringLiteral("station-a"));
    EXPECT_EQ((*live)->holder, QStringLiteral("station-a:1:feed"));

    // Without a holder, begin makes one naming the station and this process.
    ASSERT_TRUE(repo.finish(kActor, session->id, SessionStatus::Completed).has_value());
    EXPECT_FALSE(repo.liveSession().value().has_value());
    auto second = repo.begin(kActor, startOf());
    ASSERT_TRUE(second.has_value()) << second.error().message();
    EXPECT_TRUE(second->start.leaseHolder.startsWith(
        QStringLiteral("station-a:%1:").arg(QCoreApplication::applicationPid())))
        << second->start.leaseHolder.toStdString();
    EXPECT_NE(makeLeaseHolder(QStringLiteral("x")), makeLeaseHolder(QStringLiteral("x")));
}

TEST_P(Leases, BeginWhileAnotherLeaseIsLiveFailsNamingTheStation) {
    auto other = openSecond(QStringLiteral(":b"));
    ASSERT_TRUE(other.has_value()) << other.error().message();
    SessionRepository here(m_connection, QStringLiteral("station-a"));
    SessionRepository there(*other, QStringLiteral("station-b"));
    auto first = there.begin(kActor, startOf(QStringLiteral("station-b:77:abc")));
    ASSERT_TRUE(first.has_value()) << first.error().message();
    const auto sessionsBefore = count(QStringLiteral("sessions"));
    const auto auditBefore = count(QStringLiteral("audit_log"));

    auto refused = here.begin(kActor, startOf());
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::Database);
    EXPECT_NE(refused.error().detail.find("another session is live"), std::string::npos)
        << refused.error().detail;
    EXPECT_NE(refused.error().detail.find("station station-b (lease holder station-b:77:abc"),
              std::string::npos)
        << refused.error().detail;
    EXPECT_EQ(count(QStringLiteral("sessions")), sessionsBefore);
    EXPECT_EQ(count(QStringLiteral("audit_log")), auditBefore);

    // Once the other session is finished, this station may begin.
    ASSERT_TRUE(there.finish(kActor, first->id, SessionStatus::Completed).has_value());
    auto now = here.begin(kActor, startOf());
    EXPECT_TRUE(now.has_value()) << now.error().message();
    *other = Connection();
    closeConnection(m_connectionName + QStringLiteral(":b"));
}

TEST_P(Leases, SecondProgramLeavesALiveSessionAloneAndTheFirstKeepsRecording) {
    // The first program: a real second process holding a live session.
    QProcess holder;
    holder.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    holder.start(QStringLiteral(NEUROHAND_SESSION_HOLDER_PATH),
                 {m_location, QString::number(patientId), QStringLiteral("station-first")});
    ASSERT_TRUE(holder.waitForStarted(10000));
    const QStringList started = readLine(holder).split(QLatin1Char(' '));
    ASSERT_EQ(started.size(), 3) << started.join(QLatin1Char(' ')).toStdString();
    ASSERT_EQ(started[0], QStringLiteral("session"));
    const RowId sessionId = started[1].toLongLong();
    const QString holderId = started[2];
    EXPECT_TRUE(holderId.startsWith(QStringLiteral("station-first:%1:").arg(holder.processId())));

    // The second program starts on the same station and on another one: both recover crashed
    // sessions at start, and neither touches the live one.
    for (const auto* station : {"station-first", "station-second"}) {
        SessionRepository second(m_connection, QString::fromLatin1(station));
        auto marked = second.markInterrupted(Actor::system(QStringLiteral("gui")));
        ASSERT_TRUE(marked.has_value()) << marked.error().message();
        EXPECT_EQ(*marked, 0) << station;
        EXPECT_EQ(statusOf(sessionId), SessionStatus::Running);
        auto live = second.liveSession();
        ASSERT_TRUE(live.has_value() && live->has_value());
        EXPECT_EQ((*live)->sessionId, sessionId);
        EXPECT_EQ((*live)->station, QStringLiteral("station-first"));
        EXPECT_EQ((*live)->holder, holderId);
        auto refused = second.begin(kActor, startOf());
        ASSERT_FALSE(refused.has_value());
        EXPECT_NE(refused.error().detail.find("station station-first"), std::string::npos)
            << refused.error().detail;
    }

    // A headless demo on the same records is refused before it writes anything: no demo
    // patient appears in the clinic's patient list.
    const auto patientsBefore = count(QStringLiteral("patients"));
    QProcess demo;
    demo.setProcessChannelMode(QProcess::MergedChannels);
    demo.start(QStringLiteral(NEUROHAND_CLI_PATH),
               {QStringLiteral("demo"), QStringLiteral("--trials"), QStringLiteral("2"),
                QStringLiteral("--db"), m_location});
    ASSERT_TRUE(demo.waitForFinished(60000));
    const QString demoOut = QString::fromUtf8(demo.readAll());
    EXPECT_EQ(demo.exitCode(), 1) << demoOut.toStdString();
    EXPECT_TRUE(demoOut.contains(QStringLiteral("session did not start: another session is live")))
        << demoOut.toStdString();
    EXPECT_EQ(count(QStringLiteral("patients")), patientsBefore);
    EXPECT_EQ(statusOf(sessionId), SessionStatus::Running);

    // The first program still records and renews.
    EXPECT_TRUE(ask(holder, "trial 0").startsWith(QStringLiteral("trial ok ")));
    EXPECT_EQ(ask(holder, "renew"), QStringLiteral("renew ok"));
    EXPECT_TRUE(ask(holder, "trial 1").startsWith(QStringLiteral("trial ok ")));
    EXPECT_EQ(ask(holder, "finish"), QStringLiteral("finish ok"));
    holder.closeWriteChannel();
    ASSERT_TRUE(holder.waitForFinished(10000));
    EXPECT_EQ(holder.exitCode(), 0);
    EXPECT_EQ(statusOf(sessionId), SessionStatus::Completed);
    EXPECT_EQ(SessionRepository(m_connection).trialsOf(sessionId).value().size(), 2u);
}

TEST_P(Leases, StaleLeaseIsRecoveredAsInterruptedAndItsHolderIsTold) {
    QProcess holder;
    holder.setProcessChannelMode(QProcess::ForwardedErrorChannel);
    holder.start(QStringLiteral(NEUROHAND_SESSION_HOLDER_PATH),
                 {m_location, QString::number(patientId), QStringLiteral("station-first")});
    ASSERT_TRUE(holder.waitForStarted(10000));
    const QStringList started = readLine(holder).split(QLatin1Char(' '));
    ASSERT_EQ(started.size(), 3) << started.join(QLatin1Char(' ')).toStdString();
    const RowId sessionId = started[1].toLongLong();
    ASSERT_TRUE(ask(holder, "trial 0").startsWith(QStringLiteral("trial ok ")));
    ageLease(sessionId); // the holder "hung" longer than kLeaseStaleAfter

    SessionRepository recovery(m_connection, QStringLiteral("station-second"));
    EXPECT_FALSE(recovery.liveSession().value().has_value());
    auto marked = recovery.markInterrupted(Actor::system(QStringLiteral("gui")));
    ASSERT_TRUE(marked.has_value()) << marked.error().message();
    EXPECT_EQ(*marked, 1);
    EXPECT_EQ(statusOf(sessionId), SessionStatus::Interrupted);
    auto audit = AuditLogRepository(m_connection).recent(1, QStringLiteral("sessions"));
    ASSERT_TRUE(audit.has_value() && !audit->empty());
    EXPECT_EQ(audit->front().action, QStringLiteral("interrupted"));
    EXPECT_TRUE(audit->front().afterJson.contains(QStringLiteral("station-second")));

    // The old holder learns it lost the session, and its trials are refused with a reason.
    const QString renew = ask(holder, "renew");
    EXPECT_TRUE(renew.startsWith(QStringLiteral("renew error "))) << renew.toStdString();
    EXPECT_TRUE(renew.contains(QStringLiteral("lease was ended by system:gui on station "
                                              "station-second (the session is interrupted)")))
        << renew.toStdString();
    const QString trial = ask(holder, "trial 1");
    EXPECT_TRUE(trial.contains(QStringLiteral("interrupted, not running"))) << trial.toStdString();
    holder.closeWriteChannel();
    ASSERT_TRUE(holder.waitForFinished(10000));
    EXPECT_EQ(SessionRepository(m_connection).trialsOf(sessionId).value().size(), 1u);
}

TEST_P(Leases, StaleLeaseDoesNotBlockBeginWhichRecoversItAndRenewAfterTakeoverFails) {
    SessionRepository crashed(m_connection, QStringLiteral("station-a"));
    auto old = crashed.begin(kActor, startOf(QStringLiteral("station-a:1:old")));
    ASSERT_TRUE(old.has_value()) << old.error().message();
    ageLease(old->id);

    auto other = openSecond(QStringLiteral(":b"));
    ASSERT_TRUE(other.has_value()) << other.error().message();
    SessionRepository next(*other, QStringLiteral("station-b"));
    auto fresh = next.begin(kActor, startOf(QStringLiteral("station-b:2:new")));
    ASSERT_TRUE(fresh.has_value()) << fresh.error().message();
    // The new session's start recovered the crashed one (a program restarted while its killed
    // session's lease was live found nothing to recover at its own start): never two running.
    EXPECT_EQ(statusOf(old->id), SessionStatus::Interrupted);
    EXPECT_EQ(statusOf(fresh->id), SessionStatus::Running);
    ASSERT_EQ(SessionRepository(m_connection).liveSession().value().value().sessionId, fresh->id);
    auto marked = next.markInterrupted(Actor::system(QStringLiteral("gui")));
    ASSERT_TRUE(marked.has_value()) << marked.error().message();
    EXPECT_EQ(*marked, 0);

    // The old holder wakes up: its session is over, and it is told so.
    auto renewed = crashed.renewLease(old->id, QStringLiteral("station-a:1:old"));
    ASSERT_FALSE(renewed.has_value());
    EXPECT_EQ(renewed.error().code, ErrorCode::Safety);
    EXPECT_NE(renewed.error().detail.find("the session's lease was ended by"), std::string::npos)
        << renewed.error().detail;
    // Another holder's renewal of the live session is refused, naming the holder.
    auto foreign = crashed.renewLease(fresh->id, QStringLiteral("station-a:1:old"));
    ASSERT_FALSE(foreign.has_value());
    EXPECT_NE(foreign.error().detail.find("taken over by station-b:2:new (station station-b)"),
              std::string::npos)
        << foreign.error().detail;
    EXPECT_TRUE(next.renewLease(fresh->id, QStringLiteral("station-b:2:new")).has_value());
    EXPECT_EQ(crashed.renewLease(987654, QStringLiteral("x")).error().code,
              ErrorCode::InvalidInput);
    *other = Connection();
    closeConnection(m_connectionName + QStringLiteral(":b"));
}

TEST_P(Leases, RenewalKeepsAnAgedLeaseLive) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(kActor, startOf(QStringLiteral("station-a:1:t")));
    ASSERT_TRUE(session.has_value());
    ageLease(session->id);
    ASSERT_TRUE(repo.renewLease(session->id, QStringLiteral("station-a:1:t")).has_value());
    EXPECT_EQ(repo.markInterrupted(kActor).value_or(-1), 0);
    EXPECT_EQ(statusOf(session->id), SessionStatus::Running);
    ASSERT_TRUE(repo.liveSession().value().has_value());
}

TEST_P(Leases, RunningSessionsWithoutALeaseAreRecoveredOnlyByTheirStation) {
    // Rows as schema version 4 left them: running, no lease.
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto mine = repo.begin(kActor, startOf());
    ASSERT_TRUE(mine.has_value());
    ASSERT_TRUE(repo.finish(kActor, mine->id, SessionStatus::Completed).has_value());
    SessionRepository b(m_connection, QStringLiteral("station-b"));
    auto theirs = b.begin(kActor, startOf());
    ASSERT_TRUE(theirs.has_value());
    {
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(q.exec(QStringLiteral("UPDATE sessions SET status = 'running', lease_holder = "
                                          "NULL, lease_renewed_at = NULL")))
            << q.lastError().text().toStdString();
    }
    EXPECT_FALSE(repo.liveSession().value().has_value());
    EXPECT_EQ(repo.markInterrupted(kActor).value_or(-1), 1);
    EXPECT_EQ(statusOf(mine->id), SessionStatus::Interrupted);
    EXPECT_EQ(statusOf(theirs->id), SessionStatus::Running);
    EXPECT_EQ(b.markInterrupted(kActor).value_or(-1), 1);
    EXPECT_EQ(statusOf(theirs->id), SessionStatus::Interrupted);
}

TEST_P(Leases, RecorderRenewsItsLeaseAndNamesItsHolder) {
    auto worker = DatabaseWorker::start(m_location, {}, QStringLiteral("station-w"));
    ASSERT_TRUE(worker.has_value()) << worker.error().message();
    SessionRecorder recorder(**worker, Actor::system(QStringLiteral("demo")));
    EXPECT_TRUE(recorder.leaseHolder().startsWith(QStringLiteral("station-w:")));
    auto early = recorder.renewLease(); // queued before begin: refused with begin's reason
    auto begun = recorder.begin(startOf());
    auto renewed = recorder.renewLease();
    EXPECT_FALSE(early.get().has_value());
    auto session = begun.get();
    ASSERT_TRUE(session.has_value()) << session.error().message();
    EXPECT_EQ(session->start.leaseHolder, recorder.leaseHolder());
    EXPECT_TRUE(renewed.get().has_value());
    ageLease(session->id);
    ASSERT_TRUE(recorder.renewLease().get().has_value());
    auto live = SessionRepository(m_connection).liveSession();
    ASSERT_TRUE(live.has_value() && live->has_value());
    EXPECT_EQ((*live)->holder, recorder.leaseHolder());
    EXPECT_TRUE(recorder.finish().get().has_value());
    auto after = recorder.renewLease().get();
    ASSERT_FALSE(after.has_value());
    EXPECT_NE(after.error().detail.find("the session is completed"), std::string::npos)
        << after.error().detail;
}

INSTANTIATE_TEST_SUITE_P(Backends, Leases,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
