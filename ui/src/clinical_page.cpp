// SPDX-License-Identifier: GPL-3.0-or-later
#include "clinical_format.h"
#include "record_format.h"
#include "touch_style.h"

#include <neurohand/db/worker.h>
#include <neurohand/ui/clinical_page.h>

#include <QComboBox>
#include <QDateEdit>
#include <QDateTimeEdit>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTabBar>
#include <QTabWidget>
#include <QTableWidget>
#include <QVBoxLayout>

namespace neurohand::ui {

namespace {

/// Item data role of the outcome table: the row id of the assessment.
constexpr int kOutcomeIdRole = Qt::UserRole;

/// A number between − and + buttons (makeStepper); `spin` is set to the box. Returns the row.
QWidget* touchSpin(QWidget* parent, QSpinBox*& spin, const QString& objectName, int low, int high) {
    QWidget* row = makeStepper(parent, spin, objectName, low, high, 1, 64);
    spin->setFont(withPointSize(spin->font(), 13));
    return row;
}

QPushButton* primaryButton(QWidget* parent, const QString& objectName) {
    auto* button = new QPushButton(parent);
    button->setObjectName(objectName);
    makeTouchFriendly(button);
    button->setMinimumHeight(kPrimaryActionPx);
    button->setStyleSheet(QStringLiteral(
        "QPushButton { background: #1f4e79; color: white; border-radius: 6px; padding: 0 20px; }"
        "QPushButton:pressed { background: #163a5a; }"
        "QPushButton:disabled { background: #8aa2b8; }"));
    return button;
}

QTableWidget* touchTable(QWidget* parent, const QString& objectName, int columns) {
    auto* table = new QTableWidget(0, columns, parent);
    table->setObjectName(objectName);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->verticalHeader()->setVisible(false);
    makeTouchRows(table);
    table->horizontalHeader()->setStretchLastSection(true);
    table->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    table->setTextElideMode(Qt::ElideRight);
    table->setWordWrap(false);
    return table;
}

QLabel* errorLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: #b3261e; font-weight: bold;"));
    label->hide();
    return label;
}

QDateEdit* touchDate(QWidget* parent, const QString& objectName) {
    auto* edit = new QDateEdit(QDate::currentDate(), parent);
    edit->setObjectName(objectName);
    edit->setCalendarPopup(true);
    edit->setMinimumHeight(kMinTouchPx);
    edit->setFont(withPointSize(edit->font(), 13));
    edit->setMaximumDate(QDate::currentDate());
    return edit;
}

/// The item key of a repository refusal ("outcome field 'C': ..."), or empty.
QString refusedField(const QString& message) {
    const qsizetype open = message.indexOf(QLatin1String("field '"));
    if (open < 0) {
        return {};
    }
    const qsizetype start = open + 7;
    const qsizetype end = message.indexOf(QLatin1Char('\''), start);
    return end > start ? message.mid(start, end - start) : QString();
}

/// Marks `widget` as the refused field (a red border), keeping its own style ("baseStyle").
void setInvalid(QWidget* widget, bool invalid) {
    const QString base = widget->property("baseStyle").toString();
    widget->setStyleSheet(
        invalid ? base + QStringLiteral(" %1 { border: 2px solid #d63b2f; }")
                             .arg(QString::fromLatin1(widget->metaObject()->className()))
                : base);
}

} // namespace

// ---- AdverseEventForm ------------------------------------------------------------------------

