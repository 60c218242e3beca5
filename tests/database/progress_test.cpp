// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/repositories.h>

namespace neurohand::db::test {
namespace {

TEST(WilsonInterval, MatchesTheTextbookValues) {
    // 8 of 10: p = 0.8, Wilson 95 % interval [0.4902, 0.9433] (Newcombe 1998, method 3).
    const auto p = wilsonInterval(8, 10);
    EXPECT_DOUBLE_EQ(p.value, 0.8);
    EXPECT_NEAR(p.low, 0.4902, 1e-4);
    EXPECT_NEAR(p.high, 0.9433, 1e-4);
    // 0 of 10 keeps a non-zero upper bound: [0, 0.2775].
    const auto zero = wilsonInterval(0, 10);
    EXPECT_DOUBLE_EQ(zero.low, 0.0);
    EXPECT_NEAR(zero.high, 0.2775, 1e-4);
    const auto none = wilsonInterval(0, 0);
    EXPECT_EQ(none.n, 0);
    EXPECT_DOUBLE_EQ(none.high, 1.0);
}

class Progress : public RecordsTest {};

/// Stores a session with the given (cue, decoded, latency) trials.
void addSession(const Connection& c, RowId patient, SessionMode mode, const QDateTime& start,
                int minutes, const std::vector<std::tuple<Intent, Intent, double>>& trials) {
    const Actor actor = Actor::system(QStringLiteral("test"));
    SessionRepository repo(c, QStringLiteral("station-a"));
    SessionStart s;
    s.patientId = patient;
    s.mode = mode;
    s.eegDevice = QStringLiteral("simulated");
    s.startedAt = start;
    auto session = repo.begin(actor, s);
    ASSERT_TRUE(session.has_value()) << session.error().message();
    int index = 0;
    for (const auto& [cue, decoded, latency] : trials) {
        TrialRecord t;
        t.sessionId = session->id;
        t.index = index;
        t.cue = cue;
        t.decoded = decoded;
        t.latencyMs = latency;
        t.onsetAt = start.addSecs(10 * (index + 1));
        if (decoded != Intent::None) {
            t.correct = decoded == cue;
        }
        ASSERT_TRUE(repo.addTrial(actor, t).has_value());
        ++index;
    }
    ASSERT_TRUE(
        repo.finish(actor, session->id, SessionStatus::Completed, start.addSecs(60 * minutes))
            .has_value());
}

TEST_P(Progress, ReportCountsAccuracyRatesMinutesAndLatency) {
    auto patient =
        PatientRepository(m_connection)
            .create(Actor::system(QStringLiteral("test")), samplePatient(QStringLiteral("P-R")));
    ASSERT_TRUE(patient.has_value());
    const QDateTime day1(QDate(2026, 11, 2), QTime(10, 0), QTimeZone::utc());
    using enum Intent;
    // Session 1 (active, 20 min): 6 move cues (5 hit), 4 rest cues (1 false move), 1 undecided.
    std::vector<std::tuple<Intent, Intent, double>> s1 = {
        {Move, Move, 100}, {Move, Move, 200},  {Move, Move, 300}, {Move, Move, 400},
        {Move, Move, 500}, {Move, Rest, 600},  {Rest, Rest, 700}, {Rest, Rest, 800},
        {Rest, Rest, 900}, {Rest, Move, 1000}, {Move, None, 0}};
    addSession(m_connection, patient->id, SessionMode::Active, day1, 20, s1);
    // Session 2 (passive, 15 min), two days later: 2 of 2 correct.
    addSession(m_connection, patient->id, SessionMode::Passive, day1.addDays(2), 15,
               {{Move, Move, 250}, {Rest, Rest, 350}});

    auto report = loadProgressReport(m_connection, QStringLiteral("P-R"));
    ASSERT_TRUE(report.has_value()) << report.error().message();
    ASSERT_EQ(report->sessions.size(), 2u);
    const auto& first = report->sessions[0];
    EXPECT_EQ(first.trials, 11);
    EXPECT_EQ(first.accuracy.n, 10);
    EXPECT_EQ(first.accuracy.successes, 8);
    EXPECT_NEAR(first.accuracy.low, 0.4902, 1e-4);
    EXPECT_NEAR(first.accuracy.high, 0.9433, 1e-4);
    EXPECT_EQ(first.truePositive.successes, 5);
    EXPECT_EQ(first.truePositive.n, 6);
    EXPECT_EQ(first.falsePositive.successes, 1);
    EXPECT_EQ(first.falsePositive.n, 4);
    EXPECT_DOUBLE_EQ(first.minutes, 20.0);
    EXPECT_DOUBLE_EQ(first.meanLatencyMs, 550.0);   // mean of 100..1000
    EXPECT_DOUBLE_EQ(first.medianLatencyMs, 550.0); // (500 + 600) / 2
    EXPECT_DOUBLE_EQ(report->activeMinutes, 20.0);
    EXPECT_DOUBLE_EQ(report->passiveMinutes, 15.0);
    EXPECT_EQ(report->totalTrials, 13);
    EXPECT_EQ(report->overallAccuracy.successes, 10);
    EXPECT_EQ(report->overallAccuracy.n, 12);
    EXPECT_EQ(report->sessions[1].startedAt, day1.addDays(2));
}

TEST_P(Progress, UnknownPatientIsAClearError) {
    auto report = loadProgressReport(m_connection, QStringLiteral("NOPE"));
    ASSERT_FALSE(report.has_value());
    EXPECT_EQ(report.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(report.error().detail.find("no patient with code 'NOPE'"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(Backends, Progress,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
