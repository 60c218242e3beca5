// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/band_power_widget.h>
#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/head_map_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/session_summary_page.h>

#include <QComboBox>
#include <QEvent>
#include <QFontMetricsF>
#include <QGraphicsOpacityEffect>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMetaMethod>
#include <QPainter>
#include <QPropertyAnimation>
#include <QPushButton>
#include <QStackedWidget>
#include <QStyle>
#include <QVBoxLayout>
#include <qcustomplot.h>

#include <algorithm>
#include <cmath>

namespace neurohand::ui {

namespace {

constexpr int kStopHeightPx = kPrimaryActionPx;

constexpr double kCuePointSize = 20.0;      ///< the cue's font where its words fit
constexpr double kFeedbackPointSize = 15.0; ///< the feedback banner's
constexpr double kMinFitPointSize = 12.0;   ///< smaller than this, a line wraps instead

/// `label`'s font at `pointSize`, or smaller so that its text fits its width; below
/// kMinFitPointSize it wraps instead. A label that fits its font to its width can take
/// QSizePolicy::Ignored: its words never make the page wider (German ones are the longest).
void fitFont(QLabel* label, double pointSize) {
    QFont font = label->font();
    font.setPointSizeF(pointSize);
    const double room = std::max(1, label->contentsRect().width() - 16);
    font.setPointSizeF(fittedPointSize(font, label->text(), room, kMinFitPointSize));
    const bool wrap = QFontMetricsF(font).horizontalAdvance(label->text()) > room;
    if (font != label->font()) {
        label->setFont(font);
    }
    if (wrap != label->wordWrap()) {
        label->setWordWrap(wrap);
    }
}

QLabel* headerLabel(QWidget* parent, const QString& objectName, bool bold) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    QFont font = label->font();
    font.setPointSizeF(13);
    font.setBold(bold);
    label->setFont(font);
    return label;
}

/// Sets `text` only when it differs: a label's setText() asks its layout to recompute even
/// for the same text, and the session repeats its state many times a second.
void setTextIfChanged(QLabel* label, const QString& text) {
    if (label->text() != text) {
        label->setText(text);
    }
}

QPushButton* touchButton(QWidget* parent, const QString& objectName) {
    auto* button = new QPushButton(parent);
    button->setObjectName(objectName);
    makeTouchFriendly(button);
    return button;
}

} // namespace

/// The line of state under the hand ("Decision: rest, p(move) 0.42", a notice). A label would
/// ask the whole window to lay itself out again at every decision (its size depends on its
/// text); this line has a fixed height of three lines, wraps its text and only repaints.
class StatusLine : public QWidget {
public:
    explicit StatusLine(QWidget* parent)
        : QWidget(parent) {
        setSizePolicy(QSizePolicy::Preferred, QSizePolicy::Fixed);
        fitFont();
    }

    void setText(const QString& text) {
        if (text != m_text) {
            m_text = text;
            setToolTip(text);
            setAccessibleName(text);
            update();
        }
    }
    [[nodiscard]] QString text() const { return m_text; }
    [[nodiscard]] QSize sizeHint() const override { return {120, height()}; }
    [[nodiscard]] QSize minimumSizeHint() const override { return {60, height()}; }

protected:
    void paintEvent(QPaintEvent* /*event*/) override {
        QPainter p(this);
        p.setPen(palette().windowText().color());
        p.drawText(rect(),
                   static_cast<int>(QStyle::visualAlignment(layoutDirection(),
                                                            Qt::AlignLeading | Qt::AlignTop)) |
                       Qt::TextWordWrap,
                   m_text);
    }
    void changeEvent(QEvent* event) override {
        if (event->type() == QEvent::FontChange) {
            fitFont();
        }
        QWidget::changeEvent(event);
    }

private:
    void fitFont() { setFixedHeight(fontMetrics().lineSpacing() * 3); }

    QString m_text;
};

