// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/eeg_trace_widget.h>

#include <QEvent>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace neurohand::ui {

namespace {

constexpr double kDefaultScaleUv = 120.0; // µV between rows: ±3 SD of 8–40 Hz EEG fits

QCustomPlot* makePlot(QWidget* parent, const QString& objectName) {
    auto* plot = new QCustomPlot(parent);
    plot->setObjectName(objectName);
    plot->setNotAntialiasedElements(QCP::aeAll); // traces are dense: keep replots cheap
    plot->setNoAntialiasingOnDrag(true);
    plot->axisRect()->setAutoMargins(QCP::msLeft | QCP::msBottom);
    plot->axisRect()->setMargins(QMargins(0, 6, 8, 0));
    plot->xAxis->setLabel(EegTraceWidget::tr("seconds"));
    // The graphs' layer gets its own paint buffer: a refresh redraws the lines alone, over the
    // axes, grid and tick labels drawn once (QCPLayer::replot).
    plot->layer(QStringLiteral("main"))->setMode(QCPLayer::lmBuffered);
    return plot;
}

/// Redraws what changed: everything when the axes changed (range, ticks, labels), else only the
/// graphs' layer. QCPLayer::replot() falls back to a whole replot when the buffers are invalid
/// (a resize), and then repaints the widget.
void replotPlot(QCustomPlot* plot, bool axesChanged) {
    if (axesChanged) {
        plot->replot(QCustomPlot::rpQueuedRefresh);
    } else {
        plot->layer(QStringLiteral("main"))->replot();
    }
}

// The time axis label in the current language, unless the owner removed it (an empty label
// stays empty).
void retranslateTimeAxis(QCustomPlot* plot) {
    plot->setLocale(plotLocale()); // tick labels in the language's digits
    if (!plot->xAxis->label().isEmpty()) {
        plot->xAxis->setLabel(EegTraceWidget::tr("seconds"));
    }
}

} // namespace

EegTraceWidget::EegTraceWidget(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("eegTraces"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_plot = makePlot(this, QStringLiteral("eegPlot"));
    layout->addWidget(m_plot);
    m_refreshTimer.setSingleShot(true);
    m_refreshTimer.setInterval(kReplotIntervalMs);
    connect(&m_refreshTimer, &QTimer::timeout, this, &EegTraceWidget::refresh);
}

void EegTraceWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateTimeAxis(m_plot);
        m_plot->replot(QCustomPlot::rpQueuedReplot);
    }
    QWidget::changeEvent(event);
}

void EegTraceWidget::setChannels(const std::vector<std::string>& labels, double sampleRateHz) {
    m_labels = labels;
    m_rateHz = sampleRateHz > 0 ? sampleRateHz : 128.0;
    m_buffers.assign(labels.size(), {});
    m_scaleUv.assign(labels.size(), kDefaultScaleUv);
    m_plottedSamples.assign(labels.size(), 0);
    m_appended = 0;
    m_plot->clearGraphs();
    QSharedPointer<QCPAxisTickerText> ticker(new QCPAxisTickerText);
    const auto n = static_cast<int>(labels.size());
    for (int c = 0; c < n; ++c) {
        auto* graph = m_plot->addGraph();
        graph->setPen(QPen(QColor::fromHsv((c * 360 / std::max(1, n) + 200) % 360, 200, 140), 1));
        graph->setAdaptiveSampling(false); // refresh() hands over at most 2 points per column
        ticker->addTick(n - 1 - c, QString::fromStdString(labels[static_cast<std::size_t>(c)]));
    }
    m_plot->yAxis->setTicker(ticker);
    m_plot->yAxis->setRange(-0.8, n - 0.2);
    m_plot->xAxis->setRange(-m_windowSec, 0);
    scheduleRefresh(true);
}

void EegTraceWidget::setWindowSec(double seconds) {
    m_windowSec = std::clamp(seconds, 5.0, 10.0);
    scheduleRefresh(true);
}

void EegTraceWidget::setScaleUv(double microvolts) {
    std::fill(m_scaleUv.begin(), m_scaleUv.end(), std::max(1.0, microvolts));
    scheduleRefresh();
}

void EegTraceWidget::setChannelScaleUv(int channel, double microvolts) {
    if (channel >= 0 && channel < static_cast<int>(m_scaleUv.size())) {
        m_scaleUv[static_cast<std::size_t>(channel)] = std::max(1.0, microvolts);
        scheduleRefresh();
    }
}

