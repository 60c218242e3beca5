// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QSqlError>
#include <QSqlQuery>
#include <QThread>

namespace neurohand::db::test {
namespace {

class Worker : public RecordsTest {};

TEST_P(Worker, RecorderWritesASessionOnTheWorkerThread) {
    auto patient =
        PatientRepository(m_connection)
            .create(Actor::system(QStringLiteral("test")), samplePatient(QStringLiteral("P-W")));
    ASSERT_TRUE(patient.has_value());
    auto worker = DatabaseWorker::start(m_location, {}, QStringLiteral("station-w"));
    ASSERT_TRUE(worker.has_value()) << worker.error().message();
    SessionRecorder recorder(**worker, Actor::system(QStringLiteral("demo")));
    SessionStart start;
    start.patientId = patient->id;
    start.eegDevice = QStringLiteral("simulated");
    auto begun = recorder.begin(start);
    std::vector<std::future<Result<TrialRecord>>> trials;
    for (int i = 0; i < 5; ++i) {
        TrialRecord t;
        t.index = i;
        t.cue = i % 2 == 0 ? Intent::Move : Intent::Rest;
        t.decoded = Intent::Move;
        trials.push_back(recorder.recordTrial(t));
    }
    ExoEvent event;
    event.kind = QStringLiteral("close");
    auto exo = recorder.recordExoEvent(event);
    auto finished = recorder.finish();

    auto session = begun.get();
    ASSERT_TRUE(session.has_value()) << session.error().message();
    EXPECT_EQ(session->station, QStringLiteral("station-w"));
    for (auto& f : trials) {
        auto t = f.get();
        ASSERT_TRUE(t.has_value()) << t.error().message();
        EXPECT_EQ(t->sessionId, session->id);
    }
    EXPECT_TRUE(exo.get().has_value());
    auto done = finished.get();
    ASSERT_TRUE(done.has_value()) << done.error().message();
    EXPECT_EQ(done->status, SessionStatus::Completed);
    // The work ran on another thread and its own connection; this connection sees it committed.
    EXPECT_EQ(count(QStringLiteral("trials")), 5);
    EXPECT_EQ(count(QStringLiteral("exo_events")), 1);
}

TEST_P(Worker, RecorderReportsWhyTheSessionDidNotStart) {
    auto worker = DatabaseWorker::start(m_location);
    ASSERT_TRUE(worker.has_value());
    SessionRecorder recorder(**worker, Actor::system(QStringLiteral("demo")));
    SessionStart start;
    start.patientId = 424242; // no such patient
    start.eegDevice = QStringLiteral("simulated");
    auto begun = recorder.begin(start);
    TrialRecord t;
    t.cue = Intent::Move;
    auto trial = recorder.recordTrial(t);
    ASSERT_FALSE(begun.get().has_value());
    auto result = trial.get();
    ASSERT_FALSE(result.has_value());
    EXPECT_NE(result.error().detail.find("no patient with id 424242"), std::string::npos);
    EXPECT_EQ(count(QStringLiteral("trials")), 0);
}

TEST_P(Worker, CallbackArrivesOnTheContextThread) {
    int argc = 1;
    char name[] = "worker_test";
    char* argv[] = {name, nullptr};
    QCoreApplication app(argc, argv);
    auto worker = DatabaseWorker::start(m_location);
    ASSERT_TRUE(worker.has_value());
    QObject context;
    std::optional<Result<long long>> received;
    Qt::HANDLE workThread = nullptr;
    Qt::HANDLE doneThread = nullptr;
    (*worker)->submit<long long>(
        [&workThread](const Connection& c) -> Result<long long> {
            workThread = QThread::currentThreadId();
            QSqlQuery q(c.sql());
            if (!q.exec(QStringLiteral("SELECT count(*) FROM patients")) || !q.next()) {
                return fail(ErrorCode::Database, "count failed");
            }
            return q.value(0).toLongLong();
        },
        &context,
        [&](Result<long long> r) {
            doneThread = QThread::currentThreadId();
            received = std::move(r);
        });
    QElapsedTimer timer;
    timer.start();
    while (!received && timer.elapsed() < 5000) {
        QCoreApplication::processEvents(QEventLoop::AllEvents, 20);
    }
    ASSERT_TRUE(received.has_value());
    ASSERT_TRUE(received->has_value());
    EXPECT_EQ(**received, 0);
    EXPECT_EQ(doneThread, QThread::currentThreadId());
    EXPECT_NE(workThread, QThread::currentThreadId());
}

TEST_P(Worker, OnPostgresItConnectsAgainWhenTheServerDroppedItsConnection) {
    // A restarted server (or a dropped link) ends the worker's connection: the next job must
    // reach the records again, not fail for as long as the program runs.
    if (!isPostgres()) {
        GTEST_SKIP() << "a SQLite file has no connection to lose";
    }
    auto worker = DatabaseWorker::start(m_location);
    ASSERT_TRUE(worker.has_value()) << worker.error().message();
    const auto backendPid = [](const Connection& c) -> Result<long long> {
        QSqlQuery q(c.sql());
        if (!q.exec(QStringLiteral("SELECT pg_backend_pid()")) || !q.next()) {
            return fail(ErrorCode::Database, q.lastError().text().toStdString());
        }
        return q.value(0).toLongLong();
    };
    auto first = (*worker)->submit<long long>(backendPid).get();
    ASSERT_TRUE(first.has_value()) << first.error().message();
    {
        // What a server restart does to that connection: the server ends it.
        QSqlQuery kill(m_connection.sql());
        ASSERT_TRUE(kill.exec(QStringLiteral("SELECT pg_terminate_backend(%1)").arg(*first)))
            << kill.lastError().text().toStdString();
    }
    auto created =
        (*worker)
            ->submit<Patient>([](const Connection& c) {
                PatientInput input;
                input.code = QStringLiteral("R-001");
                input.name = QStringLiteral("After the restart");
                input.birthYear = 1950;
                return PatientRepository(c).create(Actor::system(QStringLiteral("t")), input);
            })
            .get();
    ASSERT_TRUE(created.has_value()) << created.error().message();
    auto second = (*worker)->submit<long long>(backendPid).get();
    ASSERT_TRUE(second.has_value()) << second.error().message();
    EXPECT_NE(*second, *first);
}

TEST(WorkerStart, NewerSchemaFailsTheStart) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("new.sqlite"));
    {
        auto c = openRecords(path, QStringLiteral("worker_start_newer"));
        ASSERT_TRUE(c.has_value());
        QSqlQuery q(c->sql());
        ASSERT_TRUE(q.exec(QStringLiteral("PRAGMA user_version = %1").arg(kSchemaVersion + 1)));
    }
    closeConnection(QStringLiteral("worker_start_newer"));
    auto worker = DatabaseWorker::start(path);
    ASSERT_FALSE(worker.has_value());
    EXPECT_NE(worker.error().detail.find("schema version " + std::to_string(kSchemaVersion + 1)),
              std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Backends, Worker,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
