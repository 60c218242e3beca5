// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>

#include <QAbstractTableModel>
#include <QWidget>

#include <optional>
#include <vector>

class QCheckBox;
class QComboBox;
class QDateEdit;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QPushButton;
class QSortFilterProxyModel;
class QStackedWidget;
class QTableView;

namespace neurohand::db {
class DatabaseWorker;
}

namespace neurohand::ui {

/// The patients as a table: code, name, birth year, affected hand, stroke date.
class PatientTableModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { Code = 0, Name, BirthYear, AffectedHand, StrokeDate, ColumnCount };
    /// Role holding "code\nname" on every column: what the search field filters on.
    static constexpr int kSearchRole = Qt::UserRole + 1;
    /// Role holding the patient's row id (qlonglong).
    static constexpr int kIdRole = Qt::UserRole + 2;

    using QAbstractTableModel::QAbstractTableModel;

    void setPatients(std::vector<db::Patient> patients);
    [[nodiscard]] const std::vector<db::Patient>& patients() const noexcept { return m_patients; }
    /// Row of the patient with `id`, or -1.
    [[nodiscard]] int rowOf(db::RowId id) const;

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation,
                                      int role) const override;

private:
    std::vector<db::Patient> m_patients;
};

/// Translated name of a hand ("Left", "Right", "Both").
[[nodiscard]] QString affectedHandName(db::AffectedHand hand);

/// Patients list with search, and the in-page form that creates or edits one. Reads and writes
/// go through the DatabaseWorker with the logged-in actor (every change is in the audit log).
class PatientsPage : public QWidget {
    Q_OBJECT
public:
    explicit PatientsPage(QWidget* parent = nullptr);

    /// The worker for reads and writes; not owned.
    void setDatabase(db::DatabaseWorker* worker);
    /// Who creates and edits patients (the logged-in therapist).
    void setActor(const db::Actor& actor);

    /// The patient selected in the list, if any.
    [[nodiscard]] std::optional<db::Patient> selectedPatient() const;
    /// True while the form (new or edit) is shown instead of the list.
    [[nodiscard]] bool isEditing() const;
    [[nodiscard]] const PatientTableModel* model() const noexcept { return m_model; }
    /// Rows left after the search filter.
    [[nodiscard]] int visibleRowCount() const;

public Q_SLOTS:
    /// Reads the patients again (keeps the selection when the patient is still there).
    void reload();
    /// Opens the empty form.
    void newPatient();
    /// Opens the form with the selected patient; nothing when none is selected.
    void editSelected();

Q_SIGNALS:
    void patientSelected(const neurohand::db::Patient& patient);
    void sessionRequested(const neurohand::db::Patient& patient);
    /// A patient was created or updated and is stored.
    void patientSaved(const neurohand::db::Patient& patient);

protected:
    void changeEvent(QEvent* event) override;

private:
    enum class Field { Code, Name, BirthYear, AffectedHand, StrokeDate, Notes, General };
    static constexpr int kFieldCount = 7;

    void retranslate();
    void buildList();
    void buildForm();
    void showList();
    void showForm(const std::optional<db::Patient>& patient);
    void save();
    void clearFieldErrors();
    void showFieldError(const QString& repositoryMessage);
    void selectById(db::RowId id);
    void updateButtons();
    [[nodiscard]] db::PatientInput formInput() const;

    db::DatabaseWorker* m_worker = nullptr;
    db::Actor m_actor;
    std::optional<db::RowId> m_editingId; ///< empty for a new patient
    std::optional<db::RowId> m_selectAfterReload;
    bool m_saving = false;

    QStackedWidget* m_stack = nullptr;
    // List.
    QLabel* m_heading = nullptr;
    QLineEdit* m_search = nullptr;
    QTableView* m_table = nullptr;
    PatientTableModel* m_model = nullptr;
    QSortFilterProxyModel* m_filter = nullptr;
    QLabel* m_listStatus = nullptr;
    QPushButton* m_new = nullptr;
    QPushButton* m_edit = nullptr;
    QPushButton* m_start = nullptr;
    // Form.
    QLabel* m_formHeading = nullptr;
    std::vector<QLabel*> m_fieldLabels;
    std::vector<QLabel*> m_fieldErrors; ///< one per Field
    QLineEdit* m_code = nullptr;
    QLineEdit* m_name = nullptr;
    QLineEdit* m_birthYear = nullptr;
    QComboBox* m_hand = nullptr;
    QCheckBox* m_strokeKnown = nullptr;
    QDateEdit* m_strokeDate = nullptr;
    QPlainTextEdit* m_notes = nullptr;
    QPushButton* m_save = nullptr;
    QPushButton* m_cancel = nullptr;
};

} // namespace neurohand::ui
