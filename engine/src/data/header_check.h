// SPDX-License-Identifier: GPL-3.0-or-later
// Our own structural checks of EDF/BDF, GDF and XDF files before a third-party library sees
// them: truncated or inconsistent headers get an error with the byte offset, and the libraries
// only ever parse files whose sizes add up.
#pragma once

#include "neurohand/engine/error.h"

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

namespace neurohand::engine::data::detail {

/// What the first bytes say the file is.
enum class Magic { Edf, Bdf, Gdf, Xdf, Other };

[[nodiscard]] Magic sniff(std::string_view head) noexcept;

/// Checks an EDF/EDF+/BDF header. `header` holds at least the first 256 bytes of the file (more
/// when available: the whole header), `fileSize` the real size. Returns the format name
/// ("EDF", "EDF+", "BDF", "BDF+"). `name` is used in errors.
[[nodiscard]] Result<std::string> checkEdfHeader(std::string_view header, std::uint64_t fileSize,
                                                 const std::string& name);

/// For EDF+/BDF+ files: every record's annotation slot must end in a 0 byte (the EDF+ rule that
/// unused annotation bytes are 0). BioSig runs strlen() over these slots, so an unterminated one
/// would make it read past its buffer. `header` as for checkEdfHeader (already checked by it).
[[nodiscard]] Result<void> checkEdfAnnotations(std::string_view header,
                                               const std::filesystem::path& path,
                                               const std::string& name);

/// Checks a GDF 1.x / 2.x header the same way; returns "GDF 1.25", "GDF 2.10", …
[[nodiscard]] Result<std::string> checkGdfHeader(std::string_view header, std::uint64_t fileSize,
                                                 const std::string& name);

/// Checks a BrainVision header (.vhdr text in `header`, in folder `dir`): binary data file and
/// marker file present, channel count, sampling interval, binary format and a data size that is
/// a whole number of samples.
[[nodiscard]] Result<void> checkBrainVision(std::string_view header,
                                            const std::filesystem::path& dir,
                                            const std::string& name);

/// One XDF stream as stored (no clock-offset correction).
struct XdfStream {
    std::uint32_t id = 0;
    std::string name;
    std::string type;
    std::string format; ///< channel_format: float32, double64, int8..int64, string
    std::uint64_t channels = 0;
    std::uint64_t valueBytes = 0;    ///< 0 for string streams
    double nominalRateHz = 0.0;      ///< 0 = irregular (marker streams)
    std::vector<std::string> labels; ///< from desc/channels/channel/label (may be empty)
    std::vector<std::string> units;
    std::vector<double> timestamps;   ///< seconds, one per sample (omitted ones deduced)
    std::vector<float> values;        ///< numeric streams: sample-major, channels per sample
    std::vector<std::string> strings; ///< string streams: sample-major
};

/// Parses an XDF file (`file` = all of it): every chunk length, every stream header, footer and
/// file header as well-formed XML (pugixml), every sample against its stream's channel count
/// and format. Errors name the byte offset.
[[nodiscard]] Result<std::vector<XdfStream>> parseXdf(std::string_view file,
                                                      const std::string& name);

} // namespace neurohand::engine::data::detail
