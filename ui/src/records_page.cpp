// SPDX-License-Identifier: GPL-3.0-or-later
#include "clinical_format.h"
#include "record_format.h"
#include "touch_style.h"

#include <neurohand/db/repositories.h>
#include <neurohand/db/worker.h>
#include <neurohand/ui/records_page.h>

#include <QAbstractItemDelegate>
#include <QApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QItemSelectionModel>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QScroller>
#include <QSplitter>
#include <QStackedWidget>
#include <QStyle>
#include <QStyleOptionViewItem>
#include <QTabWidget>
#include <QTableWidget>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace neurohand::ui {

namespace {

// What one read of the session list brings back to the GUI thread.
struct SessionsData {
    std::vector<db::Session> sessions;
    db::ProgressReport report;
};

struct DetailsData {
    std::vector<db::TrialRecord> trials;
    std::vector<db::CalibrationRecord> calibrations;
};

// Item data roles the tests (and the composition root) may read.
constexpr int kSessionIdRole = Qt::UserRole;   // sessions table, column 0
constexpr int kStatusRole = Qt::UserRole + 1;  // sessions table, status column: db string
constexpr int kCorrectRole = Qt::UserRole + 2; // trials table, result column: 1, 0, -1

/// Selects the whole of `row`. QTableView::selectRow() selects the row's cell at the
/// viewport's leading edge, which in a right-to-left table wider than its columns lies past
/// the last column: in Arabic it selected nothing, and no session's trials were shown.
void selectWholeRow(QTableWidget* table, int row) {
    if (row < 0 || row >= table->rowCount() || table->columnCount() == 0) {
        return;
    }
    table->selectionModel()->setCurrentIndex(table->model()->index(row, 0),
                                             QItemSelectionModel::ClearAndSelect |
                                                 QItemSelectionModel::Rows);
}
constexpr int kAcceptedRole = Qt::UserRole + 3; // calibrations table, accepted column: bool

enum SessionColumn { SStart, SMode, SStatus, STrials, SAccuracy, SDuration, SColumnCount };
enum TrialColumn {
    TIndex,
    TCue,
    TDecoded,
    TResult,
    THand,
    TProbability,
    TLatency,
    TGates,
    TColumnCount
};
enum CalibrationColumn { CTime, CTrials, CAccuracy, CDecoder, CIca, CAccepted, CColumnCount };

/// Who closed the hand in a trial, for the trial table; "—" when the trial was stored before
/// the records kept it.
QString handText(const std::optional<db::HandCloser>& closer) {
    if (!closer) {
        return QStringLiteral("—");
    }
    switch (*closer) {
    case db::HandCloser::None:
        return RecordsPage::tr("Stayed open");
    case db::HandCloser::Patient:
        return RecordsPage::tr("Closed by the patient");
    case db::HandCloser::Assist:
        return RecordsPage::tr("Closed by the assist");
    case db::HandCloser::Device:
        return RecordsPage::tr("Moved by the device");
    }
    return {};
}

/// Lets a table's last column take the width the others leave, but never less than its own
/// contents: QHeaderView's stretched last section falls to the default section size when the
/// columns are together wider than the table, and the German "Übernommen" was cut even
/// scrolled fully right. The last column stretches only while everything fits.
class LastColumnFit final : public QObject {
public:
    explicit LastColumnFit(QTableWidget* table)
        : QObject(table)
        , m_table(table) {
        table->viewport()->installEventFilter(this);
        QAbstractItemModel* model = table->model();
        connect(model, &QAbstractItemModel::modelReset, this, &LastColumnFit::schedule);
        connect(model, &QAbstractItemModel::layoutChanged, this, &LastColumnFit::schedule);
        connect(model, &QAbstractItemModel::dataChanged, this, &LastColumnFit::schedule);
        connect(model, &QAbstractItemModel::rowsInserted, this, &LastColumnFit::schedule);
        connect(model, &QAbstractItemModel::headerDataChanged, this, &LastColumnFit::schedule);
    }

