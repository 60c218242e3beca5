// SPDX-License-Identifier: GPL-3.0-or-later
// Cost of storing one trial (its own transaction + audit row) on SQLite: directly on the
// connection's thread and through the DatabaseWorker round trip, with the synchronous setting
// NeuroHand uses (FULL) and, for comparison, NORMAL. Also one Argon2id hash at production limits.
#include <neurohand/db/accounts.h>
#include <neurohand/db/repositories.h>
#include <neurohand/db/schema.h>
#include <neurohand/db/worker.h>

#include <QSqlQuery>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

namespace {

using namespace neurohand::db;

struct Bench {
    QTemporaryDir dir;
    Connection connection;
    RowId sessionId = 0;
    int index = 0;
    QString name;

    explicit Bench(const QString& connectionName, const char* synchronous)
        : name(connectionName) {
        auto c = openRecords(dir.filePath(QStringLiteral("bench.sqlite")), name);
        if (!c) {
            throw std::runtime_error(c.error().message());
        }
        connection = *c;
        QSqlQuery q(connection.sql());
        q.exec(QStringLiteral("PRAGMA synchronous = ") + QString::fromLatin1(synchronous));
        const Actor actor = Actor::system(QStringLiteral("bench"));
        PatientInput p;
        p.code = QStringLiteral("B-1");
        p.name = QStringLiteral("Bench");
        p.birthYear = 1960;
        auto patient = PatientRepository(connection).create(actor, p);
        SessionStart s;
        s.patientId = patient->id;
        s.eegDevice = QStringLiteral("simulated");
        sessionId = SessionRepository(connection, QStringLiteral("b")).begin(actor, s)->id;
    }
    ~Bench() {
        connection = Connection();
        closeConnection(name);
    }
};

TrialRecord trial(RowId session, int index) {
    TrialRecord t;
    t.sessionId = session;
    t.index = index;
    t.cue = Intent::Move;
    t.decoded = Intent::Move;
    t.probabilityMean = 0.7;
    t.probabilityMin = 0.5;
    t.probabilityMax = 0.9;
    t.latencyMs = 250;
    return t;
}

void addTrial(benchmark::State& state, const char* synchronous) {
    Bench bench(QStringLiteral("bench.direct.") + QString::fromLatin1(synchronous), synchronous);
    SessionRepository repo(bench.connection, QStringLiteral("b"));
    const Actor actor = Actor::system(QStringLiteral("bench"));
    for (auto _ : state) {
        auto stored = repo.addTrial(actor, trial(bench.sessionId, bench.index++));
        benchmark::DoNotOptimize(stored);
    }
}

void BM_AddTrialSynchronousFull(benchmark::State& state) {
    addTrial(state, "FULL");
}
void BM_AddTrialSynchronousNormal(benchmark::State& state) {
    addTrial(state, "NORMAL");
}

void BM_RecordTrialThroughWorker(benchmark::State& state) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("worker.sqlite"));
    RowId patientId = 0;
    {
        auto c = openRecords(path, QStringLiteral("bench.worker.setup"));
        PatientInput p;
        p.code = QStringLiteral("B-2");
        p.name = QStringLiteral("Bench");
        p.birthYear = 1960;
        patientId = PatientRepository(*c).create(Actor::system(QStringLiteral("bench")), p)->id;
        *c = Connection();
    }
    closeConnection(QStringLiteral("bench.worker.setup"));
    auto worker = DatabaseWorker::start(path);
    SessionRecorder recorder(**worker, Actor::system(QStringLiteral("bench")));
    SessionStart s;
    s.patientId = patientId;
    s.eegDevice = QStringLiteral("simulated");
    (void)recorder.begin(s).get();
    int index = 0;
    for (auto _ : state) {
        auto stored = recorder.recordTrial(trial(0, index++)).get();
        benchmark::DoNotOptimize(stored);
    }
}

void BM_Argon2idHashInteractive(benchmark::State& state) {
    Bench bench(QStringLiteral("bench.argon"), "FULL");
    AccountService accounts(bench.connection);
    auto admin = accounts.createFirstAdministrator(QStringLiteral("admin"), QStringLiteral("A"),
                                                   QStringLiteral("a long enough password"));
    for (auto _ : state) {
        auto ok = accounts.login(QStringLiteral("admin"), QStringLiteral("a long enough password"));
        benchmark::DoNotOptimize(ok);
    }
}

// Username enumeration by timing: a wrong password for an existing account against a login
// with a username that does not exist, both at production Argon2id limits. The unknown username
// is verified against a dummy hash of the same cost, so the medians should agree within 10 %.
// (No lock-out here: the policy allows unlimited failures so that every iteration is the same.)
void login(benchmark::State& state, const char* username) {
    Bench bench(QStringLiteral("bench.login.") + QString::fromLatin1(username), "FULL");
    AccountPolicy policy;
    policy.maxFailedLogins = 1 << 30;
    AccountService accounts(bench.connection, policy);
    auto admin = accounts.createFirstAdministrator(QStringLiteral("admin"), QStringLiteral("A"),
                                                   QStringLiteral("a long enough password"));
    if (!admin) {
        state.SkipWithError(admin.error().message().c_str());
        return;
    }
    // The dummy hash is made on the first unknown username: not part of the measurement.
    auto warmUp = accounts.login(QStringLiteral("warm-up"), QStringLiteral("x"));
    benchmark::DoNotOptimize(warmUp);
    for (auto _ : state) {
        auto refused = accounts.login(QString::fromLatin1(username),
                                      QStringLiteral("not the password at all"));
        if (refused) {
            state.SkipWithError("a wrong password was accepted");
            return;
        }
        benchmark::DoNotOptimize(refused);
    }
}

void BM_LoginKnownUsernameWrongPassword(benchmark::State& state) {
    login(state, "admin");
}
void BM_LoginUnknownUsername(benchmark::State& state) {
    login(state, "nobody");
}

BENCHMARK(BM_AddTrialSynchronousFull)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AddTrialSynchronousNormal)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_RecordTrialThroughWorker)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_Argon2idHashInteractive)
    ->Repetitions(3)
    ->Iterations(5)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

BENCHMARK(BM_LoginKnownUsernameWrongPassword)
    ->Repetitions(9)
    ->Iterations(3)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LoginUnknownUsername)
    ->Repetitions(9)
    ->Iterations(3)
    ->ReportAggregatesOnly(true)
    ->Unit(benchmark::kMillisecond);

} // namespace

BENCHMARK_MAIN();
