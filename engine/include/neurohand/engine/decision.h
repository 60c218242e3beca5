// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace neurohand::engine {

/// One output of the real-time decoder for one EEG window: intent to move or rest.
/// Small value type, copied across threads by queued signals.
struct Decision {
    bool move = false;               ///< decoded "intend to move" (after smoothing)
    double probability = 0.0;        ///< classifier probability of "move", 0..1
    std::int64_t newestSampleNs = 0; ///< steady-clock time of the newest sample in the window, ns
    /// Why the decision must not drive the hand ("artifact", "contact", "confidence"); empty when
    /// it may.
    std::vector<std::string> gateReasons;

    /// True when no gate blocked this decision.
    [[nodiscard]] bool usable() const noexcept { return gateReasons.empty(); }
};

} // namespace neurohand::engine
