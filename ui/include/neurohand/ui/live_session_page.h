// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <QWidget>

#include <array>
#include <string>
#include <vector>

class QLabel;
class QPushButton;

namespace neurohand::ui {

class EegTraceWidget;
class HandWidget;
class HeadMapWidget;
class ProbabilityTraceWidget;

/// The therapy screen's live view: stacked EEG traces, p(move) with the thresholds, the virtual
/// hand, the electrode contact map, the cue, counters, and a large STOP button that is always
/// visible. A view only: the composition root feeds it and acts on its signals.
class LiveSessionPage : public QWidget {
    Q_OBJECT
public:
    explicit LiveSessionPage(QWidget* parent = nullptr);

    void setChannels(const std::vector<std::string>& labels, double rateHz);
    void appendTraces(const engine::SampleMatrix& samplesUv);
    void appendProbability(double timeSec, double probability, bool move);
    void setThresholds(double on, double off);
    void setContactQuality(const std::vector<std::string>& labels,
                           const std::vector<engine::ContactQuality>& quality);
    void setFingerAngles(const std::array<double, 5>& degrees);
    /// The instruction shown to the patient ("Rest", "Imagine closing your hand").
    void setCue(const QString& text, bool move);
    /// One line of state: decision, latency, gates.
    void setStatus(const QString& text);
    /// Trials done and how many were decoded correctly.
    void setTrialCount(int trials, int correct);
    /// Shows the hand as stopped (e-stop latched) or running.
    void setStopped(bool stopped);

    [[nodiscard]] HandWidget* hand() const noexcept { return m_hand; }
    [[nodiscard]] EegTraceWidget* traces() const noexcept { return m_traces; }

Q_SIGNALS:
    /// The therapist pressed STOP: e-stop the hand and stop the session.
    void stopRequested();
    /// The therapist wants the session (re)started after a stop.
    void startRequested();

private:
    EegTraceWidget* m_traces = nullptr;
    ProbabilityTraceWidget* m_probability = nullptr;
    HandWidget* m_hand = nullptr;
    HeadMapWidget* m_headMap = nullptr;
    QLabel* m_cue = nullptr;
    QLabel* m_status = nullptr;
    QLabel* m_trials = nullptr;
    QPushButton* m_stop = nullptr;
    QPushButton* m_start = nullptr;
};

} // namespace neurohand::ui
