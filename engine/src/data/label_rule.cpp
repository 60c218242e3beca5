// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/label_rule.h"

#include <algorithm>
#include <cctype>
#include <string>

namespace neurohand::engine::data {

namespace {

std::string_view trim(std::string_view s) {
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) {
        s.remove_prefix(1);
    }
    while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) {
        s.remove_suffix(1);
    }
    return s;
}

std::string lower(std::string_view s) {
    std::string out;
    for (const char c : s) {
        out.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
    }
    return out;
}

} // namespace

Result<LabelRule> LabelRule::parse(std::string_view text) {
    const std::string_view t = trim(text);
    if (t.empty()) {
        return fail(ErrorCode::InvalidInput, "label rule: empty");
    }
    const std::string preset = lower(t);
    if (preset == "eegmmidb") {
        LabelRule rule;
        rule.kind = Kind::Blocks;
        rule.classes = {{"T0", kLabelRest}, {"T1", kLabelMove}, {"T2", kLabelMove}};
        rule.name = "eegmmidb";
        return rule;
    }
    if (preset == "way-eeg-gal" || preset == "wayeeggal" || preset == "way_eeg_gal") {
        LabelRule rule;
        rule.kind = Kind::WayEegGal;
        rule.name = "way-eeg-gal";
        return rule;
    }
    LabelRule rule;
    rule.kind = Kind::Blocks;
    rule.name = std::string(t);
    std::size_t start = 0;
    while (start <= t.size()) {
        const std::size_t comma = t.find(',', start);
        const std::string_view item = trim(t.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
        start = comma == std::string_view::npos ? t.size() + 1 : comma + 1;
        if (item.empty()) {
            return fail(ErrorCode::InvalidInput, "label rule '" + std::string(t) + "': empty item");
        }
        const std::size_t eq = item.find('=');
        if (eq == std::string_view::npos) {
            return fail(ErrorCode::InvalidInput, "label rule: item '" + std::string(item) +
                                                     "' is not LABEL=rest or LABEL=move");
        }
        const std::string label(trim(item.substr(0, eq)));
        const std::string cls = lower(trim(item.substr(eq + 1)));
        if (label.empty()) {
            return fail(ErrorCode::InvalidInput,
                        "label rule: item '" + std::string(item) + "' has an empty label");
        }
        int value = 0;
        if (cls == "rest" || cls == "0") {
            value = kLabelRest;
        } else if (cls == "move" || cls == "1") {
            value = kLabelMove;
        } else {
            return fail(ErrorCode::InvalidInput,
                        "label rule: class '" + cls + "' of '" + label + "' is not rest or move");
        }
        if (!rule.classes.emplace(label, value).second) {
            return fail(ErrorCode::InvalidInput, "label rule: label '" + label + "' given twice");
        }
    }
    if (rule.classes.empty()) {
        return fail(ErrorCode::InvalidInput, "label rule: no LABEL=class item");
    }
    return rule;
}

} // namespace neurohand::engine::data
