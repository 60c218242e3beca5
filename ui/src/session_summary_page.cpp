// SPDX-License-Identifier: GPL-3.0-or-later
#include "record_format.h"
#include "touch_style.h"

#include <neurohand/db/clinical.h>
#include <neurohand/db/worker.h>
#include <neurohand/ui/clinical_page.h>
#include <neurohand/ui/session_summary_page.h>

#include <QDialog>
#include <QDialogButtonBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>
#include <utility>
#include <vector>

namespace neurohand::ui {

namespace {

/// A write that failed is tried again after this long.
constexpr int kRetryMs = 5000;

QLabel* makeLabel(QWidget* parent, const QString& objectName, double points, bool bold = false) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    QFont font = label->font();
    font.setPointSizeF(points);
    font.setBold(bold);
    label->setFont(font);
    return label;
}

QString percent(double fraction) {
    return QLocale().toString(std::isfinite(fraction) ? std::round(fraction * 100.0) : 0.0, 'f', 0);
}

} // namespace

QString formatDuration(double seconds) {
    const long long total =
        std::isfinite(seconds) && seconds > 0 ? static_cast<long long>(std::floor(seconds)) : 0;
    const long long hours = total / 3600;
    const long long minutes = (total / 60) % 60;
    const long long secs = total % 60;
    // Digits of the current locale (Arabic-Indic in Arabic), two per field after the first.
    const QLocale locale;
    const auto twoDigits = [&locale](long long value) {
        const QString digits = locale.toString(value);
        return value < 10 ? locale.zeroDigit() + digits : digits;
    };
    if (hours > 0) {
        return QStringLiteral("%1:%2:%3")
            .arg(locale.toString(hours), twoDigits(minutes), twoDigits(secs));
    }
    return QStringLiteral("%1:%2").arg(twoDigits(minutes), twoDigits(secs));
}

