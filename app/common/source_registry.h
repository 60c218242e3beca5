// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_source.h>

#include <QString>

#include <memory>

namespace neurohand::app {

/// Every EEG source this build has: "simulated" (the simulated EPOC+), "replay" (a recording),
/// "cortex" and "epoc-hid" (Emotiv).
[[nodiscard]] engine::EegSourceRegistry makeSourceRegistry();

/// Makes the source a session setup names: "simulated", "simulated:SEED", "replay:PATH",
/// "epoc-hid" (first dongle), "epoc-hid:SERIAL", or "cortex" (client id, secret, licence and
/// CA file from the settings group "cortex"). `simulatedPaced` = false lets a simulated headset
/// run as fast as it is read (tests). InvalidInput for an unknown kind.
[[nodiscard]] Result<std::unique_ptr<engine::EegSource>>
createSource(const engine::EegSourceRegistry& registry, const QString& key,
             bool simulatedPaced = true);

} // namespace neurohand::app
