// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/repositories.h>

#include <QFile>
#include <QJsonObject>
#include <QSqlQuery>

namespace neurohand::db::test {
namespace {

class Sessions : public RecordsTest {
protected:
    void SetUp() override {
        RecordsTest::SetUp();
        if (IsSkipped() || HasFatalFailure()) {
            return;
        }
        auto patient =
            PatientRepository(m_connection).create(actor, samplePatient(QStringLiteral("P-100")));
        ASSERT_TRUE(patient.has_value()) << patient.error().message();
        patientId = patient->id;
    }

    SessionStart startOf(SessionMode mode = SessionMode::Active) const {
        SessionStart s;
        s.patientId = patientId;
        s.mode = mode;
        s.eegDevice = QStringLiteral("simulated");
        s.exoDevice = QStringLiteral("serial:/dev/ttyACM0");
        s.modelBundleHash = QStringLiteral("ab12cd34");
        s.startedAt = QDateTime(QDate(2026, 12, 1), QTime(9, 0, 0), QTimeZone::utc());
        return s;
    }

    Actor actor = Actor::system(QStringLiteral("test"));
    RowId patientId = 0;
};

TrialRecord sampleTrial(RowId session, int index) {
    TrialRecord t;
    t.sessionId = session;
    t.index = index;
    t.cue = Intent::Move;
    t.onsetAt = QDateTime(QDate(2026, 12, 1), QTime(9, 1, index), QTimeZone::utc());
    t.onsetSec = 60.0 + index;
    t.decoded = Intent::Rest;
    t.probabilityMean = 0.375;
    t.probabilityMin = 0.125;
    t.probabilityMax = 0.625;
    t.windows = 4;
    t.latencyMs = 212.5;
    t.correct = false;
    t.gateReasons = {QStringLiteral("artifact"), QStringLiteral("contact")};
    return t;
}

TEST_P(Sessions, AReplacedOrMovedRecordsFileRefusesEveryWriteInsteadOfLosingIt) {
    if (GetParam() != TestBackend::Sqlite) {
        GTEST_SKIP() << "a file of its own only on SQLite";
    }
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf());
    ASSERT_TRUE(session.has_value()) << session.error().message();
    ASSERT_TRUE(repo.addTrial(actor, sampleTrial(session->id, 0)).has_value());
    // Another program moves the live file away and puts another in its place.
    const QString path = m_dir.filePath(QStringLiteral("records.sqlite"));
    const QString aside = m_dir.filePath(QStringLiteral("moved.sqlite"));
    ASSERT_TRUE(QFile::rename(path, aside));
    ASSERT_TRUE(QFile::copy(aside, path));
    auto lost = repo.addTrial(actor, sampleTrial(session->id, 1));
    ASSERT_FALSE(lost.has_value()) << "a trial was reported stored in a file that is gone";
    EXPECT_EQ(lost.error().code, ErrorCode::Database);
    EXPECT_NE(lost.error().detail.find("moved, replaced or deleted"), std::string::npos)
        << lost.error().detail;
    EXPECT_FALSE(repo.renewLease(session->id, session->start.leaseHolder).has_value());
    // The file at the path holds only what was stored before.
    auto reopened = openRecords(path, QStringLiteral("test:reopened"), options());
    ASSERT_TRUE(reopened.has_value()) << reopened.error().message();
    auto trials = SessionRepository(*reopened, QStringLiteral("station-b")).trialsOf(session->id);
    ASSERT_TRUE(trials.has_value());
    EXPECT_EQ(trials->size(), 1U);
}

TEST_P(Sessions, TrialRoundTripKeepsEveryField) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf());
    ASSERT_TRUE(session.has_value()) << session.error().message();
    EXPECT_EQ(session->status, SessionStatus::Running);
    auto stored = repo.addTrial(actor, sampleTrial(session->id, 0));
    ASSERT_TRUE(stored.has_value()) << stored.error().message();
    auto trials = repo.trialsOf(session->id);
    ASSERT_TRUE(trials.has_value());
    ASSERT_EQ(trials->size(), 1u);
    const auto& t = trials->front();
    EXPECT_EQ(t.id, stored->id);
    EXPECT_EQ(t.cue, Intent::Move);
    EXPECT_EQ(t.decoded, Intent::Rest);
    EXPECT_EQ(t.onsetAt, QDateTime(QDate(2026, 12, 1), QTime(9, 1, 0), QTimeZone::utc()));
    EXPECT_DOUBLE_EQ(t.onsetSec, 60.0);
    EXPECT_DOUBLE_EQ(t.probabilityMean, 0.375);
    EXPECT_DOUBLE_EQ(t.probabilityMin, 0.125);
    EXPECT_DOUBLE_EQ(t.probabilityMax, 0.625);
    EXPECT_EQ(t.windows, 4);
    EXPECT_DOUBLE_EQ(t.latencyMs, 212.5);
    ASSERT_TRUE(t.correct.has_value());
    EXPECT_FALSE(*t.correct);
    EXPECT_EQ(t.gateReasons, (QStringList{QStringLiteral("artifact"), QStringLiteral("contact")}));

    auto read = repo.find(session->id);
    ASSERT_TRUE(read.has_value() && read->has_value());
    EXPECT_EQ((*read)->start.modelBundleHash, QStringLiteral("ab12cd34"));
    EXPECT_EQ((*read)->start.exoDevice, QStringLiteral("serial:/dev/ttyACM0"));
    EXPECT_EQ((*read)->station, QStringLiteral("station-a"));
    EXPECT_EQ((*read)->start.startedAt, startOf().startedAt);
}

