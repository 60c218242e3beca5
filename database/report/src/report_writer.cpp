// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/report/report_writer.h>

#include <QDir>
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

QString outcomeScaleName(db::OutcomeScale scale) {
    switch (scale) {
    case db::OutcomeScale::FuglMeyerUpperExtremity:
        return QStringLiteral("FMA-UE");
    case db::OutcomeScale::ActionResearchArmTest:
        return QStringLiteral("ARAT");
    case db::OutcomeScale::BoxAndBlock:
        return QStringLiteral("BBT");
    }
    return {};
}

QString percent(const db::Estimate& e) {
    if (!e.valid) {
        return QStringLiteral("–");
    }
    return QStringLiteral("%1 % [%2, %3]")
        .arg(100.0 * e.value, 0, 'f', 1)
        .arg(100.0 * e.low, 0, 'f', 1)
        .arg(100.0 * e.high, 0, 'f', 1);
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

/// One line in a plot: points at dates (x in days since the epoch, local time), with optional
/// interval bars and value labels.
struct Series {
    QString name;
    QColor color;
    std::vector<double> xs;
    std::vector<double> values;
    std::vector<double> lows; ///< empty: no bars
    std::vector<double> highs;
    std::vector<QString> labels; ///< empty: none; else a label beside each point
};

/// A time as days since the epoch in local time (the clinic's calendar).
double dayOf(const QDateTime& time) {
    const QDateTime local = time.toLocalTime();
    return static_cast<double>(QDate(1970, 1, 1).daysTo(local.date())) +
           static_cast<double>(local.time().msecsSinceStartOfDay()) / 86400000.0;
}

double dayOf(const QDate& date) {
    return static_cast<double>(QDate(1970, 1, 1).daysTo(date)) + 0.5;
}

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

/// A plot over dates: every series on one time axis from `fromDay` to `toDay` (whole days,
/// ticks labelled yyyy-MM-dd). The value range is padded below `yMin`, so that a value of 0 is a
/// point above the axis, never hidden in it.
void drawPlot(Page& page, const QRectF& area, const QString& title, const QString& unit,
              double yMin, double yMax, const std::vector<Series>& series, double fromDay,
              double toDay, std::optional<double> reference = std::nullopt) {
    QPainter& p = page.painter();
    const double pt = page.pt();
    setFont(p, 10, true);
    p.setPen(Qt::black);
    p.drawText(QRectF(area.left(), area.top(), area.width(), 14 * pt), Qt::AlignLeft, title);
    const QRectF plot(area.left() + 42 * pt, area.top() + 20 * pt, area.width() - 52 * pt,
                      area.height() - 50 * pt);
    p.setPen(QPen(QColor(0x99, 0x99, 0x99), 0.5 * pt));
    p.drawRect(plot);
    const double padded = yMin - 0.05 * (yMax - yMin);
    const auto yOf = [&](double v) {
        const double clamped = std::clamp(v, padded, yMax);
        return plot.bottom() - (clamped - padded) / (yMax - padded) * plot.height();
    };
    const double span = std::max(1.0, toDay - fromDay);
    const auto xOf = [&](double day) {
        return plot.left() + (day - fromDay) / span * plot.width();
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
    // Date ticks: at most 8, on whole days.
    const int days = static_cast<int>(std::ceil(span));
    const int stepDays = std::max(1, (days + 7) / 8);
    p.setPen(Qt::black);
    for (int d = 0; d <= days; d += stepDays) {
        const double day = std::floor(fromDay) + d;
        const QDate date = QDate(1970, 1, 1).addDays(static_cast<qint64>(day));
        const double x = xOf(day + 0.5);
        if (x < plot.left() || x > plot.right()) {
            continue;
        }
        p.setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 0.4 * pt));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(Qt::black);
        p.drawText(QRectF(x - 30 * pt, plot.bottom() + 3 * pt, 60 * pt, 12 * pt),
                   Qt::AlignHCenter | Qt::AlignTop, date.toString(Qt::ISODate));
    }
    double legendX = plot.left();
    for (const auto& s : series) {
        p.setPen(QPen(s.color, 1.2 * pt));
        QPainterPath path;
        for (std::size_t i = 0; i < s.values.size(); ++i) {
            const QPointF point(xOf(s.xs[i]), yOf(s.values[i]));
            if (i == 0) {
                path.moveTo(point);
            } else {
                path.lineTo(point);
            }
            if (!s.lows.empty()) {
                const double lo = yOf(s.lows[i]);
                const double hi = yOf(s.highs[i]);
                p.drawLine(QPointF(point.x(), lo), QPointF(point.x(), hi));
                p.drawLine(QPointF(point.x() - 2 * pt, lo), QPointF(point.x() + 2 * pt, lo));
                p.drawLine(QPointF(point.x() - 2 * pt, hi), QPointF(point.x() + 2 * pt, hi));
            }
            p.setBrush(s.color);
            p.drawEllipse(point, 1.8 * pt, 1.8 * pt);
            p.setBrush(Qt::NoBrush);
            if (!s.labels.empty()) {
                p.setPen(Qt::black);
                p.drawText(QRectF(point.x() + 3 * pt, point.y() - 11 * pt, 40 * pt, 10 * pt),
                           Qt::AlignLeft | Qt::AlignVCenter, s.labels[i]);
                p.setPen(QPen(s.color, 1.2 * pt));
            }
        }
        p.drawPath(path);
        p.drawLine(QPointF(legendX, area.bottom() - 8 * pt),
                   QPointF(legendX + 14 * pt, area.bottom() - 8 * pt));
        p.setPen(Qt::black);
        p.drawText(QRectF(legendX + 17 * pt, area.bottom() - 14 * pt, 130 * pt, 12 * pt),
                   Qt::AlignLeft | Qt::AlignVCenter, s.name);
        legendX += 135 * pt;
    }
}

