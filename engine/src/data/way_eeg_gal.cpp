// SPDX-License-Identifier: GPL-3.0-or-later
#include "neurohand/engine/data/way_eeg_gal.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <string>

namespace neurohand::engine::data {

namespace {

constexpr std::size_t kMaxLineBytes = 1U << 20U;

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
        s.remove_prefix(1);
    }
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) {
        s.remove_suffix(1);
    }
    return s;
}

/// Splits at commas (no quoting: the Kaggle files have none).
void splitFields(std::string_view line, std::vector<std::string_view>& out) {
    out.clear();
    std::size_t start = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        if (comma == std::string_view::npos) {
            out.push_back(line.substr(start));
            return;
        }
        out.push_back(line.substr(start, comma - start));
        start = comma + 1;
    }
}

bool parseFloat(std::string_view text, float& value) {
    text = trim(text);
    if (!text.empty() && text.front() == '+') {
        text.remove_prefix(1);
    }
    if (text.empty()) {
        return false;
    }
    double v = 0.0;
    const auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
    if (ec != std::errc() || ptr != text.data() + text.size() || !std::isfinite(v) ||
        std::abs(v) > 3.0e38) {
        return false;
    }
    value = static_cast<float>(v);
    return true;
}

std::string fileName(const std::filesystem::path& p) {
    return p.filename().string();
}

} // namespace

CsvRowReader::CsvRowReader(std::istream& in, std::string sourceName)
    : m_in(in)
    , m_name(std::move(sourceName)) {}

Result<void> CsvRowReader::readHeader() {
    m_columns.clear();
    if (!std::getline(m_in, m_buffer)) {
        return fail(ErrorCode::InvalidInput, m_name + ":1: empty file, expected a header line");
    }
    m_line = 1;
    if (m_buffer.size() > kMaxLineBytes) {
        return fail(ErrorCode::InvalidInput, m_name + ":1: header line longer than 1 MiB");
    }
    std::string_view line = m_buffer;
    if (line.starts_with("\xEF\xBB\xBF")) {
        line.remove_prefix(3);
    }
    if (!line.empty() && line.back() == '\r') {
        line.remove_suffix(1);
    }
    std::vector<std::string_view> fields;
    splitFields(line, fields);
    if (trim(fields[0]) != "id") {
        return fail(ErrorCode::InvalidInput, m_name + ":1: first header column is '" +
                                                 std::string(trim(fields[0]).substr(0, 40)) +
                                                 "', expected 'id'");
    }
    if (fields.size() < 2) {
        return fail(ErrorCode::InvalidInput, m_name + ":1: header has no data columns");
    }
    for (std::size_t i = 1; i < fields.size(); ++i) {
        const auto name = trim(fields[i]);
        if (name.empty()) {
            return fail(ErrorCode::InvalidInput,
                        m_name + ":1: header column " + std::to_string(i + 1) + " is empty");
        }
        m_columns.emplace_back(name);
    }
    return {};
}

Result<bool> CsvRowReader::next(std::string& id, std::vector<float>& values) {
    if (!std::getline(m_in, m_buffer)) {
        return false;
    }
    ++m_line;
    const std::string where = m_name + ":" + std::to_string(m_line) + ": ";
    if (m_buffer.size() > kMaxLineBytes) {
        return fail(ErrorCode::InvalidInput, where + "line longer than 1 MiB");
    }
    std::string_view line = m_buffer;
    if (!line.empty() && line.back() == '\r') {
        line.remove_suffix(1);
    }
    if (trim(line).empty()) {
        return fail(ErrorCode::InvalidInput, where + "blank line");
    }
    // Count columns first so a wrong row is reported with its size, without parsing it.
    std::size_t commas = 0;
    for (const char c : line) {
        commas += c == ',' ? 1U : 0U;
    }
    const std::size_t expected = m_columns.size() + 1;
    if (commas + 1 != expected) {
        return fail(ErrorCode::InvalidInput, where + "row has " + std::to_string(commas + 1) +
                                                 " columns, header has " +
                                                 std::to_string(expected));
    }
    values.resize(m_columns.size());
    std::size_t start = 0;
    std::size_t column = 0;
    while (true) {
        const std::size_t comma = line.find(',', start);
        const std::string_view field = line.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
        if (column == 0) {
            id.assign(trim(field));
        } else if (!parseFloat(field, values[column - 1])) {
            return fail(ErrorCode::InvalidInput, where + "column " + std::to_string(column + 1) +
                                                     " ('" + m_columns[column - 1] +
                                                     "') is not a finite number: '" +
                                                     std::string(trim(field).substr(0, 40)) + "'");
        }
        if (comma == std::string_view::npos) {
            break;
        }
        start = comma + 1;
        ++column;
    }
    return true;
}

std::filesystem::path wayEegGalEventsPath(const std::filesystem::path& dataCsv) {
    std::string name = dataCsv.filename().string();
    constexpr std::string_view kSuffix = "_data.csv";
    if (name.size() >= kSuffix.size()) {
        name.replace(name.size() - kSuffix.size(), kSuffix.size(), "_events.csv");
    }
    return dataCsv.parent_path() / name;
}

bool isWayEegGalDataFile(const std::filesystem::path& path) {
    const std::string name = path.filename().string();
    return name.size() > 9 && name.ends_with("_data.csv");
}