TEST_P(Sessions, DuplicateTrialIndexAndBadValuesAreRefused) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf());
    ASSERT_TRUE(session.has_value());
    ASSERT_TRUE(repo.addTrial(actor, sampleTrial(session->id, 3)).has_value());
    auto again = repo.addTrial(actor, sampleTrial(session->id, 3));
    ASSERT_FALSE(again.has_value());
    EXPECT_EQ(again.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(again.error().detail.find("already stored"), std::string::npos);
    auto bad = sampleTrial(session->id, 4);
    bad.probabilityMax = 1.5;
    EXPECT_EQ(repo.addTrial(actor, bad).error().code, ErrorCode::InvalidInput);
    bad = sampleTrial(session->id, 4);
    bad.cue = Intent::None;
    EXPECT_EQ(repo.addTrial(actor, bad).error().code, ErrorCode::InvalidInput);
    EXPECT_EQ(count(QStringLiteral("trials")), 1);
}

TEST_P(Sessions, FinishedSessionTakesNoMoreTrials) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf());
    ASSERT_TRUE(session.has_value());
    auto finished = repo.finish(actor, session->id, SessionStatus::Completed,
                                QDateTime(QDate(2026, 12, 1), QTime(9, 30, 0), QTimeZone::utc()));
    ASSERT_TRUE(finished.has_value()) << finished.error().message();
    EXPECT_EQ(finished->status, SessionStatus::Completed);
    auto late = repo.addTrial(actor, sampleTrial(session->id, 0));
    ASSERT_FALSE(late.has_value());
    EXPECT_NE(late.error().detail.find("completed, not running"), std::string::npos);
    EXPECT_FALSE(repo.finish(actor, session->id, SessionStatus::Completed).has_value());
    EXPECT_EQ(repo.find(session->id).value()->endedAt,
              QDateTime(QDate(2026, 12, 1), QTime(9, 30, 0), QTimeZone::utc()));
}

