// SPDX-License-Identifier: GPL-3.0-or-later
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

#include <cmath>

namespace neurohand::ui {

namespace {

const QColor kAccuracyColour(0x1f, 0x4e, 0x79);
const QColor kTprColour(0x10, 0x7c, 0x10);
const QColor kFprColour(0xa4, 0x26, 0x2c);
const QColor kActiveColour(0x1f, 0x4e, 0x79);
const QColor kPassiveColour(0x4a, 0xa3, 0xa3);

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
    QSharedPointer<QCPAxisTickerFixed> ticker(new QCPAxisTickerFixed);
    ticker->setTickStep(1.0);
    ticker->setScaleStrategy(QCPAxisTickerFixed::ssMultiples);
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
    m_ratesPlot = makePlot(plots, QStringLiteral("reports.ratesPlot"), m_plotTitles[1]);
    m_minutesPlot = makePlot(plots, QStringLiteral("reports.minutesPlot"), m_plotTitles[2]);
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
    const QString code = m_patient->fields.code;
    if (!m_report) {
        m_summary->setText(tr("Progress of %1").arg(code));
        m_empty->setText(tr("Reading the progress of %1…").arg(code));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    const QLocale locale;
    const int sessionCount = static_cast<int>(m_report->sessions.size());
    const int trialCount = static_cast<int>(m_report->totalTrials);
    //: %1 patient code, %2 "N sessions", %3 "N trials", %4 accuracy with its interval
    m_summary->setText(tr("%1: %2, %3, overall accuracy %4")
                           .arg(code, tr("%Ln session(s)", nullptr, sessionCount),
                                tr("%Ln trial(s)", nullptr, trialCount),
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
    const double lastX = static_cast<double>(sessions.size()) + 0.5;
    QVector<double> accX, acc, accMinus, accPlus, tprX, tpr, fprX, fpr, sessionX, active, passive;
    for (std::size_t i = 0; i < sessions.size(); ++i) {
        const auto& s = sessions[i];
        const double x = static_cast<double>(i + 1);
        if (s.accuracy.n > 0) {
            accX << x;
            acc << 100.0 * s.accuracy.value;
            accMinus << 100.0 * (s.accuracy.value - s.accuracy.low);
            accPlus << 100.0 * (s.accuracy.high - s.accuracy.value);
        }
        if (s.truePositive.n > 0) {
            tprX << x;
            tpr << 100.0 * s.truePositive.value;
        }
        if (s.falsePositive.n > 0) {
            fprX << x;
            fpr << 100.0 * s.falsePositive.value;
        }
        sessionX << x;
        active << (s.mode == db::SessionMode::Active ? s.minutes : 0.0);
        passive << (s.mode == db::SessionMode::Passive ? s.minutes : 0.0);
    }

    // Accuracy with its 95 % Wilson interval, and the 50 % chance level.
    m_accuracyPlot->clearPlottables();
    m_accuracyPlot->clearItems();
    auto* accuracy = m_accuracyPlot->addGraph();
    accuracy->setName(tr("accuracy"));
    accuracy->setPen(pen(kAccuracyColour));
    accuracy->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 8));
    accuracy->setData(accX, acc, true);
    auto* bars = new QCPErrorBars(m_accuracyPlot->xAxis, m_accuracyPlot->yAxis);
    bars->setName(tr("95 % CI"));
    bars->setDataPlottable(accuracy);
    bars->setData(accMinus, accPlus);
    bars->setPen(pen(kAccuracyColour, 1.5));
    bars->setWhiskerWidth(8);
    auto* chance = new QCPItemStraightLine(m_accuracyPlot);
    chance->point1->setCoords(0, 50);
    chance->point2->setCoords(1, 50);
    QPen chancePen(QColor(0x88, 0x88, 0x88));
    chancePen.setStyle(Qt::DashLine);
    chance->setPen(chancePen);
    m_accuracyPlot->xAxis->setLabel(tr("session"));
    m_accuracyPlot->yAxis->setLabel(tr("trial accuracy (%)"));
    m_accuracyPlot->xAxis->setRange(0.5, lastX);
    m_accuracyPlot->yAxis->setRange(0, 100);
    m_accuracyPlot->replot();

    // Sensitivity and false alarms per session.
    m_ratesPlot->clearPlottables();
    auto* tprGraph = m_ratesPlot->addGraph();
    tprGraph->setName(tr("true positive rate"));
    tprGraph->setPen(pen(kTprColour));
    tprGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssDisc, 6));
    tprGraph->setData(tprX, tpr, true);
    auto* fprGraph = m_ratesPlot->addGraph();
    fprGraph->setName(tr("false positive rate"));
    fprGraph->setPen(pen(kFprColour));
    fprGraph->setScatterStyle(QCPScatterStyle(QCPScatterStyle::ssSquare, 6));
    fprGraph->setData(fprX, fpr, true);
    m_ratesPlot->yAxis->setLabel(tr("%"));
    m_ratesPlot->xAxis->setRange(0.5, lastX);
    m_ratesPlot->yAxis->setRange(0, 100);
    m_ratesPlot->replot();

    // Practice time, stacked by mode (calibration sessions count as neither).
    m_minutesPlot->clearPlottables();
    auto* activeBars = new QCPBars(m_minutesPlot->xAxis, m_minutesPlot->yAxis);
    //: legend; %1 total minutes
    activeBars->setName(
        tr("active BCI: %1 min").arg(QLocale().toString(m_report->activeMinutes, 'f', 1)));
    activeBars->setPen(Qt::NoPen);
    activeBars->setBrush(kActiveColour);
    activeBars->setWidth(0.6);
    activeBars->setData(sessionX, active, true);
    auto* passiveBars = new QCPBars(m_minutesPlot->xAxis, m_minutesPlot->yAxis);
    passiveBars->setName(
        tr("passive assist: %1 min").arg(QLocale().toString(m_report->passiveMinutes, 'f', 1)));
    passiveBars->setPen(Qt::NoPen);
    passiveBars->setBrush(kPassiveColour);
    passiveBars->setWidth(0.6);
    passiveBars->setData(sessionX, passive, true);
    passiveBars->moveAbove(activeBars);
    double maxMinutes = 1.0;
    for (int i = 0; i < sessionX.size(); ++i) {
        maxMinutes = std::max(maxMinutes, active[i] + passive[i]);
    }
    m_minutesPlot->yAxis->setLabel(tr("minutes"));
    m_minutesPlot->xAxis->setRange(0.5, lastX);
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
    }
    m_heading->setText(tr("Reports"));
    m_plotTitles[0]->setText(tr("Trial accuracy per session (95 % CI)"));
    m_plotTitles[1]->setText(tr("True and false positive rate per session"));
    m_plotTitles[2]->setText(tr("Minutes of practice per session"));
    m_exportPdf->setText(tr("Export PDF"));
    m_exportCsv->setText(tr("Export CSV"));
    m_reload->setText(tr("Reload"));
    showReport();
}

} // namespace neurohand::ui
