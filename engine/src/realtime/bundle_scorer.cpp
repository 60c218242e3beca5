// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/realtime/bundle_scorer.h>

namespace neurohand::engine {

WindowScorer makeBundleScorer(const model::ModelBundle& bundle) {
    return [&bundle](const SampleMatrix& window) -> Result<double> {
        auto cls = bundle.predict(window);
        if (!cls) {
            return std::unexpected(cls.error());
        }
        return *cls == 1 ? 1.0 : 0.0;
    };
}

} // namespace neurohand::engine