AdverseEventForm::AdverseEventForm(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("adverseEventForm"));
    auto* form = new QFormLayout(this);
    form->setContentsMargins(0, 0, 0, 0);
    form->setSpacing(6);
    m_when = new QDateTimeEdit(QDateTime::currentDateTime(), this);
    m_when->setObjectName(QStringLiteral("adverse.when"));
    m_when->setCalendarPopup(true);
    m_when->setMinimumHeight(kMinTouchPx);
    m_when->setFont(withPointSize(m_when->font(), 13));
    m_type = makeTouchCombo(this, QStringLiteral("adverse.type"));
    m_type->setMinimumContentsLength(16);
    m_severity = makeTouchCombo(this, QStringLiteral("adverse.severity"));
    m_severity->setMinimumContentsLength(10);
    m_description = new QLineEdit(this);
    m_description->setObjectName(QStringLiteral("adverse.description"));
    m_description->setMinimumHeight(kMinTouchPx);
    m_description->setMaxLength(2000);
    m_action = new QLineEdit(this);
    m_action->setObjectName(QStringLiteral("adverse.action"));
    m_action->setMinimumHeight(kMinTouchPx);
    m_action->setMaxLength(2000);
    m_whenLabel = new QLabel(this);
    m_typeLabel = new QLabel(this);
    m_severityLabel = new QLabel(this);
    m_descriptionLabel = new QLabel(this);
    m_actionLabel = new QLabel(this);
    form->addRow(m_whenLabel, m_when);
    form->addRow(m_typeLabel, m_type);
    form->addRow(m_severityLabel, m_severity);
    form->addRow(m_descriptionLabel, m_description);
    form->addRow(m_actionLabel, m_action);
    m_error = errorLabel(this, QStringLiteral("adverse.error"));
    form->addRow(m_error);
    for (auto type : db::adverseEventTypes()) {
        m_type->addItem(QString(), static_cast<int>(type));
    }
    for (auto severity :
         {db::AdverseSeverity::Mild, db::AdverseSeverity::Moderate, db::AdverseSeverity::Severe}) {
        m_severity->addItem(QString(), static_cast<int>(severity));
    }
    retranslate();
}

db::AdverseEvent AdverseEventForm::event(db::RowId patientId,
                                         std::optional<db::RowId> sessionId) const {
    db::AdverseEvent e;
    e.patientId = patientId;
    e.sessionId = sessionId;
    e.occurredAt = m_when->dateTime().toUTC();
    e.type = static_cast<db::AdverseEventType>(m_type->currentData().toInt());
    e.severity = static_cast<db::AdverseSeverity>(m_severity->currentData().toInt());
    e.description = m_description->text().trimmed();
    e.actionTaken = m_action->text().trimmed();
    return e;
}

void AdverseEventForm::showError(const QString& message) {
    const QString field = refusedField(message);
    setInvalid(m_description, field == QLatin1String("description"));
    setInvalid(m_action, field == QLatin1String("action_taken"));
    setInvalid(m_when, field == QLatin1String("occurred_at"));
    m_error->setText(field == QLatin1String("description")
                         ? tr("Describe what happened (required for \"Other\").")
                     : field == QLatin1String("occurred_at")
                         ? tr("The time of the event is in the future.")
                         : message);
    m_error->setVisible(!message.isEmpty());
}

void AdverseEventForm::reset() {
    m_when->setDateTime(QDateTime::currentDateTime());
    m_type->setCurrentIndex(0);
    m_severity->setCurrentIndex(0);
    m_description->clear();
    m_action->clear();
    showError({});
}

void AdverseEventForm::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void AdverseEventForm::retranslate() {
    m_whenLabel->setText(tr("When"));
    m_typeLabel->setText(tr("Type"));
    m_severityLabel->setText(tr("Severity"));
    m_descriptionLabel->setText(tr("What happened"));
    m_actionLabel->setText(tr("Action taken"));
    m_description->setPlaceholderText(tr("e.g. redness under the index finger strap"));
    m_action->setPlaceholderText(tr("e.g. strap padded, session continued"));
    for (int i = 0; i < m_type->count(); ++i) {
        m_type->setItemText(i, adverseEventTypeText(
                                   static_cast<db::AdverseEventType>(m_type->itemData(i).toInt())));
    }
    for (int i = 0; i < m_severity->count(); ++i) {
        m_severity->setItemText(i, adverseSeverityText(static_cast<db::AdverseSeverity>(
                                       m_severity->itemData(i).toInt())));
    }
}

// ---- ClinicalPage ----------------------------------------------------------------------------

