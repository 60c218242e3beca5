// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/session_summary_page.h>

#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QVBoxLayout>

#include <cmath>

namespace neurohand::ui {

namespace {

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
    return QLocale().toString(std::isfinite(fraction) ? fraction * 100.0 : 0.0, 'f', 0);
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
    layout->setContentsMargins(16, 12, 16, 12);
    layout->setSpacing(10);

    auto* top = new QHBoxLayout;
    m_heading = makeLabel(this, QStringLiteral("summary.heading"), 20, true);
    top->addWidget(m_heading, 1);
    m_patient = makeLabel(this, QStringLiteral("summary.patient"), 13);
    top->addWidget(m_patient);
    layout->addLayout(top);

    m_outcome = makeLabel(this, QStringLiteral("summary.outcome"), 16, true);
    m_outcome->setWordWrap(true);
    m_outcome->setMinimumHeight(48);
    m_outcome->setMargin(8);
    layout->addWidget(m_outcome);

    // Tiles: a large value over a caption. The success rate gets the widest tile.
    auto* grid = new QGridLayout;
    grid->setSpacing(10);
    const auto tile = [&](const QString& name, int row, int column, int columnSpan, double points) {
        auto* frame = new QWidget(this);
        frame->setObjectName(name + QStringLiteral("Tile"));
        frame->setAttribute(Qt::WA_StyledBackground);
        frame->setStyleSheet(
            QStringLiteral("#%1 { background: #e8eef4; border-radius: 8px; }")
                .arg(
                    QString(frame->objectName()).replace(QLatin1Char('.'), QStringLiteral("\\."))));
        auto* inner = new QVBoxLayout(frame);
        inner->setContentsMargins(12, 8, 12, 8);
        inner->setSpacing(2);
        auto* value = makeLabel(frame, name, points, true);
        inner->addWidget(value);
        auto* text = makeLabel(frame, name + QStringLiteral("Caption"), 11);
        text->setWordWrap(true);
        inner->addWidget(text);
        grid->addWidget(frame, row, column, 1, columnSpan);
        return value;
    };
    m_successRate = tile(QStringLiteral("summary.successRate"), 0, 0, 2, 30);
    m_successInterval = makeLabel(this, QStringLiteral("summary.successInterval"), 12);
    findChild<QWidget*>(QStringLiteral("summary.successRateTile"))
        ->layout()
        ->addWidget(m_successInterval);
    m_trials = tile(QStringLiteral("summary.trials"), 0, 2, 1, 24);
    m_correct = tile(QStringLiteral("summary.correct"), 0, 3, 1, 24);
    m_tpr = tile(QStringLiteral("summary.tpr"), 1, 0, 1, 20);
    m_fpr = tile(QStringLiteral("summary.fpr"), 1, 1, 1, 20);
    m_duration = tile(QStringLiteral("summary.duration"), 1, 2, 1, 20);
    m_latency = tile(QStringLiteral("summary.latency"), 1, 3, 1, 20);
    for (int c = 0; c < 4; ++c) {
        grid->setColumnStretch(c, 1);
    }
    layout->addLayout(grid);
    layout->addStretch(1);

    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(12);
    auto* records = new QPushButton(this);
    records->setObjectName(QStringLiteral("summary.records"));
    makeTouchFriendly(records);
    records->setMinimumHeight(56);
    buttons->addWidget(records, 1);
    auto* again = new QPushButton(this);
    again->setObjectName(QStringLiteral("summary.newSession"));
    makeTouchFriendly(again);
    again->setMinimumHeight(56);
    again->setStyleSheet(QStringLiteral(
        "QPushButton { background: #1f4e79; color: white; border-radius: 6px; padding: 0 24px; }"
        "QPushButton:pressed { background: #163a5a; }"));
    buttons->addWidget(again, 1);
    layout->addLayout(buttons);
    connect(records, &QPushButton::clicked, this, &SessionSummaryPage::recordsRequested);
    connect(again, &QPushButton::clicked, this, &SessionSummaryPage::newSessionRequested);

    retranslate();
}

void SessionSummaryPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void SessionSummaryPage::retranslate() {
    const auto caption = [this](const char* name, const QString& text) {
        if (auto* label = findChild<QLabel*>(QLatin1String(name))) {
            label->setText(text);
        }
    };
    m_heading->setText(tr("Session summary"));
    caption("summary.successRateCaption", tr("Success rate"));
    caption("summary.trialsCaption", tr("Trials"));
    caption("summary.correctCaption", tr("Successful trials"));
    caption("summary.tprCaption", tr("True positive rate (move cues decoded as move)"));
    caption("summary.fprCaption", tr("False positive rate (rest cues decoded as move)"));
    caption("summary.durationCaption", tr("Duration"));
    caption("summary.latencyCaption", tr("Median decision latency"));
    if (auto* records = findChild<QPushButton*>(QStringLiteral("summary.records"))) {
        records->setText(tr("Records"));
    }
    if (auto* again = findChild<QPushButton*>(QStringLiteral("summary.newSession"))) {
        again->setText(tr("New session"));
    }
    showSummary();
}

void SessionSummaryPage::setSummary(const SessionSummaryData& summary) {
    m_summary = summary;
    showSummary();
}

void SessionSummaryPage::showSummary() {
    const SessionSummaryData& summary = m_summary;
    m_patient->setText(
        summary.patientCode.isEmpty()
            ? modeName(summary.mode)
            : tr("Patient %1 · %2").arg(summary.patientCode, modeName(summary.mode)));
    if (summary.interrupted) {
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
        // Unsaved work is never presented as saved.
        m_outcome->setText(
            m_outcome->text() + QLatin1Char('\n') +
            tr("NOT SAVED: %n trial(s) missing from the records", nullptr, summary.trialsNotSaved) +
            QStringLiteral(" (") + tr("%n write(s) failed", nullptr, summary.writesFailed) +
            QLatin1Char(')'));
        m_outcome->setStyleSheet(QStringLiteral(
            "background: #fdecea; color: #b3261e; border: 2px solid #d63b2f; border-radius: 6px;"));
    }
    m_trials->setText(QLocale().toString(summary.trials));
    m_correct->setText(QLocale().toString(summary.correct));
    if (summary.trials > 0) {
        m_successRate->setText(tr("%1 %").arg(percent(summary.successRate)));
        m_successInterval->setText(
            tr("95 % confidence interval %1–%2 %")
                .arg(percent(summary.successLow), percent(summary.successHigh)));
        m_tpr->setText(tr("%1 %").arg(percent(summary.truePositiveRate)));
        m_fpr->setText(tr("%1 %").arg(percent(summary.falsePositiveRate)));
    } else {
        m_successRate->setText(tr("—"));
        m_successInterval->setText(tr("No trials were completed."));
        m_tpr->setText(tr("—"));
        m_fpr->setText(tr("—"));
    }
    m_duration->setText(formatDuration(summary.durationSec));
    m_latency->setText(std::isfinite(summary.medianLatencyMs) && summary.medianLatencyMs > 0
                           ? tr("%1 ms").arg(QLocale().toString(summary.medianLatencyMs, 'f', 0))
                           : tr("—"));
}

} // namespace neurohand::ui
