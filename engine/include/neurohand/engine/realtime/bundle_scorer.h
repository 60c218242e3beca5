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

/// `base` with the decision policy's hysteresis thresholds (policy.onThreshold / offThreshold)
/// replaced by the per-patient ones a calibration stored in the bundle's model.json
/// (training.calibration.decision.on_threshold / off_threshold, see
/// calibration::DecisionThresholds). A bundle without them, or with values that are not finite
/// numbers with 0 < off <= on < 1, gives `base` unchanged. Pure, any thread.
[[nodiscard]] DecoderConfig decoderConfigFor(const model::ModelBundle& bundle,
                                             DecoderConfig base = {});

} // namespace neurohand::engine