LiveSessionPage::LiveSessionPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("liveSessionPage"));
    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(8, 6, 8, 8);
    outer->setSpacing(6);
    m_header = makeHeader();
    outer->addWidget(m_header);

    auto* layout = new QHBoxLayout;
    layout->setSpacing(8);
    outer->addLayout(layout, 1);

    auto* left = new QVBoxLayout;
    left->setSpacing(4);
    m_cue = new QLabel(this);
    m_cue->setObjectName(QStringLiteral("session.cue"));
    m_cue->setAlignment(Qt::AlignCenter);
    QFont cueFont = m_cue->font();
    cueFont.setPointSizeF(kCuePointSize);
    cueFont.setBold(true);
    m_cue->setFont(cueFont);
    m_cue->setMinimumHeight(52);
    // The cue never widens the page (the German move cue is twice the English one): its font
    // is made smaller to fit the width it has (fitFont).
    m_cue->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    m_cue->installEventFilter(this);
    left->addWidget(m_cue);

    // The feedback banner keeps its place when hidden so that nothing jumps when it appears.
    m_feedback = new QLabel(this);
    m_feedback->setObjectName(QStringLiteral("session.feedback"));
    m_feedback->setAlignment(Qt::AlignCenter);
    QFont feedbackFont = m_feedback->font();
    feedbackFont.setPointSizeF(kFeedbackPointSize);
    feedbackFont.setBold(true);
    m_feedback->setFont(feedbackFont);
    m_feedback->setMinimumHeight(36);
    QSizePolicy keepPlace(QSizePolicy::Ignored, QSizePolicy::Preferred); // as the cue
    keepPlace.setRetainSizeWhenHidden(true);
    m_feedback->setSizePolicy(keepPlace);
    m_feedback->installEventFilter(this);
    m_feedbackOpacity = new QGraphicsOpacityEffect(m_feedback);
    m_feedbackOpacity->setOpacity(1.0);
    m_feedback->setGraphicsEffect(m_feedbackOpacity);
    m_feedbackFade = new QPropertyAnimation(m_feedbackOpacity, "opacity", this);
    m_feedbackFade->setDuration(kFeedbackFadeMs);
    m_feedbackFade->setStartValue(1.0);
    m_feedbackFade->setEndValue(0.0);
    connect(m_feedbackFade, &QPropertyAnimation::finished, m_feedback, &QWidget::hide);
    m_feedbackHold.setSingleShot(true);
    m_feedbackHold.setInterval(kFeedbackHoldMs);
    connect(&m_feedbackHold, &QTimer::timeout, m_feedbackFade, [this] { m_feedbackFade->start(); });
    m_feedback->hide();
    left->addWidget(m_feedback);

    left->addWidget(makeTraceControls());
    m_traces = new EegTraceWidget(this);
    m_traces->setMinimumHeight(160);
    // The p(move) plot below shares the time axis and names its unit.
    m_traces->plot()->xAxis->setLabel(QString());
    m_bandPower = new BandPowerWidget(this);
    m_signalViews = new QStackedWidget(this);
    m_signalViews->setObjectName(QStringLiteral("session.signalViews"));
    m_signalViews->addWidget(m_traces);
    m_signalViews->addWidget(m_bandPower);
    left->addWidget(m_signalViews, 3);
    m_probability = new ProbabilityTraceWidget(this);
    m_probability->setMinimumHeight(96);
    left->addWidget(m_probability, 1);
    layout->addLayout(left, 3);

    auto* right = new QVBoxLayout;
    right->setSpacing(6);
    // The hand beside the electrode chips: side by side, both get the column's full height.
    auto* views = new QHBoxLayout;
    views->setSpacing(6);
    m_hand = new HandWidget(this);
    m_hand->setObjectName(QStringLiteral("live.hand"));
    m_hand->setMinimumSize(170, 220);
    views->addWidget(m_hand, 3);
    m_headMap = new HeadMapWidget(this);
    m_headMap->setCompact(true);
    // Above the chips the traces/band-power toggle, under them the patient's full-screen view
    // (the header and the trace controls have no room left at 1024x600). The column must not
    // be taller than the hand's minimum.
    m_headMap->setMinimumHeight(160);
    auto* chips = new QVBoxLayout;
    chips->setSpacing(4);
    chips->addWidget(m_bandToggle);
    chips->addWidget(m_headMap, 1);
    m_patientView = touchButton(this, QStringLiteral("session.patientView"));
    chips->addWidget(m_patientView);
    connect(m_patientView, &QPushButton::clicked, this, &LiveSessionPage::patientViewRequested);
    views->addLayout(chips, 2);
    right->addLayout(views, 1);
    m_status = new StatusLine(this);
    m_status->setObjectName(QStringLiteral("session.status"));
    right->addWidget(m_status);
    auto* buttons = new QHBoxLayout;
    m_start = touchButton(this, QStringLiteral("session.start"));
    m_start->setMinimumHeight(kStopHeightPx);
    m_start->setEnabled(false);
    m_start->setVisible(false); // only after STOP; until then STOP has the whole row
    buttons->addWidget(m_start, 1);
    m_stop = touchButton(this, QStringLiteral("session.stop"));
    m_stop->setMinimumHeight(kStopHeightPx);
    QFont stopFont = m_stop->font();
    stopFont.setPointSizeF(22);
    stopFont.setBold(true);
    m_stop->setFont(stopFont);
    m_stop->setStyleSheet(
        QStringLiteral("QPushButton { background: #c62828; color: white; border-radius: 8px; }"
                       "QPushButton:pressed { background: #8e0000; }"));
    buttons->addWidget(m_stop, 2);
    right->addLayout(buttons);
    layout->addLayout(right, 2);
    m_stop->raise(); // nothing drawn in this page may cover the e-stop

    connect(m_stop, &QPushButton::clicked, this, &LiveSessionPage::stopRequested);
    connect(m_start, &QPushButton::clicked, this, &LiveSessionPage::startRequested);
    connect(m_pause, &QPushButton::clicked, this, [this] {
        if (m_paused) {
            Q_EMIT resumeRequested();
        } else {
            Q_EMIT pauseRequested();
        }
    });
    // Ending early is one of the few actions that cannot be undone: the first tap asks, a
    // second tap within a few seconds ends the session.
    m_endTap = new TapAgain(
        m_end, [] { return tr("End session"); }, [] { return tr("Tap again"); },
        [this] { Q_EMIT endRequested(); });
    retranslate();
    setMode(TherapyMode::Active);
    setElapsed(0.0);
    setTrialProgress(0, 0);
    setCueCounts(0, 0, 0, 0);
    setPaused(false);
}

