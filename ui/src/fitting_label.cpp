// SPDX-License-Identifier: GPL-3.0-or-later
#include "fitting_label.h"

#include "touch_style.h"

#include <QEvent>
#include <QFontMetrics>
#include <QResizeEvent>

namespace neurohand::ui {

FittingLabel::FittingLabel(QWidget* parent, double minimumPointSize)
    : QLabel(parent)
    , m_font(font())
    , m_minimumPointSize(minimumPointSize) {
    setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    alignToLayoutDirection();
}

void FittingLabel::alignToLayoutDirection() {
    setAlignment(Qt::AlignAbsolute | Qt::AlignVCenter |
                 (layoutDirection() == Qt::RightToLeft ? Qt::AlignRight : Qt::AlignLeft));
}

void FittingLabel::changeEvent(QEvent* event) {
    QLabel::changeEvent(event);
    if (event->type() == QEvent::LayoutDirectionChange) {
        alignToLayoutDirection();
    }
}

void FittingLabel::setFullText(const QString& text) {
    m_fullText = text;
    fit();
}

void FittingLabel::setFittingFont(const QFont& font) {
    m_font = font;
    fit();
}

void FittingLabel::resizeEvent(QResizeEvent* event) {
    QLabel::resizeEvent(event);
    fit();
}

void FittingLabel::fit() {
    const int room = std::max(1, contentsRect().width());
    QFont shown = m_font;
    shown.setPointSizeF(fittedPointSize(m_font, m_fullText, room, m_minimumPointSize));
    if (shown != font()) {
        setFont(shown);
    }
    const QString text = QFontMetrics(shown).elidedText(m_fullText, Qt::ElideRight, room);
    if (text != QLabel::text()) {
        setText(text);
    }
}

} // namespace neurohand::ui
