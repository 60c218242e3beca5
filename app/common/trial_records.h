// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <QDateTime>

namespace neurohand::app {

/// The database row of a finished trial (`sessionStartUtc`: wall-clock time of the session's
/// clock zero). A trial without a usable decision is stored with decoded = None and no
/// "correct" value, with the gate reasons that withheld its decisions.
[[nodiscard]] db::TrialRecord toTrialRecord(const engine::TrialResult& result,
                                            const QDateTime& sessionStartUtc);

} // namespace neurohand::app
