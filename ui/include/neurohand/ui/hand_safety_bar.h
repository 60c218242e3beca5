// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFrame>
#include <QList>
#include <QPointer>
#include <QTimer>

class QLabel;
class QPushButton;

namespace neurohand::ui {

/// The bar above the session pages that tells the therapist what the hand needs: a prompt with
/// one confirmation button (power-on after the therapist checked the hand is open, clearing a
/// latched e-stop or fault), or a message (the hand controller restarted, a write failed).
/// Hidden while there is nothing to say. GUI thread.
class HandSafetyBar : public QFrame {
    Q_OBJECT
public:
    /// `name` is the bar's objectName; its text and button are `name`.text and `name`.confirm.
    explicit HandSafetyBar(const QString& name = QStringLiteral("handSafety"),
                           QWidget* parent = nullptr);

    /// Shows `text` with a button labelled `confirmText` (the confirmation itself); an alert
    /// is drawn in red, otherwise in amber.
    void showPrompt(const QString& text, const QString& confirmText, bool alert);
    /// Shows `text` without a button; with `hideAfterMs` > 0 it goes by itself after that long
    /// (unless something else was shown meanwhile).
    void showMessage(const QString& text, bool alert, int hideAfterMs = 0);
    void clear();

    [[nodiscard]] bool prompting() const;
    /// Lies over the top edge of `host` (its parent) instead of taking room in a layout: it
    /// follows the host's width and stays above its other children.
    void setOverlayOf(QWidget* host);
    /// While `widget` (a child of the host) is visible, the bar lies below it instead of over
    /// it: the live session's header with Pause / Resume and End session stays reachable under
    /// a message that stays until the session resumes, and the setup's patient line stays
    /// readable under the switch-on prompt. May be called for several widgets; the lowest
    /// visible one counts.
    void keepClearOf(QWidget* widget);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

Q_SIGNALS:
    void confirmed();

private:
    QLabel* m_text = nullptr;
    QPushButton* m_confirm = nullptr;
    QWidget* m_host = nullptr;
    QList<QPointer<QWidget>> m_keepClear;
    QTimer m_hide;

    void followHost();
};

} // namespace neurohand::ui
