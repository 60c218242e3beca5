// SPDX-License-Identifier: GPL-3.0-or-later
#include "clinical_format.h"
#include "record_format.h"
#include "touch_style.h"

#include <neurohand/db/worker.h>
#include <neurohand/report/report_writer.h>
#include <neurohand/ui/reports_page.h>

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QStackedWidget>
#include <QStandardPaths>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace neurohand::ui {

namespace {

const QColor kAccuracyColour(0x1f, 0x4e, 0x79);
const QColor kTprColour(0x10, 0x7c, 0x10);
const QColor kFprColour(0xa4, 0x26, 0x2c);
const QColor kActiveColour(0x1f, 0x4e, 0x79);
const QColor kAssistColour(0x6a, 0xa8, 0x4f);
const QColor kPassiveColour(0x4a, 0xa3, 0xa3);
const std::array kOutcomeColours = {QColor(0x7b, 0x3f, 0x9e), QColor(0xd9, 0x7a, 0x0b),
                                    QColor(0x17, 0x8f, 0xa6)};
constexpr double kDaySec = 86400.0;

/// A date axis ticked on whole days, at noon, where a day's points and bars stand. The
/// library's own steps include half days: two sessions a day apart were labelled
/// "17 Dec, 17 Dec, 18 Dec, 18 Dec".
class DayTicker final : public QCPAxisTickerDateTime {
protected:
    double getTickStep(const QCPRange& range) override {
        constexpr double kMonth = 28.0 * kDaySec;
        const double step = QCPAxisTickerDateTime::getTickStep(range);
        if (step >= kMonth) {
            return step; // the library keeps such ticks on the same day of each month
        }
        mDateStrategy = dsNone; // whole days from the noon origin
        return std::max(kDaySec, std::round(step / kDaySec) * kDaySec);
    }
};

/// Keys of the date axis: seconds since the epoch (QCPAxisTickerDateTime).
double keyOf(const QDateTime& time) {
    return QCPAxisTickerDateTime::dateTimeToKey(time);
}

/// Noon of a local day, so that a day's bar sits on its date tick.
double keyOf(const QDate& day) {
    return QCPAxisTickerDateTime::dateTimeToKey(QDateTime(day, QTime(12, 0)));
}

QCustomPlot* makePlot(QWidget* parent, const QString& objectName, QCPTextElement*& title) {
    auto* plot = new QCustomPlot(parent);
    plot->setObjectName(objectName);
    plot->setMinimumHeight(150);
    plot->setNoAntialiasingOnDrag(true);
    plot->plotLayout()->insertRow(0);
    QFont titleFont = plot->font();
    titleFont.setPointSizeF(11);
    titleFont.setBold(true);
    title = new QCPTextElement(plot, QString(), titleFont);
    plot->plotLayout()->addElement(0, 0, title);
    QFont tickFont = plot->font();
    tickFont.setPointSizeF(9);
    for (QCPAxis* axis : {plot->xAxis, plot->yAxis}) {
        axis->setTickLabelFont(tickFont);
        axis->setLabelFont(tickFont);
    }
    // Every plot runs over the calendar: one date axis for sessions, outcomes and practice.
    QSharedPointer<QCPAxisTickerDateTime> ticker(new DayTicker);
    ticker->setTickOrigin(
        QCPAxisTickerDateTime::dateTimeToKey(QDateTime(QDate(2000, 1, 1), QTime(12, 0))));
    ticker->setDateTimeFormat(QStringLiteral("d MMM")); // and the language's, by retranslate()
    ticker->setTickCount(5);
    ticker->setTickStepStrategy(QCPAxisTicker::tssMeetTickCount);
    plot->xAxis->setTicker(ticker);
    // The legend goes in a row of its own under the axes, so that it never hides a point.
    plot->legend->setFont(tickFont);
    plot->legend->setVisible(true);
    plot->legend->setBorderPen(Qt::NoPen);
    plot->legend->setBrush(Qt::NoBrush);
    plot->legend->setFillOrder(QCPLayoutGrid::foColumnsFirst);
    plot->legend->setColumnSpacing(16);
    plot->legend->setMargins(QMargins(4, 0, 4, 2));
    plot->axisRect()->insetLayout()->take(plot->legend);
    plot->plotLayout()->addElement(2, 0, plot->legend);
    plot->plotLayout()->setRowStretchFactor(2, 0.001);
    plot->plotLayout()->setRowSpacing(0);
    return plot;
}

QPen pen(const QColor& colour, double width = 2.0) {
    QPen p(colour);
    p.setWidthF(width);
    return p;
}

} // namespace

