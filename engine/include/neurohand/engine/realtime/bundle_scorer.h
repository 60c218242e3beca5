// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/decoder_engine.h>

namespace neurohand::engine {

/// The bundle's encoder + classifier as the decoder's scorer: p(move) of a normalised window.
/// `bundle` must outlive the scorer; the scorer is for one thread (the decoder's).
[[nodiscard]] WindowScorer makeBundleScorer(const model::ModelBundle& bundle);

} // namespace neurohand::engine