ClinicalPage::ClinicalPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("clinicalPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 6, 16, 6);
    layout->setSpacing(4);
    auto* top = new QHBoxLayout;
    m_heading = makeHeading(this, QStringLiteral("clinical.heading"));
    top->addWidget(m_heading, 1);
    m_patientLabel = new QLabel(this);
    m_patientLabel->setObjectName(QStringLiteral("clinical.patient"));
    m_patientLabel->setFont(withPointSize(m_patientLabel->font(), 13));
    top->addWidget(m_patientLabel);
    layout->addLayout(top);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("clinical.status"));
    m_status->setWordWrap(true);
    m_status->hide();
    layout->addWidget(m_status);

    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("clinical.tabs"));
    m_tabs->tabBar()->setFont(withPointSize(m_tabs->tabBar()->font(), 13));
    m_tabs->tabBar()->setStyleSheet(
        QStringLiteral("QTabBar::tab { min-height: 48px; padding: 0 18px; }"));
    m_tabs->addTab(buildOutcomesTab(), QString());
    m_tabs->addTab(buildPlanTab(), QString());
    m_tabs->addTab(buildEventsTab(), QString());
    layout->addWidget(m_tabs, 1);
    retranslate();
    setPatient(std::nullopt);
}

QWidget* ClinicalPage::buildOutcomesTab() {
    auto* tab = new QWidget(this);
    tab->setObjectName(QStringLiteral("clinical.outcomesTab"));
    auto* row = new QHBoxLayout(tab);
    row->setContentsMargins(6, 8, 6, 6);
    row->setSpacing(12);
    auto* left = new QVBoxLayout;
    m_outcomes = touchTable(tab, QStringLiteral("clinical.outcomes"), 3);
    left->addWidget(m_outcomes, 1);
    m_deleteOutcome = new QPushButton(tab);
    m_deleteOutcome->setObjectName(QStringLiteral("clinical.deleteOutcome"));
    makeTouchFriendly(m_deleteOutcome);
    m_deleteOutcome->hide();
    left->addWidget(m_deleteOutcome);
    row->addLayout(left, 3);

    auto* right = new QVBoxLayout;
    auto* form = new QFormLayout;
    form->setSpacing(6);
    m_scaleLabel = new QLabel(tab);
    m_scale = makeTouchCombo(tab, QStringLiteral("clinical.scale"));
    m_scale->setMinimumContentsLength(16);
    m_scale->setSizeAdjustPolicy(QComboBox::AdjustToContents);
    for (auto scale : {db::OutcomeScale::FuglMeyerUpperExtremity,
                       db::OutcomeScale::ActionResearchArmTest, db::OutcomeScale::BoxAndBlock}) {
        m_scale->addItem(QString(), static_cast<int>(scale));
    }
    form->addRow(m_scaleLabel, m_scale);
    m_assessedLabel = new QLabel(tab);
    m_assessedOn = touchDate(tab, QStringLiteral("clinical.assessedOn"));
    form->addRow(m_assessedLabel, m_assessedOn);
    right->addLayout(form);
    m_itemsBox = new QWidget(tab);
    m_itemsBox->setObjectName(QStringLiteral("clinical.items"));
    auto* items = new QFormLayout(m_itemsBox);
    items->setContentsMargins(0, 0, 0, 0);
    items->setSpacing(6);
    // Four rows: the most items a scale has. Unused rows are hidden.
    for (int i = 0; i < 4; ++i) {
        auto* label = new QLabel(m_itemsBox);
        label->setWordWrap(true); // a long item name takes two lines, never cut (Arabic BBT)
        // Out-of-range entries are possible on purpose: they are refused with the field named,
        // not silently clamped.
        QSpinBox* spin = nullptr;
        items->addRow(
            label, touchSpin(m_itemsBox, spin, QStringLiteral("clinical.item%1").arg(i), 0, 999));
        m_items.emplace_back(label, spin);
        connect(spin, &QSpinBox::valueChanged, this, &ClinicalPage::updateTotal);
    }
    right->addWidget(m_itemsBox);
    m_outcomeError = errorLabel(tab, QStringLiteral("clinical.outcomeError"));
    right->addWidget(m_outcomeError);
    right->addStretch(1);
    // The total beside the action that stores it: the form fits the 1024x600 screen.
    auto* saveRow = new QHBoxLayout;
    saveRow->setSpacing(10);
    m_total = new QLabel(tab);
    m_total->setObjectName(QStringLiteral("clinical.total"));
    m_total->setFont(withPointSize(m_total->font(), 14, true));
    m_total->setWordWrap(true);
    saveRow->addWidget(m_total);
    m_saveOutcome = primaryButton(tab, QStringLiteral("clinical.saveOutcome"));
    saveRow->addWidget(m_saveOutcome, 1);
    right->addLayout(saveRow);
    row->addLayout(right, 2);

    connect(m_scale, &QComboBox::currentIndexChanged, this, &ClinicalPage::rebuildItems);
    connect(m_saveOutcome, &QPushButton::clicked, this, &ClinicalPage::saveOutcome);
    connect(m_deleteOutcome, &QPushButton::clicked, this, &ClinicalPage::deleteOutcome);
    connect(m_outcomes, &QTableWidget::itemSelectionChanged, this,
            &ClinicalPage::updateOutcomeButtons);
    return tab;
}

