// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/emotiv/cortex_source.h>
#include <neurohand/engine/devices/emotiv/emotiv_sources.h>
#include <neurohand/engine/devices/emotiv/epoc_hid_source.h>

namespace neurohand::engine::emotiv {

void registerEmotivSources(EegSourceRegistry& registry) {
    registry.add("cortex", "Emotiv headset through the Cortex service (wss://localhost:6868)",
                 [](const SourceOptions& options) -> Result<std::unique_ptr<EegSource>> {
                     auto parsed = CortexOptions::parse(options);
                     if (!parsed) {
                         return std::unexpected(parsed.error());
                     }
                     return std::make_unique<CortexSource>(std::move(*parsed));
                 });
    registry.add("epoc-hid", "Emotiv EPOC/EPOC+/EPOC X USB dongle read directly (hidapi)",
                 [](const SourceOptions& options) -> Result<std::unique_ptr<EegSource>> {
                     auto parsed = EpocHidOptions::parse(options);
                     if (!parsed) {
                         return std::unexpected(parsed.error());
                     }
                     return std::make_unique<EpocHidSource>(std::move(*parsed));
                 });
}

} // namespace neurohand::engine::emotiv