TEST_P(Sessions, WhyAnInterruptedSessionEndedIsKeptAndACompletedOneHasNoCause) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    for (const SessionEndCause cause :
         {SessionEndCause::Therapist, SessionEndCause::Stop, SessionEndCause::Fault,
          SessionEndCause::ProgramClosed, SessionEndCause::Unknown}) {
        auto session = repo.begin(actor, startOf());
        ASSERT_TRUE(session.has_value()) << session.error().message();
        // A completed session cannot carry a cause of interruption.
        auto refused = repo.finish(actor, session->id, SessionStatus::Completed, {},
                                   SessionEndCause::Therapist);
        ASSERT_FALSE(refused.has_value());
        auto ended = repo.finish(actor, session->id, SessionStatus::Interrupted, {}, cause);
        ASSERT_TRUE(ended.has_value()) << ended.error().message();
        EXPECT_EQ(ended->endCause, cause);
        const auto stored = repo.find(session->id);
        ASSERT_TRUE(stored.has_value() && stored->has_value());
        EXPECT_EQ((*stored)->endCause, cause) << toDbString(cause).toStdString();
        EXPECT_EQ((*stored)->status, SessionStatus::Interrupted);
    }
    auto done = repo.begin(actor, startOf());
    ASSERT_TRUE(done.has_value());
    ASSERT_TRUE(repo.finish(actor, done->id, SessionStatus::Completed).has_value());
    EXPECT_EQ(repo.find(done->id).value()->endCause, SessionEndCause::Unknown);
    // The column refuses a cause it does not know, whatever writes it.
    QSqlQuery q(m_connection.sql());
    EXPECT_FALSE(q.exec(
        QStringLiteral("UPDATE sessions SET end_cause = 'tired' WHERE id = %1").arg(done->id)));
}

TEST_P(Sessions, RunningSessionsWithAStaleLeaseAreMarkedInterrupted) {
    SessionRepository here(m_connection, QStringLiteral("station-a"));
    auto done = here.begin(actor, startOf());
    ASSERT_TRUE(done.has_value()) << done.error().message();
    ASSERT_TRUE(here.finish(actor, done->id, SessionStatus::Completed).has_value());
    auto mine = here.begin(actor, startOf());
    ASSERT_TRUE(mine.has_value()) << mine.error().message();
    ASSERT_TRUE(here.addTrial(actor, sampleTrial(mine->id, 0)).has_value());
    ASSERT_TRUE(here.addTrial(actor, sampleTrial(mine->id, 7)).has_value());
    EXPECT_EQ(here.markInterrupted(actor).value_or(-1), 0); // its lease is live
    {
        // The program holding it crashed long ago: the lease is stale.
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(q.exec(
            QStringLiteral("UPDATE sessions SET lease_renewed_at = '2000-01-01T00:00:00.000Z'")));
    }

    auto marked = here.markInterrupted(actor);
    ASSERT_TRUE(marked.has_value()) << marked.error().message();
    EXPECT_EQ(*marked, 1);
    const auto after = here.find(mine->id).value().value();
    EXPECT_EQ(after.status, SessionStatus::Interrupted);
    EXPECT_EQ(after.endedAt, sampleTrial(mine->id, 7).onsetAt); // the last stored trial
    EXPECT_EQ(here.find(done->id).value()->status, SessionStatus::Completed);
    EXPECT_EQ(here.markInterrupted(actor).value_or(-1), 0);
    auto audit = AuditLogRepository(m_connection).recent(1, QStringLiteral("sessions"));
    ASSERT_TRUE(audit.has_value() && !audit->empty());
    EXPECT_EQ(audit->front().action, QStringLiteral("interrupted"));
}

TEST_P(Sessions, AnInterruptedSessionEndsWhenItWasLastKnownToRunNotAtItsLastTrial) {
    // The program kept renewing its lease for minutes after its last trial (its final write
    // failed, then it stopped): the end is the last renewal, the last sign of life.
    SessionRepository here(m_connection, QStringLiteral("station-a"));
    auto session = here.begin(actor, startOf());
    ASSERT_TRUE(session.has_value()) << session.error().message();
    ASSERT_TRUE(here.addTrial(actor, sampleTrial(session->id, 7)).has_value()); // 09:01:07
    {
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(q.exec(
            QStringLiteral("UPDATE sessions SET lease_renewed_at = '2026-12-01T09:05:30.000Z'")));
    }
    ASSERT_EQ(here.markInterrupted(actor).value_or(-1), 1);
    const auto after = here.find(session->id).value().value();
    EXPECT_EQ(after.status, SessionStatus::Interrupted);
    EXPECT_EQ(after.endedAt, QDateTime(QDate(2026, 12, 1), QTime(9, 5, 30), QTimeZone::utc()));
}

