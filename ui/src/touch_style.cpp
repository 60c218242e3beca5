// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <QAbstractButton>

namespace neurohand::ui {

void makeTouchFriendly(QAbstractButton* button) {
    button->setMinimumSize(kMinTouchPx, kMinTouchPx);
    QFont font = button->font();
    font.setPointSizeF(qMax(font.pointSizeF(), 12.0));
    button->setFont(font);
}

} // namespace neurohand::ui
