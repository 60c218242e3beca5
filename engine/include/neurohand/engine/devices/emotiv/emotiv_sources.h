// SPDX-License-Identifier: GPL-3.0-or-later
// Registers the Emotiv sources ("cortex", "epoc-hid") in a registry.
#pragma once

#include <neurohand/engine/eeg_source.h>

namespace neurohand::engine::emotiv {

/// Adds "cortex" (CortexOptions keys) and "epoc-hid" (EpocHidOptions keys) to `registry`.
/// The factories validate the options (InvalidInput naming the key) but open nothing: the
/// device is opened by EegSource::start().
void registerEmotivSources(EegSourceRegistry& registry);

} // namespace neurohand::engine::emotiv