QWidget* ClinicalPage::buildPlanTab() {
    auto* tab = new QWidget(this);
    tab->setObjectName(QStringLiteral("clinical.planTab"));
    auto* row = new QHBoxLayout(tab);
    row->setContentsMargins(6, 8, 6, 6);
    row->setSpacing(16);
    auto* left = new QWidget(tab);
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    leftLayout->setSpacing(12);
    for (QLabel** label : {&m_planSummary, &m_doseSummary}) {
        *label = new QLabel(left);
        (*label)->setWordWrap(true);
        (*label)->setFont(withPointSize((*label)->font(), 13));
        (*label)->setTextFormat(Qt::PlainText);
        (*label)->setAlignment(Qt::AlignLeading | Qt::AlignTop);
        (*label)->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Expanding);
        leftLayout->addWidget(*label);
    }
    m_planSummary->setObjectName(QStringLiteral("clinical.planSummary"));
    m_doseSummary->setObjectName(QStringLiteral("clinical.dose"));
    row->addWidget(left, 1);

    auto* right = new QVBoxLayout;
    auto* form = new QFormLayout;
    form->setSpacing(6);
    m_planStartLabel = new QLabel(tab);
    m_planStart = touchDate(tab, QStringLiteral("clinical.planStart"));
    m_planStart->setMaximumDate(QDate(9999, 12, 31));
    form->addRow(m_planStartLabel, m_planStart);
    m_perWeekLabel = new QLabel(tab);
    QWidget* perWeekRow =
        touchSpin(tab, m_perWeek, QStringLiteral("clinical.sessionsPerWeek"), 1, 14);
    m_perWeek->setValue(3);
    form->addRow(m_perWeekLabel, perWeekRow);
    m_runsLabel = new QLabel(tab);
    QWidget* runsRow = touchSpin(tab, m_runs, QStringLiteral("clinical.runsPerSession"), 1, 10);
    m_runs->setValue(3);
    form->addRow(m_runsLabel, runsRow);
    m_minutesLabel = new QLabel(tab);
    QWidget* minutesRow =
        touchSpin(tab, m_minutes, QStringLiteral("clinical.minutesPerRun"), 1, 60);
    m_minutes->setValue(10);
    form->addRow(m_minutesLabel, minutesRow);
    m_totalSessionsLabel = new QLabel(tab);
    QWidget* totalSessionsRow =
        touchSpin(tab, m_totalSessions, QStringLiteral("clinical.totalSessions"), 1, 500);
    m_totalSessions->setValue(20);
    form->addRow(m_totalSessionsLabel, totalSessionsRow);
    right->addLayout(form);
    m_planError = errorLabel(tab, QStringLiteral("clinical.planError"));
    right->addWidget(m_planError);
    right->addStretch(1);
    m_savePlan = primaryButton(tab, QStringLiteral("clinical.savePlan"));
    right->addWidget(m_savePlan);
    row->addLayout(right, 1);
    connect(m_savePlan, &QPushButton::clicked, this, &ClinicalPage::savePlan);
    return tab;
}

