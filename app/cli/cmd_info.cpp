// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli info FILE [--json]: what an EEG file holds (format, channels, rate, length,
// events per label and the first few events).
#include "commands.h"

#include <neurohand/engine/data/reader.h>

#include <QCommandLineParser>
#include <QTextStream>

#include <cstdio>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace neurohand::cli {

namespace {

constexpr std::size_t kFirstEvents = 5;

QString q(const std::string& s) {
    return QString::fromUtf8(s.data(), static_cast<qsizetype>(s.size()));
}

nlohmann::json toJson(const engine::Recording& rec, const std::map<std::string, int>& counts) {
    nlohmann::json j;
    j["path"] = rec.path;
    j["format"] = rec.format;
    j["channel_count"] = rec.channelCount();
    j["channels"] = rec.channelLabels;
    j["sample_rate_hz"] = rec.sampleRateHz;
    j["samples"] = rec.sampleCount();
    j["duration_sec"] = rec.durationSec();
    nlohmann::json events;
    events["count"] = rec.events.size();
    events["per_label"] = nlohmann::json::object();
    for (const auto& [label, n] : counts) {
        events["per_label"][label] = n;
    }
    events["first"] = nlohmann::json::array();
    for (std::size_t i = 0; i < rec.events.size() && i < kFirstEvents; ++i) {
        const auto& e = rec.events[i];
        events["first"].push_back({{"onset_sec", e.onsetSec},
                                   {"duration_sec", e.durationSec},
                                   {"code", e.code},
                                   {"label", e.label}});
    }
    j["events"] = std::move(events);
    return j;
}

} // namespace

int runInfo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Print what an EEG file holds: format, channel labels, sample rate, number of samples, "
        "duration, and events (count per label, the first few with onset and duration). Reads "
        "EDF, EDF+, BDF, GDF, BrainVision (BioSig), XDF and WAY-EEG-GAL *_data.csv."));
    parser.addHelpOption();
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Recording to inspect."));
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    const QStringList files = parser.positionalArguments();
    if (files.size() != 1) {
        return usageError(QStringLiteral("info: expected exactly one FILE"));
    }
    const auto rec = engine::data::readRecording(files.constFirst().toStdString());
    if (!rec) {
        return usageError(QStringLiteral("info: ") + q(rec.error().message()));
    }
    std::map<std::string, int> counts;
    for (const auto& e : rec->events) {
        ++counts[e.label];
    }
    if (parser.isSet(json)) {
        const std::string text =
            toJson(*rec, counts).dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
        std::fwrite(text.data(), 1, text.size(), stdout);
        std::fputc('\n', stdout);
        return kExitOk;
    }
    QTextStream out(stdout);
    out << "file      " << q(rec->path) << '\n';
    out << "format    " << q(rec->format) << '\n';
    out << "channels  " << rec->channelCount() << ':';
    for (const auto& l : rec->channelLabels) {
        out << ' ' << q(l);
    }
    out << '\n';
    out << "rate      " << QString::number(rec->sampleRateHz, 'g', 10) << " Hz\n";
    out << "samples   " << rec->sampleCount() << '\n';
    out << "duration  " << QString::number(rec->durationSec(), 'f', 3) << " s\n";
    out << "events    " << rec->events.size();
    if (!counts.empty()) {
        out << " (";
        bool first = true;
        for (const auto& [label, n] : counts) {
            out << (first ? "" : ", ") << q(label) << ' ' << n;
            first = false;
        }
        out << ')';
    }
    out << '\n';
    for (std::size_t i = 0; i < rec->events.size() && i < kFirstEvents; ++i) {
        const auto& e = rec->events[i];
        out << "  onset " << QString::number(e.onsetSec, 'f', 3) << " s  duration "
            << QString::number(e.durationSec, 'f', 3) << " s  " << q(e.label) << '\n';
    }
    return kExitOk;
}

} // namespace neurohand::cli
