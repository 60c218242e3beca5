// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/decoder_engine.h>

namespace neurohand::engine {

/// The bundle's decoder (CAE encoder or window features) + classifier as the decoder's scorer:
/// ModelBundle::probability() of a normalised window, P(move) in [0, 1], >= 0.5 exactly when
/// the classifier's class is move (so the raw per-window class is unchanged).
/// `bundle` must outlive the scorer; the scorer is for one thread (the decoder's).
[[nodiscard]] WindowScorer makeBundleScorer(const model::ModelBundle& bundle);

} // namespace neurohand::engine