QWidget* ClinicalPage::buildEventsTab() {
    auto* tab = new QWidget(this);
    tab->setObjectName(QStringLiteral("clinical.eventsTab"));
    auto* row = new QHBoxLayout(tab);
    row->setContentsMargins(6, 8, 6, 6);
    row->setSpacing(12);
    m_events = touchTable(tab, QStringLiteral("clinical.events"), 4);
    row->addWidget(m_events, 3);
    auto* right = new QVBoxLayout;
    m_eventForm = new AdverseEventForm(tab);
    right->addWidget(m_eventForm);
    right->addStretch(1);
    m_saveEvent = primaryButton(tab, QStringLiteral("clinical.saveEvent"));
    right->addWidget(m_saveEvent);
    row->addLayout(right, 2);
    connect(m_saveEvent, &QPushButton::clicked, this, &ClinicalPage::saveEvent);
    return tab;
}

void ClinicalPage::setDatabase(db::DatabaseWorker* worker) {
    m_worker = worker;
}

void ClinicalPage::setActor(const db::Actor& actor) {
    m_actor = actor;
}

void ClinicalPage::setPatient(const std::optional<db::Patient>& patient) {
    m_patient = patient;
    m_report.reset();
    m_tabs->setEnabled(patient.has_value());
    m_tabs->setVisible(patient.has_value());
    retranslate();
    if (patient) {
        reload();
    }
}

void ClinicalPage::reload() {
    if (m_worker == nullptr || !m_patient) {
        return;
    }
    const QString code = m_patient->fields.code;
    m_worker->submit<db::ProgressReport>(
        [code](const db::Connection& c) { return db::loadProgressReport(c, code); }, this,
        [this, code](Result<db::ProgressReport> report) {
            if (!m_patient || m_patient->fields.code != code) {
                return; // another patient was chosen meanwhile
            }
            if (!report) {
                m_status->setText(errorText(report.error()));
                m_status->show();
                return;
            }
            m_status->hide();
            m_report = std::move(*report);
            showReport();
            Q_EMIT reloaded();
        });
}

void ClinicalPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ClinicalPage::retranslate() {
    m_heading->setText(tr("Clinical record"));
    m_patientLabel->setText(m_patient ? tr("Patient %1").arg(isolated(m_patient->fields.code))
                                      : tr("Choose a patient on the Patients page first."));
    m_tabs->setTabText(0, tr("Outcome measures"));
    m_tabs->setTabText(1, tr("Therapy plan"));
    m_tabs->setTabText(2, tr("Adverse events"));
    m_outcomes->setHorizontalHeaderLabels({tr("Date"), tr("Scale"), tr("Score")});
    m_deleteOutcome->setText(tr("Delete the selected entry"));
    m_scaleLabel->setText(tr("Scale"));
    m_assessedLabel->setText(tr("Assessed on"));
    for (int i = 0; i < m_scale->count(); ++i) {
        const auto scale = static_cast<db::OutcomeScale>(m_scale->itemData(i).toInt());
        m_scale->setItemText(i, outcomeScaleText(scale));
        m_scale->setItemData(i, outcomeScaleText(scale), Qt::ToolTipRole);
    }
    // Never narrower than its longest name in the language shown: the layout squeezed the
    // Arabic one to "(MA-UE" (its minimum size counts only 16 characters).
    m_scale->setMinimumWidth(0);
    m_scale->setMinimumWidth(m_scale->sizeHint().width());
    m_saveOutcome->setText(tr("Add assessment"));
    keepWordWidth(m_saveOutcome, 48); // its 20-px padding on each side; the total wraps instead
    m_planStartLabel->setText(tr("Starts on"));
    m_perWeekLabel->setText(tr("Sessions per week"));
    m_runsLabel->setText(tr("Runs per session"));
    m_minutesLabel->setText(tr("Minutes per run"));
    m_totalSessionsLabel->setText(tr("Sessions in the course"));
    m_savePlan->setText(tr("Save plan"));
    m_events->setHorizontalHeaderLabels(
        {tr("When"), tr("Type"), tr("Severity"), tr("What happened / action taken")});
    m_saveEvent->setText(tr("Record adverse event"));
    rebuildItems();
    showReport();
}