SessionSummaryPage::SessionSummaryPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("sessionSummaryPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 8, 16, 8);
    layout->setSpacing(6);

    auto* top = new QHBoxLayout;
    m_heading = makeLabel(this, QStringLiteral("summary.heading"), 18, true);
    top->addWidget(m_heading, 1);
    m_patient = makeLabel(this, QStringLiteral("summary.patient"), 13);
    m_patient->setWordWrap(true); // "Patient … · <mode>" in German would widen the page
    m_patient->setAlignment(Qt::AlignTrailing | Qt::AlignVCenter);
    // Half of the row each: squeezed to the heading's leftover, the Arabic line was wrapped
    // and drawn past its left edge ("مساعدة" cut).
    top->addWidget(m_patient, 1);
    layout->addLayout(top);

    m_outcome = makeLabel(this, QStringLiteral("summary.outcome"), 16, true);
    m_outcome->setWordWrap(true);
    m_outcome->setMinimumHeight(44);
    m_outcome->setMargin(6);
    layout->addWidget(m_outcome);

    // Tiles: a large value over a caption (and a detail line). Row 0: the per-cue headline,
    // row 1: the session's other figures. A 12-column grid gives three and four equal tiles.
    auto* grid = new QGridLayout;
    grid->setSpacing(8);
    const auto tile = [&](const QString& name, int row, int column, int columnSpan, double points,
                          QLabel** detail) {
        auto* frame = new QWidget(this);
        frame->setObjectName(name + QStringLiteral("Tile"));
        frame->setAttribute(Qt::WA_StyledBackground);
        frame->setStyleSheet(
            QStringLiteral("#%1 { background: #e8eef4; border-radius: 8px; }")
                .arg(
                    QString(frame->objectName()).replace(QLatin1Char('.'), QStringLiteral("\\."))));
        auto* inner = new QVBoxLayout(frame);
        inner->setContentsMargins(10, 6, 10, 6);
        inner->setSpacing(1);
        auto* value = makeLabel(frame, name, points, true);
        inner->addWidget(value);
        auto* text = makeLabel(frame, name + QStringLiteral("Caption"), 11);
        text->setWordWrap(true);
        inner->addWidget(text);
        if (detail != nullptr) {
            *detail = makeLabel(frame, name + QStringLiteral("Detail"), 10);
            (*detail)->setWordWrap(true);
            inner->addWidget(*detail);
        }
        grid->addWidget(frame, row, column, 1, columnSpan);
        return value;
    };
    m_moveCues = tile(QStringLiteral("summary.moveCues"), 0, 0, 4, 24, &m_moveDetail);
    m_restCues = tile(QStringLiteral("summary.restCues"), 0, 4, 4, 24, &m_restDetail);
    m_balanced = tile(QStringLiteral("summary.balanced"), 0, 8, 4, 24, &m_balancedDetail);
    m_trials = tile(QStringLiteral("summary.trials"), 1, 0, 3, 18, nullptr);
    m_closures = tile(QStringLiteral("summary.closures"), 1, 3, 3, 18, nullptr);
    m_duration = tile(QStringLiteral("summary.duration"), 1, 6, 3, 18, &m_durationDetail);
    m_latency = tile(QStringLiteral("summary.latency"), 1, 9, 3, 18, nullptr);
    for (int c = 0; c < 12; ++c) {
        grid->setColumnStretch(c, 1);
    }
    layout->addLayout(grid);

    // The session's documentation: ratings, notes, adverse events.
    m_documentation = new QWidget(this);
    m_documentation->setObjectName(QStringLiteral("summary.documentation"));
    auto* doc = new QVBoxLayout(m_documentation);
    doc->setContentsMargins(0, 0, 0, 0);
    doc->setSpacing(4);
    auto* ratings = new QHBoxLayout;
    ratings->setSpacing(8);
    m_fatigueLabel = makeLabel(m_documentation, QStringLiteral("summary.fatigueLabel"), 12);
    m_painLabel = makeLabel(m_documentation, QStringLiteral("summary.painLabel"), 12);
    // The two captions wrap: on one line each, their German words made the row wider than the
    // touchscreen's session area (854 px) and pushed the adverse-event button off it.
    m_fatigueLabel->setWordWrap(true);
    m_painLabel->setWordWrap(true);
    // The captions share what the steppers leave (the save status is beside the notes), so that
    // no caption is squeezed to three lines: the tiles above would lose height to it.
    ratings->addWidget(m_fatigueLabel, 1);
    ratings->addWidget(makeRatingStepper(m_documentation, m_fatigueBefore,
                                         QStringLiteral("summary.fatigueBefore")));
    ratings->addWidget(
        makeRatingStepper(m_documentation, m_fatigueAfter, QStringLiteral("summary.fatigueAfter")));
    ratings->addWidget(m_painLabel, 1);
    ratings->addWidget(
        makeRatingStepper(m_documentation, m_painBefore, QStringLiteral("summary.painBefore")));
    ratings->addWidget(
        makeRatingStepper(m_documentation, m_painAfter, QStringLiteral("summary.painAfter")));
    doc->addLayout(ratings);
    auto* notesRow = new QHBoxLayout;
    notesRow->setSpacing(8);
    m_notes = new QLineEdit(m_documentation);
    m_notes->setObjectName(QStringLiteral("summary.notes"));
    m_notes->setMinimumHeight(kMinTouchPx);
    m_notes->setMaxLength(5000);
    notesRow->addWidget(m_notes, 3);
    m_documentationStatus = makeLabel(m_documentation, QStringLiteral("summary.notesStatus"), 11);
    m_documentationStatus->setWordWrap(true);
    notesRow->addWidget(m_documentationStatus, 1);
    m_saveNotes = new QPushButton(m_documentation);
    m_saveNotes->setObjectName(QStringLiteral("summary.saveNotes"));
    makeTouchFriendly(m_saveNotes);
    notesRow->addWidget(m_saveNotes);
    m_adverse = new QPushButton(m_documentation);
    m_adverse->setObjectName(QStringLiteral("summary.adverseEvent"));
    makeTouchFriendly(m_adverse);
    notesRow->addWidget(m_adverse);
    doc->addLayout(notesRow);
    layout->addWidget(m_documentation);
    connect(m_saveNotes, &QPushButton::clicked, this, &SessionSummaryPage::saveNotes);
    m_ratingsSave = new QTimer(this);
    m_ratingsSave->setSingleShot(true);
    m_ratingsSave->setInterval(800); // a few taps of − / + make one write
    connect(m_ratingsSave, &QTimer::timeout, this, [this] { storeDocumentation(true); });
    m_retry = new QTimer(this);
    m_retry->setSingleShot(true);
    m_retry->setInterval(kRetryMs);
    connect(m_retry, &QTimer::timeout, this, &SessionSummaryPage::retryNotStored);
    for (QSpinBox* rating : {m_fatigueBefore, m_fatigueAfter, m_painBefore, m_painAfter}) {
        connect(rating, &QSpinBox::valueChanged, this, [this] {
            markUnsaved();
            if (!m_showing) {
                m_ratingsSave->start();
            }
        });
    }
    connect(m_notes, &QLineEdit::textEdited, this, &SessionSummaryPage::markUnsaved);
    connect(m_adverse, &QPushButton::clicked, this, &SessionSummaryPage::reportAdverseEvent);
    layout->addStretch(1);

    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(12);
    auto* records = new QPushButton(this);
    records->setObjectName(QStringLiteral("summary.records"));
    makeTouchFriendly(records);
    records->setMinimumHeight(kPrimaryActionPx);
    buttons->addWidget(records, 1);
    auto* again = new QPushButton(this);
    again->setObjectName(QStringLiteral("summary.newSession"));
    makeTouchFriendly(again);
    again->setMinimumHeight(kPrimaryActionPx);
    again->setStyleSheet(QStringLiteral(
        "QPushButton { background: #1f4e79; color: white; border-radius: 6px; padding: 0 24px; }"
        "QPushButton:pressed { background: #163a5a; }"));
    buttons->addWidget(again, 1);
    layout->addLayout(buttons);
    connect(records, &QPushButton::clicked, this, &SessionSummaryPage::recordsRequested);
    connect(again, &QPushButton::clicked, this, &SessionSummaryPage::newSessionRequested);

    retranslate();
    updateDocumentation();
}

