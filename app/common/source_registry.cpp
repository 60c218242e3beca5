// SPDX-License-Identifier: GPL-3.0-or-later
#include "source_registry.h"

#include <neurohand/engine/devices/emotiv/emotiv_sources.h>
#include <neurohand/engine/realtime/replay_source.h>
#include <neurohand/engine/realtime/simulated_headset.h>

#include <QSettings>

namespace neurohand::app {

engine::EegSourceRegistry makeSourceRegistry() {
    engine::EegSourceRegistry registry;
    registry.add(
        "simulated", "Simulated EPOC+ headset (demo and training)",
        [](const engine::SourceOptions& options) -> Result<std::unique_ptr<engine::EegSource>> {
            auto config = engine::SimulatedHeadsetConfig::fromOptions(options);
            if (!config) {
                return std::unexpected(config.error());
            }
            return std::make_unique<engine::SimulatedHeadset>(*config);
        });
    registry.add("replay", "A recorded EEG file played back (EDF, BDF, GDF, XDF, ...)",
                 &engine::ReplaySource::fromOptions);
    engine::emotiv::registerEmotivSources(registry);
    return registry;
}

Result<std::unique_ptr<engine::EegSource>> createSource(const engine::EegSourceRegistry& registry,
                                                        const QString& key, bool simulatedPaced) {
    const qsizetype colon = key.indexOf(QLatin1Char(':'));
    const QString kind = colon < 0 ? key : key.left(colon);
    const QString argument = colon < 0 ? QString() : key.mid(colon + 1);
    engine::SourceOptions options;
    if (kind == QLatin1String("simulated")) {
        options["script"] = "external"; // the simulated patient follows the session's cues
        if (!argument.isEmpty()) {
            options["seed"] = argument.toStdString();
        }
        if (!simulatedPaced) {
            options["speed"] = "max";
        }
    } else if (kind == QLatin1String("replay")) {
        options["file"] = argument.toStdString();
        options["speed"] = "1";
    } else if (kind == QLatin1String("epoc-hid")) {
        if (!argument.isEmpty()) {
            options["serial"] = argument.toStdString();
        }
        // The headset model and rate must match the headset (settings group "epoc").
        QSettings settings;
        settings.beginGroup(QStringLiteral("epoc"));
        for (const char* name : {"model", "rate"}) {
            const QString value = settings.value(QLatin1String(name)).toString();
            if (!value.isEmpty()) {
                options[name] = value.toStdString();
            }
        }
    } else if (kind == QLatin1String("cortex")) {
        QSettings settings;
        settings.beginGroup(QStringLiteral("cortex"));
        for (const char* name : {"client_id", "client_secret", "license", "ca_file", "headset"}) {
            const QString value = settings.value(QLatin1String(name)).toString();
            if (!value.isEmpty()) {
                options[name] = value.toStdString();
            }
        }
    }
    return registry.create(kind.toStdString(), options);
}

} // namespace neurohand::app