    bool eventFilter(QObject* watched, QEvent* event) override {
        if (event->type() == QEvent::Resize || event->type() == QEvent::Show) {
            schedule();
        }
        return QObject::eventFilter(watched, event);
    }

private:
    void schedule() {
        if (!m_pending) {
            m_pending = true;
            QTimer::singleShot(0, this, [this] {
                m_pending = false;
                update();
            });
        }
    }

    void update() {
        QHeaderView* header = m_table->horizontalHeader();
        int last = -1;
        int others = 0;
        for (int visual = header->count() - 1; visual >= 0; --visual) {
            const int logical = header->logicalIndex(visual);
            if (header->isSectionHidden(logical)) {
                continue;
            }
            if (last < 0) {
                last = logical;
            } else {
                others += header->sectionSize(logical);
            }
        }
        if (last < 0) {
            return;
        }
        int content = header->sectionSizeHint(last);
        QStyleOptionViewItem option;
        option.initFrom(m_table->viewport());
        option.font = m_table->font();
        for (int row = 0; row < m_table->rowCount(); ++row) {
            content = std::max(content, m_table->itemDelegate()
                                            ->sizeHint(option, m_table->model()->index(row, last))
                                            .width());
        }
        header->setStretchLastSection(others + content <= m_table->viewport()->width());
    }

    QTableWidget* m_table;
    bool m_pending = false;
};

QTableWidget* makeTable(QWidget* parent, const QString& objectName, int columns, int rowHeight) {
    auto* table = new QTableWidget(0, columns, parent);
    table->setObjectName(objectName);
    table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    table->setSelectionBehavior(QAbstractItemView::SelectRows);
    table->setSelectionMode(QAbstractItemView::SingleSelection);
    table->setAlternatingRowColors(true);
    table->setWordWrap(false);
    table->verticalHeader()->setVisible(false);
    table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);
    table->verticalHeader()->setDefaultSectionSize(rowHeight);
    makeTouchRows(table);
    table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    table->horizontalHeader()->setStretchLastSection(true);
    new LastColumnFit(table);
    table->horizontalHeader()->setHighlightSections(false);
    table->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);
    // Finger scrolling on the touchscreen; mouse clicks still select.
    QScroller::grabGesture(table->viewport(), QScroller::TouchGesture);
    return table;
}

QLabel* makeEmptyLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setAlignment(Qt::AlignCenter);
    label->setWordWrap(true);
    QFont font = label->font();
    font.setPointSizeF(14);
    label->setFont(font);
    label->setStyleSheet(QStringLiteral("color: #555;"));
    return label;
}

QTableWidgetItem* makeItem(const QString& text, Qt::Alignment alignment = Qt::AlignVCenter) {
    auto* item = new QTableWidgetItem(text);
    item->setTextAlignment(alignment);
    return item;
}

QTableWidgetItem* makeNumberItem(const QString& text) {
    return makeItem(text, Qt::AlignVCenter | Qt::AlignTrailing);
}

} // namespace