QWidget* LiveSessionPage::makeHeader() {
    auto* header = new QWidget(this);
    header->setObjectName(QStringLiteral("session.header"));
    auto* row = new QHBoxLayout(header);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(10);
    m_mode = headerLabel(header, QStringLiteral("session.mode"), true);
    m_mode->setStyleSheet(QStringLiteral(
        "background: #1f4e79; color: white; border-radius: 6px; padding: 4px 10px;"));
    row->addWidget(m_mode);
    m_elapsed = headerLabel(header, QStringLiteral("session.elapsed"), true);
    row->addWidget(m_elapsed);
    // The trial and the successes one above the other: side by side, their German and Arabic
    // words made the header wider than the touchscreen's session area (854 px).
    auto* progress = new QVBoxLayout;
    progress->setContentsMargins(0, 0, 0, 0);
    progress->setSpacing(0);
    m_trialProgress = headerLabel(header, QStringLiteral("session.trialProgress"), true);
    progress->addWidget(m_trialProgress);
    m_trials = headerLabel(header, QStringLiteral("session.trials"), false);
    progress->addWidget(m_trials);
    row->addLayout(progress);
    row->addStretch(1);
    m_pausedBadge = headerLabel(header, QStringLiteral("session.pausedBadge"), true);
    m_pausedBadge->setStyleSheet(QStringLiteral(
        "background: #f0b429; color: #1b1b1b; border-radius: 6px; padding: 4px 10px;"));
    row->addWidget(m_pausedBadge);
    m_pause = touchButton(header, QStringLiteral("session.pause"));
    row->addWidget(m_pause);
    m_end = touchButton(header, QStringLiteral("session.end"));
    row->addWidget(m_end);
    return header;
}

