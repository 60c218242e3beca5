// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/report/report_writer.h>

#include <QFile>
#include <QFileInfo>
#include <QGuiApplication>
#include <QPageSize>
#include <QPainter>
#include <QPainterPath>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>
#include <vector>

namespace neurohand::report {

namespace {

using db::ProgressReport;
using db::SessionSummary;

QString csvField(const QString& text) {
    if (text.contains(QLatin1Char(',')) || text.contains(QLatin1Char('"')) ||
        text.contains(QLatin1Char('\n'))) {
        QString quoted = text;
        quoted.replace(QLatin1String("\""), QLatin1String("\"\""));
        return QLatin1Char('"') + quoted + QLatin1Char('"');
    }
    return text;
}

QString number(double value, int decimals = 4) {
    return QString::number(value, 'f', decimals);
}

// "1 session", "2 sessions": the report is written in English.
QString counted(qsizetype n, const char* one, const char* many) {
    return QStringLiteral("%1 %2").arg(n).arg(QLatin1String(n == 1 ? one : many));
}

QString percent(const db::Proportion& p) {
    if (p.n == 0) {
        return QStringLiteral("–");
    }
    return QStringLiteral("%1 % [%2, %3]")
        .arg(100.0 * p.value, 0, 'f', 1)
        .arg(100.0 * p.low, 0, 'f', 1)
        .arg(100.0 * p.high, 0, 'f', 1);
}

/// One line in a plot: values with optional interval bars, per session.
struct Series {
    QString name;
    QColor color;
    std::vector<double> values;
    std::vector<double> lows; ///< empty: no bars
    std::vector<double> highs;
    std::vector<bool> present; ///< false: no value for that session
};

class Page {
public:
    explicit Page(QPdfWriter& writer)
        : m_writer(writer)
        , m_painter(&writer) {
        m_width = writer.width();
        m_height = writer.height();
    }
    QPainter& painter() { return m_painter; }
    [[nodiscard]] double width() const { return m_width; }
    [[nodiscard]] double height() const { return m_height; }
    /// One point in device units (the writer's resolution is in dots per inch).
    [[nodiscard]] double pt() const { return m_writer.resolution() / 72.0; }
    void newPage() { m_writer.newPage(); }

private:
    QPdfWriter& m_writer;
    QPainter m_painter;
    double m_width = 0;
    double m_height = 0;
};

void setFont(QPainter& painter, double pointSize, bool bold = false) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPointSizeF(pointSize);
    font.setBold(bold);
    painter.setFont(font);
}

void drawPlot(Page& page, const QRectF& area, const QString& title, const QString& unit,
              double yMin, double yMax, const std::vector<Series>& series,
              const QStringList& xLabels, std::optional<double> reference = std::nullopt) {
    QPainter& p = page.painter();
    const double pt = page.pt();
    setFont(p, 10, true);
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), area.top(), area.width(), 14 * pt), Qt::AlignLeft, title);
    const QRectF plot(area.left() + 42 * pt, area.top() + 20 * pt, area.width() - 52 * pt,
                      area.height() - 50 * pt);
    p.setPen(QPen(QColor(0x99, 0x99, 0x99), 0.5 * pt));
    p.drawRect(plot);
    const auto yOf = [&](double v) {
        const double clamped = std::clamp(v, yMin, yMax);
        return plot.bottom() - (clamped - yMin) / (yMax - yMin) * plot.height();
    };
    const int n = static_cast<int>(xLabels.size());
    const auto xOf = [&](int i) {
        return n <= 1 ? plot.center().x() : plot.left() + (i + 0.5) * plot.width() / n;
    };
    setFont(p, 7);
    for (int tick = 0; tick <= 4; ++tick) {
        const double v = yMin + (yMax - yMin) * tick / 4.0;
        const double y = yOf(v);
        p.setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 0.4 * pt));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(Qt::black);
        p.drawText(QRectF(area.left(), y - 6 * pt, 38 * pt, 12 * pt),
                   Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v, 'f', yMax - yMin >= 10 ? 0 : 2) + unit);
    }
    if (reference) {
        p.setPen(QPen(QColor(0xcc, 0x44, 0x44), 0.7 * pt, Qt::DashLine));
        p.drawLine(QPointF(plot.left(), yOf(*reference)), QPointF(plot.right(), yOf(*reference)));
    }
    const int labelEvery = std::max(1, n / 10);
    p.setPen(Qt::black);
    for (int i = 0; i < n; i += labelEvery) {
        p.drawText(QRectF(xOf(i) - 30 * pt, plot.bottom() + 3 * pt, 60 * pt, 12 * pt),
                   Qt::AlignHCenter | Qt::AlignTop, xLabels.at(i));
    }
    double legendX = plot.left();
    for (const auto& s : series) {
        p.setPen(QPen(s.color, 1.2 * pt));
        QPainterPath path;
        bool started = false;
        for (int i = 0; i < n; ++i) {
            if (!s.present[static_cast<std::size_t>(i)]) {
                continue;
            }
            const QPointF point(xOf(i), yOf(s.values[static_cast<std::size_t>(i)]));
            if (!started) {
                path.moveTo(point);
                started = true;
            } else {
                path.lineTo(point);
            }
            if (!s.lows.empty()) {
                const double lo = yOf(s.lows[static_cast<std::size_t>(i)]);
                const double hi = yOf(s.highs[static_cast<std::size_t>(i)]);
                p.drawLine(QPointF(point.x(), lo), QPointF(point.x(), hi));
                p.drawLine(QPointF(point.x() - 2 * pt, lo), QPointF(point.x() + 2 * pt, lo));
                p.drawLine(QPointF(point.x() - 2 * pt, hi), QPointF(point.x() + 2 * pt, hi));
            }
            p.setBrush(s.color);
            p.drawEllipse(point, 1.8 * pt, 1.8 * pt);
            p.setBrush(Qt::NoBrush);
        }
        p.drawPath(path);
        p.drawLine(QPointF(legendX, area.bottom() - 8 * pt),
                   QPointF(legendX + 14 * pt, area.bottom() - 8 * pt));
        p.setPen(Qt::black);
        p.drawText(QRectF(legendX + 17 * pt, area.bottom() - 14 * pt, 140 * pt, 12 * pt),
                   Qt::AlignLeft | Qt::AlignVCenter, s.name);
        legendX += 150 * pt;
    }
}