ReportsPage::ReportsPage(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 12, 16, 12);
    layout->setSpacing(6);

    m_heading = makeHeading(this, QStringLiteral("heading"));
    layout->addWidget(m_heading);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("reports.summary"));
    m_summary->setWordWrap(true);
    QFont summaryFont = m_summary->font();
    summaryFont.setPointSizeF(12);
    m_summary->setFont(summaryFont);
    layout->addWidget(m_summary);

    m_body = new QStackedWidget(this);
    m_empty = new QLabel(m_body);
    m_empty->setObjectName(QStringLiteral("reports.empty"));
    m_empty->setAlignment(Qt::AlignCenter);
    m_empty->setWordWrap(true);
    QFont emptyFont = m_empty->font();
    emptyFont.setPointSizeF(14);
    m_empty->setFont(emptyFont);
    m_empty->setStyleSheet(QStringLiteral("color: #555;"));
    m_body->addWidget(m_empty);
    auto* plots = new QWidget(m_body);
    auto* grid = new QGridLayout(plots);
    grid->setContentsMargins(0, 0, 0, 0);
    grid->setSpacing(6);
    m_accuracyPlot = makePlot(plots, QStringLiteral("reports.accuracyPlot"), m_plotTitles[0]);
    m_ratesPlot = makePlot(plots, QStringLiteral("reports.outcomesPlot"), m_plotTitles[1]);
    m_minutesPlot = makePlot(plots, QStringLiteral("reports.minutesPlot"), m_plotTitles[2]);
    // Two legend entries a row: the names stay whole at the touchscreen's width.
    m_accuracyPlot->legend->setWrap(2);
    m_minutesPlot->legend->setWrap(2);
    grid->addWidget(m_accuracyPlot, 0, 0, 2, 1);
    grid->addWidget(m_ratesPlot, 0, 1);
    grid->addWidget(m_minutesPlot, 1, 1);
    grid->setColumnStretch(0, 1);
    grid->setColumnStretch(1, 1);
    m_body->addWidget(plots);
    layout->addWidget(m_body, 1);

    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(8);
    m_exportPdf = new QPushButton(this);
    m_exportPdf->setObjectName(QStringLiteral("reports.exportPdf"));
    m_exportCsv = new QPushButton(this);
    m_exportCsv->setObjectName(QStringLiteral("reports.exportCsv"));
    m_reload = new QPushButton(this);
    m_reload->setObjectName(QStringLiteral("reports.reload"));
    for (QPushButton* button : {m_exportPdf, m_exportCsv, m_reload}) {
        makeTouchFriendly(button);
        button->setMinimumHeight(kPrimaryActionPx);
        button->setMinimumWidth(140);
        buttons->addWidget(button);
    }
    m_exportPdf->setEnabled(false);
    m_exportCsv->setEnabled(false);
    buttons->addStretch(1);
    layout->addLayout(buttons);
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("reports.message"));
    m_message->setWordWrap(true);
    m_message->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_message);

    connect(m_exportPdf, &QPushButton::clicked, this, [this] { exportPdf(); });
    connect(m_exportCsv, &QPushButton::clicked, this, [this] { exportCsv(); });
    connect(m_reload, &QPushButton::clicked, this, &ReportsPage::reload);

    retranslate();
}

void ReportsPage::setDatabase(db::DatabaseWorker* worker) {
    m_worker = worker;
    if (m_patient) {
        reload();
    }
}

void ReportsPage::setPatient(const db::Patient& patient) {
    if (!m_patient || m_patient->id != patient.id) {
        m_report.reset();
        m_message->clear();
    }
    m_patient = patient;
    showReport();
    reload();
}

void ReportsPage::setExportFolder(const QString& folder) {
    m_exportFolder = folder;
}