QWidget* LiveSessionPage::makeTraceControls() {
    auto* bar = new QWidget(this);
    bar->setObjectName(QStringLiteral("session.traceControls"));
    auto* row = new QHBoxLayout(bar);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(6);
    auto* caption = new QLabel(bar);
    caption->setObjectName(QStringLiteral("session.scaleCaption"));
    row->addWidget(caption);
    m_scaleChannel = new QComboBox(bar);
    m_scaleChannel->setObjectName(QStringLiteral("session.scaleChannel"));
    m_scaleChannel->setMinimumHeight(kMinTouchPx);
    m_scaleChannel->setMinimumWidth(110);
    m_scaleChannel->addItem(QString());
    row->addWidget(m_scaleChannel);
    m_scaleDown = touchButton(bar, QStringLiteral("session.scaleDown"));
    m_scaleDown->setText(QStringLiteral("−"));
    m_scaleDown->setFixedWidth(kMinTouchPx);
    row->addWidget(m_scaleDown);
    m_scaleValue = new QLabel(bar);
    m_scaleValue->setObjectName(QStringLiteral("session.scaleValue"));
    m_scaleValue->setAlignment(Qt::AlignCenter);
    row->addWidget(m_scaleValue);
    m_scaleUp = touchButton(bar, QStringLiteral("session.scaleUp"));
    m_scaleUp->setText(QStringLiteral("+"));
    m_scaleUp->setFixedWidth(kMinTouchPx);
    row->addWidget(m_scaleUp);
    row->addStretch(1);
    m_freeze = touchButton(bar, QStringLiteral("session.freezeTraces"));
    m_freeze->setCheckable(true);
    row->addWidget(m_freeze);

    // The band power replaces the traces in the same place; the scale and freeze are the traces'.
    // The toggle sits above the electrode chips (the trace controls' row is full at 1024×600).
    m_bandToggle = touchButton(this, QStringLiteral("session.bandPowerToggle"));
    m_bandToggle->setCheckable(true);
    connect(m_bandToggle, &QPushButton::toggled, this, [this](bool bands) {
        m_signalViews->setCurrentWidget(bands ? static_cast<QWidget*>(m_bandPower) : m_traces);
        // Hidden traces keep buffering without replotting (the therapy screen's CPU budget).
        m_traces->setPaused(bands || m_freeze->isChecked());
        for (QWidget* w : std::initializer_list<QWidget*>{m_scaleChannel, m_scaleDown, m_scaleUp,
                                                          m_scaleValue, m_freeze}) {
            w->setEnabled(!bands);
        }
        m_bandToggle->setText(bands ? tr("Traces") : tr("Band power"));
    });
    connect(m_scaleDown, &QPushButton::clicked, this, [this] { stepScale(+1); });
    connect(m_scaleUp, &QPushButton::clicked, this, [this] { stepScale(-1); });
    connect(m_scaleChannel, &QComboBox::currentIndexChanged, this, [this] { showScale(); });
    // Freezing the display is the view's own business: the data keeps being buffered.
    connect(m_freeze, &QPushButton::toggled, this, [this](bool frozen) {
        m_traces->setPaused(frozen);
        m_freeze->setText(frozen ? tr("Live traces") : tr("Freeze traces"));
    });
    return bar;
}

void LiveSessionPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void LiveSessionPage::retranslate() {
    if (auto* caption = findChild<QLabel*>(QStringLiteral("session.scaleCaption"))) {
        caption->setText(tr("Scale"));
    }
    m_scaleChannel->setItemText(0, tr("All channels"));
    m_scaleDown->setToolTip(tr("Smaller traces"));
    m_scaleDown->setAccessibleName(tr("Smaller traces"));
    m_scaleUp->setToolTip(tr("Larger traces"));
    m_scaleUp->setAccessibleName(tr("Larger traces"));
    m_scaleValue->setMinimumWidth(
        m_scaleValue->fontMetrics().horizontalAdvance(tr("%1 µV").arg(QLocale().toString(1000))) +
        8);
    m_freeze->setText(m_freeze->isChecked() ? tr("Live traces") : tr("Freeze traces"));
    // Room for either word and the button's margins: the Arabic one lost its first letter.
    keepWordWidth(m_freeze, 16, {tr("Live traces"), tr("Freeze traces")});
    m_bandToggle->setText(m_bandToggle->isChecked() ? tr("Traces") : tr("Band power"));
    m_pausedBadge->setText(tr("Paused"));
    keepWordWidth(m_pause, 32, {tr("Resume"), tr("Pause")});
    m_pause->setText(m_paused ? tr("Resume") : tr("Pause"));
    // Room for the confirmation too: "Tap again to end" was cut to "ap again to en" in a full
    // header. It is no longer than "End session" now, so the header keeps its room.
    keepWordWidth(m_end, 32, {tr("End session"), tr("Tap again")});
    m_patientView->setText(tr("Patient view"));
    // Its column gives way to the hand, never below its word (German is the longest).
    keepWordWidth(m_patientView, 24);
    m_endTap->showText();
    m_start->setText(tr("Start"));
    m_stop->setText(tr("STOP"));
    showHandOverlay();
    m_mode->setText(modeName(m_modeValue));
    m_elapsed->setText(formatDuration(m_elapsedSec));
    showScale();
    showTrialTexts();
    if (m_feedbackDefault) {
        m_feedback->setText(m_feedbackSuccess ? tr("Well done!") : tr("Not this time"));
        fitFont(m_feedback, kFeedbackPointSize);
    }
}

