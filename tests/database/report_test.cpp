// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/report/report_writer.h>

#include <QFile>
#include <QGuiApplication>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimeZone>

#include <gtest/gtest.h>

namespace neurohand::report {
namespace {

db::ProgressReport sampleReport(int sessions) {
    db::ProgressReport r;
    r.patient.id = 1;
    r.patient.fields.code = QStringLiteral("P-9,\"x\""); // needs CSV quoting
    r.patient.fields.name = QStringLiteral("Alex Example");
    r.patient.fields.birthYear = 1958;
    r.generatedAt = QDateTime(QDate(2026, 12, 14), QTime(12, 0), QTimeZone::utc());
    for (int i = 0; i < sessions; ++i) {
        db::SessionSummary s;
        s.sessionId = i + 1;
        s.startedAt = QDateTime(QDate(2026, 11, 1).addDays(i), QTime(9, 0), QTimeZone::utc());
        s.mode = i % 2 == 0 ? db::SessionMode::Active : db::SessionMode::Passive;
        s.trials = 20;
        s.accuracy = db::wilsonInterval(10 + i % 8, 20);
        s.truePositive = db::wilsonInterval(6, 10);
        s.falsePositive = db::wilsonInterval(2, 10);
        s.minutes = 12.5;
        s.meanLatencyMs = 300 + i;
        s.medianLatencyMs = 280 + i;
        r.sessions.push_back(s);
    }
    r.totalTrials = 20 * sessions;
    r.overallAccuracy = db::wilsonInterval(12 * sessions, 20 * sessions);
    return r;
}

int pdfPages(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) {
        return -1;
    }
    const QByteArray pdf = f.readAll();
    if (!pdf.startsWith("%PDF-")) {
        return -1;
    }
    // Page objects, not the /Pages tree node.
    return static_cast<int>(pdf.count("/Type /Page") - pdf.count("/Type /Pages"));
}

TEST(ReportWriter, CsvHasOneQuotedLinePerSession) {
    auto report = sampleReport(3);
    report.sessions[0].status = db::SessionStatus::Interrupted;
    report.sessions[0].endCause = db::SessionEndCause::Therapist;
    const auto csv = progressCsv(report);
    const auto lines = csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 4);
    EXPECT_TRUE(lines[0].startsWith(
        QStringLiteral("patient_code,session_id,started_at_utc,mode,status,end_cause,trials,")));
    EXPECT_TRUE(lines[1].startsWith(QStringLiteral(
        "\"P-9,\"\"x\"\"\",1,2026-11-01T09:00:00Z,active,interrupted,therapist,20,")))
        << lines[1].toStdString();
    EXPECT_TRUE(lines[2].contains(QStringLiteral(",passive,completed,,20,20,11,0.5500,")))
        << lines[2].toStdString();
}

TEST(ReportWriter, PdfHasSummaryAndTablePages) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("r.pdf"));
    auto ok = writeProgressPdf(sampleReport(5), path);
    ASSERT_TRUE(ok.has_value()) << ok.error().message();
    EXPECT_EQ(pdfPages(path), 2);
    // A long history continues the table on further pages.
    const QString longPath = dir.filePath(QStringLiteral("long.pdf"));
    ASSERT_TRUE(writeProgressPdf(sampleReport(120), longPath).has_value());
    EXPECT_GE(pdfPages(longPath), 3);
}

/// The text of a PDF as pdftotext (poppler-utils) reads it, or empty when it is not installed.
QString pdfText(const QString& path) {
    const QString tool = QStandardPaths::findExecutable(QStringLiteral("pdftotext"));
    if (tool.isEmpty()) {
        return {};
    }
    QProcess process;
    process.start(tool, {QStringLiteral("-layout"), path, QStringLiteral("-")});
    if (!process.waitForFinished(30000)) {
        return {};
    }
    return QString::fromUtf8(process.readAllStandardOutput());
}

