// SPDX-License-Identifier: GPL-3.0-or-later
#include "record_format.h"
#include "touch_style.h"

#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/signal_check_widget.h>

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QStackedWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace neurohand::ui {

namespace {

QLabel* makeLabel(QWidget* parent, const QString& objectName, double points, bool bold = false) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setWordWrap(true);
    QFont font = label->font();
    font.setPointSizeF(points);
    font.setBold(bold);
    label->setFont(font);
    return label;
}

QPushButton* makeButton(QWidget* parent, const QString& objectName) {
    auto* button = new QPushButton(parent);
    button->setObjectName(objectName);
    makeTouchFriendly(button);
    button->setMinimumHeight(56);
    return button;
}

QString percent(double fraction) {
    return QLocale().toString(std::isfinite(fraction) ? fraction * 100.0 : 0.0, 'f', 0);
}

// "78 % [70, 85]": a proportion with its confidence interval.
QString withInterval(double value, double low, double high) {
    return CalibrationPage::tr("%1 % [%2, %3]").arg(percent(value), percent(low), percent(high));
}

} // namespace

CalibrationPage::CalibrationPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("calibrationPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(12, 12, 12, 12);
    m_states = new QStackedWidget(this);
    m_states->setObjectName(QStringLiteral("calibration.states"));
    m_states->addWidget(makeReady());
    m_states->addWidget(makeRunning());
    m_states->addWidget(makeFitting());
    m_states->addWidget(makeResult());
    m_states->addWidget(makeError());
    layout->addWidget(m_states);
    retranslate();
    showReady(20);
}

void CalibrationPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void CalibrationPage::retranslate() {
    const auto label = [this](const char* name, const QString& text) {
        if (auto* widget = findChild<QLabel*>(QLatin1String(name))) {
            widget->setText(text);
        }
    };
    const auto button = [this](const char* name, const QString& text) {
        if (auto* widget = findChild<QPushButton*>(QLatin1String(name))) {
            widget->setText(text);
        }
    };
    label("calibration.readyHeading", tr("Calibration for this patient"));
    button("calibration.decoderDetails", tr("Details"));
    label("calibration.readyHint",
          tr("Ask the patient to look at the screen and follow each cue without moving. "
             "Afterwards the decoders are fitted to this patient's EEG and compared with the "
             "current model; you choose which one the therapy uses."));
    label("calibration.cancelledNotice",
          tr("Calibration cancelled: its recording was discarded and nothing of it is used."));
    button("calibration.start", tr("Start calibration"));
    button("calibration.cancel", tr("Cancel"));
    const QString skip = tr("Skip: therapy with the current model");
    button("calibration.ready.skip", skip);
    button("calibration.error.skip", skip);
    for (TapAgain* end : m_endTaps) {
        end->showText();
    }
    label("calibration.fittingText",
          tr("Cleaning the signal and fitting the decoder to this patient…"));
    label("calibration.fittingHint", tr("This takes a few seconds. The patient can relax."));
    label("calibration.resultHeading", tr("Calibration result"));
    label("calibration.calibratedAccuracyCaption", tr("Calibrated for this patient"));
    label("calibration.baseAccuracyCaption", tr("Default model, same trials"));
    label("calibration.ciNote",
          tr("Accuracy, cross-validated, with its 95 % confidence interval."));
    button("calibration.rollback", tr("Roll back to previous calibration"));
    button("calibration.reject", tr("Reject"));
    button("calibration.accept", tr("Accept"));
    label("calibration.errorHeading", tr("Calibration failed"));
    button("calibration.retry", tr("Retry"));
    // Room beside the words: the German "Abbrechen" and "Überspringen: …" touched the edges.
    for (QPushButton* b : findChildren<QPushButton*>()) {
        if (b->objectName() == QLatin1String("calibration.ready.end") ||
            b->objectName() == QLatin1String("calibration.error.end")) {
            keepWordWidth(b, 24, {tr("End session"), tr("Tap again")});
        } else if (b->objectName() != QLatin1String("calibration.start")) {
            keepWordWidth(b, 24);
        }
    }
    showStateTexts();
}