void LiveSessionPage::showTrialTexts() {
    if (m_moveCues + m_restCues <= 0) {
        setTextIfChanged(m_trials, tr("Success: none yet"));
    } else {
        // Per kind of cue: resting well cannot hide a hand that never closed.
        //: %1 of %2 move cues succeeded (the hand closed), %3 of %4 rest cues (it stayed open)
        setTextIfChanged(m_trials, tr("Move %1/%2 · rest %3/%4")
                                       .arg(QLocale().toString(m_moveSuccesses),
                                            QLocale().toString(m_moveCues),
                                            QLocale().toString(m_restSuccesses),
                                            QLocale().toString(m_restCues)));
    }
    if (m_progressTotal == 0) {
        setTextIfChanged(m_trialProgress, tr("No trials yet"));
    } else {
        const int current =
            std::min(std::clamp(m_progressDone, 0, m_progressTotal) + 1, m_progressTotal);
        setTextIfChanged(m_trialProgress, tr("Trial %1 of %2")
                                              .arg(QLocale().toString(current),
                                                   QLocale().toString(m_progressTotal)));
    }
}

void LiveSessionPage::stepScale(int direction) {
    const int selected = m_scaleChannel->currentIndex(); // 0 = all channels
    const int channels = static_cast<int>(m_traces->channelLabels().size());
    if (channels == 0) {
        return;
    }
    const double current = m_traces->channelScaleUv(selected > 0 ? selected - 1 : 0);
    double next = current;
    if (direction > 0) {
        const auto* it = std::upper_bound(kScaleStepsUv.begin(), kScaleStepsUv.end(), current);
        next = it == kScaleStepsUv.end() ? kScaleStepsUv.back() : *it;
    } else {
        const auto* it = std::lower_bound(kScaleStepsUv.begin(), kScaleStepsUv.end(), current);
        next = it == kScaleStepsUv.begin() ? kScaleStepsUv.front() : *(it - 1);
    }
    if (selected > 0) {
        m_traces->setChannelScaleUv(selected - 1, next);
    } else {
        m_traces->setScaleUv(next);
    }
    showScale();
}

void LiveSessionPage::showScale() {
    const int selected = m_scaleChannel->currentIndex();
    const int channels = static_cast<int>(m_traces->channelLabels().size());
    if (channels == 0) {
        m_scaleValue->setText(QString());
        return;
    }
    double shown = m_traces->channelScaleUv(selected > 0 ? selected - 1 : 0);
    if (selected == 0) {
        for (int c = 1; c < channels; ++c) {
            if (m_traces->channelScaleUv(c) != shown) {
                m_scaleValue->setText(tr("mixed"));
                return;
            }
        }
    }
    m_scaleValue->setText(tr("%1 µV").arg(QLocale().toString(shown, 'f', 0)));
    m_scaleDown->setEnabled(shown < kScaleStepsUv.back() || selected == 0);
    m_scaleUp->setEnabled(shown > kScaleStepsUv.front() || selected == 0);
}

void LiveSessionPage::setChannels(const std::vector<std::string>& labels, double rateHz) {
    m_traces->setChannels(labels, rateHz);
    m_bandPower->setChannels(labels, rateHz);
    const QSignalBlocker blocker(m_scaleChannel);
    m_scaleChannel->clear();
    m_scaleChannel->addItem(tr("All channels"));
    for (const auto& label : labels) {
        m_scaleChannel->addItem(QString::fromStdString(label));
    }
    showScale();
}

void LiveSessionPage::appendTraces(const engine::SampleMatrix& samplesUv) {
    m_traces->appendSamples(samplesUv);
    m_bandPower->appendSamples(samplesUv);
}

void LiveSessionPage::appendProbability(double timeSec, double probability, bool move) {
    m_probability->appendProbability(timeSec, probability, move);
}

void LiveSessionPage::setThresholds(double on, double off) {
    m_probability->setThresholds(on, off);
}