RecordsPage::RecordsPage(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 12, 16, 12);
    layout->setSpacing(8);

    auto* top = new QHBoxLayout;
    auto* titles = new QVBoxLayout;
    titles->setSpacing(2);
    m_heading = makeHeading(this, QStringLiteral("heading"));
    titles->addWidget(m_heading);
    m_subtitle = new QLabel(this);
    m_subtitle->setObjectName(QStringLiteral("records.patient"));
    titles->addWidget(m_subtitle);
    top->addLayout(titles, 1);
    m_reload = new QPushButton(this);
    m_reload->setObjectName(QStringLiteral("records.reload"));
    makeTouchFriendly(m_reload);
    connect(m_reload, &QPushButton::clicked, this, &RecordsPage::reload);
    top->addWidget(m_reload, 0, Qt::AlignTop);
    layout->addLayout(top);

    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("records.message"));
    m_message->setWordWrap(true);
    m_message->setStyleSheet(QStringLiteral("color: #a4262c;"));
    m_message->hide();
    layout->addWidget(m_message);

    m_body = new QStackedWidget(this);
    m_empty = makeEmptyLabel(m_body, QStringLiteral("records.empty"));
    m_body->addWidget(m_empty);

    auto* splitter = new QSplitter(Qt::Vertical, m_body);
    splitter->setObjectName(QStringLiteral("records.splitter"));
    splitter->setChildrenCollapsible(false);
    splitter->setHandleWidth(10);
    m_sessionTable =
        makeTable(splitter, QStringLiteral("records.sessions"), SColumnCount, kMinTouchPx);
    splitter->addWidget(m_sessionTable);

    auto* details = new QWidget(splitter);
    auto* detailsLayout = new QVBoxLayout(details);
    detailsLayout->setContentsMargins(0, 4, 0, 0);
    detailsLayout->setSpacing(4);
    m_detailTitle = new QLabel(details);
    m_detailTitle->setObjectName(QStringLiteral("records.detailTitle"));
    QFont detailFont = m_detailTitle->font();
    detailFont.setBold(true);
    m_detailTitle->setFont(detailFont);
    // The session's line wraps: in German it made the page, and the window, 1073 px wide.
    m_detailTitle->setWordWrap(true);
    detailsLayout->addWidget(m_detailTitle);
    m_detailNotes = new QLabel(details);
    m_detailNotes->setObjectName(QStringLiteral("records.detailNotes"));
    m_detailNotes->setWordWrap(true);
    m_detailNotes->hide();
    detailsLayout->addWidget(m_detailNotes);
    m_detailTabs = new QTabWidget(details);
    m_detailTabs->setObjectName(QStringLiteral("records.detailTabs"));
    m_detailTabs->setStyleSheet(
        QStringLiteral("QTabBar::tab { min-height: %1px; padding: 0 16px; }").arg(kMinTouchPx));

    m_trialStack = new QStackedWidget(m_detailTabs);
    m_trialEmpty = makeEmptyLabel(m_trialStack, QStringLiteral("records.trialsEmpty"));
    m_trialTable =
        makeTable(m_trialStack, QStringLiteral("records.trials"), TColumnCount, kTableRowPx);
    m_trialTable->setSelectionMode(QAbstractItemView::NoSelection);
    m_trialStack->addWidget(m_trialEmpty);
    m_trialStack->addWidget(m_trialTable);
    m_detailTabs->addTab(m_trialStack, QString());

    m_calibrationStack = new QStackedWidget(m_detailTabs);
    m_calibrationEmpty =
        makeEmptyLabel(m_calibrationStack, QStringLiteral("records.calibrationsEmpty"));
    m_calibrationTable = makeTable(m_calibrationStack, QStringLiteral("records.calibrations"),
                                   CColumnCount, kTableRowPx);
    m_calibrationTable->setSelectionMode(QAbstractItemView::NoSelection);
    m_calibrationStack->addWidget(m_calibrationEmpty);
    m_calibrationStack->addWidget(m_calibrationTable);
    m_detailTabs->addTab(m_calibrationStack, QString());
    detailsLayout->addWidget(m_detailTabs, 1);
    splitter->addWidget(details);
    splitter->setStretchFactor(0, 2);
    splitter->setStretchFactor(1, 3);
    m_body->addWidget(splitter);
    layout->addWidget(m_body, 1);

    connect(m_sessionTable, &QTableWidget::itemSelectionChanged, this, [this] {
        const auto id = selectedSessionId();
        if (id && id != m_detailSessionId) {
            loadDetails(*id);
        }
    });

    retranslate();
}

void RecordsPage::setDatabase(db::DatabaseWorker* worker) {
    m_worker = worker;
    if (m_patient) {
        reload();
    }
}

void RecordsPage::setPatient(const db::Patient& patient) {
    const bool samePatient = m_patient && m_patient->id == patient.id;
    m_patient = patient;
    if (!samePatient) {
        m_sessions.clear();
        m_trials.clear();
        m_calibrations.clear();
        m_detailSessionId.reset();
        m_loaded = false;
        showSessions();
    }
    retranslate();
    reload();
}