double EegTraceWidget::channelScaleUv(int channel) const {
    if (channel < 0 || channel >= static_cast<int>(m_scaleUv.size())) {
        return 0.0;
    }
    return m_scaleUv[static_cast<std::size_t>(channel)];
}

void EegTraceWidget::setPaused(bool paused) {
    m_paused = paused;
    if (!paused) {
        scheduleRefresh();
    }
}

void EegTraceWidget::appendSamples(const engine::SampleMatrix& samplesUv) {
    if (samplesUv.rows() < static_cast<Eigen::Index>(m_buffers.size())) {
        return;
    }
    const auto capacity = static_cast<std::size_t>(std::ceil(10.0 * m_rateHz));
    for (std::size_t c = 0; c < m_buffers.size(); ++c) {
        auto& buffer = m_buffers[c];
        for (Eigen::Index i = 0; i < samplesUv.cols(); ++i) {
            buffer.push_back(samplesUv(static_cast<Eigen::Index>(c), i));
        }
        while (buffer.size() > capacity) {
            buffer.pop_front();
        }
    }
    m_appended += static_cast<std::uint64_t>(samplesUv.cols());
    scheduleRefresh();
}

int EegTraceWidget::bufferedSamples() const {
    if (m_buffers.empty()) {
        return 0;
    }
    const auto visible = static_cast<std::size_t>(std::ceil(m_windowSec * m_rateHz));
    return static_cast<int>(std::min(m_buffers.front().size(), visible));
}

int EegTraceWidget::plottedSamples(int channel) const {
    if (channel < 0 || channel >= static_cast<int>(m_plottedSamples.size())) {
        return 0;
    }
    return m_plottedSamples[static_cast<std::size_t>(channel)];
}

int EegTraceWidget::plottedPoints(int channel) const {
    if (channel < 0 || channel >= m_plot->graphCount()) {
        return 0;
    }
    return m_plot->graph(channel)->data()->size();
}

void EegTraceWidget::scheduleRefresh(bool axesChanged) {
    m_axesChanged = m_axesChanged || axesChanged;
    if (!m_paused && !m_refreshTimer.isActive()) {
        m_refreshTimer.start();
    }
}

void EegTraceWidget::refresh() {
    if (m_paused) {
        return;
    }
    const auto n = static_cast<int>(m_buffers.size());
    const auto visible = static_cast<std::size_t>(std::ceil(m_windowSec * m_rateHz));
    // Pixel columns of the plot's time axis; more samples than two per column are drawn as
    // each column's minimum and maximum. Columns are counted from the first sample ever
    // appended, so a column keeps its samples while the traces scroll (no shimmer).
    const int columns = std::max(1, m_plot->axisRect()->width());
    for (int c = 0; c < n; ++c) {
        const auto& buffer = m_buffers[static_cast<std::size_t>(c)];
        const std::size_t count = std::min(buffer.size(), visible);
        const std::size_t first = buffer.size() - count;
        // Centre each trace on its own mean so that electrode offsets do not push it off-row.
        double mean = 0.0;
        for (std::size_t i = first; i < buffer.size(); ++i) {
            mean += buffer[i];
        }
        mean = count > 0 ? mean / static_cast<double>(count) : 0.0;
        const double scale = m_scaleUv[static_cast<std::size_t>(c)];
        const double offset = n - 1 - c;
        const auto at = [&](std::size_t i) {
            return QCPGraphData(-static_cast<double>(count - 1 - i) / m_rateHz,
                                offset + (buffer[first + i] - mean) / scale);
        };
        QVector<QCPGraphData> points;
        const auto perColumn = static_cast<std::size_t>(
            std::ceil(static_cast<double>(visible) / static_cast<double>(columns)));
        if (count <= 2 * static_cast<std::size_t>(columns) || perColumn < 2) {
            points.resize(static_cast<int>(count));
            for (std::size_t i = 0; i < count; ++i) {
                points[static_cast<int>(i)] = at(i);
            }
        } else {
            points.reserve(static_cast<int>(2 * (count / perColumn + 2)));
            // Absolute index of the buffer's sample `first`.
            const std::uint64_t firstAbsolute = m_appended - count;
            std::size_t i = 0;
            while (i < count) {
                const std::uint64_t column = (firstAbsolute + i) / perColumn;
                const std::size_t end = std::min(
                    count, static_cast<std::size_t>((column + 1) * perColumn - firstAbsolute));
                std::size_t lo = i;
                std::size_t hi = i;
                for (std::size_t j = i + 1; j < end; ++j) {
                    if (buffer[first + j] < buffer[first + lo]) {
                        lo = j;
                    }
                    if (buffer[first + j] > buffer[first + hi]) {
                        hi = j;
                    }
                }
                // In time order, so that the line joins the columns as the signal went.
                points.push_back(at(std::min(lo, hi)));
                if (lo != hi) {
                    points.push_back(at(std::max(lo, hi)));
                }
                i = end;
            }
        }
        m_plot->graph(c)->data()->set(points, true);
        m_plottedSamples[static_cast<std::size_t>(c)] = static_cast<int>(count);
    }
    if (m_axesChanged) {
        m_plot->xAxis->setRange(-m_windowSec, 0);
    }
    replotPlot(m_plot, m_axesChanged);
    m_axesChanged = false;
    ++m_refreshes;
    Q_EMIT refreshed();
}

