// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/eeg_source.h>

namespace neurohand::engine {

void EegSourceRegistry::add(std::string kind, std::string description, Factory factory) {
    m_entries.insert_or_assign(std::move(kind), Entry{std::move(description), std::move(factory)});
}

Result<std::unique_ptr<EegSource>> EegSourceRegistry::create(const std::string& kind,
                                                             const SourceOptions& options) const {
    const auto it = m_entries.find(kind);
    if (it == m_entries.end()) {
        std::string known;
        for (const auto& [name, entry] : m_entries) {
            known += known.empty() ? name : ", " + name;
        }
        return fail(ErrorCode::InvalidInput,
                    "unknown EEG source kind '" + kind + "' (known: " + known + ")");
    }
    return it->second.factory(options);
}

std::vector<std::pair<std::string, std::string>> EegSourceRegistry::kinds() const {
    std::vector<std::pair<std::string, std::string>> out;
    out.reserve(m_entries.size());
    for (const auto& [name, entry] : m_entries) {
        out.emplace_back(name, entry.description);
    }
    return out;
}

} // namespace neurohand::engine
