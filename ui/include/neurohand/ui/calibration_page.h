// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/ui/session_types.h>

#include <QWidget>

#include <optional>
#include <vector>

namespace neurohand::engine::calibration {
struct ErdReport;
}

class QLabel;
class QProgressBar;
class QPushButton;
class QStackedWidget;
class QVBoxLayout;

namespace neurohand::ui {

class SignalCheckWidget;
class TapAgain;

/// The calibration wizard's view. States: Ready (what will happen, Start) → Running (a very
/// large cue, the seconds left in it, "Trial 7 of 40" and a progress bar, Cancel) → Fitting
/// (busy) → Result (calibrated accuracy beside the default model's on the same trials; Accept,
/// Reject, Roll back) and Error (message, Retry). Ready and Error also offer the ways out that
/// need no calibration: Skip (therapy with the model in force) and End session. Holds no logic: the
/// composition root runs the trials and the fitting and calls the show… setters; the page only
/// emits what was pressed.
class CalibrationPage : public QWidget {
    Q_OBJECT
public:
    enum class State { Ready, Running, Fitting, Result, Error };

    explicit CalibrationPage(QWidget* parent = nullptr);

    /// Ready: explains the `trialsPerClass` trials of each class, with a Start button.
    void showReady(int trialsPerClass);
    /// Ready after Cancel: as showReady(), and a line saying that the cancelled recording was
    /// discarded (nothing of it is kept or used), until the next showReady() or cue.
    void showCancelled(int trialsPerClass);
    /// Running: the cue `text` (the move cue is coloured differently) and `secondsLeft` in it.
    void showCue(const QString& text, bool move, int secondsLeft);
    /// `done` of `total` trials are finished; the label names the one under way, done + 1
    /// (at most `total`), and the bar shows done / total. Does not change the state.
    void showProgress(int done, int total);
    /// Fitting the ICA and the classifier: a busy indicator, no buttons.
    void showFitting();
    /// Result: the figures of `summary`; Roll back enabled when summary.previousAvailable.
    void showResult(const CalibrationSummary& summary);
    /// Error: `message` (already translated) and Retry.
    void showError(const QString& message);
    /// The recording's signal check (move vs rest band power, contact, verdict), shown beside
    /// the result and under an error; cleared by showReady() and the first cue of a new run.
    void showSignalCheck(const engine::calibration::ErdReport& report);
    [[nodiscard]] SignalCheckWidget* signalCheck() const noexcept { return m_signalResult; }

    [[nodiscard]] State state() const noexcept { return m_state; }

Q_SIGNALS:
    void startRequested();
    void cancelRequested();
    void acceptRequested();
    void rejectRequested();
    void rollbackRequested();
    void retryRequested();
    /// Therapy without calibrating now (Ready and Error).
    void skipRequested();
    /// The session ends here (Ready and Error).
    void endRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    /// The texts that depend on the last values shown (trial counts, countdown, result).
    void showStateTexts();
    QWidget* makeReady();
    QWidget* makeRunning();
    QWidget* makeFitting();
    QWidget* makeResult();
    QWidget* makeError();
    /// End session and Skip ("calibration.<state>.end", ".skip"), in a row under the state's
    /// main action.
    void addWayOut(QWidget* page, QVBoxLayout* layout, const QString& state);
    void setState(State state);

    State m_state = State::Ready;
    std::vector<TapAgain*> m_endTaps; ///< End session of the ready and error states
    QStackedWidget* m_states = nullptr;
    QLabel* m_explanation = nullptr;
    QLabel* m_cancelled = nullptr; ///< "Calibration cancelled …" on the ready state
    QLabel* m_cue = nullptr;
    QLabel* m_countdown = nullptr;
    QLabel* m_trial = nullptr;
    QProgressBar* m_progress = nullptr;
    QLabel* m_calibrated = nullptr;
    QLabel* m_base = nullptr;
    QLabel* m_verdict = nullptr;
    QLabel* m_resultTrials = nullptr;
    QLabel* m_ica = nullptr;
    QLabel* m_decoder = nullptr;
    QPushButton* m_decoderMore = nullptr; ///< shows which decoder was kept, in place
    QLabel* m_decoderDetails = nullptr;
    QPushButton* m_rollback = nullptr;
    QLabel* m_error = nullptr;
    SignalCheckWidget* m_signalResult = nullptr; ///< on the result page
    SignalCheckWidget* m_signalError = nullptr;  ///< on the error page
    int m_trialsPerClass = 0;
    int m_secondsLeft = -1; ///< -1 until the first cue
    int m_progressDone = 0;
    int m_progressTotal = -1; ///< -1 until the first progress
    std::optional<CalibrationSummary> m_result;
};

} // namespace neurohand::ui
