// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <QTimer>
#include <QWidget>

#include <array>
#include <deque>
#include <string>
#include <vector>

class QCustomPlot;

namespace neurohand::ui {

/// Live EEG: the channels stacked in one QCustomPlot, scrolling over the last `windowSec`
/// seconds. Samples are appended into buffers; one single-shot timer (40 ms) replots, so the
/// plot refreshes at most 25 times a second however fast blocks arrive. Pause freezes the view
/// while samples keep being buffered.
class EegTraceWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kReplotIntervalMs = 40;

    explicit EegTraceWidget(QWidget* parent = nullptr);

    /// Resets the buffers for these channels (top to bottom) at this rate.
    void setChannels(const std::vector<std::string>& labels, double sampleRateHz);
    /// Visible time span, clamped to 5–10 s.
    void setWindowSec(double seconds);
    /// Microvolts per channel spacing for every channel (default 120 µV).
    void setScaleUv(double microvolts);
    /// Microvolts per channel spacing for one channel.
    void setChannelScaleUv(int channel, double microvolts);
    /// Microvolts per channel spacing of `channel`; 0 when there is no such channel.
    [[nodiscard]] double channelScaleUv(int channel) const;
    /// The channels set by setChannels(), top to bottom.
    [[nodiscard]] const std::vector<std::string>& channelLabels() const noexcept {
        return m_labels;
    }
    void setPaused(bool paused);
    [[nodiscard]] bool isPaused() const noexcept { return m_paused; }

    /// Appends a block (rows = channels in setChannels() order, µV). Rows beyond the channel
    /// count are ignored; a block with fewer rows is refused.
    void appendSamples(const engine::SampleMatrix& samplesUv);

    /// Points now held per channel (≤ windowSec × rate).
    [[nodiscard]] int bufferedSamples() const;
    /// Points in the plot's graph of `channel` after the last refresh.
    [[nodiscard]] int plottedSamples(int channel) const;
    /// Refreshes done since construction (each one replot).
    [[nodiscard]] int refreshCount() const noexcept { return m_refreshes; }
    [[nodiscard]] QCustomPlot* plot() const noexcept { return m_plot; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void scheduleRefresh();
    void refresh();

    QCustomPlot* m_plot = nullptr;
    QTimer m_refreshTimer;
    std::vector<std::string> m_labels;
    std::vector<std::deque<float>> m_buffers;
    std::vector<double> m_scaleUv;
    double m_rateHz = 128.0;
    double m_windowSec = 8.0;
    bool m_paused = false;
    int m_refreshes = 0;
};

/// The decoder's p(move) over time with the on/off thresholds, and the decided state shaded.
class ProbabilityTraceWidget : public QWidget {
    Q_OBJECT
public:
    explicit ProbabilityTraceWidget(QWidget* parent = nullptr);

    void setThresholds(double on, double off);
    void setWindowSec(double seconds);
    /// Adds one decision point (`timeSec` monotonic).
    void appendProbability(double timeSec, double probability, bool move);

    [[nodiscard]] int plottedPoints() const;
    [[nodiscard]] int refreshCount() const noexcept { return m_refreshes; }
    [[nodiscard]] QCustomPlot* plot() const noexcept { return m_plot; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void refresh();

    QCustomPlot* m_plot = nullptr;
    QTimer m_refreshTimer;
    std::deque<std::array<double, 3>> m_points; // time, probability, move
    double m_windowSec = 8.0;
    double m_on = 0.6;
    double m_off = 0.4;
    int m_refreshes = 0;
};

} // namespace neurohand::ui