void ClinicalPage::rebuildItems() {
    const auto scale = static_cast<db::OutcomeScale>(m_scale->currentData().toInt());
    const auto items = db::outcomeItems(scale);
    for (std::size_t i = 0; i < m_items.size(); ++i) {
        auto [label, spin] = m_items[i];
        const bool used = i < items.size();
        label->setVisible(used);
        spin->parentWidget()->setVisible(used); // the stepper row: its buttons too
        setInvalid(spin, false);
        if (used) {
            label->setText(tr("%1 (0–%2)")
                               .arg(outcomeItemText(scale, QString::fromLatin1(items[i].key)),
                                    QLocale().toString(items[i].maximum)));
            spin->setProperty("itemKey", QString::fromLatin1(items[i].key));
        }
    }
    m_outcomeError->hide();
    updateTotal();
}

void ClinicalPage::updateTotal() {
    const auto scale = static_cast<db::OutcomeScale>(m_scale->currentData().toInt());
    const auto items = db::outcomeItems(scale);
    int total = 0;
    for (std::size_t i = 0; i < items.size() && i < m_items.size(); ++i) {
        total += items[i].inTotal ? m_items[i].second->value() : 0;
    }
    db::OutcomeMeasure shown;
    shown.scale = scale;
    shown.total = total;
    m_total->setText(tr("Total: %1").arg(outcomeTotalText(shown)));
}

void ClinicalPage::saveOutcome() {
    if (m_worker == nullptr || !m_patient || m_busy) {
        return;
    }
    db::OutcomeMeasure measure;
    measure.patientId = m_patient->id;
    measure.scale = static_cast<db::OutcomeScale>(m_scale->currentData().toInt());
    measure.assessedOn = m_assessedOn->date();
    const auto items = db::outcomeItems(measure.scale);
    for (std::size_t i = 0; i < items.size() && i < m_items.size(); ++i) {
        setInvalid(m_items[i].second, false);
        // The optional reference hand counts only when entered.
        if (!items[i].inTotal && m_items[i].second->value() == 0) {
            continue;
        }
        measure.items[QString::fromLatin1(items[i].key)] = m_items[i].second->value();
    }
    // The same check the records make, before anything is sent: the field is named in the
    // therapist's language.
    for (std::size_t i = 0; i < items.size() && i < m_items.size(); ++i) {
        const int value = m_items[i].second->value();
        if (value > items[i].maximum) {
            setInvalid(m_items[i].second, true);
            m_outcomeError->setText(
                tr("%1: %2 is outside 0–%3; nothing was stored.")
                    .arg(outcomeItemText(measure.scale, QString::fromLatin1(items[i].key)),
                         QLocale().toString(value), QLocale().toString(items[i].maximum)));
            m_outcomeError->show();
            return;
        }
    }
    m_outcomeError->hide();
    m_busy = true;
    m_saveOutcome->setEnabled(false);
    m_worker->submit<db::OutcomeMeasure>(
        [actor = m_actor, measure](const db::Connection& c) {
            return db::ClinicalRepository(c).addOutcome(actor, measure);
        },
        this,
        [this](Result<db::OutcomeMeasure> stored) {
            m_busy = false;
            m_saveOutcome->setEnabled(true);
            if (!stored) {
                const QString field = refusedField(QString::fromStdString(stored.error().detail));
                for (auto& [label, spin] : m_items) {
                    setInvalid(spin, spin->property("itemKey").toString() == field);
                }
                m_outcomeError->setText(errorText(stored.error()));
                m_outcomeError->show();
                return;
            }
            for (auto& [label, spin] : m_items) {
                spin->setValue(0);
            }
            Q_EMIT recordChanged();
            reload();
        });
}