Result<Recording> readWayEegGal(std::istream& data, std::string_view dataName, std::istream& events,
                                std::string_view eventsName) {
    CsvRowReader dataReader(data, std::string(dataName));
    CsvRowReader eventReader(events, std::string(eventsName));
    if (auto r = dataReader.readHeader(); !r) {
        return std::unexpected(r.error());
    }
    if (auto r = eventReader.readHeader(); !r) {
        return std::unexpected(r.error());
    }
    const auto& eventColumns = eventReader.columns();
    bool eventHeaderOk = eventColumns.size() == kWayEegGalEventColumns.size();
    for (std::size_t i = 0; eventHeaderOk && i < eventColumns.size(); ++i) {
        eventHeaderOk = eventColumns[i] == kWayEegGalEventColumns[i];
    }
    if (!eventHeaderOk) {
        return fail(ErrorCode::InvalidInput,
                    std::string(eventsName) +
                        ":1: header must be id,HandStart,FirstDigitTouch,BothStartLoadPhase,"
                        "LiftOff,Replace,BothReleased");
    }
    const std::size_t channels = dataReader.columns().size();
    std::vector<float> samples; // sample-major while streaming, transposed at the end
    std::vector<float> row;
    std::vector<float> flags;
    std::string dataId;
    std::string eventId;
    std::vector<std::int64_t> runStart(kWayEegGalEventColumns.size(), -1);
    std::vector<Event> found;
    std::int64_t n = 0;
    const auto closeRun = [&](std::size_t k, std::int64_t end) {
        if (runStart[k] >= 0) {
            Event e;
            e.onsetSec = static_cast<double>(runStart[k]) / kWayEegGalRateHz;
            e.durationSec = static_cast<double>(end - runStart[k]) / kWayEegGalRateHz;
            e.code = static_cast<int>(k) + 1;
            e.label = std::string(kWayEegGalEventColumns[k]);
            found.push_back(std::move(e));
            runStart[k] = -1;
        }
    };
    while (true) {
        auto more = dataReader.next(dataId, row);
        if (!more) {
            return std::unexpected(more.error());
        }
        auto moreEvents = eventReader.next(eventId, flags);
        if (!moreEvents) {
            return std::unexpected(moreEvents.error());
        }
        if (*more != *moreEvents) {
            const bool dataLonger = *more;
            const std::string shorter(dataLonger ? eventsName : dataName);
            const std::string longer(dataLonger ? dataName : eventsName);
            const std::size_t last =
                dataLonger ? eventReader.lineNumber() : dataReader.lineNumber();
            return fail(ErrorCode::InvalidInput,
                        shorter + ":" + std::to_string(last + 1) + ": file ends after " +
                            std::to_string(n) + " rows but " + longer +
                            " has more; both files must have the same rows");
        }
        if (!*more) {
            break;
        }
        if (dataId != eventId) {
            return fail(ErrorCode::InvalidInput,
                        std::string(eventsName) + ":" + std::to_string(eventReader.lineNumber()) +
                            ": row id '" + eventId.substr(0, 60) + "' differs from '" +
                            dataId.substr(0, 60) + "' in " + std::string(dataName));
        }
        for (std::size_t k = 0; k < flags.size(); ++k) {
            if (flags[k] != 0.0F && flags[k] != 1.0F) {
                return fail(ErrorCode::InvalidInput,
                            std::string(eventsName) + ":" +
                                std::to_string(eventReader.lineNumber()) + ": column '" +
                                std::string(kWayEegGalEventColumns[k]) + "' must be 0 or 1");
            }
            if (flags[k] == 1.0F && runStart[k] < 0) {
                runStart[k] = n;
            } else if (flags[k] == 0.0F) {
                closeRun(k, n);
            }
        }
        samples.insert(samples.end(), row.begin(), row.end());
        ++n;
    }
    for (std::size_t k = 0; k < runStart.size(); ++k) {
        closeRun(k, n);
    }
    if (n == 0) {
        return fail(ErrorCode::InvalidInput, std::string(dataName) + ":2: no samples");
    }
    Recording rec;
    rec.format = "WAY-EEG-GAL CSV";
    rec.channelLabels = dataReader.columns();
    rec.sampleRateHz = kWayEegGalRateHz;
    rec.samplesUv = Eigen::Map<const SampleMatrix>(samples.data(), static_cast<Eigen::Index>(n),
                                                   static_cast<Eigen::Index>(channels))
                        .transpose();
    std::stable_sort(found.begin(), found.end(),
                     [](const Event& a, const Event& b) { return a.onsetSec < b.onsetSec; });
    rec.events = std::move(found);
    return rec;
}

Result<Recording> readWayEegGal(const std::filesystem::path& dataCsv) {
    std::ifstream data(dataCsv, std::ios::binary);
    if (!data) {
        return fail(ErrorCode::Io, dataCsv.string() + ": cannot open");
    }
    const auto eventsPath = wayEegGalEventsPath(dataCsv);
    if (!std::filesystem::exists(eventsPath)) {
        return fail(ErrorCode::InvalidInput,
                    dataCsv.string() + ": events file " + eventsPath.string() + " is missing");
    }
    std::ifstream events(eventsPath, std::ios::binary);
    if (!events) {
        return fail(ErrorCode::Io, eventsPath.string() + ": cannot open");
    }
    auto rec = readWayEegGal(data, fileName(dataCsv), events, fileName(eventsPath));
    if (rec) {
        rec->path = dataCsv.string();
    }
    return rec;
}

} // namespace neurohand::engine::data