void LiveSessionPage::setContactQuality(const std::vector<std::string>& labels,
                                        const std::vector<engine::ContactQuality>& quality) {
    m_headMap->setContactQuality(labels, quality);
}

void LiveSessionPage::setFingerAngles(const std::array<double, 5>& degrees) {
    m_hand->setFingerAngles(degrees);
}

void LiveSessionPage::setFingersLastKnown(bool lastKnown) {
    if (lastKnown != m_fingersLastKnown) {
        m_fingersLastKnown = lastKnown;
        showHandOverlay();
    }
}

void LiveSessionPage::showHandOverlay() {
    m_hand->setOverlayText(m_stopped            ? tr("STOPPED")
                           : m_fingersLastKnown ? tr("Last known position")
                                                : QString());
}

bool LiveSessionPage::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Resize) {
        if (watched == m_cue) {
            fitFont(m_cue, kCuePointSize);
        } else if (watched == m_feedback) {
            fitFont(m_feedback, kFeedbackPointSize);
        }
    }
    return QWidget::eventFilter(watched, event);
}

void LiveSessionPage::setCue(const QString& text, bool move) {
    // The session repeats its cue with every tick (20 a second): a style sheet set again
    // re-polishes the label, so only a change is applied.
    if (m_cue->text() != text) {
        m_cue->setText(text);
        fitFont(m_cue, kCuePointSize);
    }
    if (!m_cueStyled || move != m_cueMove) {
        m_cueStyled = true;
        m_cueMove = move;
        m_cue->setStyleSheet(move ? QStringLiteral("background: #2e7d32; color: white;")
                                  : QStringLiteral("background: #e8eef4; color: #1b1b1b;"));
    }
}

void LiveSessionPage::setStatus(const QString& text) {
    m_status->setText(text);
}

void LiveSessionPage::setCueCounts(int moveSuccesses, int moveCues, int restSuccesses,
                                   int restCues) {
    m_moveCues = std::max(0, moveCues);
    m_moveSuccesses = std::clamp(moveSuccesses, 0, m_moveCues);
    m_restCues = std::max(0, restCues);
    m_restSuccesses = std::clamp(restSuccesses, 0, m_restCues);
    showTrialTexts();
}

void LiveSessionPage::setStopped(bool stopped) {
    m_stopped = stopped;
    showHandOverlay();
    // Start only where it can act: after STOP, and when something answers it.
    const bool canStart =
        stopped && isSignalConnected(QMetaMethod::fromSignal(&LiveSessionPage::startRequested));
    m_start->setEnabled(canStart);
    m_start->setVisible(canStart);
    m_pause->setEnabled(!stopped);
    m_pause->setVisible(!stopped);
}

void LiveSessionPage::setLeftHand(bool left) {
    m_hand->setSide(left ? HandWidget::Side::Left : HandWidget::Side::Right);
}

void LiveSessionPage::setMode(TherapyMode mode) {
    m_modeValue = mode;
    m_mode->setText(modeName(mode));
}

void LiveSessionPage::setElapsed(double seconds) {
    m_elapsedSec = seconds;
    setTextIfChanged(m_elapsed, formatDuration(seconds));
}

void LiveSessionPage::setTrialProgress(int done, int total) {
    m_progressTotal = std::max(0, total);
    m_progressDone = done;
    showTrialTexts();
}

void LiveSessionPage::showTrialFeedback(bool success, const QString& text) {
    m_feedbackHold.stop();
    m_feedbackFade->stop();
    m_feedbackDefault = text.isEmpty();
    m_feedbackSuccess = success;
    m_feedback->setText(!text.isEmpty() ? text : success ? tr("Well done!") : tr("Not this time"));
    fitFont(m_feedback, kFeedbackPointSize);
    m_feedback->setProperty("success", success);
    m_feedback->setStyleSheet(
        success ? QStringLiteral("background: #2e7d32; color: white; border-radius: 6px;")
                : QStringLiteral("background: #f0b429; color: #1b1b1b; border-radius: 6px;"));
    m_feedbackOpacity->setOpacity(1.0);
    m_feedback->show();
    m_feedbackHold.start();
}

void LiveSessionPage::setPaused(bool paused) {
    m_paused = paused;
    m_pausedBadge->setVisible(paused);
    const QString text = paused ? tr("Resume") : tr("Pause");
    if (m_pause->text() != text) {
        m_pause->setText(text);
    }
}

} // namespace neurohand::ui