db::ProgressReport clinicalReport() {
    auto r = sampleReport(2);
    r.sessions[0].mode = db::SessionMode::AssistAsNeeded;
    r.sessions[0].cues.moveCues = db::wilsonInterval(0, 5);
    r.sessions[0].cues.restCues = db::wilsonInterval(5, 5);
    r.sessions[0].cues.balanced =
        db::balancedAccuracy(r.sessions[0].cues.moveCues, r.sessions[0].cues.restCues);
    db::SessionNotes notes;
    notes.fatigueBefore = 2;
    notes.fatigueAfter = 7;
    notes.notes = QStringLiteral("Tired after the second run");
    r.sessions[0].notes = notes;
    r.sessions[0].adverseEvents = 1;
    db::AdverseEvent e;
    e.occurredAt = QDateTime(QDate(2026, 11, 1), QTime(9, 20), QTimeZone::utc());
    e.sessionId = 1;
    e.type = db::AdverseEventType::SkinRedness;
    e.severity = db::AdverseSeverity::Moderate;
    e.description = QStringLiteral("Redness under the index strap");
    e.actionTaken = QStringLiteral("Strap padded");
    r.adverseEvents.push_back(e);
    db::OutcomeMeasure m;
    m.scale = db::OutcomeScale::FuglMeyerUpperExtremity;
    m.assessedOn = QDate(2026, 10, 30);
    m.items = {{QStringLiteral("A"), 20},
               {QStringLiteral("B"), 4},
               {QStringLiteral("C"), 3},
               {QStringLiteral("D"), 1}};
    m.total = 28;
    r.outcomes.push_back(m);
    db::TherapyPlan plan;
    plan.startsOn = QDate(2026, 10, 30);
    r.plans.push_back(plan);
    return r;
}

TEST(ReportWriter, PdfShowsAdverseEventsOutcomesNotesAndDates) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("clinical.pdf"));
    auto ok = writeProgressPdf(clinicalReport(), path);
    ASSERT_TRUE(ok.has_value()) << ok.error().message();
    const QString text = pdfText(path);
    if (text.isEmpty()) {
        GTEST_SKIP() << "pdftotext (poppler-utils) is not installed: bash packaging/setup-deps.sh";
    }
    EXPECT_TRUE(text.contains(QStringLiteral("Adverse events"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral("Redness under the index strap")));
    EXPECT_TRUE(text.contains(QStringLiteral("skin-redness")));
    EXPECT_TRUE(text.contains(QStringLiteral("Strap padded")));
    EXPECT_TRUE(text.contains(QStringLiteral("28 / 66")));
    EXPECT_TRUE(text.contains(QStringLiteral("Tired after the second run")));
    EXPECT_TRUE(text.contains(QStringLiteral("assist-as-needed")));
    // The plots' time axis is labelled with dates, not session numbers.
    EXPECT_TRUE(text.contains(QStringLiteral("2026-11-01")));
    EXPECT_TRUE(text.contains(QStringLiteral("0/5"))); // move cues: none closed, shown
}

TEST(ReportWriter, CsvCarriesThePerCueFiguresAndCompanionFiles) {
    const auto report = clinicalReport();
    const auto lines = progressCsv(report).split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 3);
    EXPECT_TRUE(lines[0].contains(QStringLiteral(",move_cues,move_successes,move_success,")));
    EXPECT_TRUE(lines[1].contains(QStringLiteral(",assist-as-needed,")));
    EXPECT_TRUE(lines[1].contains(QStringLiteral(",hand,5,0,0.0000,")));
    EXPECT_TRUE(lines[1].endsWith(QStringLiteral(",2,7,,,1,Tired after the second run")))
        << lines[1].toStdString();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("report.csv"));
    ASSERT_TRUE(writeProgressCsv(report, path).has_value());
    QFile outcomes(dir.filePath(QStringLiteral("report-outcomes.csv")));
    ASSERT_TRUE(outcomes.open(QIODevice::ReadOnly));
    const QString outcomeText = QString::fromUtf8(outcomes.readAll());
    EXPECT_TRUE(outcomeText.contains(QStringLiteral(",2026-10-30,fma-ue,28,66,A=20;B=4;C=3;D=1,")))
        << outcomeText.toStdString();
    QFile events(dir.filePath(QStringLiteral("report-adverse-events.csv")));
    ASSERT_TRUE(events.open(QIODevice::ReadOnly));
    EXPECT_TRUE(QString::fromUtf8(events.readAll())
                    .contains(QStringLiteral(",skin-redness,moderate,Redness under the index "
                                             "strap,Strap padded")));
}

TEST(ReportWriter, UnwritablePathIsAnIoErrorNamingIt) {
    auto ok = writeProgressPdf(sampleReport(1), QStringLiteral("/nonexistent-dir/r.pdf"));
    ASSERT_FALSE(ok.has_value());
    EXPECT_EQ(ok.error().code, ErrorCode::Io);
    EXPECT_NE(ok.error().detail.find("/nonexistent-dir/r.pdf"), std::string::npos);
}

} // namespace
} // namespace neurohand::report

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QGuiApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