void SessionSummaryPage::setDatabase(db::DatabaseWorker* worker) {
    m_worker = worker;
    updateDocumentation();
}

void SessionSummaryPage::setActor(const db::Actor& actor) {
    m_actor = actor;
}

void SessionSummaryPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void SessionSummaryPage::retranslate() {
    m_heading->setText(tr("Session summary"));
    m_fatigueLabel->setText(tr("Fatigue before / after"));
    m_painLabel->setText(tr("Pain before / after"));
    for (QSpinBox* spin : {m_fatigueBefore, m_fatigueAfter, m_painBefore, m_painAfter}) {
        spin->setToolTip(tr("0 = none, 10 = worst imaginable; — = not asked"));
    }
    m_notes->setPlaceholderText(tr("Notes on this session"));
    m_saveNotes->setText(tr("Save notes"));
    m_adverse->setText(tr("Adverse event…"));
    // The notes field gives way to the two buttons, never they to it.
    for (QPushButton* button : {m_saveNotes, m_adverse}) {
        keepWordWidth(button, 24);
    }
    if (auto* records = findChild<QPushButton*>(QStringLiteral("summary.records"))) {
        records->setText(tr("Records"));
    }
    if (auto* again = findChild<QPushButton*>(QStringLiteral("summary.newSession"))) {
        again->setText(tr("New session"));
    }
    showSummary();
}

