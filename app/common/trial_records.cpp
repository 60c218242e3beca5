// SPDX-License-Identifier: GPL-3.0-or-later
#include "trial_records.h"

#include <QStringList>

namespace neurohand::app {

db::TrialRecord toTrialRecord(const engine::TrialResult& r, const QDateTime& sessionStartUtc) {
    db::TrialRecord t;
    t.index = r.index - 1;
    t.cue = r.cue == engine::Cue::Move ? db::Intent::Move : db::Intent::Rest;
    t.onsetAt = sessionStartUtc.addMSecs(static_cast<qint64>(r.onsetSec * 1000.0));
    t.onsetSec = r.onsetSec;
    t.decoded = r.usableDecisions == 0 ? db::Intent::None
                                       : (r.decodedMove ? db::Intent::Move : db::Intent::Rest);
    t.probabilityMean = r.meanProbability;
    t.probabilityMin = r.minProbability;
    t.probabilityMax = r.maxProbability;
    t.windows = static_cast<int>(r.decisions);
    t.latencyMs = r.firstMoveDelaySec ? *r.firstMoveDelaySec * 1000.0 : 0.0;
    if (r.usableDecisions > 0) {
        t.correct = r.correct;
    }
    for (const auto& [reason, count] : r.gateReasons) {
        t.gateReasons << QString::fromStdString(reason);
    }
    return t;
}

} // namespace neurohand::app
