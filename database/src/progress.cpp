// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>

#include <algorithm>
#include <cmath>

namespace neurohand::db {

Proportion wilsonInterval(int successes, int n, double z) {
    Proportion p;
    p.successes = successes;
    p.n = n;
    if (n <= 0) {
        return p;
    }
    const double nd = n;
    const double phat = successes / nd;
    const double z2 = z * z;
    const double denominator = 1.0 + z2 / nd;
    const double centre = (phat + z2 / (2.0 * nd)) / denominator;
    const double margin =
        z * std::sqrt(phat * (1.0 - phat) / nd + z2 / (4.0 * nd * nd)) / denominator;
    p.value = phat;
    p.low = std::max(0.0, centre - margin);
    p.high = std::min(1.0, centre + margin);
    return p;
}

Result<ProgressReport> loadProgressReport(const Connection& connection,
                                          const QString& patientCode) {
    PatientRepository patients(connection);
    auto patient = patients.findByCode(patientCode);
    if (!patient) {
        return std::unexpected(patient.error());
    }
    if (!*patient) {
        return fail(ErrorCode::InvalidInput, QStringLiteral("%1: no patient with code '%2'")
                                                 .arg(connection.location(), patientCode)
                                                 .toStdString());
    }
    ProgressReport report;
    report.patient = **patient;
    report.generatedAt = detail::nowUtc();
    SessionRepository sessions(connection);
    auto list = sessions.sessionsOf(report.patient.id);
    if (!list) {
        return std::unexpected(list.error());
    }
    int allCorrect = 0;
    int allDecided = 0;
    for (const auto& session : *list) {
        auto trials = sessions.trialsOf(session.id);
        if (!trials) {
            return std::unexpected(trials.error());
        }
        SessionSummary s;
        s.sessionId = session.id;
        s.startedAt = session.start.startedAt;
        s.mode = session.start.mode;
        s.status = session.status;
        s.trials = static_cast<int>(trials->size());
        int correct = 0;
        int decided = 0;
        int moveCued = 0;
        int moveHit = 0;
        int restCued = 0;
        int restFalse = 0;
        std::vector<double> latencies;
        QDateTime lastOnset;
        for (const auto& t : *trials) {
            if (!lastOnset.isValid() || t.onsetAt > lastOnset) {
                lastOnset = t.onsetAt;
            }
            if (t.decoded == Intent::None) {
                continue;
            }
            ++decided;
            correct += t.decoded == t.cue ? 1 : 0;
            latencies.push_back(t.latencyMs);
            if (t.cue == Intent::Move) {
                ++moveCued;
                moveHit += t.decoded == Intent::Move ? 1 : 0;
            } else {
                ++restCued;
                restFalse += t.decoded == Intent::Move ? 1 : 0;
            }
        }
        s.accuracy = wilsonInterval(correct, decided);
        s.truePositive = wilsonInterval(moveHit, moveCued);
        s.falsePositive = wilsonInterval(restFalse, restCued);
        if (!latencies.empty()) {
            double sum = 0.0;
            for (double l : latencies) {
                sum += l;
            }
            s.meanLatencyMs = sum / static_cast<double>(latencies.size());
            std::sort(latencies.begin(), latencies.end());
            const auto mid = latencies.size() / 2;
            s.medianLatencyMs = latencies.size() % 2 == 1
                                    ? latencies[mid]
                                    : 0.5 * (latencies[mid - 1] + latencies[mid]);
        }
        QDateTime end = session.endedAt;
        if (!end.isValid()) {
            end = lastOnset.isValid() ? lastOnset : session.start.startedAt;
        }
        s.minutes = std::max<qint64>(0, session.start.startedAt.msecsTo(end)) / 60000.0;
        if (s.mode == SessionMode::Active) {
            report.activeMinutes += s.minutes;
        } else if (s.mode == SessionMode::Passive) {
            report.passiveMinutes += s.minutes;
        }
        report.totalTrials += s.trials;
        allCorrect += correct;
        allDecided += decided;
        report.sessions.push_back(s);
    }
    report.overallAccuracy = wilsonInterval(allCorrect, allDecided);
    return report;
}

} // namespace neurohand::db
