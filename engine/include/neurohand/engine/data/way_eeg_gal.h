// SPDX-License-Identifier: GPL-3.0-or-later
// WAY-EEG-GAL grasp-and-lift data in the Kaggle layout: a streaming CSV parser of our own.
#pragma once

#include "neurohand/engine/eeg_types.h"
#include "neurohand/engine/error.h"

#include <array>
#include <cstddef>
#include <filesystem>
#include <istream>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::data {

/// Sample rate of every WAY-EEG-GAL Kaggle series.
inline constexpr double kWayEegGalRateHz = 500.0;

/// Event columns of `subjS_seriesN_events.csv`, in file order.
inline constexpr std::array<std::string_view, 6> kWayEegGalEventColumns = {
    "HandStart", "FirstDigitTouch", "BothStartLoadPhase", "LiftOff", "Replace", "BothReleased"};

/// Streaming reader for "id,<name>,<name>,…" CSV files whose rows are an id string followed by
/// numbers (the layout of both Kaggle files). Reads one line at a time; memory is one row.
/// Lines may end in "\n" or "\r\n"; a final line without newline is accepted; blank lines are
/// errors. Not thread-safe.
class CsvRowReader {
public:
    /// `sourceName` names the input in errors ("subj1_series1_data.csv").
    CsvRowReader(std::istream& in, std::string sourceName);

    /// Reads the header line. Errors: empty input, first column not "id", fewer than 2 columns,
    /// an empty column name.
    [[nodiscard]] Result<void> readHeader();
    /// Column names after "id".
    [[nodiscard]] const std::vector<std::string>& columns() const noexcept { return m_columns; }

    /// Reads the next row into `id` and `values` (resized to columns().size()). Returns false at
    /// end of input. Errors (InvalidInput, "<file>:<line>: …"): wrong number of columns (says
    /// how many), a value that is not a finite number (says which column), a line longer than
    /// 1 MiB.
    [[nodiscard]] Result<bool> next(std::string& id, std::vector<float>& values);

    /// 1-based number of the last line read.
    [[nodiscard]] std::size_t lineNumber() const noexcept { return m_line; }
    [[nodiscard]] const std::string& sourceName() const noexcept { return m_name; }

private:
    std::istream& m_in;
    std::string m_name;
    std::vector<std::string> m_columns;
    std::string m_buffer;
    std::size_t m_line = 0;
};

/// Reads `subjS_seriesN_data.csv` (id + channels in µV at 500 Hz) and the events file next to it
/// (`…_events.csv`, the 6 columns of kWayEegGalEventColumns as 0/1). Each run of 1s in an event
/// column becomes one Event {onset = first 1, duration = run length, code = column index + 1,
/// label = column name}; the Kaggle labels span ±150 ms around the moment, so the moment is
/// onset + duration / 2.
/// Errors: missing events file (names it), header or row problems (file:line), row ids that
/// differ between the two files (line), event values other than 0/1, no samples.
[[nodiscard]] Result<Recording> readWayEegGal(const std::filesystem::path& dataCsv);

/// The same from two streams (used by tests and the fuzzer); names are used in errors.
[[nodiscard]] Result<Recording> readWayEegGal(std::istream& data, std::string_view dataName,
                                              std::istream& events, std::string_view eventsName);

/// The events file belonging to a data file: "…_data.csv" → "…_events.csv".
[[nodiscard]] std::filesystem::path wayEegGalEventsPath(const std::filesystem::path& dataCsv);

/// True when the file name has the Kaggle data layout "*_data.csv".
[[nodiscard]] bool isWayEegGalDataFile(const std::filesystem::path& path);

} // namespace neurohand::engine::data
