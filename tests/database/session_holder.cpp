// SPDX-License-Identifier: GPL-3.0-or-later
// Test helper for the session lease: a second program on the same records. Opens the records
// at argv[1] (SQLite file or PostgreSQL URL) through the database worker as station argv[3],
// begins a session of patient argv[2] with a SessionRecorder and prints
// "session <id> <lease holder>" (or "begin-failed <message>" and exits 1). Then obeys one
// command per line on stdin, answering one line each:
//   trial <index>  -> "trial ok <id>"  | "trial error <message>"
//   renew          -> "renew ok"       | "renew error <message>"
//   finish         -> "finish ok"      | "finish error <message>"
// and exits 0 at end of input.
#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>

#include <QCoreApplication>

#include <cstdio>
#include <iostream>
#include <string>

namespace {

void answer(const std::string& line) {
    std::printf("%s\n", line.c_str());
    std::fflush(stdout);
}

} // namespace

int main(int argc, char** argv) {
    using namespace neurohand;
    using namespace neurohand::db;
    QCoreApplication app(argc, argv);
    if (argc != 4) {
        std::fprintf(stderr, "usage: session_holder DB PATIENT-ID STATION\n");
        return 2;
    }
    const QString location = QString::fromLocal8Bit(argv[1]);
    const RowId patientId = QString::fromLocal8Bit(argv[2]).toLongLong();
    auto worker = DatabaseWorker::start(location, {}, QString::fromLocal8Bit(argv[3]));
    if (!worker) {
        answer("begin-failed " + worker.error().message());
        return 1;
    }
    SessionRecorder recorder(**worker, Actor::system(QStringLiteral("session-holder")));
    SessionStart start;
    start.patientId = patientId;
    start.eegDevice = QStringLiteral("simulated");
    auto session = recorder.begin(start).get();
    if (!session) {
        answer("begin-failed " + session.error().message());
        return 1;
    }
    answer("session " + std::to_string(session->id) + " " + recorder.leaseHolder().toStdString());
    std::string line;
    while (std::getline(std::cin, line)) {
        if (line.rfind("trial ", 0) == 0) {
            TrialRecord t;
            t.index = std::stoi(line.substr(6));
            t.cue = Intent::Move;
            t.decoded = Intent::Move;
            t.probabilityMean = 0.5;
            t.probabilityMax = 0.9;
            auto stored = recorder.recordTrial(t).get();
            answer(stored ? "trial ok " + std::to_string(stored->id)
                          : "trial error " + stored.error().message());
        } else if (line == "renew") {
            auto renewed = recorder.renewLease().get();
            answer(renewed ? std::string("renew ok") : "renew error " + renewed.error().message());
        } else if (line == "finish") {
            auto finished = recorder.finish().get();
            answer(finished ? std::string("finish ok")
                            : "finish error " + finished.error().message());
        } else {
            answer("unknown command " + line);
        }
    }
    return 0;
}
