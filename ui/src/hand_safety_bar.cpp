// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/ui/hand_safety_bar.h>

#include <QEvent>
#include <QHBoxLayout>
#include <QLabel>
#include <QPoint>
#include <QPushButton>

#include <algorithm>

namespace neurohand::ui {

namespace {
constexpr int kTouchHeightPx = 64;
}

HandSafetyBar::HandSafetyBar(const QString& name, QWidget* parent)
    : QFrame(parent) {
    setObjectName(name);
    setFrameShape(QFrame::StyledPanel);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(12, 6, 12, 6);
    m_text = new QLabel(this);
    m_text->setObjectName(name + QStringLiteral(".text"));
    m_text->setWordWrap(true);
    QFont font = m_text->font();
    font.setPointSizeF(font.pointSizeF() * 1.15);
    font.setBold(true);
    m_text->setFont(font);
    layout->addWidget(m_text, 1);
    m_confirm = new QPushButton(this);
    m_confirm->setObjectName(name + QStringLiteral(".confirm"));
    m_confirm->setMinimumHeight(kTouchHeightPx);
    m_confirm->setMinimumWidth(220);
    layout->addWidget(m_confirm);
    connect(m_confirm, &QPushButton::clicked, this, &HandSafetyBar::confirmed);
    m_hide.setSingleShot(true);
    connect(&m_hide, &QTimer::timeout, this, &HandSafetyBar::clear);
    clear();
}

void HandSafetyBar::showPrompt(const QString& text, const QString& confirmText, bool alert) {
    m_hide.stop();
    m_text->setText(text);
    m_confirm->setText(confirmText);
    m_confirm->setVisible(true);
    // The selector names this bar (an objectName with dots must be escaped in a selector).
    const QString id = QStringLiteral("QFrame#") +
                       QString(objectName()).replace(QLatin1Char('.'), QStringLiteral("\\."));
    setStyleSheet(alert ? QStringLiteral("%1 { background: #fde2e1; border: 2px solid #b3261e; } "
                                         "%1 QLabel { color: #7a1c16; border: none; }")
                              .arg(id)
                        : QStringLiteral("%1 { background: #fff4d6; border: 2px solid #b26a00; } "
                                         "%1 QLabel { color: #5c3700; border: none; }")
                              .arg(id));
    setVisible(true);
    followHost();
}

void HandSafetyBar::showMessage(const QString& text, bool alert, int hideAfterMs) {
    showPrompt(text, {}, alert);
    m_confirm->setVisible(false);
    if (hideAfterMs > 0) {
        m_hide.start(hideAfterMs);
    }
}

void HandSafetyBar::clear() {
    m_hide.stop();
    m_text->clear();
    m_confirm->setVisible(false);
    setVisible(false);
}

bool HandSafetyBar::prompting() const {
    return isVisible() && m_confirm->isVisible();
}

void HandSafetyBar::setOverlayOf(QWidget* host) {
    m_host = host;
    host->installEventFilter(this);
    followHost();
}

void HandSafetyBar::keepClearOf(QWidget* widget) {
    m_keepClear.append(widget);
    widget->installEventFilter(this);
    followHost();
}

bool HandSafetyBar::eventFilter(QObject* watched, QEvent* event) {
    const auto type = event->type();
    if ((watched == m_host && type == QEvent::Resize) ||
        (std::any_of(m_keepClear.begin(), m_keepClear.end(),
                     [watched](const QPointer<QWidget>& w) { return w == watched; }) &&
         (type == QEvent::Show || type == QEvent::Hide || type == QEvent::Resize ||
          type == QEvent::Move))) {
        followHost();
    }
    return QFrame::eventFilter(watched, event);
}

void HandSafetyBar::followHost() {
    if (m_host == nullptr) {
        return;
    }
    int top = 0;
    for (const QPointer<QWidget>& kept : m_keepClear) {
        if (QWidget* clear = kept.data(); clear != nullptr && clear->isVisible()) {
            top = std::max(top, clear->mapTo(m_host, QPoint(0, clear->height())).y() + 4);
        }
    }
    setGeometry(0, top, m_host->width(), std::max(sizeHint().height(), kTouchHeightPx + 12));
    raise();
}

} // namespace neurohand::ui