QString ReportsPage::exportFolder() const {
    if (!m_exportFolder.isEmpty()) {
        return m_exportFolder;
    }
    QString dataDir = QCoreApplication::instance()->property("neurohandDataDir").toString();
    if (dataDir.isEmpty()) {
        dataDir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    }
    return QDir(dataDir).filePath(QStringLiteral("reports"));
}

void ReportsPage::reload() {
    const unsigned generation = ++m_generation;
    if (!m_patient) {
        return;
    }
    if (m_worker == nullptr) {
        showMessage(tr("No database is open."), true);
        return;
    }
    const QString code = m_patient->fields.code;
    m_worker->submit<db::ProgressReport>(
        [code](const db::Connection& connection) {
            return db::loadProgressReport(connection, code);
        },
        this,
        [this, generation](Result<db::ProgressReport> result) {
            if (generation != m_generation) {
                return; // another patient, or a newer reload, is under way
            }
            if (!result) {
                const QString message = errorText(result.error());
                showMessage(message, true);
                Q_EMIT loadFailed(message);
                return;
            }
            m_report = std::move(*result);
            showReport();
            Q_EMIT reportLoaded();
        });
}

QString ReportsPage::exportPdf() {
    return exportAs(Format::Pdf);
}

QString ReportsPage::exportCsv() {
    return exportAs(Format::Csv);
}

QString ReportsPage::exportAs(Format format) {
    if (!m_report) {
        showMessage(tr("The report has not been read yet."), true);
        return {};
    }
    const QString folder = exportFolder();
    if (!QDir().mkpath(folder)) {
        showMessage(tr("The folder %1 could not be created.").arg(folder), true);
        return {};
    }
    const QString name =
        QStringLiteral("%1-progress-%2.%3")
            .arg(m_report->patient.fields.code,
                 QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmm")),
                 format == Format::Pdf ? QStringLiteral("pdf") : QStringLiteral("csv"));
    const QString path = QDir(folder).filePath(name);
    const auto written = format == Format::Pdf ? report::writeProgressPdf(*m_report, path)
                                               : report::writeProgressCsv(*m_report, path);
    if (!written) {
        showMessage(errorText(written.error()), true);
        return {};
    }
    showMessage(tr("Saved: %1").arg(QDir::toNativeSeparators(path)), false);
    Q_EMIT exported(path);
    return path;
}

void ReportsPage::showMessage(const QString& text, bool error) {
    m_message->setStyleSheet(error ? QStringLiteral("color: #a4262c;")
                                   : QStringLiteral("color: #107c10;"));
    m_message->setText(text);
}