Series proportionSeries(const ProgressReport& r, const QString& name, const QColor& color,
                        db::Proportion SessionSummary::*member) {
    Series s{name, color, {}, {}, {}, {}};
    for (const auto& session : r.sessions) {
        const auto& p = session.*member;
        s.values.push_back(100.0 * p.value);
        s.lows.push_back(100.0 * p.low);
        s.highs.push_back(100.0 * p.high);
        s.present.push_back(p.n > 0);
    }
    return s;
}

Series latencySeries(const ProgressReport& r, const QString& name, const QColor& color,
                     double SessionSummary::*member) {
    Series s{name, color, {}, {}, {}, {}};
    for (const auto& session : r.sessions) {
        s.values.push_back(session.*member);
        s.present.push_back(session.accuracy.n > 0);
    }
    return s;
}

} // namespace

QString progressCsv(const ProgressReport& report) {
    QString out;
    QTextStream stream(&out);
    stream << "patient_code,session_id,started_at_utc,mode,status,trials,decided,correct,"
              "accuracy,accuracy_ci_low,accuracy_ci_high,tpr,tpr_ci_low,tpr_ci_high,fpr,"
              "fpr_ci_low,fpr_ci_high,minutes,mean_latency_ms,median_latency_ms\n";
    for (const auto& s : report.sessions) {
        stream << csvField(report.patient.fields.code) << ',' << s.sessionId << ','
               << s.startedAt.toUTC().toString(Qt::ISODate) << ',' << db::toDbString(s.mode) << ','
               << db::toDbString(s.status) << ',' << s.trials << ',' << s.accuracy.n << ','
               << s.accuracy.successes << ',' << number(s.accuracy.value) << ','
               << number(s.accuracy.low) << ',' << number(s.accuracy.high) << ','
               << number(s.truePositive.value) << ',' << number(s.truePositive.low) << ','
               << number(s.truePositive.high) << ',' << number(s.falsePositive.value) << ','
               << number(s.falsePositive.low) << ',' << number(s.falsePositive.high) << ','
               << number(s.minutes, 2) << ',' << number(s.meanLatencyMs, 1) << ','
               << number(s.medianLatencyMs, 1) << '\n';
    }
    return out;
}