void ClinicalPage::deleteOutcome() {
    const auto selected = m_outcomes->selectedItems();
    if (m_worker == nullptr || selected.isEmpty() || m_busy) {
        return;
    }
    const auto id = m_outcomes->item(selected.front()->row(), 0)->data(kOutcomeIdRole).toLongLong();
    m_busy = true;
    m_worker->submit<void>(
        [actor = m_actor, id](const db::Connection& c) {
            return db::ClinicalRepository(c).removeOutcome(actor, id);
        },
        this,
        [this](Result<void> done) {
            m_busy = false;
            if (!done) {
                m_outcomeError->setText(errorText(done.error()));
                m_outcomeError->show();
                return;
            }
            Q_EMIT recordChanged();
            reload();
        });
}

void ClinicalPage::savePlan() {
    if (m_worker == nullptr || !m_patient || m_busy) {
        return;
    }
    db::TherapyPlan plan;
    plan.patientId = m_patient->id;
    plan.startsOn = m_planStart->date();
    plan.sessionsPerWeek = m_perWeek->value();
    plan.runsPerSession = m_runs->value();
    plan.minutesPerRun = m_minutes->value();
    plan.totalSessions = m_totalSessions->value();
    m_busy = true;
    m_savePlan->setEnabled(false);
    m_worker->submit<db::TherapyPlan>(
        [actor = m_actor, plan](const db::Connection& c) {
            return db::ClinicalRepository(c).setPlan(actor, plan);
        },
        this,
        [this](Result<db::TherapyPlan> stored) {
            m_busy = false;
            m_savePlan->setEnabled(true);
            if (!stored) {
                m_planError->setText(errorText(stored.error()));
                m_planError->show();
                return;
            }
            m_planError->hide();
            Q_EMIT recordChanged();
            reload();
        });
}

void ClinicalPage::saveEvent() {
    if (m_worker == nullptr || !m_patient || m_busy) {
        return;
    }
    const db::AdverseEvent event = m_eventForm->event(m_patient->id, std::nullopt);
    m_busy = true;
    m_saveEvent->setEnabled(false);
    m_worker->submit<db::AdverseEvent>(
        [actor = m_actor, event](const db::Connection& c) {
            return db::ClinicalRepository(c).addAdverseEvent(actor, event);
        },
        this,
        [this](Result<db::AdverseEvent> stored) {
            m_busy = false;
            m_saveEvent->setEnabled(true);
            if (!stored) {
                m_eventForm->showError(QString::fromStdString(stored.error().detail));
                return;
            }
            m_eventForm->reset();
            Q_EMIT recordChanged();
            reload();
        });
}

void ClinicalPage::updateOutcomeButtons() {
    // Shown only when it can act: an entry is selected.
    m_deleteOutcome->setVisible(!m_outcomes->selectedItems().isEmpty());
}

