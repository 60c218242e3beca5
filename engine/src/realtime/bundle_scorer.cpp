// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/bundle_scorer.h>

#include <cmath>

namespace neurohand::engine {

WindowScorer makeBundleScorer(const model::ModelBundle& bundle) {
    return [&bundle](const SampleMatrix& window) -> Result<double> {
        return bundle.probability(window);
    };
}

DecoderConfig decoderConfigFor(const model::ModelBundle& bundle, DecoderConfig base) {
    const nlohmann::json& training = bundle.info().training;
    if (!training.is_object()) {
        return base;
    }
    const auto calibration = training.find("calibration");
    if (calibration == training.end() || !calibration->is_object()) {
        return base;
    }
    const auto decision = calibration->find("decision");
    if (decision == calibration->end() || !decision->is_object()) {
        return base;
    }
    const auto on = decision->find("on_threshold");
    const auto off = decision->find("off_threshold");
    if (on == decision->end() || off == decision->end() || !on->is_number() || !off->is_number()) {
        return base;
    }
    const double onValue = on->get<double>();
    const double offValue = off->get<double>();
    if (!std::isfinite(onValue) || !std::isfinite(offValue) || !(offValue > 0.0) ||
        !(onValue < 1.0) || offValue > onValue) {
        return base;
    }
    base.policy.onThreshold = onValue;
    base.policy.offThreshold = offValue;
    return base;
}

} // namespace neurohand::engine
