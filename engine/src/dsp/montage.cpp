// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/dsp/montage.h"

#include <algorithm>
#include <cctype>

namespace neurohand::engine::dsp {

std::string canonicalLabel(std::string_view label) {
    std::string s;
    s.reserve(label.size());
    for (const char c : label) {
        s.push_back(static_cast<char>(std::toupper(static_cast<unsigned char>(c))));
    }
    const auto isBlank = [](char c) { return c == ' ' || c == '\t' || c == '\0' || c == '.'; };
    while (!s.empty() && isBlank(s.back())) {
        s.pop_back();
    }
    std::size_t start = 0;
    while (start < s.size() && isBlank(s[start])) {
        ++start;
    }
    s.erase(0, start);
    // "EEG F7", "EEG:F7", "EEG-F7", "eeg:C3" (GDF), but not a label that is only "EEG".
    if (s.size() > 4 && s.starts_with("EEG") &&
        (s[3] == ' ' || s[3] == ':' || s[3] == '-' || s[3] == '_')) {
        s.erase(0, 4);
        while (!s.empty() && isBlank(s.front())) {
            s.erase(0, 1);
        }
    }
    if (s == "T3") {
        return "T7";
    }
    if (s == "T4") {
        return "T8";
    }
    if (s == "T5") {
        return "P7";
    }
    if (s == "T6") {
        return "P8";
    }
    return s;
}

Result<Montage> Montage::fromLabels(const std::vector<std::string>& sourceLabels,
                                    const std::vector<std::string>& target) {
    if (target.empty()) {
        return fail(ErrorCode::InvalidInput, "montage: empty target channel list");
    }
    std::vector<std::string> canonicalSource;
    canonicalSource.reserve(sourceLabels.size());
    for (const auto& l : sourceLabels) {
        canonicalSource.push_back(canonicalLabel(l));
    }
    Montage m;
    m.m_target = target;
    m.m_sourceCount = static_cast<int>(sourceLabels.size());
    for (const auto& t : target) {
        const std::string want = canonicalLabel(t);
        int found = -1;
        for (std::size_t i = 0; i < canonicalSource.size(); ++i) {
            if (canonicalSource[i] != want) {
                continue;
            }
            if (found >= 0) {
                return fail(ErrorCode::InvalidInput,
                            "montage: channel " + t + " matches two source channels '" +
                                sourceLabels[static_cast<std::size_t>(found)] + "' and '" +
                                sourceLabels[i] + "'");
            }
            found = static_cast<int>(i);
        }
        if (found < 0) {
            std::string list;
            for (const auto& l : sourceLabels) {
                list += list.empty() ? l : " " + l;
            }
            return fail(ErrorCode::InvalidInput, "montage: channel " + t +
                                                     " missing from the source (source has: " +
                                                     (list.empty() ? "no channels" : list) + ")");
        }
        m.m_indices.push_back(found);
    }
    return m;
}

Result<void> Montage::apply(const SampleMatrix& in, SampleMatrix& out) const {
    if (in.rows() != m_sourceCount) {
        return fail(ErrorCode::InvalidInput, "montage: block has " + std::to_string(in.rows()) +
                                                 " channels, expected " +
                                                 std::to_string(m_sourceCount));
    }
    out.resize(static_cast<Eigen::Index>(m_indices.size()), in.cols());
    for (std::size_t r = 0; r < m_indices.size(); ++r) {
        out.row(static_cast<Eigen::Index>(r)) = in.row(m_indices[r]);
    }
    return {};
}

} // namespace neurohand::engine::dsp