void CalibrationPage::showStateTexts() {
    m_explanation->setText(
        tr("%Ln trial(s) of each: rest and imagine closing the hand.", nullptr, m_trialsPerClass));
    if (m_secondsLeft >= 0) {
        m_countdown->setText(tr("%1 s").arg(QLocale().toString(m_secondsLeft)));
    }
    if (m_progressTotal >= 0) {
        m_trial->setText(
            tr("Trial %1 of %2")
                .arg(QLocale().toString(std::min(m_progressDone + 1, std::max(1, m_progressTotal))),
                     QLocale().toString(m_progressTotal)));
    }
    if (!m_result) {
        return;
    }
    const CalibrationSummary& summary = *m_result;
    m_calibrated->setText(
        withInterval(summary.accuracy, summary.accuracyLow, summary.accuracyHigh));
    m_base->setText(
        withInterval(summary.baseAccuracy, summary.baseAccuracyLow, summary.baseAccuracyHigh));
    if (summary.accuracyLow > summary.baseAccuracyHigh) {
        m_verdict->setText(tr("The calibration is clearly better than the default model."));
    } else if (summary.baseAccuracyLow > summary.accuracyHigh) {
        m_verdict->setText(tr("The default model is clearly better on these trials."));
    } else {
        m_verdict->setText(tr("The difference is within the uncertainty of so few trials."));
    }
    m_resultTrials->setText(tr("Trials: %1").arg(QLocale().toString(summary.trials)));
    m_decoder->setVisible(!summary.decoder.isEmpty());
    m_decoderMore->setVisible(!summary.decoder.isEmpty());
    m_decoder->setText(summary.decodersCompared > 1
                           ? tr("Decoder: the best of %Ln compared on these trials", nullptr,
                                summary.decodersCompared)
                           : tr("Decoder: fitted to this patient"));
    m_decoderDetails->setText(decoderText(summary.decoder));
    // The ICA component numbers are kept in the records; the therapist needs only whether
    // blinks and muscle activity were taken out of the signal.
    m_ica->setText(summary.icaComponentsRemoved.isEmpty()
                       ? tr("Eye-blink and muscle cleaning: nothing to remove")
                   : summary.decoder == QLatin1String("base-no-ica")
                       ? tr("Eye-blink and muscle cleaning: fitted, not used by the chosen decoder")
                       : tr("Eye-blink and muscle cleaning: on"));
}

QWidget* CalibrationPage::makeReady() {
    auto* page = new QWidget(this);
    page->setObjectName(QStringLiteral("calibration.state.ready"));
    auto* layout = new QVBoxLayout(page);
    layout->setSpacing(16);
    auto* heading = makeLabel(page, QStringLiteral("calibration.readyHeading"), 20, true);
    layout->addWidget(heading);
    m_explanation = makeLabel(page, QStringLiteral("calibration.explanation"), 16);
    layout->addWidget(m_explanation);
    m_cancelled = makeLabel(page, QStringLiteral("calibration.cancelledNotice"), 14, true);
    m_cancelled->setStyleSheet(QStringLiteral("color: #8a5a00;"));
    m_cancelled->setVisible(false);
    layout->addWidget(m_cancelled);
    auto* hint = makeLabel(page, QStringLiteral("calibration.readyHint"), 13);
    layout->addWidget(hint);
    layout->addStretch(1);
    auto* start = makeButton(page, QStringLiteral("calibration.start"));
    start->setMinimumHeight(72);
    QFont font = start->font();
    font.setPointSizeF(18);
    font.setBold(true);
    start->setFont(font);
    start->setStyleSheet(QStringLiteral(
        "QPushButton { background: #1f4e79; color: white; border-radius: 8px; padding: 0 24px; }"
        "QPushButton:pressed { background: #163a5a; }"));
    layout->addWidget(start);
    connect(start, &QPushButton::clicked, this, &CalibrationPage::startRequested);
    addWayOut(page, layout, QStringLiteral("ready"));
    return page;
}