ProbabilityTraceWidget::ProbabilityTraceWidget(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("probabilityTrace"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    m_plot = makePlot(this, QStringLiteral("probabilityPlot"));
    m_plot->yAxis->setRange(0, 1);
    m_plot->yAxis->setLabel(tr("p(move)"));
    // The plot is short: a smaller axis label still fits its height when rotated.
    m_plot->yAxis->setLabelFont(withPointSize(m_plot->yAxis->labelFont(), 7.5));
    m_plot->yAxis->ticker()->setTickCount(2); // 0, 0.5, 1: readable in a short plot
    auto* probability = m_plot->addGraph();
    probability->setPen(QPen(QColor(0x1f, 0x4e, 0x79), 2));
    auto* decided = m_plot->addGraph();
    decided->setPen(Qt::NoPen);
    decided->setBrush(QColor(0x2e, 0x9d, 0x4c, 60));
    decided->setLineStyle(QCPGraph::lsStepLeft);
    for (int i = 0; i < 2; ++i) {
        auto* line = m_plot->addGraph();
        line->setPen(
            QPen(i == 0 ? QColor(0xd6, 0x3b, 0x2f) : QColor(0x80, 0x80, 0x80), 1, Qt::DashLine));
    }
    layout->addWidget(m_plot);
    m_refreshTimer.setSingleShot(true);
    m_refreshTimer.setInterval(EegTraceWidget::kReplotIntervalMs);
    connect(&m_refreshTimer, &QTimer::timeout, this, &ProbabilityTraceWidget::refresh);
}

void ProbabilityTraceWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslateTimeAxis(m_plot);
        m_plot->yAxis->setLabel(tr("p(move)"));
        m_plot->replot(QCustomPlot::rpQueuedReplot);
        m_axesChanged = true;
    }
    QWidget::changeEvent(event);
}

void ProbabilityTraceWidget::setThresholds(double on, double off) {
    m_on = on;
    m_off = off;
    if (!m_refreshTimer.isActive()) {
        m_refreshTimer.start();
    }
}

void ProbabilityTraceWidget::setWindowSec(double seconds) {
    m_windowSec = std::clamp(seconds, 5.0, 60.0);
    m_axesChanged = true;
}

void ProbabilityTraceWidget::appendProbability(double timeSec, double probability, bool move) {
    m_points.push_back({timeSec, probability, move ? 1.0 : 0.0});
    while (!m_points.empty() && m_points.front()[0] < timeSec - m_windowSec) {
        m_points.pop_front();
    }
    if (!m_refreshTimer.isActive()) {
        m_refreshTimer.start();
    }
}

int ProbabilityTraceWidget::plottedPoints() const {
    return m_plot->graph(0)->data()->size();
}

void ProbabilityTraceWidget::refresh() {
    const double now = m_points.empty() ? 0.0 : m_points.back()[0];
    QVector<QCPGraphData> p;
    QVector<QCPGraphData> d;
    p.reserve(static_cast<int>(m_points.size()));
    d.reserve(static_cast<int>(m_points.size()));
    for (const auto& point : m_points) {
        p.push_back({point[0] - now, point[1]});
        d.push_back({point[0] - now, point[2]});
    }
    m_plot->graph(0)->data()->set(p, true);
    m_plot->graph(1)->data()->set(d, true);
    m_plot->graph(2)->data()->set({{-m_windowSec, m_on}, {0, m_on}}, true);
    m_plot->graph(3)->data()->set({{-m_windowSec, m_off}, {0, m_off}}, true);
    if (m_axesChanged) {
        m_plot->xAxis->setRange(-m_windowSec, 0);
    }
    replotPlot(m_plot, m_axesChanged);
    m_axesChanged = false;
    ++m_refreshes;
}

} // namespace neurohand::ui