TEST_P(Sessions, CalibrationsAndExoskeletonEventsRoundTrip) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf(SessionMode::Calibration));
    ASSERT_TRUE(session.has_value());
    CalibrationRecord c;
    c.sessionId = session->id;
    c.trials = 40;
    c.accuracy = 0.75;
    c.accuracyCiLow = 0.6;
    c.accuracyCiHigh = 0.86;
    c.icaComponentsRemoved = {0, 3};
    c.accepted = true;
    ASSERT_TRUE(repo.addCalibration(actor, c).has_value());
    c.accuracyCiLow = 0.8; // above the accuracy: refused
    EXPECT_EQ(repo.addCalibration(actor, c).error().code, ErrorCode::InvalidInput);
    auto trial = repo.addTrial(actor, sampleTrial(session->id, 0));
    ASSERT_TRUE(trial.has_value());
    ExoEvent e;
    e.sessionId = session->id;
    e.trialId = trial->id;
    e.kind = QStringLiteral("close");
    e.detail = QStringLiteral("all fingers 80%");
    ASSERT_TRUE(repo.addExoEvent(actor, e).has_value());
    auto calibrations = repo.calibrationsOf(session->id);
    ASSERT_TRUE(calibrations.has_value());
    ASSERT_EQ(calibrations->size(), 1u);
    EXPECT_EQ(calibrations->front().trials, 40);
    EXPECT_DOUBLE_EQ(calibrations->front().accuracyCiHigh, 0.86);
    EXPECT_EQ(calibrations->front().icaComponentsRemoved, (std::vector<int>{0, 3}));
    EXPECT_TRUE(calibrations->front().accepted);
    auto events = repo.exoEventsOf(session->id);
    ASSERT_TRUE(events.has_value());
    ASSERT_EQ(events->size(), 1u);
    EXPECT_EQ(events->front().kind, QStringLiteral("close"));
    EXPECT_EQ(events->front().trialId, trial->id);
}

TEST_P(Sessions, AcceptedCalibrationsOfAPatientNewestFirstWithTheirBundles) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto first = repo.begin(actor, startOf(SessionMode::Calibration));
    ASSERT_TRUE(first.has_value());
    ASSERT_TRUE(repo.finish(actor, first->id, SessionStatus::Completed).has_value());
    auto second = repo.begin(actor, startOf(SessionMode::Calibration));
    ASSERT_TRUE(second.has_value());
    CalibrationRecord c;
    c.trials = 20;
    c.accuracy = 0.7;
    c.accuracyCiLow = 0.5;
    c.accuracyCiHigh = 0.85;
    c.baseAccuracy = 0.5;
    c.baseAccuracyCiLow = 0.35;
    c.baseAccuracyCiHigh = 0.65;
    c.accepted = true;
    c.sessionId = first->id;
    c.createdAt = QDateTime(QDate(2026, 12, 1), QTime(10, 0), Qt::UTC);
    c.bundlePath = QStringLiteral("/data/models/P-1/older");
    c.decoder = QStringLiteral("base");
    ASSERT_TRUE(repo.addCalibration(actor, c).has_value());
    c.sessionId = second->id;
    c.decoder = QStringLiteral("mdm");
    c.createdAt = QDateTime(QDate(2026, 12, 8), QTime(10, 0), Qt::UTC);
    c.bundlePath = QStringLiteral("/data/models/P-1/newer");
    // The fingerprint of the bundle's model.json: 64 lower-case hex digits or nothing.
    c.bundleHash = QString(63, QLatin1Char('a')); // one digit too few
    EXPECT_EQ(repo.addCalibration(actor, c).error().code, ErrorCode::InvalidInput);
    c.bundleHash = QString(64, QLatin1Char('A')); // upper case: not how it is written
    EXPECT_EQ(repo.addCalibration(actor, c).error().code, ErrorCode::InvalidInput);
    c.bundleHash = QStringLiteral("0123456789abcdef").repeated(4);
    ASSERT_TRUE(repo.addCalibration(actor, c).has_value());
    c.bundleHash.clear();
    c.accepted = false; // rejected: never offered for roll-back
    c.bundlePath = QStringLiteral("/data/models/P-1/rejected");
    ASSERT_TRUE(repo.addCalibration(actor, c).has_value());
    c.decoder = QString(65, QLatin1Char('x')); // longer than a decoder name can be: refused
    EXPECT_EQ(repo.addCalibration(actor, c).error().code, ErrorCode::InvalidInput);
    c.decoder = QStringLiteral("mdm");
    c.baseAccuracyCiHigh = 1.5; // not a fraction: refused
    EXPECT_EQ(repo.addCalibration(actor, c).error().code, ErrorCode::InvalidInput);

    auto accepted = repo.acceptedCalibrationsOf(first->start.patientId);
    ASSERT_TRUE(accepted.has_value()) << accepted.error().message();
    ASSERT_EQ(accepted->size(), 2u);
    EXPECT_EQ(accepted->at(0).bundlePath, QStringLiteral("/data/models/P-1/newer"));
    EXPECT_EQ(accepted->at(1).bundlePath, QStringLiteral("/data/models/P-1/older"));
    EXPECT_DOUBLE_EQ(accepted->at(0).baseAccuracyCiLow, 0.35);
    EXPECT_EQ(accepted->at(0).decoder, QStringLiteral("mdm"));
    EXPECT_EQ(accepted->at(1).decoder, QStringLiteral("base"));
    EXPECT_EQ(accepted->at(0).bundleHash, QStringLiteral("0123456789abcdef").repeated(4));
    EXPECT_TRUE(accepted->at(1).bundleHash.isEmpty());
}

