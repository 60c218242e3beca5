// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/progress.h>

#include <QWidget>

#include <array>
#include <optional>

class QCPTextElement;
class QCustomPlot;
class QLabel;
class QPushButton;
class QStackedWidget;

namespace neurohand::db {
class DatabaseWorker;
}

namespace neurohand::ui {

/// The Reports page: one patient's progress report (db::loadProgressReport, read on the
/// database worker) as plots — trial accuracy per session with its 95 % interval as error bars,
/// true and false positive rates per session, minutes of active and passive practice — with a
/// summary line and PDF / CSV export (report::writeProgressPdf / writeProgressCsv, written on
/// the GUI thread because the PDF is painted with QtGui).
class ReportsPage : public QWidget {
    Q_OBJECT
public:
    explicit ReportsPage(QWidget* parent = nullptr);

    /// The database to read from; not owned, must outlive the page (or be reset to nullptr).
    void setDatabase(db::DatabaseWorker* worker);
    /// Shows the progress of `patient` (loads it when a database is set).
    void setPatient(const db::Patient& patient);
    /// Folder the exports are written to (created when missing). Default: the "reports"
    /// subfolder of the data folder (application property neurohandDataDir).
    void setExportFolder(const QString& folder);
    [[nodiscard]] QString exportFolder() const;

    /// The report shown, once loaded.
    [[nodiscard]] const std::optional<db::ProgressReport>& report() const noexcept {
        return m_report;
    }

public Q_SLOTS:
    /// Reads the report again (e.g. when the page is shown after a session).
    void reload();
    /// Writes <code>-progress-<yyyyMMdd-HHmm>.pdf into the export folder; returns the path, or
    /// an empty string on failure (the page shows why).
    QString exportPdf();
    /// Same as exportPdf() for the CSV file.
    QString exportCsv();

Q_SIGNALS:
    /// The report has been read and drawn.
    void reportLoaded();
    /// A read failed; the page shows the message too.
    void loadFailed(const QString& message);
    /// A PDF or CSV file was written to `path`.
    void exported(const QString& path);

protected:
    void changeEvent(QEvent* event) override;

private:
    enum class Format { Pdf, Csv };
    QString exportAs(Format format);
    void retranslate();
    void showReport();
    void drawPlots();
    void showMessage(const QString& text, bool error);

    db::DatabaseWorker* m_worker = nullptr;
    std::optional<db::Patient> m_patient;
    std::optional<db::ProgressReport> m_report;
    QString m_exportFolder;
    unsigned m_generation = 0;

    QLabel* m_heading = nullptr;
    QLabel* m_summary = nullptr;
    QStackedWidget* m_body = nullptr;
    QLabel* m_empty = nullptr;
    QCustomPlot* m_accuracyPlot = nullptr;
    QCustomPlot* m_ratesPlot = nullptr;
    QCustomPlot* m_minutesPlot = nullptr;
    std::array<QCPTextElement*, 3> m_plotTitles{};
    QPushButton* m_exportPdf = nullptr;
    QPushButton* m_exportCsv = nullptr;
    QPushButton* m_reload = nullptr;
    QLabel* m_message = nullptr;
};

} // namespace neurohand::ui
