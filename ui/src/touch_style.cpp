// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <QAbstractButton>
#include <QChar>
#include <QComboBox>

namespace neurohand::ui {

void makeTouchFriendly(QAbstractButton* button) {
    button->setMinimumSize(kMinTouchPx, kMinTouchPx);
    QFont font = button->font();
    font.setPointSizeF(qMax(font.pointSizeF(), 12.0));
    button->setFont(font);
}

QFont withPointSize(QFont font, double points, bool bold) {
    font.setPointSizeF(points);
    font.setBold(bold);
    return font;
}

QComboBox* makeTouchCombo(QWidget* parent, const QString& objectName) {
    auto* combo = new QComboBox(parent);
    combo->setObjectName(objectName);
    combo->setMinimumHeight(kMinTouchPx);
    combo->setFont(withPointSize(combo->font(), 13));
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(24);
    return combo;
}

QString leftToRight(const QString& text) {
    return QChar(0x202A) + text + QChar(0x202C); // LRE … PDF
}

} // namespace neurohand::ui