void ReportsPage::showReport() {
    m_exportPdf->setEnabled(m_report.has_value());
    m_exportCsv->setEnabled(m_report.has_value());
    if (!m_patient) {
        m_summary->clear();
        m_empty->setText(tr("Choose a patient on the Patients page to see their progress."));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    const QString code = isolated(m_patient->fields.code); // its own direction in Arabic
    if (!m_report) {
        m_summary->setText(tr("Progress of %1").arg(code));
        m_empty->setText(tr("Reading the progress of %1…").arg(code));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    const QLocale locale;
    const int sessionCount = static_cast<int>(m_report->sessions.size());
    const int trialCount = static_cast<int>(m_report->totalTrials);
    //: %1 patient code, %2 "N sessions", %3 "N trials", %4 balanced success with its interval,
    //: %5 the decoder's accuracy with its interval
    m_summary->setText(tr("%1: %2, %3, balanced success %4, decoder accuracy %5")
                           .arg(code, tr("%Ln session(s)", nullptr, sessionCount),
                                tr("%Ln trial(s)", nullptr, trialCount),
                                estimateText(m_report->balancedAccuracy),
                                proportionText(m_report->overallAccuracy)));
    if (m_report->sessions.empty()) {
        m_empty->setText(tr("No sessions yet for %1").arg(code));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    m_body->setCurrentIndex(1);
    drawPlots();
}

void ReportsPage::drawPlots() {
    const auto& sessions = m_report->sessions;
    // One date range for the three plots: every session and assessment, a day of margin.
    QDate first = QDate::currentDate();
    QDate last = first;
    bool any = false;
    const auto cover = [&](const QDate& day) {
        first = any ? std::min(first, day) : day;
        last = any ? std::max(last, day) : day;
        any = true;
    };
    for (const auto& s : sessions) {
        cover(s.startedAt.toLocalTime().date());
    }
    for (const auto& m : m_report->outcomes) {
        cover(m.assessedOn);
    }
    const double fromKey = keyOf(QDateTime(first.addDays(-1), QTime(0, 0)));
    const double toKey = keyOf(QDateTime(last.addDays(2), QTime(0, 0)));

    // Patient-driven success per session: balanced (with its 95 % interval), move and rest
    // cues. Passive and calibration sessions are not the patient's and are left out.
    QVector<double> x, balanced, minus, plus, moveX, move, restX, rest;
    for (const auto& s : sessions) {
        if (!s.cues.fromHandEvents) {
            continue;
        }
        const double key = keyOf(s.startedAt);
        if (s.cues.balanced.valid) {
            x << key;
            balanced << 100.0 * s.cues.balanced.value;
            minus << 100.0 * (s.cues.balanced.value - s.cues.balanced.low);
            plus << 100.0 * (s.cues.balanced.high - s.cues.balanced.value);
        }
        if (s.cues.moveCues.n > 0) {
            moveX << key;
            move << 100.0 * s.cues.moveCues.value;
        }
        if (s.cues.restCues.n > 0) {
            restX << key;
            rest << 100.0 * s.cues.restCues.value;
        }
    }
    m_accuracyPlot->clearPlottables();
    m_accuracyPlot->clearItems();
    auto* graph = m_accuracyPlot->addGraph();
    graph->setName(tr("balanced"));
    graph->setPen(pen(kAccuracyColour));
    graph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 8));
    graph->setData(x, balanced, true);
    auto* bars = new QCPErrorBars(m_accuracyPlot->xAxis, m_accuracyPlot->yAxis);
    bars->setName(tr("95 % CI"));
    bars->setDataPlottable(graph);
    bars->setData(minus, plus);
    bars->setPen(pen(kAccuracyColour, 1.5));
    bars->setWhiskerWidth(8);
    auto* moveGraph = m_accuracyPlot->addGraph();
    moveGraph->setName(tr("move cues: closed"));
    moveGraph->setPen(Qt::NoPen);
    moveGraph->setLineStyle(QCPGraph::lsNone);
    moveGraph->setScatterStyle(
        QCPScatterStyle(QCPScatterStyle::ssTriangle, kTprColour, kTprColour, 7));
    moveGraph->setData(moveX, move, true);
    auto* restGraph = m_accuracyPlot->addGraph();
    restGraph->setName(tr("rest cues: open"));
    restGraph->setPen(Qt::NoPen);
    restGraph->setLineStyle(QCPGraph::lsNone);
    restGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, kFprColour, 6));
    restGraph->setData(restX, rest, true);
    auto* chance = new QCPItemStraightLine(m_accuracyPlot);
    chance->point1->setCoords(0, 50);
    chance->point2->setCoords(1, 50);
    QPen chancePen(QColor(0x88, 0x88, 0x88));
    chancePen.setStyle(Qt::DashLine);
    chance->setPen(chancePen);
    m_accuracyPlot->yAxis->setLabel(tr("success (%)"));
    m_accuracyPlot->xAxis->setRange(fromKey, toKey);
    // A little below 0: a rate of 0 is a point above the axis, not hidden in it.
    m_accuracyPlot->yAxis->setRange(-6, 106);
    m_accuracyPlot->replot();

    // Outcome measures by date, as % of each scale's maximum (the score in the legend's scale).
    m_ratesPlot->clearPlottables();
    const std::array scales = {db::OutcomeScale::FuglMeyerUpperExtremity,
                               db::OutcomeScale::ActionResearchArmTest,
                               db::OutcomeScale::BoxAndBlock};
    for (std::size_t i = 0; i < scales.size(); ++i) {
        QVector<double> keys, values;
        for (const auto& m : m_report->outcomes) {
            if (m.scale == scales[i]) {
                keys << keyOf(m.assessedOn);
                values << 100.0 * m.total / db::outcomeMaximum(scales[i]);
            }
        }
        auto* outcome = m_ratesPlot->addGraph();
        //: legend of the outcome plot, e.g. "FMA-UE (of 66)"
        outcome->setName(tr("%1 (of %2)")
                             .arg(outcomeScaleShortText(scales[i]),
                                  QLocale().toString(db::outcomeMaximum(scales[i]))));
        outcome->setPen(pen(kOutcomeColours[i]));
        outcome->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
        outcome->setData(keys, values, true);
    }
    m_ratesPlot->yAxis->setLabel(tr("% of maximum"));
    m_ratesPlot->xAxis->setRange(fromKey, toKey);
    m_ratesPlot->yAxis->setRange(-6, 106);
    m_ratesPlot->replot();

    // Practice time per day, stacked by mode (calibration sessions count as none).
    std::map<QDate, std::array<double, 3>> perDay;
    for (const auto& s : sessions) {
        const int column = s.mode == db::SessionMode::Active           ? 0
                           : s.mode == db::SessionMode::AssistAsNeeded ? 1
                           : s.mode == db::SessionMode::Passive        ? 2
                                                                       : -1;
        if (column >= 0) {
            perDay[s.startedAt.toLocalTime().date()][static_cast<std::size_t>(column)] += s.minutes;
        }
    }
    m_minutesPlot->clearPlottables();
    const std::array<std::pair<QString, QColor>, 3> modes = {
        std::pair{tr("active BCI: %1 min").arg(QLocale().toString(m_report->activeMinutes, 'f', 1)),
                  kActiveColour},
        std::pair{
            tr("assist as needed: %1 min").arg(QLocale().toString(m_report->assistMinutes, 'f', 1)),
            kAssistColour},
        std::pair{
            tr("passive assist: %1 min").arg(QLocale().toString(m_report->passiveMinutes, 'f', 1)),
            kPassiveColour}};
    QCPBars* below = nullptr;
    double maxMinutes = 1.0;
    for (std::size_t m = 0; m < modes.size(); ++m) {
        auto* barsOfMode = new QCPBars(m_minutesPlot->xAxis, m_minutesPlot->yAxis);
        barsOfMode->setName(modes[m].first);
        barsOfMode->setPen(Qt::NoPen);
        barsOfMode->setBrush(modes[m].second);
        barsOfMode->setWidth(0.6 * kDaySec);
        QVector<double> keys, values;
        for (const auto& [day, minutes] : perDay) {
            keys << keyOf(day);
            values << minutes[m];
        }
        barsOfMode->setData(keys, values, true);
        if (below != nullptr) {
            barsOfMode->moveAbove(below);
        }
        below = barsOfMode;
    }
    for (const auto& [day, minutes] : perDay) {
        maxMinutes = std::max(maxMinutes, minutes[0] + minutes[1] + minutes[2]);
    }
    m_minutesPlot->yAxis->setLabel(tr("minutes"));
    m_minutesPlot->xAxis->setRange(fromKey, toKey);
    m_minutesPlot->yAxis->setRange(0, std::ceil(maxMinutes * 1.25));
    m_minutesPlot->replot();
}

void ReportsPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ReportsPage::retranslate() {
    for (QCustomPlot* plot : {m_accuracyPlot, m_ratesPlot, m_minutesPlot}) {
        plot->setLocale(plotLocale()); // tick labels in the language's digits
        if (auto ticker = plot->xAxis->ticker().dynamicCast<QCPAxisTickerDateTime>()) {
            //: The day ticks of the report plots, as a Qt date format (d day, MMM month name):
            //: German writes the day with a point, "17. Dez."
            ticker->setDateTimeFormat(tr("d MMM"));
        }
    }
    m_heading->setText(tr("Reports"));
    m_plotTitles[0]->setText(tr("Patient-driven success per session (95 % CI)"));
    m_plotTitles[1]->setText(tr("Outcome measures"));
    m_plotTitles[2]->setText(tr("Minutes of practice per day"));
    m_exportPdf->setText(tr("Export PDF"));
    m_exportCsv->setText(tr("Export CSV"));
    m_reload->setText(tr("Reload"));
    showReport();
}

} // namespace neurohand::ui
