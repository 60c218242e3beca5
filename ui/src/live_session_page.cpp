// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/eeg_trace_widget.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/head_map_widget.h>
#include <neurohand/ui/live_session_page.h>

#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace neurohand::ui {

LiveSessionPage::LiveSessionPage(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(8, 8, 8, 8);
    layout->setSpacing(8);

    auto* left = new QVBoxLayout;
    m_cue = new QLabel(this);
    m_cue->setObjectName(QStringLiteral("session.cue"));
    m_cue->setAlignment(Qt::AlignCenter);
    QFont cueFont = m_cue->font();
    cueFont.setPointSizeF(18);
    cueFont.setBold(true);
    m_cue->setFont(cueFont);
    m_cue->setMinimumHeight(44);
    left->addWidget(m_cue);
    m_traces = new EegTraceWidget(this);
    left->addWidget(m_traces, 3);
    m_probability = new ProbabilityTraceWidget(this);
    m_probability->setMinimumHeight(90);
    left->addWidget(m_probability, 1);
    layout->addLayout(left, 3);

    auto* right = new QVBoxLayout;
    m_hand = new HandWidget(this);
    m_hand->setMinimumSize(200, 200);
    right->addWidget(m_hand, 3);
    m_headMap = new HeadMapWidget(this);
    m_headMap->setMinimumSize(150, 150);
    right->addWidget(m_headMap, 2);
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("session.status"));
    m_status->setWordWrap(true);
    right->addWidget(m_status);
    m_trials = new QLabel(this);
    m_trials->setObjectName(QStringLiteral("session.trials"));
    right->addWidget(m_trials);
    auto* buttons = new QHBoxLayout;
    m_start = new QPushButton(tr("Start"), this);
    m_start->setObjectName(QStringLiteral("session.start"));
    makeTouchFriendly(m_start);
    m_start->setMinimumHeight(64);
    m_start->setEnabled(false);
    buttons->addWidget(m_start, 1);
    m_stop = new QPushButton(tr("STOP"), this);
    m_stop->setObjectName(QStringLiteral("session.stop"));
    makeTouchFriendly(m_stop);
    m_stop->setMinimumHeight(64);
    QFont stopFont = m_stop->font();
    stopFont.setPointSizeF(20);
    stopFont.setBold(true);
    m_stop->setFont(stopFont);
    m_stop->setStyleSheet(
        QStringLiteral("QPushButton { background: #c62828; color: white; border-radius: 8px; }"
                       "QPushButton:pressed { background: #8e0000; }"));
    buttons->addWidget(m_stop, 2);
    right->addLayout(buttons);
    layout->addLayout(right, 2);

    connect(m_stop, &QPushButton::clicked, this, &LiveSessionPage::stopRequested);
    connect(m_start, &QPushButton::clicked, this, &LiveSessionPage::startRequested);
    setTrialCount(0, 0);
}

void LiveSessionPage::setChannels(const std::vector<std::string>& labels, double rateHz) {
    m_traces->setChannels(labels, rateHz);
}

void LiveSessionPage::appendTraces(const engine::SampleMatrix& samplesUv) {
    m_traces->appendSamples(samplesUv);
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

void LiveSessionPage::setCue(const QString& text, bool move) {
    m_cue->setText(text);
    m_cue->setStyleSheet(move ? QStringLiteral("background: #2e7d32; color: white;")
                              : QStringLiteral("background: #e8eef4; color: #1b1b1b;"));
}

void LiveSessionPage::setStatus(const QString& text) {
    m_status->setText(text);
}

void LiveSessionPage::setTrialCount(int trials, int correct) {
    m_trials->setText(tr("Trials: %1, decoded correctly: %2").arg(trials).arg(correct));
}

void LiveSessionPage::setStopped(bool stopped) {
    m_hand->setOverlayText(stopped ? tr("STOPPED") : QString());
    m_start->setEnabled(stopped);
}

} // namespace neurohand::ui
