// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>
#include <neurohand/ui/session_types.h>

#include <QTimer>
#include <QWidget>

#include <array>
#include <string>
#include <vector>

class QComboBox;
class QGraphicsOpacityEffect;
class QLabel;
class QPropertyAnimation;
class QPushButton;
class QStackedWidget;

namespace neurohand::ui {

class BandPowerWidget;
class EegTraceWidget;
class HandWidget;
class TapAgain;
class HeadMapWidget;
class ProbabilityTraceWidget;
class StatusLine;

/// The therapy screen: a header with the mode, session timer, trial counter, success rate,
/// Pause/Resume and End session; the cue and a fading feedback banner; stacked EEG traces with
/// a per-channel scale and a freeze; p(move) with the thresholds; the virtual hand; the
/// electrode contact map; and a large red STOP button that is always visible. A view only: the
/// composition root feeds it and acts on its signals (Pause, End and STOP change nothing here
/// until the root calls setPaused()/setStopped()). Designed for ~910×550 px.
class LiveSessionPage : public QWidget {
    Q_OBJECT
public:
    /// How long the trial feedback banner stays fully visible, then how long it fades.
    static constexpr int kFeedbackHoldMs = 1200;
    static constexpr int kFeedbackFadeMs = 800;
    /// Channel spacings the scale buttons step through (µV between rows).
    static constexpr std::array<double, 12> kScaleStepsUv = {10,  15,  25,  40,  60,  80,
                                                             120, 160, 250, 400, 600, 1000};

    explicit LiveSessionPage(QWidget* parent = nullptr);

    void setChannels(const std::vector<std::string>& labels, double rateHz);
    void appendTraces(const engine::SampleMatrix& samplesUv);
    void appendProbability(double timeSec, double probability, bool move);
    void setThresholds(double on, double off);
    void setContactQuality(const std::vector<std::string>& labels,
                           const std::vector<engine::ContactQuality>& quality);
    void setFingerAngles(const std::array<double, 5>& degrees);
    /// The angles shown are where the fingers were last known to be, not reported (after a
    /// controller restart, on a hand that cannot measure them): the picture says so, unless
    /// it says STOPPED.
    void setFingersLastKnown(bool lastKnown);
    /// The virtual hand is the patient's treated hand: a left hand when `left`, else a right.
    void setLeftHand(bool left);
    /// The instruction shown to the patient ("Rest", "Imagine closing your hand").
    void setCue(const QString& text, bool move);
    /// One line of state: decision, latency, gates.
    void setStatus(const QString& text);
    /// The session's successes per kind of cue so far (db::cueResults: move cues on which the
    /// patient closed the hand, rest cues on which it stayed open): "Move cues 3/5 · rest cues
    /// 4/5".
    void setCueCounts(int moveSuccesses, int moveCues, int restSuccesses, int restCues);
    /// Shows the hand as stopped (e-stop latched) or running. While stopped Pause is hidden and
    /// Start is shown beside STOP when startRequested() is connected; otherwise STOP has the
    /// whole row.
    void setStopped(bool stopped);

    /// The therapy mode shown in the header.
    void setMode(TherapyMode mode);
    /// Session time in seconds, shown as mm:ss (h:mm:ss from one hour).
    void setElapsed(double seconds);
    /// `done` of `total` trials are finished; the header names the one under way,
    /// "Trial done + 1 of total" (at most total).
    void setTrialProgress(int done, int total);
    /// A green (success) or amber banner with `text` (a default word when empty) that stays
    /// kFeedbackHoldMs, fades over kFeedbackFadeMs and disappears. A new one replaces it.
    void showTrialFeedback(bool success, const QString& text);
    /// Shows "Paused" and turns the toggle into "Resume" (or back).
    void setPaused(bool paused);
    [[nodiscard]] bool isPaused() const noexcept { return m_paused; }

    [[nodiscard]] HandWidget* hand() const noexcept { return m_hand; }
    /// The row with the mode, the counts, Pause / Resume and End session.
    [[nodiscard]] QWidget* header() const noexcept { return m_header; }
    [[nodiscard]] EegTraceWidget* traces() const noexcept { return m_traces; }
    /// Mu/beta power per electrode, shown instead of the traces by the "Band power" toggle.
    [[nodiscard]] BandPowerWidget* bandPower() const noexcept { return m_bandPower; }
    [[nodiscard]] HeadMapWidget* headMap() const noexcept { return m_headMap; }

Q_SIGNALS:
    /// The therapist pressed STOP: e-stop the hand and stop the session.
    void stopRequested();
    /// The therapist wants the session (re)started after a stop.
    void startRequested();
    /// The toggle was pressed while running / while paused.
    void pauseRequested();
    void resumeRequested();
    /// The therapist wants to end the session now (the summary follows).
    void endRequested();
    /// The therapist wants the full-screen patient view on this screen.
    void patientViewRequested();

protected:
    void changeEvent(QEvent* event) override;
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void retranslate();
    /// STOPPED, or "Last known position", or nothing across the hand.
    void showHandOverlay();
    /// "Success: …" and "Trial … of …" from the last counts set.
    void showTrialTexts();
    QWidget* makeHeader();
    QWidget* makeTraceControls();
    void stepScale(int direction);
    void showScale();

    EegTraceWidget* m_traces = nullptr;
    BandPowerWidget* m_bandPower = nullptr;
    QStackedWidget* m_signalViews = nullptr; ///< the traces or the band power
    QPushButton* m_bandToggle = nullptr;
    ProbabilityTraceWidget* m_probability = nullptr;
    HandWidget* m_hand = nullptr;
    HeadMapWidget* m_headMap = nullptr;
    QWidget* m_header = nullptr;
    QLabel* m_mode = nullptr;
    QLabel* m_elapsed = nullptr;
    QLabel* m_trialProgress = nullptr;
    QLabel* m_pausedBadge = nullptr;
    QLabel* m_cue = nullptr;
    QLabel* m_feedback = nullptr;
    QGraphicsOpacityEffect* m_feedbackOpacity = nullptr;
    QPropertyAnimation* m_feedbackFade = nullptr;
    QTimer m_feedbackHold;
    TapAgain* m_endTap = nullptr;   ///< End session's second tap (a child of the button)
    StatusLine* m_status = nullptr; ///< repainted, never re-laid out, on each decision
    QLabel* m_trials = nullptr;
    QComboBox* m_scaleChannel = nullptr;
    QLabel* m_scaleValue = nullptr;
    QPushButton* m_scaleUp = nullptr;
    QPushButton* m_scaleDown = nullptr;
    QPushButton* m_freeze = nullptr;
    QPushButton* m_pause = nullptr;
    QPushButton* m_patientView = nullptr;
    QPushButton* m_end = nullptr;
    QPushButton* m_stop = nullptr;
    QPushButton* m_start = nullptr;
    bool m_paused = false;
    bool m_stopped = false;
    bool m_fingersLastKnown = false;
    TherapyMode m_modeValue = TherapyMode::Active;
    double m_elapsedSec = 0.0;
    int m_moveSuccesses = 0;
    int m_moveCues = 0;
    int m_restSuccesses = 0;
    int m_restCues = 0;
    int m_progressDone = 0;
    int m_progressTotal = 0;
    bool m_feedbackDefault = false; ///< the banner shows the page's own "Well done!"/"Not…"
    bool m_feedbackSuccess = false;
    bool m_cueStyled = false; ///< the cue's style sheet was set (m_cueMove says which)
    bool m_cueMove = false;
};

} // namespace neurohand::ui