/// A per-session proportion (only sessions of the patient-driven modes, where it is defined).
Series cueSeries(const ProgressReport& r, const QString& name, const QColor& color,
                 db::Proportion db::CueResults::*member) {
    Series s{name, color, {}, {}, {}, {}, {}};
    for (const auto& session : r.sessions) {
        const auto& p = session.cues.*member;
        if (!session.cues.fromHandEvents || p.n == 0) {
            continue;
        }
        s.xs.push_back(dayOf(session.startedAt));
        s.values.push_back(100.0 * p.value);
        s.lows.push_back(100.0 * p.low);
        s.highs.push_back(100.0 * p.high);
    }
    return s;
}

Series balancedSeries(const ProgressReport& r, const QString& name, const QColor& color) {
    Series s{name, color, {}, {}, {}, {}, {}};
    for (const auto& session : r.sessions) {
        const auto& b = session.cues.balanced;
        if (!session.cues.fromHandEvents || !b.valid) {
            continue;
        }
        s.xs.push_back(dayOf(session.startedAt));
        s.values.push_back(100.0 * b.value);
        s.lows.push_back(100.0 * b.low);
        s.highs.push_back(100.0 * b.high);
    }
    return s;
}

/// One outcome scale as % of its maximum, each point labelled with its score.
Series outcomeSeries(const ProgressReport& r, db::OutcomeScale scale, const QColor& color) {
    Series s{
        QStringLiteral("%1 (of %2)").arg(outcomeScaleName(scale)).arg(db::outcomeMaximum(scale)),
        color,
        {},
        {},
        {},
        {},
        {}};
    for (const auto& m : r.outcomes) {
        if (m.scale != scale) {
            continue;
        }
        s.xs.push_back(dayOf(m.assessedOn));
        s.values.push_back(100.0 * m.total / db::outcomeMaximum(scale));
        s.labels.push_back(QString::number(m.total));
    }
    return s;
}

Series minutesSeries(const ProgressReport& r, const QString& name, const QColor& color,
                     db::SessionMode mode) {
    Series s{name, color, {}, {}, {}, {}, {}};
    for (const auto& session : r.sessions) {
        if (session.mode != mode) {
            continue;
        }
        s.xs.push_back(dayOf(session.startedAt));
        s.values.push_back(session.minutes);
    }
    return s;
}

QString rating(const std::optional<int>& value) {
    return value ? QString::number(*value) : QStringLiteral("–");
}

QString ratings(const std::optional<db::SessionNotes>& notes, bool fatigue) {
    if (!notes) {
        return QStringLiteral("–");
    }
    return QStringLiteral("%1/%2").arg(rating(fatigue ? notes->fatigueBefore : notes->painBefore),
                                       rating(fatigue ? notes->fatigueAfter : notes->painAfter));
}

} // namespace