TEST_P(Sessions, SessionEventsGoToTheAuditLog) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    auto session = repo.begin(actor, startOf());
    ASSERT_TRUE(session.has_value());
    const QJsonObject detail{{QStringLiteral("reason"), QStringLiteral("gel drying, checked")},
                             {QStringLiteral("electrodes"), QStringLiteral("F3,T7")}};
    ASSERT_TRUE(repo.logSessionEvent(actor, session->id, QStringLiteral("contact-override"), detail)
                    .has_value());
    EXPECT_FALSE(repo.logSessionEvent(actor, session->id, QString(), detail).has_value());
    auto audit = AuditLogRepository(m_connection).recent(1, QStringLiteral("sessions"));
    ASSERT_TRUE(audit.has_value() && !audit->empty());
    EXPECT_EQ(audit->front().action, QStringLiteral("contact-override"));
    EXPECT_EQ(audit->front().entityId, session->id);
    EXPECT_TRUE(audit->front().afterJson.contains(QStringLiteral("gel drying, checked")));
}

TEST_P(Sessions, StationEventsGoToTheAuditLog) {
    AuditLogRepository audit(m_connection);
    const QJsonObject detail{{QStringLiteral("source"), QStringLiteral("epoc-hid:SN1")},
                             {QStringLiteral("exo"), QStringLiteral("/dev/ttyACM0")}};
    ASSERT_TRUE(
        audit.record(actor, QStringLiteral("station-setup"), QStringLiteral("station"), detail)
            .has_value());
    EXPECT_EQ(audit.record(actor, QString(), QStringLiteral("station"), detail).error().code,
              ErrorCode::InvalidInput);
    auto rows = audit.recent(1, QStringLiteral("station"));
    ASSERT_TRUE(rows.has_value() && !rows->empty());
    EXPECT_EQ(rows->front().action, QStringLiteral("station-setup"));
    EXPECT_EQ(rows->front().actor, actor.name);
    EXPECT_TRUE(rows->front().afterJson.contains(QStringLiteral("/dev/ttyACM0")));
}

TEST_P(Sessions, SessionOfAnUnknownPatientIsRefused) {
    SessionRepository repo(m_connection, QStringLiteral("station-a"));
    SessionStart s = startOf();
    s.patientId = 987654;
    auto session = repo.begin(actor, s);
    ASSERT_FALSE(session.has_value());
    EXPECT_EQ(session.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(session.error().detail.find("no patient with id 987654"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Backends, Sessions,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
