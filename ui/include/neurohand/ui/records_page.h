// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/progress.h>
#include <neurohand/db/records.h>

#include <QWidget>

#include <optional>
#include <vector>

class QLabel;
class QPushButton;
class QStackedWidget;
class QTabWidget;
class QTableWidget;

namespace neurohand::db {
class DatabaseWorker;
}

namespace neurohand::ui {

/// The Records page: every session of one patient (local start time, mode, status with
/// interrupted sessions marked, trials, accuracy with its 95 % interval, duration) and, for the
/// selected session, its trials and calibrations. Reads only through DatabaseWorker::submit
/// (never SQL on the GUI thread); results that arrive for a patient no longer shown are dropped.
class RecordsPage : public QWidget {
    Q_OBJECT
public:
    explicit RecordsPage(QWidget* parent = nullptr);

    /// The database to read from; not owned, must outlive the page (or be reset to nullptr).
    void setDatabase(db::DatabaseWorker* worker);
    /// Shows the records of `patient` (loads them when a database is set).
    void setPatient(const db::Patient& patient);

    /// Id of the session whose trials are shown, if any.
    [[nodiscard]] std::optional<db::RowId> selectedSessionId() const;
    /// Selects the session with `sessionId` (no-op when it is not listed).
    void selectSession(db::RowId sessionId);

public Q_SLOTS:
    /// Reads the patient's sessions again (e.g. after a session ended).
    void reload();

Q_SIGNALS:
    /// The session list has been read and shown (also when it is empty).
    void sessionsLoaded(int count);
    /// The trials and calibrations of `sessionId` have been read and shown.
    void sessionDetailsLoaded(qint64 sessionId);
    /// A read failed; the page shows the message too.
    void loadFailed(const QString& message);

protected:
    void changeEvent(QEvent* event) override;

private:
    struct SessionRow {
        db::Session session;
        db::SessionSummary summary;
    };
    void retranslate();
    /// "Trials (n)", "Calibrations (n)" on the detail tabs.
    void updateDetailTabTexts();
    /// Fills the session table from m_sessions; `loadSelected` reads the selected one's trials.
    void showSessions(bool loadSelected = true);
    void showDetails();
    void loadDetails(db::RowId sessionId);
    void showError(const QString& message);

    db::DatabaseWorker* m_worker = nullptr;
    std::optional<db::Patient> m_patient;
    std::vector<SessionRow> m_sessions;
    std::vector<db::TrialRecord> m_trials;
    std::vector<db::CalibrationRecord> m_calibrations;
    std::optional<db::RowId> m_detailSessionId;
    bool m_loaded = false;
    unsigned m_generation = 0;       ///< bumps on every patient change / reload
    unsigned m_detailGeneration = 0; ///< bumps on every selection change

    QLabel* m_heading = nullptr;
    QLabel* m_subtitle = nullptr;
    QLabel* m_message = nullptr;
    QPushButton* m_reload = nullptr;
    QStackedWidget* m_body = nullptr; ///< empty state or the tables
    QLabel* m_empty = nullptr;
    QTableWidget* m_sessionTable = nullptr;
    QLabel* m_detailTitle = nullptr;
    QLabel* m_detailNotes = nullptr; ///< ratings, notes, adverse events of the session
    QTabWidget* m_detailTabs = nullptr;
    QStackedWidget* m_trialStack = nullptr;
    QTableWidget* m_trialTable = nullptr;
    QLabel* m_trialEmpty = nullptr;
    QStackedWidget* m_calibrationStack = nullptr;
    QTableWidget* m_calibrationTable = nullptr;
    QLabel* m_calibrationEmpty = nullptr;
};

} // namespace neurohand::ui