void CalibrationPage::addWayOut(QWidget* page, QVBoxLayout* layout, const QString& state) {
    auto* row = new QHBoxLayout;
    row->setSpacing(12);
    auto* end = makeButton(page, QStringLiteral("calibration.%1.end").arg(state));
    row->addWidget(end);
    // As on the therapy screen: the session cannot be resumed once ended, so a second tap.
    m_endTaps.push_back(new TapAgain(
        end, [] { return tr("End session"); }, [] { return tr("Tap again"); },
        [this] { Q_EMIT endRequested(); }));
    row->addStretch(1);
    auto* skip = makeButton(page, QStringLiteral("calibration.%1.skip").arg(state));
    row->addWidget(skip);
    layout->addLayout(row);
    connect(skip, &QPushButton::clicked, this, &CalibrationPage::skipRequested);
}

QWidget* CalibrationPage::makeRunning() {
    auto* page = new QWidget(this);
    page->setObjectName(QStringLiteral("calibration.state.running"));
    auto* layout = new QVBoxLayout(page);
    layout->setSpacing(10);
    m_cue = makeLabel(page, QStringLiteral("calibration.cue"), 40, true);
    m_cue->setAlignment(Qt::AlignCenter);
    m_cue->setMinimumHeight(200);
    layout->addWidget(m_cue, 1);
    m_countdown = makeLabel(page, QStringLiteral("calibration.countdown"), 28, true);
    m_countdown->setAlignment(Qt::AlignCenter);
    layout->addWidget(m_countdown);
    auto* bottom = new QHBoxLayout;
    bottom->setSpacing(12);
    m_trial = makeLabel(page, QStringLiteral("calibration.trial"), 14, true);
    m_trial->setWordWrap(false);
    bottom->addWidget(m_trial);
    m_progress = new QProgressBar(page);
    m_progress->setObjectName(QStringLiteral("calibration.progress"));
    m_progress->setMinimumHeight(28);
    m_progress->setTextVisible(false);
    bottom->addWidget(m_progress, 1);
    auto* cancel = makeButton(page, QStringLiteral("calibration.cancel"));
    bottom->addWidget(cancel);
    layout->addLayout(bottom);
    connect(cancel, &QPushButton::clicked, this, &CalibrationPage::cancelRequested);
    return page;
}

QWidget* CalibrationPage::makeFitting() {
    auto* page = new QWidget(this);
    page->setObjectName(QStringLiteral("calibration.state.fitting"));
    auto* layout = new QVBoxLayout(page);
    layout->addStretch(1);
    auto* text = makeLabel(page, QStringLiteral("calibration.fittingText"), 20, true);
    text->setAlignment(Qt::AlignCenter);
    layout->addWidget(text);
    auto* busy = new QProgressBar(page);
    busy->setObjectName(QStringLiteral("calibration.busy"));
    busy->setRange(0, 0); // an indeterminate, animated bar
    busy->setTextVisible(false);
    busy->setMinimumHeight(28);
    layout->addWidget(busy);
    auto* wait = makeLabel(page, QStringLiteral("calibration.fittingHint"), 13);
    wait->setAlignment(Qt::AlignCenter);
    layout->addWidget(wait);
    layout->addStretch(1);
    return page;
}