QString progressCsv(const ProgressReport& report) {
    QString out;
    QTextStream stream(&out);
    stream << "patient_code,session_id,started_at_utc,mode,status,end_cause,trials,decided,correct,"
              "accuracy,accuracy_ci_low,accuracy_ci_high,tpr,tpr_ci_low,tpr_ci_high,fpr,"
              "fpr_ci_low,fpr_ci_high,minutes,mean_latency_ms,median_latency_ms,mode_as_chosen,"
              "figures_from,move_cues,move_successes,move_success,move_ci_low,move_ci_high,"
              "rest_cues,rest_successes,rest_success,rest_ci_low,rest_ci_high,balanced_accuracy,"
              "balanced_ci_low,balanced_ci_high,patient_closures,assisted_closures,"
              "closures_recorded,fatigue_before,fatigue_after,pain_before,pain_after,"
              "adverse_events,notes\n";
    const auto optional = [](const std::optional<int>& v) {
        return v ? QString::number(*v) : QString();
    };
    for (const auto& s : report.sessions) {
        const db::CueResults& c = s.cues;
        stream << csvField(report.patient.fields.code) << ',' << s.sessionId << ','
               << s.startedAt.toUTC().toString(Qt::ISODate) << ',' << db::toDbString(s.mode) << ','
               << db::toDbString(s.status) << ',' << db::toDbString(s.endCause) << ',' << s.trials
               << ',' << s.accuracy.n << ',' << s.accuracy.successes << ','
               << number(s.accuracy.value) << ',' << number(s.accuracy.low) << ','
               << number(s.accuracy.high) << ',' << number(s.truePositive.value) << ','
               << number(s.truePositive.low) << ',' << number(s.truePositive.high) << ','
               << number(s.falsePositive.value) << ',' << number(s.falsePositive.low) << ','
               << number(s.falsePositive.high) << ',' << number(s.minutes, 2) << ','
               << number(s.meanLatencyMs, 1) << ',' << number(s.medianLatencyMs, 1) << ','
               << (s.modeAsChosen ? 1 : 0) << ',' << (c.fromHandEvents ? "hand" : "decoder") << ','
               << c.moveCues.n << ',' << c.moveCues.successes << ',' << number(c.moveCues.value)
               << ',' << number(c.moveCues.low) << ',' << number(c.moveCues.high) << ','
               << c.restCues.n << ',' << c.restCues.successes << ',' << number(c.restCues.value)
               << ',' << number(c.restCues.low) << ',' << number(c.restCues.high) << ','
               << (c.balanced.valid ? number(c.balanced.value) : QString()) << ','
               << (c.balanced.valid ? number(c.balanced.low) : QString()) << ','
               << (c.balanced.valid ? number(c.balanced.high) : QString()) << ','
               << c.patientClosures << ',' << c.assistedClosures << ','
               << (c.closuresRecorded ? 1 : 0) << ','
               << optional(s.notes ? s.notes->fatigueBefore : std::nullopt) << ','
               << optional(s.notes ? s.notes->fatigueAfter : std::nullopt) << ','
               << optional(s.notes ? s.notes->painBefore : std::nullopt) << ','
               << optional(s.notes ? s.notes->painAfter : std::nullopt) << ',' << s.adverseEvents
               << ',' << csvField(s.notes ? s.notes->notes : QString()) << '\n';
    }
    return out;
}

QString outcomesCsv(const ProgressReport& report) {
    QString out;
    QTextStream stream(&out);
    stream << "patient_code,assessed_on,scale,total,maximum,items,notes\n";
    for (const auto& m : report.outcomes) {
        QStringList items;
        for (const auto& [key, value] : m.items) {
            items << QStringLiteral("%1=%2").arg(key).arg(value);
        }
        stream << csvField(report.patient.fields.code) << ',' << m.assessedOn.toString(Qt::ISODate)
               << ',' << db::toDbString(m.scale) << ',' << m.total << ','
               << db::outcomeMaximum(m.scale) << ',' << csvField(items.join(QLatin1Char(';')))
               << ',' << csvField(m.notes) << '\n';
    }
    return out;
}

QString adverseEventsCsv(const ProgressReport& report) {
    QString out;
    QTextStream stream(&out);
    stream << "patient_code,occurred_at_utc,session_id,type,severity,description,action_taken\n";
    for (const auto& e : report.adverseEvents) {
        stream << csvField(report.patient.fields.code) << ','
               << e.occurredAt.toUTC().toString(Qt::ISODate) << ','
               << (e.sessionId ? QString::number(*e.sessionId) : QString()) << ','
               << db::toDbString(e.type) << ',' << db::toDbString(e.severity) << ','
               << csvField(e.description) << ',' << csvField(e.actionTaken) << '\n';
    }
    return out;
}

