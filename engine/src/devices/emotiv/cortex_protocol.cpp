// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/emotiv/cortex_protocol.h>

#include <QJsonValue>
#include <QString>

namespace neurohand::engine::emotiv {

std::string cortexErrorText(int code) {
    switch (code) {
    case -32700:
        return "Cortex could not parse the request (JSON parse error)";
    case -32600:
        return "Cortex rejected the request as invalid JSON-RPC";
    case -32601:
        return "Cortex does not know this method";
    case -32602:
        return "Cortex rejected the request parameters";
    case -32603:
        return "internal error in the Cortex service";
    case -32000:
        return "the EMOTIV cloud failed to process the request (server error)";
    case -32001:
        return "no headset connected to Cortex";
    case -32002:
        return "invalid licence ID (check the 'license' option, or leave it empty)";
    case -32003:
        return "Cortex cannot reach the EMOTIV cloud (no internet connection)";
    case -32004:
        return "headset not found (switched off, out of range, or wrong 'headset' option)";
    case -32005:
        return "a session already exists for this headset";
    case -32007:
        return "session not found (invalid or already closed)";
    case -32012:
        return "the session must be activated first";
    case -32014:
        return "invalid Cortex token (authorize again)";
    case -32015:
        return "the Cortex token expired (authorize again)";
    case -32016:
        return "the requested stream is not available for this headset";
    case -32019:
        return "the session limit of this licence is reached";
    case -32021:
        return "invalid client ID or client secret ('client_id' / 'client_secret' options)";
    case -32024:
        return "the licence has expired";
    case -32027:
        return "no permission: access to the raw EEG (or this application) was not granted for "
               "this licence";
    case -32033:
        return "no user is logged in to the EMOTIV Launcher";
    case -32102:
        return "the user has not approved this application in the EMOTIV Launcher";
    default:
        return "Cortex error";
    }
}

ErrorCode cortexErrorCategory(int code) noexcept {
    switch (code) {
    case -32001:
    case -32004:
    case -32016:
        return ErrorCode::DeviceNotFound;
    case -32000:
    case -32003:
        return ErrorCode::Io;
    default:
        return ErrorCode::InvalidInput;
    }
}

Result<CortexEegLayout> CortexEegLayout::fromColumns(const QJsonArray& cols) {
    CortexEegLayout out;
    for (int i = 0; i < cols.size(); ++i) {
        if (!cols.at(i).isString()) {
            continue;
        }
        const QString name = cols.at(i).toString();
        if (name == QLatin1String("COUNTER")) {
            out.counter = i;
        } else if (name == QLatin1String("INTERPOLATED")) {
            out.interpolated = i;
        } else if (name == QLatin1String("RAW_CQ")) {
            out.rawCq = i;
        } else if (name == QLatin1String("MARKER_HARDWARE")) {
            out.markerHardware = i;
        } else if (name == QLatin1String("MARKERS")) {
            out.markers = i;
        } else {
            out.sensorColumns.push_back(i);
            out.labels.push_back(name.toStdString());
        }
    }
    if (out.counter < 0) {
        return fail(ErrorCode::InvalidInput,
                    "Cortex subscribe answer: the 'eeg' cols have no COUNTER column");
    }
    if (out.sensorColumns.empty()) {
        return fail(ErrorCode::InvalidInput,
                    "Cortex subscribe answer: the 'eeg' cols name no sensor (raw EEG needs a "
                    "licence with EEG access)");
    }
    return out;
}

CortexDevLayout CortexDevLayout::fromColumns(const QJsonArray& cols) {
    CortexDevLayout out;
    for (int i = 0; i < cols.size(); ++i) {
        const QJsonValue v = cols.at(i);
        if (v.isArray()) {
            out.contactQuality = i;
            for (const auto& name : v.toArray()) {
                out.cqLabels.push_back(name.toString().toStdString());
            }
            continue;
        }
        const QString name = v.toString();
        if (name.compare(QLatin1String("Battery"), Qt::CaseInsensitive) == 0) {
            out.battery = i;
        } else if (name.compare(QLatin1String("BatteryPercent"), Qt::CaseInsensitive) == 0) {
            out.batteryPercent = i;
        } else if (name.compare(QLatin1String("Signal"), Qt::CaseInsensitive) == 0) {
            out.signal = i;
        }
    }
    return out;
}

ContactQuality cortexContactQuality(int value) noexcept {
    if (value >= 4) {
        return ContactQuality::Good;
    }
    if (value >= 2) {
        return ContactQuality::Fair;
    }
    return ContactQuality::Bad;
}

} // namespace neurohand::engine::emotiv
