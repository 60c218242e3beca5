// SPDX-License-Identifier: GPL-3.0-or-later
// Which windows of a recording are "move" (1) and which are "rest" (0).
#pragma once

#include "neurohand/engine/error.h"

#include <map>
#include <string>
#include <string_view>

namespace neurohand::engine::data {

/// Class labels of a window.
inline constexpr int kLabelRest = 0;
inline constexpr int kLabelMove = 1;

/// A labelling rule. Two kinds:
/// - Blocks: events whose label is in `classes` mark blocks [onset, onset + duration]; windows
///   fully inside a block get the block's class (events with duration shorter than a window give
///   one event-locked window starting at the onset). Preset "eegmmidb" = T0 rest, T1/T2 move.
/// - WayEegGal: move = the window centred on each FirstDigitTouch moment (onset + duration/2);
///   rest = windows between trials (after BothReleased, before the next HandStart) that stay at
///   least WindowOptions::guardSec clear of every event.
struct LabelRule {
    enum class Kind { Blocks, WayEegGal };
    Kind kind = Kind::Blocks;
    /// Event label → class, for Kind::Blocks (labels compared after trimming blanks).
    std::map<std::string, int> classes;
    /// Name it was parsed from ("eegmmidb", "way-eeg-gal" or the generic text).
    std::string name;

    /// Accepts "eegmmidb", "way-eeg-gal" (also "wayeeggal", case-insensitive) or a generic list
    /// "T0=rest,T1=move,T2=move" (labels case-sensitive; class "rest"/"move" or 0/1).
    /// Errors (InvalidInput): empty text, an item without '=', an empty label, an unknown class,
    /// a label given twice, no item at all.
    [[nodiscard]] static Result<LabelRule> parse(std::string_view text);
};

} // namespace neurohand::engine::data