QString companionPath(const QString& path, const QString& part) {
    const QFileInfo info(path);
    const QString suffix = info.suffix().isEmpty() ? QStringLiteral("csv") : info.suffix();
    return info.dir().filePath(info.completeBaseName() + QLatin1Char('-') + part +
                               QLatin1Char('.') + suffix);
}

namespace {

Result<void> writeText(const QString& path, const QString& text) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        return fail(
            ErrorCode::Io,
            QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    }
    file.write(text.toUtf8());
    if (!file.commit()) {
        return fail(
            ErrorCode::Io,
            QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()).toStdString());
    }
    return {};
}

} // namespace

Result<void> writeProgressCsv(const ProgressReport& report, const QString& path) {
    for (const auto& [file, text] :
         {std::pair{path, progressCsv(report)},
          std::pair{companionPath(path, QStringLiteral("outcomes")), outcomesCsv(report)},
          std::pair{companionPath(path, QStringLiteral("adverse-events")),
                    adverseEventsCsv(report)}}) {
        if (auto ok = writeText(file, text); !ok) {
            return ok;
        }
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
            QStringLiteral("%1 · %2 · active (BCI) %3 min · assist as needed %4 min · passive "
                           "%5 min")
                .arg(counted(static_cast<qsizetype>(report.sessions.size()), "session", "sessions"),
                     counted(report.totalTrials, "trial", "trials"))
                .arg(report.activeMinutes, 0, 'f', 1)
                .arg(report.assistMinutes, 0, 'f', 1)
                .arg(report.passiveMinutes, 0, 'f', 1),
            QStringLiteral("Patient-driven sessions: move cues closed by the patient %1, rest "
                           "cues stayed open %2, balanced %3 (95 % intervals)")
                .arg(percent(report.moveCueSuccess), percent(report.restCueSuccess),
                     percent(report.balancedAccuracy)),
            QStringLiteral("The decoder: accuracy %1 (95 % Wilson interval) over %2 decided "
                           "trials · %3 adverse event(s) · %4 outcome assessment(s)")
                .arg(percent(report.overallAccuracy))
                .arg(report.overallAccuracy.n)
                .arg(report.adverseEvents.size())
                .arg(report.outcomes.size()),
            QStringLiteral("Generated %1 UTC")
                .arg(report.generatedAt.toString(QStringLiteral("yyyy-MM-dd HH:mm"))),
        };
        for (const auto& line : summary) {
            p.drawText(QRectF(0, y, w, 13 * pt), Qt::AlignLeft, line);
            y += 14 * pt;
        }
        y += 8 * pt;
        // One time axis for the sessions, the outcome measures and the practice: from the first
        // to the last date of any of them, a day of margin on each side.
        double fromDay = dayOf(report.generatedAt);
        double toDay = fromDay;
        for (const auto& s : report.sessions) {
            fromDay = std::min(fromDay, dayOf(s.startedAt));
            toDay = std::max(toDay, dayOf(s.startedAt));
        }
        for (const auto& m : report.outcomes) {
            fromDay = std::min(fromDay, dayOf(m.assessedOn));
            toDay = std::max(toDay, dayOf(m.assessedOn));
        }
        if (!report.sessions.empty() || !report.outcomes.empty()) {
            toDay = std::min(toDay, dayOf(report.generatedAt)); // nothing after today
        }
        fromDay = std::floor(fromDay) - 1.0;
        toDay = std::floor(toDay) + 2.0;
        const double plotHeight = (page.height() - y) / 3.0;
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("Patient-driven success per session by date (95 % CI; dashed: "
                                "chance)"),
                 QStringLiteral(" %"), 0, 100,
                 {balancedSeries(report, QStringLiteral("balanced"), QColor(0x1f, 0x77, 0xb4)),
                  cueSeries(report, QStringLiteral("move cues: closed"), QColor(0x2c, 0xa0, 0x2c),
                            &db::CueResults::moveCues),
                  cueSeries(report, QStringLiteral("rest cues: stayed open"),
                            QColor(0xd6, 0x27, 0x28), &db::CueResults::restCues)},
                 fromDay, toDay, 50.0);
        y += plotHeight;
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("Outcome measures by date (% of the scale's maximum; labels: "
                                "score)"),
                 QStringLiteral(" %"), 0, 100,
                 {outcomeSeries(report, db::OutcomeScale::FuglMeyerUpperExtremity,
                                QColor(0x94, 0x67, 0xbd)),
                  outcomeSeries(report, db::OutcomeScale::ActionResearchArmTest,
                                QColor(0xff, 0x7f, 0x0e)),
                  outcomeSeries(report, db::OutcomeScale::BoxAndBlock, QColor(0x17, 0xbe, 0xcf))},
                 fromDay, toDay);
        y += plotHeight;
        double maxMinutes = 10.0;
        for (const auto& s : report.sessions) {
            maxMinutes = std::max(maxMinutes, s.minutes * 1.1);
        }
        maxMinutes = std::ceil(maxMinutes / 10.0) * 10.0;
        drawPlot(page, QRectF(0, y, w, plotHeight - 6 * pt),
                 QStringLiteral("Minutes of practice per run by date"), QStringLiteral(""), 0,
                 maxMinutes,
                 {minutesSeries(report, QStringLiteral("active BCI"), QColor(0x1f, 0x4e, 0x79),
                                db::SessionMode::Active),
                  minutesSeries(report, QStringLiteral("assist as needed"),
                                QColor(0x2c, 0xa0, 0x2c), db::SessionMode::AssistAsNeeded),
                  minutesSeries(report, QStringLiteral("passive"), QColor(0x4a, 0xa3, 0xa3),
                                db::SessionMode::Passive)},
                 fromDay, toDay);

        // Tables on the following page(s): sessions, outcome measures, adverse events, plans,
        // session notes.
        page.newPage();
        y = 0;
        const auto heading = [&](const QString& text) {
            if (y > page.height() - 60 * pt) {
                page.newPage();
                y = 0;
            }
            y += 6 * pt;
            setFont(p, 12, true);
            p.drawText(QRectF(0, y, w, 18 * pt), Qt::AlignLeft, text);
            y += 22 * pt;
        };
        const auto table = [&](const QStringList& headers, const std::vector<double>& columns,
                               const std::vector<QStringList>& rows) {
            const auto line = [&](const QStringList& cells, bool bold) {
                setFont(p, 7.5, bold);
                for (int i = 0; i < cells.size(); ++i) {
                    const double left = columns[static_cast<std::size_t>(i)] * w;
                    const double right =
                        i + 1 < cells.size() ? columns[static_cast<std::size_t>(i) + 1] * w : w;
                    p.drawText(QRectF(left, y, right - left - 2 * pt, 11 * pt),
                               Qt::AlignLeft | Qt::AlignVCenter,
                               p.fontMetrics().elidedText(cells.at(i), Qt::ElideRight,
                                                          static_cast<int>(right - left - 2 * pt)));
                }
                y += 12 * pt;
            };
            line(headers, true);
            for (const auto& cells : rows) {
                if (y > page.height() - 14 * pt) {
                    page.newPage();
                    y = 0;
                    line(headers, true);
                }
                line(cells, false);
            }
            if (rows.empty()) {
                line({QStringLiteral("none recorded")}, false);
            }
        };
        const auto rate = [](const db::Proportion& pr) {
            return pr.n == 0 ? QStringLiteral("–")
                             : QStringLiteral("%1/%2").arg(pr.successes).arg(pr.n);
        };
        heading(QStringLiteral("Sessions"));
        std::vector<QStringList> sessionRows;
        for (const auto& s : report.sessions) {
            sessionRows.push_back(
                {s.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                 db::toDbString(s.mode) + (s.modeAsChosen ? QString() : QStringLiteral("*")),
                 db::endedEarly(s.status, s.endCause) ? QStringLiteral("ended early")
                                                      : db::toDbString(s.status),
                 QString::number(s.trials), rate(s.cues.moveCues), rate(s.cues.restCues),
                 percent(s.cues.balanced), percent(s.accuracy), QString::number(s.minutes, 'f', 1),
                 ratings(s.notes, true), ratings(s.notes, false),
                 QString::number(s.adverseEvents)});
        }
        table({QStringLiteral("Date (UTC)"), QStringLiteral("Mode"), QStringLiteral("Status"),
               QStringLiteral("Trials"), QStringLiteral("Move ok"), QStringLiteral("Rest ok"),
               QStringLiteral("Balanced [95 % CI]"), QStringLiteral("Decoder [95 % CI]"),
               QStringLiteral("Min"), QStringLiteral("Fatigue"), QStringLiteral("Pain"),
               QStringLiteral("AE")},
              {0.0, 0.13, 0.26, 0.35, 0.40, 0.47, 0.54, 0.68, 0.82, 0.86, 0.92, 0.97}, sessionRows);
        setFont(p, 7);
        p.drawText(QRectF(0, y, w, 22 * pt), Qt::AlignLeft | Qt::TextWordWrap,
                   QStringLiteral("Move ok: move cues on which the patient closed the hand; rest "
                                  "ok: rest cues on which it stayed open (passive and calibration "
                                  "sessions: the decoder's decisions). Fatigue, pain: before/after "
                                  "(0–10). * mode stored before schema 6: assist-as-needed "
                                  "sessions appear as active."));
        y += 24 * pt;

        heading(QStringLiteral("Outcome measures"));
        std::vector<QStringList> outcomeRows;
        for (const auto& m : report.outcomes) {
            QStringList items;
            for (const auto& [key, value] : m.items) {
                items << QStringLiteral("%1 %2").arg(key).arg(value);
            }
            outcomeRows.push_back(
                {m.assessedOn.toString(Qt::ISODate), outcomeScaleName(m.scale),
                 QStringLiteral("%1 / %2").arg(m.total).arg(db::outcomeMaximum(m.scale)),
                 items.join(QStringLiteral(", ")), m.notes});
        }
        table({QStringLiteral("Date"), QStringLiteral("Scale"), QStringLiteral("Total"),
               QStringLiteral("Items"), QStringLiteral("Notes")},
              {0.0, 0.13, 0.25, 0.37, 0.70}, outcomeRows);

        heading(QStringLiteral("Adverse events"));
        std::vector<QStringList> eventRows;
        for (const auto& e : report.adverseEvents) {
            eventRows.push_back({e.occurredAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                                 db::toDbString(e.type), db::toDbString(e.severity), e.description,
                                 e.actionTaken});
        }
        table({QStringLiteral("When (UTC)"), QStringLiteral("Type"), QStringLiteral("Severity"),
               QStringLiteral("What happened"), QStringLiteral("Action taken")},
              {0.0, 0.15, 0.32, 0.42, 0.72}, eventRows);

        heading(QStringLiteral("Therapy plan and dose"));
        std::vector<QStringList> planRows;
        for (const auto& plan : report.plans) {
            planRows.push_back(
                {plan.startsOn.toString(Qt::ISODate), QString::number(plan.sessionsPerWeek),
                 QString::number(plan.runsPerSession), QString::number(plan.minutesPerRun),
                 QString::number(plan.totalSessions), plan.notes});
        }
        table({QStringLiteral("From"), QStringLiteral("Sessions/week"),
               QStringLiteral("Runs/session"), QStringLiteral("Min/run"), QStringLiteral("Course"),
               QStringLiteral("Notes")},
              {0.0, 0.13, 0.28, 0.42, 0.54, 0.66}, planRows);
        const db::DoseSummary& d = report.dose;
        setFont(p, 8);
        p.drawText(
            QRectF(0, y, w, 24 * pt), Qt::AlignLeft | Qt::TextWordWrap,
            QStringLiteral("Delivered: %1 sessions, %2 runs, %3 min of practice; hand closures "
                           "driven by the patient %4, by the assist or device %5.%6")
                .arg(d.therapySessions)
                .arg(d.runs)
                .arg(d.practiceMinutes, 0, 'f', 0)
                .arg(d.patientClosures)
                .arg(d.assistedClosures)
                .arg(d.planned ? QStringLiteral(" Due under the plan by the report's date: %1 "
                                                "sessions, %2 runs, %3 min.")
                                     .arg(d.plannedSessions)
                                     .arg(d.plannedRuns)
                                     .arg(d.plannedMinutes, 0, 'f', 0)
                               : QString()));
        y += 26 * pt;

        heading(QStringLiteral("Session notes"));
        std::vector<QStringList> noteRows;
        for (const auto& s : report.sessions) {
            if (s.notes && !s.notes->notes.isEmpty()) {
                noteRows.push_back(
                    {s.startedAt.toUTC().toString(QStringLiteral("yyyy-MM-dd HH:mm")),
                     s.notes->notes});
            }
        }
        table({QStringLiteral("Session (UTC)"), QStringLiteral("Notes")}, {0.0, 0.16}, noteRows);
    }
    if (!QFileInfo(path).isFile() || QFileInfo(path).size() == 0) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: the PDF was not written").arg(path).toStdString());
    }
    return {};
}

} // namespace neurohand::report
