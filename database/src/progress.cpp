// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>

#include <algorithm>
#include <cmath>
#include <set>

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

Estimate balancedAccuracy(const Proportion& moveCues, const Proportion& restCues) {
    Estimate e;
    if (moveCues.n <= 0 || restCues.n <= 0) {
        return e;
    }
    const double p1 = moveCues.value;
    const double p2 = restCues.value;
    e.value = 0.5 * (p1 + p2);
    e.low = std::max(0.0, e.value - 0.5 * std::hypot(p1 - moveCues.low, p2 - restCues.low));
    e.high = std::min(1.0, e.value + 0.5 * std::hypot(moveCues.high - p1, restCues.high - p2));
    e.valid = true;
    return e;
}

CueResults cueResults(SessionMode mode, const std::vector<TrialRecord>& trials) {
    CueResults r;
    r.fromHandEvents = mode == SessionMode::Active || mode == SessionMode::AssistAsNeeded;
    int moveCued = 0;
    int moveOk = 0;
    int restCued = 0;
    int restOk = 0;
    for (const auto& t : trials) {
        bool moved = t.decoded == Intent::Move;
        if (r.fromHandEvents) {
            if (t.handClosedBy) {
                moved = *t.handClosedBy == HandCloser::Patient;
                r.assistedClosures +=
                    *t.handClosedBy == HandCloser::Assist || *t.handClosedBy == HandCloser::Device
                        ? 1
                        : 0;
            } else {
                r.closuresRecorded = false;
            }
            r.patientClosures += moved ? 1 : 0;
        } else if (t.handClosedBy) {
            r.assistedClosures += *t.handClosedBy == HandCloser::Device ? 1 : 0;
        } else {
            r.closuresRecorded = false;
        }
        if (t.cue == Intent::Move) {
            ++moveCued;
            moveOk += moved ? 1 : 0;
        } else {
            ++restCued;
            restOk += moved ? 0 : 1;
        }
    }
    r.moveCues = wilsonInterval(moveOk, moveCued);
    r.restCues = wilsonInterval(restOk, restCued);
    r.balanced = balancedAccuracy(r.moveCues, r.restCues);
    return r;
}

DoseSummary doseSummary(const std::vector<SessionSummary>& sessions,
                        const std::vector<TherapyPlan>& plans, const QDate& until) {
    DoseSummary d;
    std::set<QDate> days;
    for (const auto& s : sessions) {
        if (s.mode == SessionMode::Calibration) {
            continue;
        }
        ++d.runs;
        d.practiceMinutes += s.minutes;
        d.patientClosures += s.cues.patientClosures;
        d.assistedClosures += s.cues.assistedClosures;
        days.insert(s.startedAt.toLocalTime().date());
    }
    d.therapySessions = static_cast<int>(days.size());
    std::vector<TherapyPlan> ordered = plans;
    std::stable_sort(
        ordered.begin(), ordered.end(),
        [](const TherapyPlan& a, const TherapyPlan& b) { return a.startsOn < b.startsOn; });
    for (std::size_t i = 0; i < ordered.size(); ++i) {
        const TherapyPlan& plan = ordered[i];
        if (plan.startsOn > until) {
            break;
        }
        // Several plans on one day: the last entered is in force.
        if (i + 1 < ordered.size() && ordered[i + 1].startsOn == plan.startsOn) {
            continue;
        }
        d.planned = true;
        const QDate end = i + 1 < ordered.size() && ordered[i + 1].startsOn <= until
                              ? ordered[i + 1].startsOn
                              : until.addDays(1);
        const double weeks = static_cast<double>(plan.startsOn.daysTo(end)) / 7.0;
        const int due = std::min(plan.totalSessions,
                                 static_cast<int>(std::ceil(weeks * plan.sessionsPerWeek - 1e-9)));
        d.plannedSessions += due;
        d.plannedRuns += due * plan.runsPerSession;
        d.plannedMinutes += static_cast<double>(due * plan.runsPerSession * plan.minutesPerRun);
    }
    return d;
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
    ClinicalRepository clinical(connection);
    auto notes = clinical.notesOfPatient(report.patient.id);
    if (!notes) {
        return std::unexpected(notes.error());
    }
    auto outcomes = clinical.outcomesOf(report.patient.id);
    if (!outcomes) {
        return std::unexpected(outcomes.error());
    }
    auto events = clinical.adverseEventsOf(report.patient.id);
    if (!events) {
        return std::unexpected(events.error());
    }
    auto plans = clinical.plansOf(report.patient.id);
    if (!plans) {
        return std::unexpected(plans.error());
    }
    report.outcomes = std::move(*outcomes);
    report.adverseEvents = std::move(*events);
    report.plans = std::move(*plans);
    int allCorrect = 0;
    int allDecided = 0;
    int moveOk = 0;
    int moveCued = 0;
    int restOk = 0;
    int restCued = 0;
    for (const auto& session : *list) {
        auto trials = sessions.trialsOf(session.id);
        if (!trials) {
            return std::unexpected(trials.error());
        }
        SessionSummary s;
        s.sessionId = session.id;
        s.startedAt = session.start.startedAt;
        s.mode = session.start.mode;
        s.modeAsChosen = session.modeAsChosen;
        s.status = session.status;
        s.endCause = session.endCause;
        s.trials = static_cast<int>(trials->size());
        s.cues = cueResults(s.mode, *trials);
        if (s.cues.fromHandEvents) {
            moveOk += s.cues.moveCues.successes;
            moveCued += s.cues.moveCues.n;
            restOk += s.cues.restCues.successes;
            restCued += s.cues.restCues.n;
        }
        if (const auto it = notes->find(session.id); it != notes->end()) {
            s.notes = it->second;
        }
        s.adverseEvents = static_cast<int>(
            std::count_if(report.adverseEvents.begin(), report.adverseEvents.end(),
                          [&session](const AdverseEvent& e) { return e.sessionId == session.id; }));
        int correct = 0;
        int decided = 0;
        int moveDecided = 0;
        int moveHit = 0;
        int restDecided = 0;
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
                ++moveDecided;
                moveHit += t.decoded == Intent::Move ? 1 : 0;
            } else {
                ++restDecided;
                restFalse += t.decoded == Intent::Move ? 1 : 0;
            }
        }
        s.accuracy = wilsonInterval(correct, decided);
        s.truePositive = wilsonInterval(moveHit, moveDecided);
        s.falsePositive = wilsonInterval(restFalse, restDecided);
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
        } else if (s.mode == SessionMode::AssistAsNeeded) {
            report.assistMinutes += s.minutes;
        } else if (s.mode == SessionMode::Passive) {
            report.passiveMinutes += s.minutes;
        }
        report.totalTrials += s.trials;
        allCorrect += correct;
        allDecided += decided;
        report.sessions.push_back(s);
    }
    report.overallAccuracy = wilsonInterval(allCorrect, allDecided);
    report.moveCueSuccess = wilsonInterval(moveOk, moveCued);
    report.restCueSuccess = wilsonInterval(restOk, restCued);
    report.balancedAccuracy = balancedAccuracy(report.moveCueSuccess, report.restCueSuccess);
    report.dose =
        doseSummary(report.sessions, report.plans, report.generatedAt.toLocalTime().date());
    return report;
}

} // namespace neurohand::db
