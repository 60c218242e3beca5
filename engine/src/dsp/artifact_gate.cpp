// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/artifact_gate.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace neurohand::engine::dsp {

GateResult checkWindow(const SampleMatrix& window, const ArtifactThresholds& t) {
    GateResult worst;
    GateResult flat;
    GateResult ptpFail;
    for (Eigen::Index r = 0; r < window.rows(); ++r) {
        float lo = std::numeric_limits<float>::infinity();
        float hi = -std::numeric_limits<float>::infinity();
        for (Eigen::Index c = 0; c < window.cols(); ++c) {
            const float v = window(r, c);
            if (!std::isfinite(v)) {
                return {GateReason::NonFinite, static_cast<int>(r),
                        std::numeric_limits<float>::quiet_NaN()};
            }
            lo = std::min(lo, v);
            hi = std::max(hi, v);
        }
        const float ptp = window.cols() > 0 ? hi - lo : 0.0F;
        if (ptp < t.minPeakToPeakUv && flat.passed()) {
            flat = {GateReason::Flat, static_cast<int>(r), ptp};
        }
        if (ptp > t.maxPeakToPeakUv && ptpFail.passed()) {
            ptpFail = {GateReason::PeakToPeak, static_cast<int>(r), ptp};
        }
    }
    if (!flat.passed()) {
        return flat;
    }
    if (!ptpFail.passed()) {
        return ptpFail;
    }
    return worst;
}

const char* toString(GateReason reason) noexcept {
    switch (reason) {
    case GateReason::None:
        return "none";
    case GateReason::NonFinite:
        return "non-finite";
    case GateReason::PeakToPeak:
        return "peak-to-peak";
    case GateReason::Flat:
        return "flat";
    }
    return "none";
}

} // namespace neurohand::engine::dsp
