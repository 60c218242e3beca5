// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/dataset.h>

#include <algorithm>

namespace neurohand::engine::model {

void WindowDataset::add(SampleMatrix window, int label, int group, std::string file, double onset) {
    samples.push_back(std::move(window));
    labels.push_back(label);
    groups.push_back(group);
    files.push_back(std::move(file));
    onsetSec.push_back(onset);
}

WindowDataset WindowDataset::subset(std::span<const std::size_t> indices) const {
    WindowDataset out;
    out.samples.reserve(indices.size());
    for (const std::size_t i : indices) {
        out.add(samples[i], labels[i], groups[i], files[i], onsetSec[i]);
    }
    return out;
}

void WindowDataset::append(const WindowDataset& other) {
    for (std::size_t i = 0; i < other.size(); ++i) {
        add(other.samples[i], other.labels[i], other.groups[i], other.files[i], other.onsetSec[i]);
    }
}

std::vector<std::size_t> WindowDataset::classCounts() const {
    std::vector<std::size_t> counts;
    for (const int label : labels) {
        const auto k = static_cast<std::size_t>(std::max(label, 0));
        if (counts.size() <= k) {
            counts.resize(k + 1, 0);
        }
        ++counts[k];
    }
    return counts;
}

std::string WindowDataset::blockKey(std::size_t index) const {
    return files[index] + '#' + std::to_string(groups[index]);
}

std::vector<int> labelsAt(const WindowDataset& dataset, std::span<const std::size_t> indices) {
    std::vector<int> out;
    out.reserve(indices.size());
    for (const std::size_t i : indices) {
        out.push_back(dataset.labels[i]);
    }
    return out;
}

} // namespace neurohand::engine::model