Result<void> writeProgressCsv(const ProgressReport& report, const QString& path) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        return fail(
            ErrorCode::Io,
            QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    }
    file.write(progressCsv(report).toUtf8());
    if (!file.commit()) {
        return fail(
            ErrorCode::Io,
            QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    }
    return {};
}

Result<void> writeProgressPdf(const ProgressReport& report, const QString& path) {
    if (qobject_cast<QGuiApplication*>(QCoreApplication::instance()) == nullptr) {
        return fail(
            ErrorCode::InvalidInput,
            "PDF reports need a QGuiApplication (use the offscreen platform without a display)");
    }
    {
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly)) {
            return fail(ErrorCode::Io, QStringLiteral("%1: cannot write: %2")
                                           .arg(path, probe.errorString())
                                           .toStdString());
        }
    }
    QPdfWriter writer(path);
    writer.setPageSize(QPageSize(QPageSize::A4));
    writer.setResolution(300);
    writer.setPageMargins(QMarginsF(15, 15, 15, 15), QPageLayout::Millimeter);
    writer.setTitle(QStringLiteral("NeuroHand progress report %1").arg(report.patient.fields.code));
    writer.setCreator(QStringLiteral("NeuroHand"));
    {
        Page page(writer);
        QPainter& p = page.painter();
        const double pt = page.pt();
        const double w = page.width();
        double y = 0;
        setFont(p, 16, true);
        p.drawText(QRectF(0, y, w, 22 * pt), Qt::AlignLeft,
                   QStringLiteral("NeuroHand progress report — patient %1")
                       .arg(report.patient.fields.code));
        y += 26 * pt;
        setFont(p, 9);
        const auto& f = report.patient.fields;
        const QStringList summary = {
            QStringLiteral("Birth year %1 · affected hand %2 · stroke %3")
                .arg(f.birthYear)
                .arg(db::toDbString(f.affectedHand), f.strokeDate.isValid()
                                                         ? f.strokeDate.toString(Qt::ISODate)
                                                         : QStringLiteral("unknown")),
            QStringLiteral("%1 · %2 · active (BCI) %3 min · passive %4 min")
                .arg(counted(static_cast<qsizetype>(report.sessions.size()), "session", "sessions"),
                     counted(report.totalTrials, "trial", "trials"))
                .arg(report.activeMinutes, 0, 'f', 1)
                .arg(report.passiveMinutes, 0, 'f', 1),
            QStringLiteral(
                "Overall decoding accuracy %1 (95 % Wilson interval) over %2 decided trials")
                .arg(percent(report.overallAccuracy))
                .arg(report.overallAccuracy.n),
            QStringLiteral("Generated %1 UTC")
                .arg(report.generatedAt.toString(QStringLiteral("yyyy-MM-dd HH:mm"))),
        };
        for (const auto& line : summary) {
            p.drawText(QRectF(0, y, w, 13 * pt), Qt::AlignLeft, line);
            y += 14 * pt;
        }
        y += 8 * pt;
        QStringList xLabels;
        for (const auto& s : report.sessions) {
            xLabels << s.startedAt.toUTC().toString(QStringLiteral("MM-dd"));
        }
        const double plotHeight = (page.height() - y) / 3.0;
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("Decoding accuracy per session (95 % CI; dashed: chance)"),
                 QStringLiteral(" %"), 0, 100,
                 {proportionSeries(report, QStringLiteral("accuracy"), QColor(0x1f, 0x77, 0xb4),
                                   &SessionSummary::accuracy)},
                 xLabels, 50.0);
        y += plotHeight;
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("True and false positive rate of 'move' per session (95 % CI)"),
                 QStringLiteral(" %"), 0, 100,
                 {proportionSeries(report, QStringLiteral("true positive"),
                                   QColor(0x2c, 0xa0, 0x2c), &SessionSummary::truePositive),
                  proportionSeries(report, QStringLiteral("false positive"),
                                   QColor(0xd6, 0x27, 0x28), &SessionSummary::falsePositive)},
                 xLabels);
        y += plotHeight;
        double maxLatency = 100.0;
        for (const auto& s : report.sessions) {
            maxLatency = std::max({maxLatency, s.meanLatencyMs * 1.1, s.medianLatencyMs * 1.1});
        }
        maxLatency = std::ceil(maxLatency / 100.0) * 100.0; // round ticks (n x 25 ms)
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("Decision latency per session (cue to decision)"),
                 QStringLiteral(" ms"), 0, maxLatency,
                 {latencySeries(report, QStringLiteral("mean"), QColor(0x94, 0x67, 0xbd),
                                &SessionSummary::meanLatencyMs),
                  latencySeries(report, QStringLiteral("median"), QColor(0xff, 0x7f, 0x0e),
                                &SessionSummary::medianLatencyMs)},
                 xLabels);

        // Session table on the following page(s).
        page.newPage();
        y = 0;
        setFont(p, 12, true);
        p.drawText(QRectF(0, y, w, 18 * pt), Qt::AlignLeft, QStringLiteral("Sessions"));
        y += 22 * pt;
        const QStringList headers = {QStringLiteral("Date (UTC)"),
                                     QStringLiteral("Mode"),
                                     QStringLiteral("Status"),
                                     QStringLiteral("Trials"),
                                     QStringLiteral("Accuracy [95 % CI]"),
                                     QStringLiteral("TPR"),
                                     QStringLiteral("FPR"),
                                     QStringLiteral("Min"),
                                     QStringLiteral("Latency ms")};
        const std::vector<double> columns = {0.0, 0.16, 0.27, 0.39, 0.46, 0.69, 0.77, 0.85, 0.91};
        const auto row = [&](const QStringList& cells, bool bold) {
            setFont(p, 7.5, bold);
            for (int i = 0; i < cells.size(); ++i) {
                p.drawText(QRectF(columns[static_cast<std::size_t>(i)] * w, y, 0.2 * w, 11 * pt),
                           Qt::AlignLeft | Qt::AlignVCenter, cells.at(i));
            }
            y += 12 * pt;
        };
        row(headers, true);
        for (const auto& s : report.sessions) {
            if (y > page.height() - 14 * pt) {
                page.newPage();
                y = 0;
                row(headers, true);
            }
            const auto rate = [](const db::Proportion& pr) {
                return pr.n == 0 ? QStringLiteral("–")
                                 : QStringLiteral("%1 %").arg(100.0 * pr.value, 0, 'f', 0);
            };
            row({s.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                 db::toDbString(s.mode), db::toDbString(s.status), QString::number(s.trials),
                 percent(s.accuracy), rate(s.truePositive), rate(s.falsePositive),
                 QString::number(s.minutes, 'f', 1),
                 s.accuracy.n == 0 ? QStringLiteral("–")
                                   : QString::number(s.meanLatencyMs, 'f', 0)},
                false);
        }
    }
    if (!QFileInfo(path).isFile() || QFileInfo(path).size() == 0) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: the PDF was not written").arg(path).toStdString());
    }
    return {};
}

} // namespace neurohand::report
