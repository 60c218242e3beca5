// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/report/report_writer.h>

#include <QFile>
#include <QGuiApplication>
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
    const auto csv = progressCsv(sampleReport(3));
    const auto lines = csv.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    ASSERT_EQ(lines.size(), 4);
    EXPECT_TRUE(lines[0].startsWith(QStringLiteral("patient_code,session_id,started_at_utc,mode")));
    EXPECT_TRUE(
        lines[1].startsWith(QStringLiteral("\"P-9,\"\"x\"\"\",1,2026-11-01T09:00:00Z,active,")))
        << lines[1].toStdString();
    EXPECT_TRUE(lines[2].contains(QStringLiteral(",passive,completed,20,20,11,0.5500,")))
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