std::optional<db::RowId> RecordsPage::selectedSessionId() const {
    const auto selected = m_sessionTable->selectionModel()->selectedRows();
    if (selected.isEmpty()) {
        return std::nullopt;
    }
    const auto* item = m_sessionTable->item(selected.first().row(), SStart);
    if (item == nullptr) {
        return std::nullopt;
    }
    return item->data(kSessionIdRole).toLongLong();
}

void RecordsPage::selectSession(db::RowId sessionId) {
    for (int row = 0; row < m_sessionTable->rowCount(); ++row) {
        if (m_sessionTable->item(row, SStart)->data(kSessionIdRole).toLongLong() == sessionId) {
            selectWholeRow(m_sessionTable, row);
            return;
        }
    }
}

void RecordsPage::reload() {
    const unsigned generation = ++m_generation;
    if (!m_patient) {
        return;
    }
    if (m_worker == nullptr) {
        showError(tr("No database is open."));
        return;
    }
    const db::RowId patientId = m_patient->id;
    const QString code = m_patient->fields.code;
    m_worker->submit<SessionsData>(
        [patientId, code](const db::Connection& connection) -> Result<SessionsData> {
            SessionsData read;
            db::SessionRepository sessions(connection);
            auto list = sessions.sessionsOf(patientId);
            if (!list) {
                return std::unexpected(list.error());
            }
            read.sessions = std::move(*list);
            auto report = db::loadProgressReport(connection, code);
            if (!report) {
                return std::unexpected(report.error());
            }
            read.report = std::move(*report);
            return read;
        },
        this,
        [this, generation](Result<SessionsData> result) {
            if (generation != m_generation) {
                return; // another patient, or a newer reload, is under way
            }
            if (!result) {
                showError(errorText(result.error()));
                return;
            }
            m_message->hide();
            std::map<db::RowId, db::SessionSummary> summaries;
            for (auto& summary : result->report.sessions) {
                summaries.emplace(summary.sessionId, summary);
            }
            m_sessions.clear();
            // Newest first: the therapist usually looks for the session just finished.
            for (auto it = result->sessions.rbegin(); it != result->sessions.rend(); ++it) {
                SessionRow row;
                row.session = *it;
                if (const auto found = summaries.find(it->id); found != summaries.end()) {
                    row.summary = found->second;
                }
                m_sessions.push_back(std::move(row));
            }
            m_loaded = true;
            showSessions();
            Q_EMIT sessionsLoaded(static_cast<int>(m_sessions.size()));
        });
}

void RecordsPage::loadDetails(db::RowId sessionId) {
    const unsigned generation = ++m_detailGeneration;
    m_detailSessionId = sessionId;
    m_trials.clear();
    m_calibrations.clear();
    if (m_worker == nullptr) {
        return;
    }
    m_worker->submit<DetailsData>(
        [sessionId](const db::Connection& connection) -> Result<DetailsData> {
            db::SessionRepository sessions(connection);
            DetailsData read;
            auto trials = sessions.trialsOf(sessionId);
            if (!trials) {
                return std::unexpected(trials.error());
            }
            read.trials = std::move(*trials);
            auto calibrations = sessions.calibrationsOf(sessionId);
            if (!calibrations) {
                return std::unexpected(calibrations.error());
            }
            read.calibrations = std::move(*calibrations);
            return read;
        },
        this,
        [this, generation, sessionId](Result<DetailsData> result) {
            if (generation != m_detailGeneration) {
                return;
            }
            if (!result) {
                showError(errorText(result.error()));
                return;
            }
            m_trials = std::move(result->trials);
            m_calibrations = std::move(result->calibrations);
            showDetails();
            Q_EMIT sessionDetailsLoaded(sessionId);
        });
}

void RecordsPage::showError(const QString& message) {
    m_message->setText(message);
    m_message->show();
    Q_EMIT loadFailed(message);
}