void ClinicalPage::showReport() {
    m_outcomes->setRowCount(0);
    m_events->setRowCount(0);
    if (!m_report) {
        m_planSummary->clear();
        m_doseSummary->clear();
        updateOutcomeButtons();
        return;
    }
    const QLocale locale;
    // Newest first: the latest assessment is the one a therapist looks for.
    for (auto it = m_report->outcomes.rbegin(); it != m_report->outcomes.rend(); ++it) {
        const int r = m_outcomes->rowCount();
        m_outcomes->insertRow(r);
        auto* date = new QTableWidgetItem(locale.toString(it->assessedOn, QLocale::ShortFormat));
        date->setData(kOutcomeIdRole, static_cast<qlonglong>(it->id));
        m_outcomes->setItem(r, 0, date);
        m_outcomes->setItem(r, 1, new QTableWidgetItem(outcomeScaleShortText(it->scale)));
        QStringList parts;
        for (const auto& item : db::outcomeItems(it->scale)) {
            const auto found = it->items.find(QString::fromLatin1(item.key));
            if (found != it->items.end() && it->scale != db::OutcomeScale::BoxAndBlock) {
                const QString key = QString::fromLatin1(item.key);
                parts << QStringLiteral("%1 %2").arg(
                    it->scale == db::OutcomeScale::FuglMeyerUpperExtremity
                        ? key
                        : outcomeItemText(it->scale, key),
                    locale.toString(found->second));
            }
        }
        m_outcomes->setItem(
            r, 2,
            new QTableWidgetItem(
                parts.isEmpty()
                    ? outcomeTotalText(*it)
                    : QStringLiteral("%1  (%2)").arg(outcomeTotalText(*it), parts.join(u' '))));
    }
    m_outcomes->resizeColumnToContents(0);
    m_outcomes->resizeColumnToContents(1);
    for (auto it = m_report->adverseEvents.rbegin(); it != m_report->adverseEvents.rend(); ++it) {
        const int r = m_events->rowCount();
        m_events->insertRow(r);
        m_events->setItem(r, 0, new QTableWidgetItem(localDateTimeText(it->occurredAt)));
        m_events->setItem(r, 1, new QTableWidgetItem(adverseEventTypeText(it->type)));
        m_events->setItem(r, 2, new QTableWidgetItem(adverseSeverityText(it->severity)));
        QString what = it->description;
        if (!it->actionTaken.isEmpty()) {
            what += (what.isEmpty() ? QString() : QStringLiteral(" — ")) + it->actionTaken;
        }
        m_events->setItem(r, 3, new QTableWidgetItem(what));
    }
    for (int c = 0; c < 3; ++c) {
        m_events->resizeColumnToContents(c);
    }

    const db::DoseSummary& dose = m_report->dose;
    if (m_report->plans.empty()) {
        m_planSummary->setText(tr("No therapy plan yet. Enter the prescribed dose on the right."));
    } else {
        const db::TherapyPlan& plan = m_report->plans.back();
        m_planSummary->setText(
            tr("Plan from %1: %2 sessions per week, %3 runs of %4 min each, %5 sessions in the "
               "course.")
                .arg(locale.toString(plan.startsOn, QLocale::LongFormat),
                     locale.toString(plan.sessionsPerWeek), locale.toString(plan.runsPerSession),
                     locale.toString(plan.minutesPerRun), locale.toString(plan.totalSessions)));
        m_planStart->setDate(plan.startsOn);
        m_perWeek->setValue(plan.sessionsPerWeek);
        m_runs->setValue(plan.runsPerSession);
        m_minutes->setValue(plan.minutesPerRun);
        m_totalSessions->setValue(plan.totalSessions);
    }
    // Counts as label and value: "1 sessions" read wrong in every language, and Arabic has six
    // plural forms.
    QString doseText = tr("Delivered: sessions %1, runs %2, practice %3 min.")
                           .arg(locale.toString(dose.therapySessions), locale.toString(dose.runs),
                                locale.toString(dose.practiceMinutes, 'f', 0));
    if (dose.planned) {
        doseText +=
            QLatin1Char('\n') + tr("Due by today under the plan: sessions %1, runs %2, %3 min.")
                                    .arg(locale.toString(dose.plannedSessions),
                                         locale.toString(dose.plannedRuns),
                                         locale.toString(dose.plannedMinutes, 'f', 0));
    }
    doseText +=
        QLatin1Char('\n') +
        tr("Hand closures driven by the patient: %1; by the assist or the device: %2.")
            .arg(locale.toString(dose.patientClosures), locale.toString(dose.assistedClosures));
    m_doseSummary->setText(doseText);
    updateOutcomeButtons();
}

} // namespace neurohand::ui
