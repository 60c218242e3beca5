// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces of the Emotiv Cortex JSON-RPC 2.0 protocol that need no connection: the error-code
// table and the column layouts the subscribe answer announces for the "eeg" and "dev" streams.
#pragma once

#include <neurohand/engine/eeg_types.h>
#include <neurohand/engine/error.h>

#include <QJsonArray>

#include <string>
#include <vector>

namespace neurohand::engine::emotiv {

/// Clear English text for a Cortex JSON-RPC error code, e.g. -32002 → "invalid licence ID
/// (check the 'license' option, or leave it empty)". Unknown codes → "Cortex error".
[[nodiscard]] std::string cortexErrorText(int code);

/// Category of a Cortex error code: headset codes → DeviceNotFound, cloud/internet → Io,
/// everything else (credentials, licence, permissions, protocol) → InvalidInput.
[[nodiscard]] ErrorCode cortexErrorCategory(int code) noexcept;

/// Column layout of the "eeg" stream, from the "cols" of the subscribe answer
/// (["COUNTER","INTERPOLATED","AF3",…,"AF4","RAW_CQ","MARKER_HARDWARE","MARKERS"]).
struct CortexEegLayout {
    int counter = -1;
    int interpolated = -1;
    int rawCq = -1;
    int markerHardware = -1;
    int markers = -1;
    std::vector<int> sensorColumns;  ///< one per sensor, in column order
    std::vector<std::string> labels; ///< sensor names, same order

    /// InvalidInput when there is no COUNTER column or no sensor column.
    [[nodiscard]] static Result<CortexEegLayout> fromColumns(const QJsonArray& cols);
};

/// Column layout of the "dev" stream: ["Battery","Signal",["AF3",…,"OVERALL"],"BatteryPercent"].
struct CortexDevLayout {
    int battery = -1;        ///< battery level 0–4
    int batteryPercent = -1; ///< 0–100
    int signal = -1;
    int contactQuality = -1;           ///< index of the nested array column
    std::vector<std::string> cqLabels; ///< names inside the nested array

    [[nodiscard]] static CortexDevLayout fromColumns(const QJsonArray& cols);
};

/// Cortex contact quality 0–4 (0 no signal … 4 good) → ours: 0–1 Bad, 2–3 Fair, 4 Good.
[[nodiscard]] ContactQuality cortexContactQuality(int value) noexcept;

} // namespace neurohand::engine::emotiv
