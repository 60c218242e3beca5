// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/bundle_scorer.h>

namespace neurohand::engine {

WindowScorer makeBundleScorer(const model::ModelBundle& bundle) {
    return [&bundle](const SampleMatrix& window) -> Result<double> {
        return bundle.probability(window);
    };
}

} // namespace neurohand::engine