void RecordsPage::showSessions(bool loadSelected) {
    const QString code = m_patient ? m_patient->fields.code : QString();
    if (!m_patient) {
        m_empty->setText(tr("Choose a patient on the Patients page to see their records."));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    if (!m_loaded) {
        m_empty->setText(tr("Reading the records of %1…").arg(code));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    if (m_sessions.empty()) {
        m_empty->setText(tr("No sessions yet for %1").arg(isolated(code)));
        m_body->setCurrentWidget(m_empty);
        return;
    }
    m_body->setCurrentIndex(1);

    const std::optional<db::RowId> keep = m_detailSessionId;
    const QSignalBlocker blocker(m_sessionTable);
    m_sessionTable->clearContents();
    m_sessionTable->setRowCount(static_cast<int>(m_sessions.size()));
    const QIcon warning = style()->standardIcon(QStyle::SP_MessageBoxWarning);
    int keepRow = -1;
    for (int row = 0; row < static_cast<int>(m_sessions.size()); ++row) {
        const auto& [session, summary] = m_sessions[static_cast<std::size_t>(row)];
        auto* start = makeItem(localDateTimeText(session.start.startedAt));
        start->setData(kSessionIdRole, static_cast<qlonglong>(session.id));
        m_sessionTable->setItem(row, SStart, start);
        auto* mode = makeItem(sessionModeText(session.start.mode) +
                              (session.modeAsChosen ? QString() : QStringLiteral(" *")));
        if (!session.modeAsChosen) {
            mode->setToolTip(tr("Stored before version 6 of the records: an assist-as-needed "
                                "session shows as Active BCI."));
        }
        m_sessionTable->setItem(row, SMode, mode);
        auto* status = makeItem(sessionStatusText(session.status, session.endCause));
        status->setData(kStatusRole, db::toDbString(session.status));
        m_sessionTable->setItem(row, SStatus, status);
        m_sessionTable->setItem(row, STrials, makeNumberItem(QLocale().toString(summary.trials)));
        // The headline is what the hand did per cue class (balanced), not the decoder's
        // agreement over decided trials (that is in the tooltip and the reports).
        auto* success = makeItem(estimateText(summary.cues.balanced));
        success->setToolTip(tr("Move cues %1, rest cues %2; decoder accuracy %3")
                                .arg(proportionText(summary.cues.moveCues),
                                     proportionText(summary.cues.restCues),
                                     proportionText(summary.accuracy)));
        m_sessionTable->setItem(row, SAccuracy, success);
        m_sessionTable->setItem(row, SDuration,
                                makeItem(session.status == db::SessionStatus::Running
                                             ? tr("running")
                                             : durationText(summary.minutes)));
        if (db::endedEarly(session.status, session.endCause)) {
            // Ended on purpose: said, but not marked as a fault.
            status->setForeground(QColor(0x7a, 0x4f, 0x00));
            status->setToolTip(sessionEndCauseText(session.endCause));
        } else if (session.status == db::SessionStatus::Interrupted) {
            status->setIcon(warning);
            QFont bold = status->font();
            bold.setBold(true);
            status->setFont(bold);
            status->setForeground(QColor(0xa4, 0x26, 0x2c));
            const QString cause = sessionEndCauseText(session.endCause);
            status->setToolTip(cause.isEmpty()
                                   ? tr("Interrupted: STOP, a device fault, or the program "
                                        "closed during the session (not recorded which).")
                                   : cause);
            for (int column = 0; column < SColumnCount; ++column) {
                m_sessionTable->item(row, column)->setBackground(QColor(0xff, 0xf1, 0xd6));
            }
        }
        if (keep && *keep == session.id) {
            keepRow = row;
        }
    }
    if (keepRow < 0) {
        keepRow = 0;
        m_detailSessionId.reset();
    }
    selectWholeRow(m_sessionTable, keepRow);
    // Also for the session already shown: its trials may have grown since.
    if (const auto id = selectedSessionId(); id && loadSelected) {
        loadDetails(*id);
    }
}

void RecordsPage::showDetails() {
    const auto found = std::find_if(m_sessions.begin(), m_sessions.end(), [this](const auto& row) {
        return m_detailSessionId && row.session.id == *m_detailSessionId;
    });
    if (found == m_sessions.end()) {
        m_detailTitle->clear();
        return;
    }
    int correct = 0;
    int incorrect = 0;
    int undecided = 0;
    for (const auto& trial : m_trials) {
        if (!trial.correct) {
            ++undecided;
        } else if (*trial.correct) {
            ++correct;
        } else {
            ++incorrect;
        }
    }
    const QLocale locale;
    // The decoder's own figures, named as such: the sessions' success column counts what the
    // hand did (a rest cue whose movement decision did not close the hand is a success there).
    //: %1 start time, %2 mode, %3 "N trials", %4 correct, %5 incorrect, %6 without decision
    m_detailTitle->setText(
        tr("Session of %1 (%2): %3; decoder: %4 correct, %5 incorrect, %6 without decision")
            .arg(localDateTimeText(found->session.start.startedAt),
                 sessionModeText(found->session.start.mode),
                 tr("%Ln trial(s)", nullptr, static_cast<int>(m_trials.size())),
                 locale.toString(correct), locale.toString(incorrect), locale.toString(undecided)));

    // How the patient felt and what happened, from the session's documentation.
    QStringList documentation;
    if (const auto& notes = found->summary.notes) {
        documentation << tr("Fatigue %1 → %2, pain %3 → %4")
                             .arg(ratingText(notes->fatigueBefore), ratingText(notes->fatigueAfter),
                                  ratingText(notes->painBefore), ratingText(notes->painAfter));
        if (!notes->notes.isEmpty()) {
            documentation << tr("Notes: %1").arg(notes->notes);
        }
    }
    if (found->summary.adverseEvents > 0) {
        documentation << tr("%n adverse event(s) (see Clinical)", nullptr,
                            found->summary.adverseEvents);
    }
    //: Between the parts of a session's documentation (Arabic: its comma; "·" beside the
    //: Arabic-Indic zero reads as two dots).
    m_detailNotes->setText(documentation.join(tr(" · ")));
    m_detailNotes->setVisible(!documentation.isEmpty());

    m_trialTable->clearContents();
    m_trialTable->setRowCount(static_cast<int>(m_trials.size()));
    bool anySignalProblem = false;
    for (int row = 0; row < static_cast<int>(m_trials.size()); ++row) {
        const auto& trial = m_trials[static_cast<std::size_t>(row)];
        m_trialTable->setItem(row, TIndex, makeNumberItem(locale.toString(trial.index + 1)));
        m_trialTable->setItem(row, TCue, makeItem(intentText(trial.cue)));
        m_trialTable->setItem(row, TDecoded, makeItem(intentText(trial.decoded)));
        QTableWidgetItem* result = nullptr;
        if (!trial.correct) {
            result = makeItem(QStringLiteral("—"));
            result->setData(kCorrectRole, -1);
        } else if (*trial.correct) {
            result = makeItem(tr("Correct"));
            result->setForeground(QColor(0x10, 0x7c, 0x10));
            result->setData(kCorrectRole, 1);
        } else {
            result = makeItem(tr("Incorrect"));
            result->setForeground(QColor(0xa4, 0x26, 0x2c));
            result->setData(kCorrectRole, 0);
        }
        m_trialTable->setItem(row, TResult, result);
        m_trialTable->setItem(row, THand, makeItem(handText(trial.handClosedBy)));
        m_trialTable->setItem(row, TProbability,
                              makeNumberItem(locale.toString(trial.probabilityMean, 'f', 2)));
        m_trialTable->setItem(row, TLatency,
                              makeNumberItem(trial.correct && trial.latencyMs > 0.0
                                                 ? locale.toString(trial.latencyMs, 'f', 0)
                                                 : QStringLiteral("—")));
        QStringList gates;
        for (const QString& reason : trial.gateReasons) {
            if (!reason.isEmpty()) {
                gates << gateReasonText(reason);
            }
        }
        m_trialTable->setItem(row, TGates, makeItem(gates.join(QStringLiteral(", "))));
        anySignalProblem = anySignalProblem || !gates.isEmpty();
    }
    // A column with nothing in it says nothing: shown only when a trial had a signal problem.
    m_trialTable->setColumnHidden(TGates, !anySignalProblem);
    m_trialEmpty->setText(tr("No trials were recorded in this session."));
    m_trialStack->setCurrentWidget(m_trials.empty() ? static_cast<QWidget*>(m_trialEmpty)
                                                    : m_trialTable);

    m_calibrationTable->clearContents();
    m_calibrationTable->setRowCount(static_cast<int>(m_calibrations.size()));
    for (int row = 0; row < static_cast<int>(m_calibrations.size()); ++row) {
        const auto& calibration = m_calibrations[static_cast<std::size_t>(row)];
        m_calibrationTable->setItem(row, CTime, makeItem(localDateTimeText(calibration.createdAt)));
        m_calibrationTable->setItem(row, CTrials,
                                    makeNumberItem(locale.toString(calibration.trials)));
        db::Proportion accuracy;
        accuracy.n = calibration.trials;
        accuracy.value = calibration.accuracy;
        accuracy.low = calibration.accuracyCiLow;
        accuracy.high = calibration.accuracyCiHigh;
        m_calibrationTable->setItem(row, CAccuracy, makeItem(proportionText(accuracy)));
        m_calibrationTable->setItem(row, CDecoder, makeItem(decoderText(calibration.decoder)));
        const auto removed = static_cast<qlonglong>(calibration.icaComponentsRemoved.size());
        m_calibrationTable->setItem(
            row, CIca,
            // The decoder kept without the cleaning does not use what was fitted: "on" beside
            // it read as a contradiction.
            makeItem(removed == 0 ? tr("nothing removed")
                     : calibration.decoder == QLatin1String("base-no-ica")
                         ? tr("%1 removed, not used by this decoder").arg(locale.toString(removed))
                         : tr("on, %1 removed").arg(locale.toString(removed))));
        auto* accepted = makeItem(calibration.accepted ? tr("Accepted") : tr("Not accepted"));
        accepted->setData(kAcceptedRole, calibration.accepted);
        m_calibrationTable->setItem(row, CAccepted, accepted);
    }
    m_calibrationEmpty->setText(tr("No calibration was run in this session."));
    m_calibrationStack->setCurrentWidget(
        m_calibrations.empty() ? static_cast<QWidget*>(m_calibrationEmpty) : m_calibrationTable);
    updateDetailTabTexts();
}

void RecordsPage::updateDetailTabTexts() {
    // The counts in the language's digits (Arabic-Indic in Arabic).
    m_detailTabs->setTabText(0, tr("Trials (%1)").arg(QLocale().toString(m_trials.size())));
    m_detailTabs->setTabText(
        1, tr("Calibrations (%1)").arg(QLocale().toString(m_calibrations.size())));
}

void RecordsPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void RecordsPage::retranslate() {
    m_heading->setText(tr("Records"));
    if (m_patient) {
        //: %1 patient code, %2 patient name
        m_subtitle->setText(
            tr("Sessions of %1 · %2")
                .arg(isolated(m_patient->fields.code), isolated(m_patient->fields.name)));
    } else {
        m_subtitle->setText(tr("No patient chosen"));
    }
    m_reload->setText(tr("Reload"));
    m_sessionTable->setHorizontalHeaderLabels({tr("Started"), tr("Mode"), tr("Status"),
                                               tr("Trials"), tr("Success (balanced)"),
                                               tr("Duration")});
    m_trialTable->setHorizontalHeaderLabels({tr("#"), tr("Cue"), tr("Decoded"), tr("Result"),
                                             tr("Hand"), tr("Movement intent (0–1)"),
                                             tr("Cue to decision (ms)"), tr("Signal problems")});
    m_calibrationTable->setHorizontalHeaderLabels({tr("Time"), tr("Trials"), tr("Accuracy"),
                                                   tr("Decoder"), tr("Blink and muscle cleaning"),
                                                   tr("Accepted")});
    updateDetailTabTexts();
    // Rows carry translated text and locale formats; redraw them from the data kept.
    showSessions(false);
    if (m_loaded && m_detailSessionId) {
        showDetails();
    }
}

} // namespace neurohand::ui