QWidget* CalibrationPage::makeResult() {
    auto* page = new QWidget(this);
    page->setObjectName(QStringLiteral("calibration.state.result"));
    auto* layout = new QVBoxLayout(page);
    layout->setSpacing(10);
    auto* heading = makeLabel(page, QStringLiteral("calibration.resultHeading"), 20, true);
    layout->addWidget(heading);

    // Two cards side by side: this patient's calibration and the default model, same trials.
    auto* cards = new QHBoxLayout;
    cards->setSpacing(12);
    const auto card = [&](const QString& name, const QString& colour, QLabel*& value) {
        auto* frame = new QWidget(page);
        frame->setObjectName(name + QStringLiteral("Card"));
        frame->setAttribute(Qt::WA_StyledBackground);
        frame->setStyleSheet(
            QStringLiteral("#%1 { background: %2; border-radius: 8px; }")
                .arg(QString(frame->objectName()).replace(QLatin1Char('.'), QStringLiteral("\\.")),
                     colour));
        auto* inner = new QVBoxLayout(frame);
        inner->setContentsMargins(12, 10, 12, 10);
        auto* title = makeLabel(frame, name + QStringLiteral("Caption"), 13);
        inner->addWidget(title);
        // 22 pt: the two cards share half of the page with the signal check beside them.
        value = makeLabel(frame, name, 22, true);
        value->setWordWrap(false);
        inner->addWidget(value);
        cards->addWidget(frame, 1);
    };
    card(QStringLiteral("calibration.calibratedAccuracy"), QStringLiteral("#e3f1e6"), m_calibrated);
    card(QStringLiteral("calibration.baseAccuracy"), QStringLiteral("#e8eef4"), m_base);
    // The figures on one side, the signal check (when it came) on the other.
    auto* columns = new QHBoxLayout;
    columns->setSpacing(12);
    auto* figures = new QVBoxLayout;
    figures->setSpacing(10);
    figures->addLayout(cards);
    auto* ciNote = makeLabel(page, QStringLiteral("calibration.ciNote"), 11);
    figures->addWidget(ciNote);
    m_verdict = makeLabel(page, QStringLiteral("calibration.verdict"), 13, true);
    figures->addWidget(m_verdict);
    m_resultTrials = makeLabel(page, QStringLiteral("calibration.trials"), 13);
    figures->addWidget(m_resultTrials);
    // Which decoder was kept is a detail for the curious, shown in place (a dialog would hold
    // up STOP while the session runs).
    auto* decoderRow = new QHBoxLayout;
    decoderRow->setSpacing(8);
    m_decoder = makeLabel(page, QStringLiteral("calibration.decoder"), 13);
    decoderRow->addWidget(m_decoder, 1);
    m_decoderMore = new QPushButton(page);
    m_decoderMore->setObjectName(QStringLiteral("calibration.decoderDetails"));
    m_decoderMore->setCheckable(true);
    makeTouchFriendly(m_decoderMore);
    decoderRow->addWidget(m_decoderMore);
    figures->addLayout(decoderRow);
    m_decoderDetails = makeLabel(page, QStringLiteral("calibration.decoderName"), 12);
    m_decoderDetails->hide();
    figures->addWidget(m_decoderDetails);
    connect(m_decoderMore, &QPushButton::toggled, m_decoderDetails, &QLabel::setVisible);
    m_ica = makeLabel(page, QStringLiteral("calibration.ica"), 13);
    figures->addWidget(m_ica);
    figures->addStretch(1);
    columns->addLayout(figures, 1);
    m_signalResult = new SignalCheckWidget(page);
    columns->addWidget(m_signalResult, 1);
    layout->addLayout(columns, 1);

    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(10);
    m_rollback = makeButton(page, QStringLiteral("calibration.rollback"));
    m_rollback->setMinimumHeight(kPrimaryActionPx);
    buttons->addWidget(m_rollback);
    buttons->addStretch(1);
    auto* reject = makeButton(page, QStringLiteral("calibration.reject"));
    reject->setMinimumHeight(kPrimaryActionPx); // level with Accept
    buttons->addWidget(reject);
    auto* accept = makeButton(page, QStringLiteral("calibration.accept"));
    makePrimaryAction(accept);
    accept->setStyleSheet(QStringLiteral(
        "QPushButton { background: #2e7d32; color: white; border-radius: 6px; padding: 0 24px; }"
        "QPushButton:pressed { background: #1e5b22; }"));
    buttons->addWidget(accept);
    layout->addLayout(buttons);
    connect(accept, &QPushButton::clicked, this, &CalibrationPage::acceptRequested);
    connect(reject, &QPushButton::clicked, this, &CalibrationPage::rejectRequested);
    connect(m_rollback, &QPushButton::clicked, this, &CalibrationPage::rollbackRequested);
    return page;
}

