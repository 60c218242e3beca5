// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper for CrashSafety: opens the records at argv[1], starts a session and stores trials
// through the database worker without end, printing "trial <id>" (flushed) after each commit
// returned. The test SIGKILLs it at a random moment.
#include <neurohand/db/repositories.h>
#include <neurohand/db/schema.h>
#include <neurohand/db/worker.h>

#include <QCoreApplication>

#include <cstdio>

int main(int argc, char** argv) {
    using namespace neurohand::db;
    QCoreApplication app(argc, argv);
    if (argc != 2) {
        std::fprintf(stderr, "usage: crash_writer DB\n");
        return 2;
    }
    const QString path = QString::fromLocal8Bit(argv[1]);
    const Actor actor = Actor::system(QStringLiteral("crash-writer"));
    RowId patientId = 0;
    {
        auto c = openRecords(path, QStringLiteral("setup"));
        if (!c) {
            std::fprintf(stderr, "%s\n", c.error().message().c_str());
            return 1;
        }
        PatientInput p;
        p.code = QStringLiteral("CRASH-1");
        p.name = QStringLiteral("Crash Test");
        p.birthYear = 1960;
        auto patient = PatientRepository(*c).create(actor, p);
        if (!patient) {
            std::fprintf(stderr, "%s\n", patient.error().message().c_str());
            return 1;
        }
        patientId = patient->id;
    }
    closeConnection(QStringLiteral("setup"));
    auto worker = DatabaseWorker::start(path, {}, QStringLiteral("crash-station"));
    if (!worker) {
        std::fprintf(stderr, "%s\n", worker.error().message().c_str());
        return 1;
    }
    SessionRecorder recorder(**worker, actor);
    SessionStart start;
    start.patientId = patientId;
    start.eegDevice = QStringLiteral("simulated");
    auto session = recorder.begin(start).get();
    if (!session) {
        std::fprintf(stderr, "%s\n", session.error().message().c_str());
        return 1;
    }
    std::printf("session %lld\n", static_cast<long long>(session->id));
    std::fflush(stdout);
    for (int i = 0;; ++i) {
        TrialRecord t;
        t.index = i;
        t.cue = i % 2 == 0 ? Intent::Move : Intent::Rest;
        t.decoded = i % 3 == 0 ? Intent::Rest : Intent::Move;
        t.onsetSec = i * 0.5;
        t.probabilityMean = 0.5;
        t.probabilityMax = 0.9;
        t.latencyMs = 120.0;
        auto stored = recorder.recordTrial(t).get();
        if (!stored) {
            std::fprintf(stderr, "%s\n", stored.error().message().c_str());
            return 1;
        }
        std::printf("trial %lld\n", static_cast<long long>(stored->id));
        std::fflush(stdout);
    }
}
