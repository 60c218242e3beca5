// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFont>
#include <QString>

class QAbstractButton;
class QComboBox;
class QWidget;

namespace neurohand::ui {

/// Smallest edge of anything a finger must hit on the 1024×600 touchscreen, in pixels.
inline constexpr int kMinTouchPx = 48;

/// Gives a button at least the touch size and a readable font.
void makeTouchFriendly(QAbstractButton* button);

/// `font` at `points` (and bold when asked).
[[nodiscard]] QFont withPointSize(QFont font, double points, bool bold = false);

/// A combo box a finger can open (at least kMinTouchPx high, 13 pt, room for 24 characters).
[[nodiscard]] QComboBox* makeTouchCombo(QWidget* parent, const QString& objectName);

/// `text` wrapped in a left-to-right embedding, so that paths and port names stay readable
/// inside right-to-left layouts.
[[nodiscard]] QString leftToRight(const QString& text);

} // namespace neurohand::ui
