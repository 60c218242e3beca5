// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/windows.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

namespace neurohand::engine::data {

namespace {

constexpr double kEps = 1e-9;

std::string trimmed(const std::string& s) {
    std::size_t a = 0;
    std::size_t b = s.size();
    while (a < b && (s[a] == ' ' || s[a] == '\t')) {
        ++a;
    }
    while (b > a && (s[b - 1] == ' ' || s[b - 1] == '\t')) {
        --b;
    }
    return s.substr(a, b - a);
}

struct Candidate {
    double startSec;
    int label;
    int group;
};

/// Sliding starts over [from, to − windowSec] with `hop`, always at least the first one when the
/// interval holds a window.
void slide(double from, double to, const WindowOptions& o, int label, int group,
           std::vector<Candidate>& out) {
    for (double t = from; t + o.windowSec <= to + kEps; t += o.hopSec) {
        out.push_back({t, label, group});
    }
}

void blocks(const Recording& rec, const LabelRule& rule, const WindowOptions& o,
            std::vector<Candidate>& out) {
    int group = 0;
    for (const Event& e : rec.events) {
        const auto it = rule.classes.find(trimmed(e.label));
        if (it == rule.classes.end()) {
            continue;
        }
        if (e.durationSec + kEps >= o.windowSec) {
            const double offset = std::min(o.cueOffsetSec, e.durationSec - o.windowSec);
            slide(e.onsetSec + std::max(0.0, offset), e.onsetSec + e.durationSec, o, it->second,
                  group, out);
        } else {
            out.push_back({e.onsetSec, it->second, group});
        }
        ++group;
    }
}

void wayEegGal(const Recording& rec, const WindowOptions& o, std::vector<Candidate>& out) {
    // Busy spans: every event, and each trial from HandStart to the end of the next BothReleased.
    std::vector<std::pair<double, double>> busy;
    int group = 0;
    std::vector<double> touches;
    for (std::size_t i = 0; i < rec.events.size(); ++i) {
        const Event& e = rec.events[i];
        busy.emplace_back(e.onsetSec, e.onsetSec + e.durationSec);
        if (e.label == "FirstDigitTouch") {
            touches.push_back(e.onsetSec + e.durationSec / 2.0);
        }
        if (e.label == "HandStart") {
            for (std::size_t k = i + 1; k < rec.events.size(); ++k) {
                if (rec.events[k].label == "BothReleased") {
                    busy.emplace_back(e.onsetSec,
                                      rec.events[k].onsetSec + rec.events[k].durationSec);
                    break;
                }
                if (rec.events[k].label == "HandStart") {
                    break;
                }
            }
        }
    }
    for (const double moment : touches) {
        out.push_back({moment - o.windowSec / 2.0, kLabelMove, group++});
    }
    for (auto& [a, b] : busy) {
        a -= o.guardSec;
        b += o.guardSec;
    }
    std::sort(busy.begin(), busy.end());
    double freeFrom = 0.0;
    const double end = rec.durationSec();
    for (const auto& [a, b] : busy) {
        if (a > freeFrom) {
            const std::size_t before = out.size();
            slide(freeFrom, std::min(a, end), o, kLabelRest, group, out);
            group += out.size() > before ? 1 : 0;
        }
        freeFrom = std::max(freeFrom, b);
    }
    if (end > freeFrom && !busy.empty()) {
        slide(freeFrom, end, o, kLabelRest, group, out);
    }
}

} // namespace

Result<WindowSet> extractWindows(const Recording& processed, const LabelRule& rule,
                                 const WindowOptions& options) {
    const double rate = processed.sampleRateHz;
    if (!std::isfinite(rate) || rate <= 0.0) {
        return fail(ErrorCode::InvalidInput,
                    "windows: " + processed.path + " has sample rate " + std::to_string(rate));
    }
    if (!(options.windowSec > 0.0) || !(options.hopSec > 0.0) || !(options.guardSec >= 0.0) ||
        !(options.skipStartSec >= 0.0) || !(options.cueOffsetSec >= 0.0)) {
        return fail(ErrorCode::InvalidInput, "windows: windowSec and hopSec must be > 0, guardSec, "
                                             "skipStartSec and cueOffsetSec >= 0");
    }
    const auto width = static_cast<Eigen::Index>(std::lround(options.windowSec * rate));
    if (width < 1) {
        return fail(ErrorCode::InvalidInput, "windows: a window is shorter than one sample");
    }
    std::vector<Candidate> candidates;
    if (rule.kind == LabelRule::Kind::WayEegGal) {
        wayEegGal(processed, options, candidates);
    } else {
        blocks(processed, rule, options, candidates);
    }
    std::stable_sort(
        candidates.begin(), candidates.end(),
        [](const Candidate& a, const Candidate& b) { return a.startSec < b.startSec; });
    WindowSet set;
    const auto firstAllowed = static_cast<Eigen::Index>(std::lround(options.skipStartSec * rate));
    for (const Candidate& c : candidates) {
        const auto start = static_cast<Eigen::Index>(std::lround(c.startSec * rate));
        if (start < firstAllowed || start < 0 || start + width > processed.sampleCount()) {
            ++set.outOfRange;
            continue;
        }
        ++set.candidates;
        const double onset = static_cast<double>(start) / rate;
        SampleMatrix samples = processed.samplesUv.middleCols(start, width);
        const dsp::GateResult gate = dsp::checkWindow(samples, options.gate);
        if (!gate.passed()) {
            switch (gate.reason) {
            case dsp::GateReason::NonFinite:
                ++set.gatedNonFinite;
                break;
            case dsp::GateReason::PeakToPeak:
                ++set.gatedPeakToPeak;
                break;
            case dsp::GateReason::Flat:
                ++set.gatedFlat;
                break;
            case dsp::GateReason::None:
                break;
            }
            set.gated.push_back({c.label, c.group, onset, gate});
            continue;
        }
        (c.label == kLabelMove ? set.moveCount : set.restCount) += 1;
        set.windows.push_back({std::move(samples), c.label, c.group, processed.path, onset});
    }
    return set;
}

} // namespace neurohand::engine::data
