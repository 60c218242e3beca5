// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/recentre.h>
#include <neurohand/engine/model/riemann.h>

#include <algorithm>
#include <cmath>

namespace neurohand::engine::model {

Eigen::MatrixXd shrunk(const Eigen::MatrixXd& c, double shrinkage) {
    const auto n = static_cast<double>(c.rows());
    Eigen::MatrixXd out = (1.0 - shrinkage) * c;
    out.diagonal().array() += shrinkage * c.trace() / std::max(n, 1.0);
    return out;
}

Result<Eigen::MatrixXd> meanCovariance(std::span<const SampleMatrix> windows, double shrinkage) {
    if (windows.empty()) {
        return fail(ErrorCode::InvalidInput, "re-centring: no window to estimate a reference from");
    }
    const Eigen::Index channels = windows.front().rows();
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(channels, channels);
    for (const SampleMatrix& w : windows) {
        if (w.rows() != channels || w.cols() < 2) {
            return fail(ErrorCode::InvalidInput, "re-centring: windows differ in channel count");
        }
        sum += windowCovariance(w, 0.0);
    }
    return shrunk(sum / static_cast<double>(windows.size()), shrinkage);
}

Result<Eigen::MatrixXd> recordingReference(const SampleMatrix& processedUv, double rateHz,
                                           double windowSec, double skipStartSec,
                                           const dsp::ArtifactThresholds& gate, double shrinkage) {
    const auto width = static_cast<Eigen::Index>(std::lround(windowSec * rateHz));
    const auto first = static_cast<Eigen::Index>(std::lround(skipStartSec * rateHz));
    if (width < 2) {
        return fail(ErrorCode::InvalidInput, "re-centring: a window is shorter than two samples");
    }
    std::vector<SampleMatrix> windows;
    std::size_t gated = 0;
    for (Eigen::Index start = std::max<Eigen::Index>(first, 0); start + width <= processedUv.cols();
         start += width) {
        SampleMatrix w = processedUv.middleCols(start, width);
        if (!dsp::checkWindow(w, gate).passed()) {
            ++gated;
            continue;
        }
        windows.push_back(std::move(w));
    }
    if (windows.empty()) {
        return fail(ErrorCode::InvalidInput,
                    "re-centring: no window of the recording passes the artifact gate (" +
                        std::to_string(gated) + " gated)");
    }
    return meanCovariance(windows, shrinkage);
}

Eigen::MatrixXf recentringMatrix(const Eigen::MatrixXd& reference) {
    return spdInvSqrt(reference).cast<float>();
}

void applyRecentring(SampleMatrix& window, const Eigen::MatrixXf& matrix) {
    window = (matrix * window).eval();
}

RunningRecentrer::RunningRecentrer(const dsp::RecentreSpec& spec, double hopSec)
    : m_spec(spec)
    , m_hopSec(hopSec)
    , m_reference(shrunk(spec.reference, 0.0)) {
    if (m_spec.enabled) {
        m_matrix = recentringMatrix(m_reference);
    }
}

void RunningRecentrer::process(SampleMatrix& window) {
    if (!m_spec.enabled) {
        return;
    }
    Eigen::MatrixXd c;
    if (!m_spec.frozen) {
        c = shrunk(windowCovariance(window, 0.0), m_spec.shrinkage);
    }
    applyRecentring(window, m_matrix);
    if (m_spec.frozen) {
        return;
    }
    ++m_updates;
    double w = 1.0 / static_cast<double>(m_spec.priorWindows + m_updates);
    if (m_spec.timeConstantSec > 0.0) {
        w = std::max(w, m_hopSec / m_spec.timeConstantSec);
    }
    m_reference += std::min(w, 1.0) * (c - m_reference);
    m_matrix = recentringMatrix(m_reference);
}

} // namespace neurohand::engine::model
