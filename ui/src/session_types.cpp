// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/ui/session_types.h>

#include <QCoreApplication>

namespace neurohand::ui {

QString modeName(TherapyMode mode) {
    switch (mode) {
    case TherapyMode::Active:
        return QCoreApplication::translate("neurohand::ui::SessionTypes", "Active BCI");
    case TherapyMode::Passive:
        return QCoreApplication::translate("neurohand::ui::SessionTypes", "Passive assist");
    case TherapyMode::AssistAsNeeded:
        return QCoreApplication::translate("neurohand::ui::SessionTypes", "Assist as needed");
    }
    return {};
}

} // namespace neurohand::ui
