// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/ui/session_types.h>

#include <QWidget>

#include <vector>

class QTimer;

class QLabel;
class QLineEdit;
class QPushButton;
class QSpinBox;

namespace neurohand::db {
class DatabaseWorker;
}

namespace neurohand::ui {

/// The end-of-session summary: whether the session finished or was interrupted (and why); the
/// headline per cue class — move cues on which the patient closed the hand, rest cues on which
/// it stayed open, and their balanced accuracy with 95 % intervals — then trials, duration, who
/// closed the hand and the decision latency. Below, the session's documentation: fatigue and pain
/// before and after (0–10), notes, and an adverse-event report, stored in the records (through
/// the DatabaseWorker, audited) once the session is there. Then "New session" or "Records".
class SessionSummaryPage : public QWidget {
    Q_OBJECT
public:
    explicit SessionSummaryPage(QWidget* parent = nullptr);

    void setSummary(const SessionSummaryData& summary);
    /// The worker the notes and adverse events are written through; not owned. Without it (or
    /// without a stored session) the documentation row is hidden.
    void setDatabase(db::DatabaseWorker* worker);
    void setActor(const db::Actor& actor);
    /// The row of the session shown, once the records named it.
    [[nodiscard]] std::optional<qint64> sessionId() const { return m_summary.sessionId; }

public Q_SLOTS:
    /// Stores the ratings and notes as entered. A changed rating is stored by itself shortly
    /// after it changed, and whatever was entered and not stored is stored when the page is
    /// left (Records, New session, another page): nothing entered is lost unsaved.
    void saveNotes();
    /// Opens the adverse-event form (a dialog over the page).
    void reportAdverseEvent();

Q_SIGNALS:
    void newSessionRequested();
    void recordsRequested();
    /// The notes (or an adverse event) reached the records.
    void documentationSaved();

protected:
    void changeEvent(QEvent* event) override;
    void hideEvent(QHideEvent* event) override;

private:
    void retranslate();
    /// Shows the figures of the last summary set.
    void showSummary();
    void updateDocumentation();
    /// Writes the documentation; `announce`: say so on the page (not for the ratings the setup
    /// asked, which are stored before the therapist entered anything here).
    void storeDocumentation(bool announce);
    /// One write of `notes`; a failed one is tried again (retryNotStored) until it is stored.
    void writeNotes(const db::SessionNotes& notes, bool announce);
    /// What failed to be stored, written again: the session shown and earlier ones.
    void retryNotStored();
    /// Something was entered that is not stored yet.
    void markUnsaved();

    SessionSummaryData m_summary;
    db::DatabaseWorker* m_worker = nullptr;
    db::Actor m_actor;
    QLabel* m_heading = nullptr;
    QLabel* m_patient = nullptr;
    QLabel* m_outcome = nullptr;
    QLabel* m_moveCues = nullptr;
    QLabel* m_moveDetail = nullptr;
    QLabel* m_restCues = nullptr;
    QLabel* m_restDetail = nullptr;
    QLabel* m_balanced = nullptr;
    QLabel* m_balancedDetail = nullptr;
    QLabel* m_trials = nullptr;
    QLabel* m_closures = nullptr;
    QLabel* m_duration = nullptr;
    QLabel* m_durationDetail = nullptr;
    QLabel* m_latency = nullptr;
    QWidget* m_documentation = nullptr;
    QLabel* m_fatigueLabel = nullptr;
    QLabel* m_painLabel = nullptr;
    QSpinBox* m_fatigueBefore = nullptr;
    QSpinBox* m_fatigueAfter = nullptr;
    QSpinBox* m_painBefore = nullptr;
    QSpinBox* m_painAfter = nullptr;
    QLineEdit* m_notes = nullptr;
    QPushButton* m_saveNotes = nullptr;
    QPushButton* m_adverse = nullptr;
    QLabel* m_documentationStatus = nullptr;
    QTimer* m_ratingsSave = nullptr; ///< a changed rating is stored when it has settled
    QTimer* m_retry = nullptr;       ///< a failed write is tried again (records locked, disk)
    /// Entries of sessions no longer shown whose write failed, kept until they are stored.
    std::vector<db::SessionNotes> m_notStored;
    bool m_failureShown = false; ///< the status line shows a failed write
    bool m_unsaved = false;
    bool m_showing = false; ///< setSummary() fills the fields: that is not an entry
};

/// "mm:ss" (or "h:mm:ss" from one hour) for a duration in seconds; negative or NaN shows 00:00.
[[nodiscard]] QString formatDuration(double seconds);

} // namespace neurohand::ui