QWidget* CalibrationPage::makeError() {
    auto* page = new QWidget(this);
    page->setObjectName(QStringLiteral("calibration.state.error"));
    auto* layout = new QVBoxLayout(page);
    layout->addStretch(1);
    auto* heading = makeLabel(page, QStringLiteral("calibration.errorHeading"), 20, true);
    heading->setStyleSheet(QStringLiteral("color: #b3261e;"));
    layout->addWidget(heading);
    m_error = makeLabel(page, QStringLiteral("calibration.errorMessage"), 14);
    m_error->setTextInteractionFlags(Qt::TextSelectableByMouse);
    layout->addWidget(m_error);
    m_signalError = new SignalCheckWidget(page);
    m_signalError->setObjectName(QStringLiteral("signalCheck.error"));
    layout->addWidget(m_signalError, 2);
    layout->addStretch(1);
    auto* retry = makeButton(page, QStringLiteral("calibration.retry"));
    makePrimaryAction(retry);
    layout->addWidget(retry);
    connect(retry, &QPushButton::clicked, this, &CalibrationPage::retryRequested);
    addWayOut(page, layout, QStringLiteral("error"));
    return page;
}

void CalibrationPage::setState(State state) {
    m_state = state;
    m_states->setCurrentIndex(static_cast<int>(state));
}

void CalibrationPage::showSignalCheck(const engine::calibration::ErdReport& report) {
    m_signalResult->setReport(report);
    m_signalError->setReport(report);
}

void CalibrationPage::showCancelled(int trialsPerClass) {
    showReady(trialsPerClass);
    m_cancelled->setVisible(true);
}

void CalibrationPage::showReady(int trialsPerClass) {
    m_cancelled->setVisible(false);
    m_signalResult->clear();
    m_signalError->clear();
    m_trialsPerClass = std::max(0, trialsPerClass);
    showStateTexts();
    setState(State::Ready);
}

void CalibrationPage::showCue(const QString& text, bool move, int secondsLeft) {
    if (m_state != State::Running) {
        // A new recording (also after Retry): the last one's signal check no longer applies.
        m_cancelled->setVisible(false);
        m_signalResult->clear();
        m_signalError->clear();
    }
    m_cue->setText(text);
    m_cue->setStyleSheet(
        move ? QStringLiteral("background: #2e7d32; color: white; border-radius: 12px;")
             : QStringLiteral("background: #e8eef4; color: #1b1b1b; border-radius: 12px;"));
    m_secondsLeft = std::max(0, secondsLeft);
    m_countdown->setText(tr("%1 s").arg(QLocale().toString(m_secondsLeft)));
    setState(State::Running);
}

void CalibrationPage::showProgress(int done, int total) {
    const int safeTotal = std::max(0, total);
    const int safeDone = std::clamp(done, 0, safeTotal);
    m_progressDone = safeDone;
    m_progressTotal = safeTotal;
    showStateTexts();
    m_progress->setRange(0, std::max(1, safeTotal));
    m_progress->setValue(safeDone);
}

void CalibrationPage::showFitting() {
    setState(State::Fitting);
}

void CalibrationPage::showResult(const CalibrationSummary& summary) {
    m_result = summary;
    showStateTexts();
    m_rollback->setEnabled(summary.previousAvailable);
    m_rollback->setVisible(summary.previousAvailable); // no greyed button at the first one
    setState(State::Result);
}

void CalibrationPage::showError(const QString& message) {
    m_error->setText(message);
    setState(State::Error);
}

} // namespace neurohand::ui
