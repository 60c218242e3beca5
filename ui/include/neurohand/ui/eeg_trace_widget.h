// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <QTimer>
#include <QWidget>

#include <array>
#include <cstdint>
#include <deque>
#include <string>
#include <vector>

class QCustomPlot;

namespace neurohand::ui {

/// Live EEG: the channels stacked in one QCustomPlot, scrolling over the last `windowSec`
/// seconds. Samples are appended into buffers; one single-shot timer (40 ms) replots, so the
/// plot refreshes at most 25 times a second however fast blocks arrive, and only when data
/// arrived. A channel with more samples in view than twice the plot's pixel columns is handed
/// to the plot as its minimum and maximum per column (the same picture: a denser line cannot be
/// drawn). Only the traces' layer is redrawn on a refresh; the axes are redrawn when they
/// change. Pause freezes the view while samples keep being buffered.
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
    /// Samples of `channel` the last refresh drew (the visible part of the buffer).
    [[nodiscard]] int plottedSamples(int channel) const;
    /// Points handed to the plot for `channel` by the last refresh: plottedSamples(), or two
    /// per pixel column when there are more samples than that.
    [[nodiscard]] int plottedPoints(int channel) const;
    /// Refreshes done since construction (each one replot).
    [[nodiscard]] int refreshCount() const noexcept { return m_refreshes; }
    [[nodiscard]] QCustomPlot* plot() const noexcept { return m_plot; }

Q_SIGNALS:
    /// A refresh (one frame of the traces) was handed to the plot.
    void refreshed();

protected:
    void changeEvent(QEvent* event) override;

private:
    void scheduleRefresh(bool axesChanged = false);
    void refresh();

    QCustomPlot* m_plot = nullptr;
    QTimer m_refreshTimer;
    std::vector<std::string> m_labels;
    std::vector<std::deque<float>> m_buffers;
    std::vector<double> m_scaleUv;
    std::vector<int> m_plottedSamples;
    std::uint64_t m_appended = 0; ///< samples per channel since setChannels (column alignment)
    double m_rateHz = 128.0;
    double m_windowSec = 8.0;
    bool m_paused = false;
    bool m_axesChanged = true; ///< the next refresh redraws the whole plot, not only the traces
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
    bool m_axesChanged = true; ///< the next refresh redraws the whole plot, not only the lines
    std::deque<std::array<double, 3>> m_points; // time, probability, move
    double m_windowSec = 8.0;
    double m_on = 0.6;
    double m_off = 0.4;
    int m_refreshes = 0;
};

} // namespace neurohand::ui
