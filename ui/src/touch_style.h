// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

class QAbstractButton;

namespace neurohand::ui {

/// Smallest edge of anything a finger must hit on the 1024×600 touchscreen, in pixels.
inline constexpr int kMinTouchPx = 48;

/// Gives a button at least the touch size and a readable font.
void makeTouchFriendly(QAbstractButton* button);

} // namespace neurohand::ui