void SessionSummaryPage::setSummary(const SessionSummaryData& summary) {
    const bool newSession = summary.sessionId != m_summary.sessionId || !summary.sessionId;
    if (newSession && m_unsaved) {
        storeDocumentation(false); // the last session's entries, before its fields are reused
    }
    m_summary = summary;
    m_showing = true;
    if (newSession) {
        m_fatigueBefore->setValue(summary.fatigueBefore.value_or(-1));
        m_painBefore->setValue(summary.painBefore.value_or(-1));
        m_fatigueAfter->setValue(-1);
        m_painAfter->setValue(-1);
        m_notes->clear();
        m_documentationStatus->clear();
        m_unsaved = false;
    }
    m_showing = false;
    showSummary();
    updateDocumentation();
    // The ratings asked before the session are stored with it at once: nothing is lost when
    // the therapist goes on without saving.
    if (newSession && m_worker != nullptr && summary.sessionId &&
        (summary.fatigueBefore || summary.painBefore)) {
        storeDocumentation(false);
    }
}

void SessionSummaryPage::markUnsaved() {
    if (m_showing) {
        return;
    }
    m_unsaved = true;
    m_documentationStatus->clear(); // "Saved." no longer holds
}

void SessionSummaryPage::hideEvent(QHideEvent* event) {
    if (m_unsaved) {
        storeDocumentation(true);
    }
    QWidget::hideEvent(event);
}

void SessionSummaryPage::updateDocumentation() {
    // Shown only when it can act: a stored session and the records to write to.
    m_documentation->setVisible(m_worker != nullptr && m_summary.sessionId.has_value());
}

void SessionSummaryPage::saveNotes() {
    storeDocumentation(true);
}

void SessionSummaryPage::storeDocumentation(bool announce) {
    m_ratingsSave->stop();
    if (m_worker == nullptr || !m_summary.sessionId) {
        return;
    }
    m_unsaved = false;
    db::SessionNotes notes;
    notes.sessionId = *m_summary.sessionId;
    notes.notes = m_notes->text().trimmed();
    notes.fatigueBefore = ratingOf(m_fatigueBefore);
    notes.fatigueAfter = ratingOf(m_fatigueAfter);
    notes.painBefore = ratingOf(m_painBefore);
    notes.painAfter = ratingOf(m_painAfter);
    writeNotes(notes, announce);
}

void SessionSummaryPage::writeNotes(const db::SessionNotes& notes, bool announce) {
    m_saveNotes->setEnabled(false);
    m_worker->submit<db::SessionNotes>(
        [actor = m_actor, notes](const db::Connection& c) {
            return db::ClinicalRepository(c).saveNotes(actor, notes);
        },
        this,
        [this, notes, announce](Result<db::SessionNotes> stored) {
            m_saveNotes->setEnabled(true);
            const bool shown = m_summary.sessionId == notes.sessionId;
            if (!stored) {
                // Said whether or not it was asked for: it is not stored, and it is tried again
                // (another program may hold the records for a moment) until it is.
                if (shown) {
                    m_unsaved = true;
                } else {
                    std::erase_if(m_notStored, [&](const db::SessionNotes& n) {
                        return n.sessionId == notes.sessionId;
                    });
                    m_notStored.push_back(notes);
                }
                // Short beside the notes (the whole error wrapped to six lines there and took
                // the height of the tiles above); the whole error as its tooltip and in the log.
                m_documentationStatus->setText(tr("Not stored yet: tried again every %n second(s).",
                                                  nullptr, kRetryMs / 1000));
                m_documentationStatus->setToolTip(errorText(stored.error()));
                qWarning("session notes not stored, tried again in %d s: %s", kRetryMs / 1000,
                         stored.error().message().c_str());
                m_documentationStatus->setStyleSheet(QStringLiteral("color: #b3261e;"));
                m_failureShown = true;
                m_retry->start();
                return;
            }
            const bool allStored = !m_unsaved && m_notStored.empty();
            if (allStored && (announce || m_failureShown)) {
                m_documentationStatus->setText(tr("Saved."));
                m_documentationStatus->setToolTip({});
                m_documentationStatus->setStyleSheet(QStringLiteral("color: #1e6b34;"));
                m_failureShown = false;
            }
            Q_EMIT documentationSaved();
        });
}

