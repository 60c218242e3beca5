// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/ui/session_types.h>

#include <QWidget>

class QLabel;

namespace neurohand::ui {

/// The end-of-session summary: whether the session finished or was interrupted (and why),
/// trials, successes, success rate with its confidence interval, true and false positive rates,
/// duration and median latency; then "New session" or "Records". A view only.
class SessionSummaryPage : public QWidget {
    Q_OBJECT
public:
    explicit SessionSummaryPage(QWidget* parent = nullptr);

    void setSummary(const SessionSummaryData& summary);

Q_SIGNALS:
    void newSessionRequested();
    void recordsRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    /// Shows the figures of the last summary set.
    void showSummary();

    SessionSummaryData m_summary;
    QLabel* m_heading = nullptr;
    QLabel* m_patient = nullptr;
    QLabel* m_outcome = nullptr;
    QLabel* m_trials = nullptr;
    QLabel* m_correct = nullptr;
    QLabel* m_successRate = nullptr;
    QLabel* m_successInterval = nullptr;
    QLabel* m_tpr = nullptr;
    QLabel* m_fpr = nullptr;
    QLabel* m_duration = nullptr;
    QLabel* m_latency = nullptr;
};

/// "mm:ss" (or "h:mm:ss" from one hour) for a duration in seconds; negative or NaN shows 00:00.
[[nodiscard]] QString formatDuration(double seconds);

} // namespace neurohand::ui