void SessionSummaryPage::retryNotStored() {
    if (m_worker == nullptr) {
        return;
    }
    for (const db::SessionNotes& notes : std::exchange(m_notStored, {})) {
        writeNotes(notes, false);
    }
    if (m_unsaved) {
        storeDocumentation(false);
    }
}

void SessionSummaryPage::reportAdverseEvent() {
    if (m_worker == nullptr || !m_summary.sessionId || !m_summary.patientId) {
        return;
    }
    auto* dialog = new QDialog(this);
    dialog->setObjectName(QStringLiteral("adverseEventDialog"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(tr("Adverse event"));
    dialog->resize(window()->size() * 0.8);
    auto* layout = new QVBoxLayout(dialog);
    auto* form = new AdverseEventForm(dialog);
    layout->addWidget(form);
    layout->addStretch(1);
    auto* box = new QDialogButtonBox(dialog);
    auto* save = box->addButton(tr("Record adverse event"), QDialogButtonBox::AcceptRole);
    save->setObjectName(QStringLiteral("adverse.save"));
    makeTouchFriendly(save);
    save->setMinimumHeight(kPrimaryActionPx);
    auto* cancel = box->addButton(tr("Cancel"), QDialogButtonBox::RejectRole);
    makeTouchFriendly(cancel);
    cancel->setMinimumHeight(kPrimaryActionPx);
    layout->addWidget(box);
    connect(cancel, &QPushButton::clicked, dialog, &QDialog::reject);
    const db::RowId patientId = *m_summary.patientId;
    const db::RowId sessionId = *m_summary.sessionId;
    connect(save, &QPushButton::clicked, dialog, [this, dialog, form, save, patientId, sessionId] {
        save->setEnabled(false);
        const db::AdverseEvent event = form->event(patientId, sessionId);
        m_worker->submit<db::AdverseEvent>(
            [actor = m_actor, event](const db::Connection& c) {
                return db::ClinicalRepository(c).addAdverseEvent(actor, event);
            },
            dialog,
            [this, dialog, form, save](Result<db::AdverseEvent> stored) {
                save->setEnabled(true);
                if (!stored) {
                    form->showError(QString::fromStdString(stored.error().detail));
                    return;
                }
                m_documentationStatus->setText(tr("Adverse event recorded."));
                m_documentationStatus->setStyleSheet(QStringLiteral("color: #1e6b34;"));
                Q_EMIT documentationSaved();
                dialog->accept();
            });
    });
    dialog->open();
}

void SessionSummaryPage::showSummary() {
    const SessionSummaryData& summary = m_summary;
    m_patient->setText(
        summary.patientCode.isEmpty()
            ? modeName(summary.mode)
            : tr("Patient %1 · %2").arg(isolated(summary.patientCode), modeName(summary.mode)));
    if (summary.notStarted) {
        m_outcome->setText(tr("The session did not start: %1").arg(summary.interruptReason));
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #fdecea; color: #b3261e; border: 2px solid #d63b2f; border-radius: 6px;"));
    } else if (summary.endedEarly) {
        // On purpose: told apart from a fault, in amber rather than the error red.
        m_outcome->setText(tr("Session ended early"));
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #fff4e0; color: #7a4f00; border: 2px solid #e0a030; border-radius: 6px;"));
    } else if (summary.interrupted) {
        m_outcome->setText(summary.interruptReason.isEmpty()
                               ? tr("Session interrupted")
                               : tr("Session interrupted: %1").arg(summary.interruptReason));
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #fdecea; color: #b3261e; border: 2px solid #d63b2f; border-radius: 6px;"));
    } else {
        m_outcome->setText(tr("Session completed"));
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #e3f1e6; color: #1e6b34; border: 2px solid #2e9d4c; border-radius: 6px;"));
    }
    if (summary.trialsNotSaved > 0 || summary.writesFailed > 0) {
        // Unsaved work is never presented as saved; saved trials are not called missing.
        const QString line =
            summary.trialsNotSaved > 0
                ? tr("NOT SAVED: %n trial(s) missing from the records", nullptr,
                     summary.trialsNotSaved) +
                      QStringLiteral(" (") +
                      tr("%n write(s) failed", nullptr, summary.writesFailed) + QLatin1Char(')')
                : tr("Every trial is saved, but %n other write(s) to the records failed (hand "
                     "events or the session's end)",
                     nullptr, summary.writesFailed);
        m_outcome->setText(m_outcome->text() + QLatin1Char('\n') + line);
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #fdecea; color: #b3261e; border: 2px solid #d63b2f; border-radius: 6px;"));
    }
    const auto caption = [this](const char* name, const QString& text) {
        if (auto* label = findChild<QLabel*>(QLatin1String(name))) {
            label->setText(text);
        }
    };
    const db::CueResults& cues = summary.cues;
    if (cues.fromHandEvents) {
        caption("summary.moveCuesCaption", tr("Move cues: the patient closed the hand"));
        caption("summary.restCuesCaption", tr("Rest cues: the hand stayed open"));
        caption("summary.balancedCaption", tr("Balanced success (both kinds of cue)"));
    } else {
        caption("summary.moveCuesCaption", tr("Move cues decoded as move"));
        caption("summary.restCuesCaption", tr("Rest cues decoded as rest"));
        caption("summary.balancedCaption", tr("Balanced accuracy of the decoder"));
    }
    caption("summary.trialsCaption", tr("Trials"));
    caption("summary.closuresCaption",
            tr("Hand closures by the patient (by the assist or device: %1)")
                .arg(QLocale().toString(cues.assistedClosures)));
    caption("summary.durationCaption", tr("Session duration"));
    caption("summary.latencyCaption", tr("Decoding delay per window (median)"));
    const auto showRate = [this](QLabel* value, QLabel* detail, const db::Proportion& p) {
        if (p.n == 0) {
            value->setText(tr("—"));
            detail->setText(tr("No such cue in this session."));
            return;
        }
        value->setText(tr("%1 %").arg(percent(p.value)));
        detail->setText(tr("%1 of %2 · 95 % CI %3–%4 %")
                            .arg(QLocale().toString(p.successes), QLocale().toString(p.n),
                                 percent(p.low), percent(p.high)));
    };
    showRate(m_moveCues, m_moveDetail, cues.moveCues);
    showRate(m_restCues, m_restDetail, cues.restCues);
    if (cues.balanced.valid) {
        m_balanced->setText(tr("%1 %").arg(percent(cues.balanced.value)));
        m_balancedDetail->setText(
            tr("95 % CI %1–%2 %").arg(percent(cues.balanced.low), percent(cues.balanced.high)));
    } else {
        m_balanced->setText(tr("—"));
        m_balancedDetail->setText(summary.trials == 0 ? tr("No trials were completed.")
                                                      : tr("Needs both move and rest cues."));
    }
    m_trials->setText(QLocale().toString(summary.trials));
    m_closures->setText(QLocale().toString(cues.patientClosures));
    m_duration->setText(formatDuration(summary.durationSec));
    // The live screen's clock counted the therapy only; the session also held the checks and
    // the calibration, so the two figures differ and both are named.
    m_durationDetail->setText(summary.therapySec
                                  ? tr("of it therapy %1").arg(formatDuration(*summary.therapySec))
                                  : tr("no therapy ran"));
    // A decoder's median is often well under a millisecond (MDM about 0.03 ms): in µs there,
    // where whole milliseconds said "0 ms".
    const double ms = summary.medianLatencyMs;
    if (!std::isfinite(ms) || ms <= 0) {
        m_latency->setText(tr("—"));
    } else if (ms < 1.0) {
        m_latency->setText(tr("%1 µs").arg(QLocale().toString(std::max(1.0, ms * 1000.0), 'f', 0)));
    } else {
        m_latency->setText(tr("%1 ms").arg(QLocale().toString(ms, 'f', ms < 10.0 ? 1 : 0)));
    }
}

} // namespace neurohand::ui
