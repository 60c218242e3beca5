// SPDX-License-Identifier: GPL-3.0-or-later
#include "data/header_check.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <pugixml.hpp>
#include <vector>

namespace neurohand::engine::data::detail {

namespace {

constexpr std::size_t kFixedHeader = 256;
constexpr long long kMaxSignals = 4096;

std::string at(const std::string& name, std::uint64_t offset) {
    return name + ": byte " + std::to_string(offset) + ": ";
}

std::string_view field(std::string_view h, std::size_t offset, std::size_t length) {
    std::string_view f = h.substr(offset, length);
    while (!f.empty() && (f.front() == ' ' || f.front() == '\0')) {
        f.remove_prefix(1);
    }
    while (!f.empty() && (f.back() == ' ' || f.back() == '\0')) {
        f.remove_suffix(1);
    }
    return f;
}

bool parseInt(std::string_view f, long long& out) {
    if (!f.empty() && f.front() == '+') {
        f.remove_prefix(1);
    }
    const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), out);
    return !f.empty() && ec == std::errc() && p == f.data() + f.size();
}

bool parseDouble(std::string_view f, double& out) {
    if (!f.empty() && f.front() == '+') {
        f.remove_prefix(1);
    }
    const auto [p, ec] = std::from_chars(f.data(), f.data() + f.size(), out);
    return !f.empty() && ec == std::errc() && p == f.data() + f.size() && std::isfinite(out);
}

std::string printable(std::string_view f) {
    std::string s;
    for (const char c : f.substr(0, 24)) {
        s.push_back(c >= 32 && c < 127 ? c : '?');
    }
    return s;
}

template <class T>
T readLe(std::string_view h, std::size_t offset) {
    T v{};
    std::memcpy(&v, h.data() + offset, sizeof(T));
    return v; // x86-64 and aarch64 (the targets) are little-endian, as GDF and XDF are
}

std::uint64_t gdfTypeBytes(std::uint32_t type) {
    switch (type) {
    case 0:
    case 1:
    case 2:
        return 1;
    case 3:
    case 4:
        return 2;
    case 5:
    case 6:
    case 16:
        return 4;
    case 7:
    case 8:
    case 17:
        return 8;
    case 18:
        return 16;
    default:
        return 0; // bit-packed or unknown: BioSig decides
    }
}

/// GDF 2 "header 3": tag (1 byte), length (3 bytes), value, repeated, ended by tag 0. BioSig
/// trusts the lengths and the strings inside, so check them first.
Result<void> checkGdfHeader3(std::string_view h, std::uint64_t start, std::uint64_t end,
                             const std::string& name) {
    if (h.size() < end) {
        return fail(ErrorCode::InvalidInput, at(name, h.size()) + "truncated GDF header 3");
    }
    std::uint64_t pos = start;
    while (pos < end) {
        const auto tag = static_cast<unsigned char>(h[pos]);
        if (tag == 0) {
            return {};
        }
        if (end - pos < 4) {
            return fail(ErrorCode::InvalidInput, at(name, pos) + "GDF header 3 tag " +
                                                     std::to_string(tag) + " without a length");
        }
        const std::uint64_t len = readLe<std::uint32_t>(h, pos) >> 8U;
        const std::uint64_t value = pos + 4;
        if (len > end - value) {
            return fail(ErrorCode::InvalidInput,
                        at(name, pos) + "GDF header 3 tag " + std::to_string(tag) + " length " +
                            std::to_string(len) + " runs past the header end at byte " +
                            std::to_string(end));
        }
        const std::string_view v = h.substr(value, len);
        bool ok = true;
        switch (tag) {
        case 1: { // event descriptions: NUL-terminated strings after one byte, ended by ""
            std::size_t k = 1;
            ok = false;
            while (k < v.size()) {
                if (v[k] == '\0') {
                    ok = true;
                    break;
                }
                const auto nul = v.find('\0', k);
                if (nul == std::string_view::npos) {
                    break;
                }
                k = nul + 1;
            }
            break;
        }
        case 3: // manufacturer: four NUL-terminated strings
            ok = std::count(v.begin(), v.end(), '\0') >= 4 && len <= 128;
            break;
        case 5: // IP address
            ok = len <= 16;
            break;
        case 2: // BCI2000 text
        case 4: // sensor orientation (ignored by BioSig)
        case 6: // technician
        case 7: // institution
            break;
        default:
            ok = false;
            break;
        }
        if (!ok) {
            return fail(ErrorCode::InvalidInput, at(name, pos) + "GDF header 3 tag " +
                                                     std::to_string(tag) +
                                                     " is malformed or not supported");
        }
        pos = value + len;
    }
    return fail(ErrorCode::InvalidInput,
                at(name, end) + "GDF header 3 has no end tag before the header end");
}

} // namespace

Magic sniff(std::string_view head) noexcept {
    if (head.starts_with("0       ")) {
        return Magic::Edf;
    }
    if (head.size() >= 8 && head.substr(0, 8) == std::string_view("\xff"
                                                                  "BIOSEMI",
                                                                  8)) {
        return Magic::Bdf;
    }
    if (head.starts_with("GDF ")) {
        return Magic::Gdf;
    }
    if (head.starts_with("XDF:")) {
        return Magic::Xdf;
    }
    return Magic::Other;
}

Result<std::string> checkEdfHeader(std::string_view h, std::uint64_t fileSize,
                                   const std::string& name) {
    const bool bdf = sniff(h) == Magic::Bdf;
    if (fileSize < kFixedHeader || h.size() < kFixedHeader) {
        return fail(ErrorCode::InvalidInput,
                    at(name, fileSize) + "truncated header: the file has " +
                        std::to_string(fileSize) + " bytes, an EDF/BDF header needs at least 256");
    }
    long long ns = 0;
    if (!parseInt(field(h, 252, 4), ns) || ns < 1 || ns > kMaxSignals) {
        return fail(ErrorCode::InvalidInput, at(name, 252) + "number of signals '" +
                                                 printable(field(h, 252, 4)) +
                                                 "' is not an integer in 1..4096");
    }
    long long headerBytes = 0;
    const long long expectedHeader = 256 * (ns + 1);
    if (!parseInt(field(h, 184, 8), headerBytes) || headerBytes != expectedHeader) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 184) + "header size '" + printable(field(h, 184, 8)) +
                        "' inconsistent with " + std::to_string(ns) + " signals (expected " +
                        std::to_string(expectedHeader) + ")");
    }
    if (fileSize < static_cast<std::uint64_t>(headerBytes) ||
        h.size() < static_cast<std::size_t>(headerBytes)) {
        return fail(ErrorCode::InvalidInput,
                    at(name, fileSize) + "truncated header: the file ends at byte " +
                        std::to_string(fileSize) + ", the header declares " +
                        std::to_string(headerBytes) + " bytes");
    }
    long long records = 0;
    if (!parseInt(field(h, 236, 8), records) || records < -1) {
        return fail(ErrorCode::InvalidInput, at(name, 236) + "number of data records '" +
                                                 printable(field(h, 236, 8)) +
                                                 "' is not an integer >= -1");
    }
    double recordSec = 0.0;
    if (!parseDouble(field(h, 244, 8), recordSec) || recordSec < 0.0) {
        return fail(ErrorCode::InvalidInput, at(name, 244) + "record duration '" +
                                                 printable(field(h, 244, 8)) +
                                                 "' is not a number >= 0");
    }
    const std::string_view reserved = field(h, 192, 44);
    const bool plus = reserved.starts_with("EDF+") || reserved.starts_with("BDF+");
    if (plus) {
        // EDF+ (spec section 2.1.3) fixes the subfields of the patient and recording fields;
        // BioSig splits them without checking and crashes on a missing one (found by fuzzing).
        const auto words = [](std::string_view text) {
            std::vector<std::string_view> out;
            std::size_t i = 0;
            while (i < text.size()) {
                while (i < text.size() && (text[i] == ' ' || text[i] == '\0')) {
                    ++i;
                }
                const std::size_t from = i;
                while (i < text.size() && text[i] != ' ' && text[i] != '\0') {
                    ++i;
                }
                if (i > from) {
                    out.push_back(text.substr(from, i - from));
                }
            }
            return out;
        };
        // A date subfield is "X" (unknown) or dd-MMM-yyyy.
        const auto isDate = [](std::string_view d) {
            if (d == "X") {
                return true;
            }
            const auto digit = [&](std::size_t k) { return d[k] >= '0' && d[k] <= '9'; };
            const auto upper = [&](std::size_t k) { return d[k] >= 'A' && d[k] <= 'Z'; };
            return d.size() == 11 && digit(0) && digit(1) && d[2] == '-' && upper(3) && upper(4) &&
                   upper(5) && d[6] == '-' && digit(7) && digit(8) && digit(9) && digit(10);
        };
        const auto patient = words(field(h, 8, 80));
        if (patient.size() < 4 || !isDate(patient[2])) {
            return fail(ErrorCode::InvalidInput,
                        at(name, 8) + "EDF+ patient field '" + printable(field(h, 8, 80)) +
                            "' is not '<code> <sex> <dd-MMM-yyyy or X> <name>'");
        }
        const auto recording = words(field(h, 88, 80));
        if (recording.size() < 5 || recording[0] != "Startdate" || !isDate(recording[1])) {
            return fail(ErrorCode::InvalidInput,
                        at(name, 88) + "EDF+ recording field '" + printable(field(h, 88, 80)) +
                            "' is not 'Startdate <dd-MMM-yyyy or X> <admin> <technician> "
                            "<equipment>'");
        }
    }
    const auto base = static_cast<std::size_t>(kFixedHeader);
    const auto n = static_cast<std::size_t>(ns);
    long long samplesPerRecord = 0;
    bool anyData = false;
    for (std::size_t i = 0; i < n; ++i) {
        const std::string_view label = field(h, base + 16 * i, 16);
        const bool annotation =
            label == "EDF Annotations" || label == "BDF Annotations" || label == "Status";
        const std::size_t sprOffset = base + n * 216 + 8 * i;
        long long spr = 0;
        if (!parseInt(field(h, sprOffset, 8), spr) || spr < 0 || spr > 100000000) {
            return fail(ErrorCode::InvalidInput,
                        at(name, sprOffset) + "samples per record of signal " +
                            std::to_string(i + 1) + " '" + printable(label) + "' is '" +
                            printable(field(h, sprOffset, 8)) + "', not an integer >= 0");
        }
        const std::size_t digMinOffset = base + n * 120 + 8 * i;
        const std::size_t digMaxOffset = base + n * 128 + 8 * i;
        const std::size_t physMinOffset = base + n * 104 + 8 * i;
        const std::size_t physMaxOffset = base + n * 112 + 8 * i;
        double digMin = 0;
        double digMax = 0;
        double physMin = 0;
        double physMax = 0;
        if (!parseDouble(field(h, digMinOffset, 8), digMin) ||
            !parseDouble(field(h, digMaxOffset, 8), digMax) || digMin >= digMax) {
            return fail(ErrorCode::InvalidInput,
                        at(name, digMinOffset) + "digital minimum/maximum of signal " +
                            std::to_string(i + 1) + " '" + printable(label) +
                            "' are not numbers with minimum < maximum");
        }
        if (!parseDouble(field(h, physMinOffset, 8), physMin) ||
            !parseDouble(field(h, physMaxOffset, 8), physMax) || physMin == physMax) {
            return fail(ErrorCode::InvalidInput,
                        at(name, physMinOffset) + "physical minimum/maximum of signal " +
                            std::to_string(i + 1) + " '" + printable(label) +
                            "' are not two different numbers");
        }
        samplesPerRecord += spr;
        if (!annotation && spr > 0) {
            anyData = true;
        }
    }
    if (!anyData) {
        return fail(ErrorCode::InvalidInput,
                    at(name, base + n * 216) + "no signal has samples (sample rate 0)");
    }
    if (recordSec <= 0.0) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 244) + "record duration 0 gives a sample rate of 0");
    }
    const long long bytesPerRecord = samplesPerRecord * (bdf ? 3 : 2);
    const std::uint64_t dataBytes = fileSize - static_cast<std::uint64_t>(headerBytes);
    if (records == -1) {
        return std::string(bdf ? "BDF" : "EDF") + (plus ? "+" : "");
    }
    const auto needed =
        static_cast<std::uint64_t>(records) * static_cast<std::uint64_t>(bytesPerRecord);
    if (records == 0) {
        return fail(ErrorCode::InvalidInput, at(name, 236) + "the header declares 0 data records");
    }
    if (dataBytes < needed) {
        return fail(ErrorCode::InvalidInput,
                    at(name, fileSize) + "truncated data: the header declares " +
                        std::to_string(records) + " records of " + std::to_string(bytesPerRecord) +
                        " bytes (file size " +
                        std::to_string(headerBytes + static_cast<long long>(needed)) +
                        "), the file has " + std::to_string(fileSize) + " bytes");
    }
    return std::string(bdf ? "BDF" : "EDF") + (plus ? "+" : "");
}

Result<void> checkEdfAnnotations(std::string_view h, const std::filesystem::path& path,
                                 const std::string& name) {
    const bool bdf = sniff(h) == Magic::Bdf;
    long long ns = 0;
    long long headerBytes = 0;
    long long records = 0;
    if (!parseInt(field(h, 252, 4), ns) || !parseInt(field(h, 184, 8), headerBytes) ||
        !parseInt(field(h, 236, 8), records) || ns < 1 || ns > kMaxSignals) {
        return fail(ErrorCode::InvalidInput, name + ": EDF header not checked");
    }
    const auto n = static_cast<std::size_t>(ns);
    const std::uint64_t bytesPerSample = bdf ? 3 : 2;
    std::uint64_t recordBytes = 0;
    std::vector<std::pair<std::uint64_t, std::uint64_t>> slots; // offset in record, length
    for (std::size_t i = 0; i < n; ++i) {
        long long spr = 0;
        parseInt(field(h, kFixedHeader + n * 216 + 8 * i, 8), spr);
        const std::string_view label = field(h, kFixedHeader + 16 * i, 16);
        const auto bytes = static_cast<std::uint64_t>(std::max(spr, 0LL)) * bytesPerSample;
        if ((label == "EDF Annotations" || label == "BDF Annotations") && bytes > 0) {
            slots.emplace_back(recordBytes, bytes);
        }
        recordBytes += bytes;
    }
    if (slots.empty() || records <= 0) {
        return {};
    }
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return fail(ErrorCode::Io, name + ": cannot open");
    }
    for (long long r = 0; r < records; ++r) {
        for (const auto& [offset, length] : slots) {
            const std::uint64_t last = static_cast<std::uint64_t>(headerBytes) +
                                       static_cast<std::uint64_t>(r) * recordBytes + offset +
                                       length - 1;
            in.seekg(static_cast<std::streamoff>(last));
            char c = 1;
            if (!in.get(c) || c != '\0') {
                return fail(ErrorCode::InvalidInput,
                            at(name, last) + "EDF+ annotations of data record " +
                                std::to_string(r + 1) + " do not end in a 0 byte");
            }
        }
    }
    return {};
}

Result<std::string> checkGdfHeader(std::string_view h, std::uint64_t fileSize,
                                   const std::string& name) {
    if (fileSize < kFixedHeader || h.size() < kFixedHeader) {
        return fail(ErrorCode::InvalidInput,
                    at(name, fileSize) + "truncated header: the file has " +
                        std::to_string(fileSize) + " bytes, a GDF header needs at least 256");
    }
    double version = 0.0;
    const std::string_view versionText = field(h, 4, 4);
    if (!parseDouble(versionText, version) || version < 1.0 || version >= 4.0) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 4) + "GDF version '" + printable(versionText) + "' not understood");
    }
    std::uint64_t headerBytes = 0;
    std::uint64_t ns = 0;
    if (version >= 2.0) {
        headerBytes = 256ULL * readLe<std::uint16_t>(h, 184);
        ns = readLe<std::uint16_t>(h, 252);
    } else {
        const auto len = readLe<std::int64_t>(h, 184);
        headerBytes = len < 0 ? 0 : static_cast<std::uint64_t>(len);
        ns = readLe<std::uint32_t>(h, 252);
    }
    if (ns < 1 || ns > kMaxSignals) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 252) + "number of signals " + std::to_string(ns) + " not in 1..4096");
    }
    if (headerBytes < 256 * (ns + 1)) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 184) + "header length " + std::to_string(headerBytes) +
                        " bytes is too short for " + std::to_string(ns) + " signals (needs " +
                        std::to_string(256 * (ns + 1)) + ")");
    }
    if (fileSize < headerBytes || h.size() < 256 * (ns + 1)) {
        return fail(ErrorCode::InvalidInput,
                    at(name, fileSize) + "truncated header: the file ends at byte " +
                        std::to_string(fileSize) + ", the header declares " +
                        std::to_string(headerBytes) + " bytes");
    }
    if (version >= 2.10 && headerBytes > 256 * (ns + 1)) {
        if (auto tlv = checkGdfHeader3(h, 256 * (ns + 1), headerBytes, name); !tlv) {
            return std::unexpected(tlv.error());
        }
    }
    const auto records = readLe<std::int64_t>(h, 236);
    // Record duration: a rational uint32 pair up to GDF 2.20, a float64 from 2.21 on.
    if (version >= 2.205) {
        const auto seconds = readLe<double>(h, 244);
        if (!(std::isfinite(seconds) && seconds > 0.0)) {
            return fail(ErrorCode::InvalidInput, at(name, 244) + "record duration " +
                                                     std::to_string(seconds) +
                                                     " s gives a sample rate of 0 or infinity");
        }
    } else {
        const auto num = readLe<std::uint32_t>(h, 244);
        const auto den = readLe<std::uint32_t>(h, 248);
        if (num == 0 || den == 0) {
            return fail(ErrorCode::InvalidInput,
                        at(name, 244) + "record duration " + std::to_string(num) + "/" +
                            std::to_string(den) + " s gives a sample rate of 0 or infinity");
        }
    }
    std::uint64_t bytesPerRecord = 0;
    const bool sized = true;
    bool anyData = false;
    for (std::uint64_t i = 0; i < ns; ++i) {
        const std::size_t sprOffset = 256 + ns * 216 + 4 * i;
        const std::size_t typeOffset = 256 + ns * 220 + 4 * i;
        const auto spr = readLe<std::uint32_t>(h, sprOffset);
        const auto type = readLe<std::uint32_t>(h, typeOffset);
        const std::uint64_t bytes = gdfTypeBytes(type);
        if (bytes == 0) {
            // Bit-packed and exotic types are not used by EEG writers; BioSig indexes a table
            // with this value, so an unknown one must not reach it.
            return fail(ErrorCode::InvalidInput, at(name, typeOffset) + "data type " +
                                                     std::to_string(type) + " of signal " +
                                                     std::to_string(i + 1) + " is not supported");
        }
        bytesPerRecord += static_cast<std::uint64_t>(spr) * bytes;
        anyData = anyData || spr > 0;
    }
    if (!anyData) {
        return fail(ErrorCode::InvalidInput,
                    at(name, 256 + ns * 216) + "no signal has samples (sample rate 0)");
    }
    if (records < -1) {
        return fail(ErrorCode::InvalidInput, at(name, 236) + "number of records " +
                                                 std::to_string(records) + " is negative");
    }
    if (records > 0 && sized) {
        const std::uint64_t dataBytes = fileSize - headerBytes;
        const std::uint64_t needed = static_cast<std::uint64_t>(records) * bytesPerRecord;
        if (bytesPerRecord > 0 &&
            (dataBytes / bytesPerRecord < static_cast<std::uint64_t>(records))) {
            return fail(ErrorCode::InvalidInput,
                        at(name, fileSize) + "truncated data: the header declares " +
                            std::to_string(records) + " records of " +
                            std::to_string(bytesPerRecord) + " bytes (needs " +
                            std::to_string(headerBytes + needed) + " bytes), the file has " +
                            std::to_string(fileSize));
        }
    }
    if (records == 0) {
        return fail(ErrorCode::InvalidInput, at(name, 236) + "the header declares 0 data records");
    }
    char text[16];
    std::snprintf(text, sizeof text, "GDF %.2f", version);
    return std::string(text);
}

Result<std::vector<XdfStream>> parseXdf(std::string_view f, const std::string& name) {
    if (!f.starts_with("XDF:")) {
        return fail(ErrorCode::InvalidInput, at(name, 0) + "not an XDF file");
    }
    std::vector<XdfStream> streams;
    std::map<std::uint32_t, std::size_t> index;
    bool sawHeader = false;
    std::size_t p = 4;
    const auto readVarLen = [&](std::size_t& q, std::size_t end, std::uint64_t& value) -> bool {
        if (q >= end) {
            return false;
        }
        const auto width = static_cast<unsigned char>(f[q]);
        if (width != 1 && width != 4 && width != 8) {
            return false;
        }
        if (q + 1 + width > end) {
            return false;
        }
        value = 0;
        for (unsigned k = 0; k < width; ++k) {
            value |= static_cast<std::uint64_t>(static_cast<unsigned char>(f[q + 1 + k]))
                     << (8 * k);
        }
        q += 1 + width;
        return true;
    };
    const auto parseXml = [&](pugi::xml_document& doc, std::size_t from, std::size_t to,
                              const char* what) -> Result<void> {
        const pugi::xml_parse_result parsed = doc.load_buffer(f.data() + from, to - from);
        if (!parsed) {
            return fail(ErrorCode::InvalidInput,
                        at(name, from + static_cast<std::size_t>(parsed.offset)) + "XDF " + what +
                            " XML: " + parsed.description());
        }
        return {};
    };
    while (p < f.size()) {
        const std::size_t chunkStart = p;
        std::uint64_t length = 0;
        if (!readVarLen(p, f.size(), length) || length < 2 || length > f.size() - p) {
            return fail(ErrorCode::InvalidInput,
                        at(name, chunkStart) + "bad or truncated XDF chunk length");
        }
        const auto tag = readLe<std::uint16_t>(f, p);
        const std::size_t body = p + 2;
        const std::size_t end = p + static_cast<std::size_t>(length);
        if (tag < 1 || tag > 6) {
            return fail(ErrorCode::InvalidInput,
                        at(name, p) + "unknown XDF chunk tag " + std::to_string(tag));
        }
        if (tag == 1) {
            pugi::xml_document doc;
            if (auto ok = parseXml(doc, body, end, "file header"); !ok) {
                return std::unexpected(ok.error());
            }
            sawHeader = true;
            p = end;
            continue;
        }
        if (end - body < 4) {
            return fail(ErrorCode::InvalidInput, at(name, body) + "XDF chunk without stream id");
        }
        const auto id = readLe<std::uint32_t>(f, body);
        if (tag == 2) {
            pugi::xml_document doc;
            if (auto ok = parseXml(doc, body + 4, end, "stream header"); !ok) {
                return std::unexpected(ok.error());
            }
            const pugi::xml_node info = doc.child("info");
            const auto text = [&](const char* key) -> std::string_view {
                return field(info.child(key).text().get(), 0, std::string_view::npos);
            };
            long long channels = 0;
            if (!parseInt(text("channel_count"), channels) || channels < 1 || channels > 100000) {
                return fail(ErrorCode::InvalidInput,
                            at(name, body) + "XDF stream header without a channel_count in "
                                             "1..100000");
            }
            double nominalRate = 0.0;
            if (!parseDouble(text("nominal_srate"), nominalRate) || nominalRate < 0.0 ||
                nominalRate > 1e7) {
                return fail(ErrorCode::InvalidInput,
                            at(name, body) + "XDF stream header without a nominal_srate in "
                                             "0..1e7 Hz");
            }
            XdfStream st;
            st.id = id;
            st.name = std::string(text("name"));
            st.type = std::string(text("type"));
            st.format = std::string(text("channel_format"));
            st.channels = static_cast<std::uint64_t>(channels);
            st.nominalRateHz = nominalRate;
            if (st.format == "float32" || st.format == "int32") {
                st.valueBytes = 4;
            } else if (st.format == "double64" || st.format == "int64") {
                st.valueBytes = 8;
            } else if (st.format == "int16") {
                st.valueBytes = 2;
            } else if (st.format == "int8") {
                st.valueBytes = 1;
            } else if (st.format != "string") {
                return fail(ErrorCode::InvalidInput, at(name, body) + "XDF channel_format '" +
                                                         printable(st.format) + "' unknown");
            }
            for (const pugi::xml_node ch :
                 info.child("desc").child("channels").children("channel")) {
                st.labels.emplace_back(
                    field(ch.child("label").text().get(), 0, std::string_view::npos));
                st.units.emplace_back(
                    field(ch.child("unit").text().get(), 0, std::string_view::npos));
            }
            if (index.contains(id)) {
                return fail(ErrorCode::InvalidInput, at(name, body) + "XDF stream " +
                                                         std::to_string(id) + " declared twice");
            }
            index[id] = streams.size();
            streams.push_back(std::move(st));
        } else if (tag == 3) {
            const auto it = index.find(id);
            if (it == index.end()) {
                return fail(ErrorCode::InvalidInput, at(name, body) + "XDF samples for stream " +
                                                         std::to_string(id) + " before its header");
            }
            XdfStream& st = streams[it->second];
            std::size_t q = body + 4;
            std::uint64_t count = 0;
            if (!readVarLen(q, end, count)) {
                return fail(ErrorCode::InvalidInput, at(name, q) + "bad XDF sample count");
            }
            for (std::uint64_t s = 0; s < count; ++s) {
                if (q >= end) {
                    return fail(ErrorCode::InvalidInput,
                                at(name, q) + "XDF samples chunk ends after " + std::to_string(s) +
                                    " of " + std::to_string(count) + " samples");
                }
                const auto stampBytes = static_cast<unsigned char>(f[q]);
                if ((stampBytes != 0 && stampBytes != 8) || end - q < 1U + stampBytes) {
                    return fail(ErrorCode::InvalidInput, at(name, q) + "bad XDF timestamp");
                }
                double stamp = 0.0;
                if (stampBytes == 8) {
                    stamp = readLe<double>(f, q + 1);
                } else if (!st.timestamps.empty()) {
                    stamp = st.timestamps.back() +
                            (st.nominalRateHz > 0.0 ? 1.0 / st.nominalRateHz : 0.0);
                }
                st.timestamps.push_back(stamp);
                q += 1 + stampBytes;
                if (st.valueBytes > 0) {
                    const std::uint64_t need = st.channels * st.valueBytes;
                    if (q > end || end - q < need) {
                        return fail(ErrorCode::InvalidInput, at(name, q) + "XDF sample " +
                                                                 std::to_string(s) +
                                                                 " runs past the end of its chunk");
                    }
                    for (std::uint64_t c = 0; c < st.channels; ++c) {
                        const std::size_t o = q + static_cast<std::size_t>(c * st.valueBytes);
                        float v = 0.0F;
                        if (st.format == "float32") {
                            v = readLe<float>(f, o);
                        } else if (st.format == "double64") {
                            v = static_cast<float>(readLe<double>(f, o));
                        } else if (st.format == "int32") {
                            v = static_cast<float>(readLe<std::int32_t>(f, o));
                        } else if (st.format == "int64") {
                            v = static_cast<float>(readLe<std::int64_t>(f, o));
                        } else if (st.format == "int16") {
                            v = static_cast<float>(readLe<std::int16_t>(f, o));
                        } else {
                            v = static_cast<float>(readLe<std::int8_t>(f, o));
                        }
                        st.values.push_back(v);
                    }
                    q += static_cast<std::size_t>(need);
                } else {
                    for (std::uint64_t c = 0; c < st.channels; ++c) {
                        std::uint64_t len = 0;
                        if (!readVarLen(q, end, len) || len > end - q) {
                            return fail(ErrorCode::InvalidInput,
                                        at(name, q) + "bad XDF string sample");
                        }
                        st.strings.emplace_back(f.substr(q, static_cast<std::size_t>(len)));
                        q += static_cast<std::size_t>(len);
                    }
                }
            }
            if (q != end) {
                return fail(ErrorCode::InvalidInput, at(name, q) + "XDF samples chunk has " +
                                                         std::to_string(end - q) +
                                                         " bytes after its last sample");
            }
        } else if (tag == 6) {
            pugi::xml_document doc;
            if (auto ok = parseXml(doc, body + 4, end, "stream footer"); !ok) {
                return std::unexpected(ok.error());
            }
        }
        // tag 4 (clock offsets) and 5 (boundary) carry no samples: recordings made on one
        // machine need no clock correction.
        p = end;
    }
    if (!sawHeader) {
        return fail(ErrorCode::InvalidInput, at(name, 4) + "XDF file header chunk missing");
    }
    if (streams.empty()) {
        return fail(ErrorCode::InvalidInput, at(name, 4) + "XDF file has no stream");
    }
    return streams;
}

Result<void> checkBrainVision(std::string_view header, const std::filesystem::path& dir,
                              const std::string& name) {
    std::map<std::string, std::string> common;
    std::map<std::string, std::string> binary;
    std::map<std::string, std::string>* section = nullptr;
    std::size_t lineNo = 0;
    std::size_t start = 0;
    while (start < header.size()) {
        const std::size_t end = std::min(header.find('\n', start), header.size());
        std::string_view line = header.substr(start, end - start);
        start = end + 1;
        ++lineNo;
        if (!line.empty() && line.back() == '\r') {
            line.remove_suffix(1);
        }
        if (line.starts_with("[")) {
            section = line.starts_with("[Common Infos]")   ? &common
                      : line.starts_with("[Binary Infos]") ? &binary
                                                           : nullptr;
            continue;
        }
        const auto eq = line.find('=');
        if (section != nullptr && eq != std::string_view::npos && !line.starts_with(";")) {
            (*section)[std::string(field(line, 0, eq))] =
                std::string(field(line, eq + 1, std::string_view::npos));
        }
    }
    const auto get = [](const std::map<std::string, std::string>& m, const char* key) {
        const auto it = m.find(key);
        return it == m.end() ? std::string() : it->second;
    };
    const std::string dataFile = get(common, "DataFile");
    if (dataFile.empty()) {
        return fail(ErrorCode::InvalidInput, name + ": BrainVision header without DataFile=");
    }
    if (get(common, "DataFormat") != "BINARY") {
        return fail(ErrorCode::InvalidInput, name + ": BrainVision DataFormat '" +
                                                 printable(get(common, "DataFormat")) +
                                                 "' not supported (only BINARY)");
    }
    long long channels = 0;
    if (!parseInt(get(common, "NumberOfChannels"), channels) || channels < 1 ||
        channels > kMaxSignals) {
        return fail(ErrorCode::InvalidInput,
                    name + ": BrainVision NumberOfChannels missing or not in 1..4096");
    }
    double intervalUs = 0.0;
    if (!parseDouble(get(common, "SamplingInterval"), intervalUs) || intervalUs <= 0.0) {
        return fail(ErrorCode::InvalidInput,
                    name + ": BrainVision SamplingInterval missing or 0 (sample rate 0)");
    }
    const std::string format = get(binary, "BinaryFormat");
    std::uint64_t bytes = 0;
    if (format == "INT_16" || format == "UINT_16") {
        bytes = 2;
    } else if (format == "INT_32" || format == "IEEE_FLOAT_32") {
        bytes = 4;
    } else {
        return fail(ErrorCode::InvalidInput,
                    name + ": BrainVision BinaryFormat '" + printable(format) + "' not supported");
    }
    const auto resolve = [&](const std::string& file) {
        const std::filesystem::path p(file);
        return p.is_absolute() ? p : dir / p;
    };
    std::error_code ec;
    const auto dataPath = resolve(dataFile);
    const auto dataSize = std::filesystem::file_size(dataPath, ec);
    if (ec || !std::filesystem::is_regular_file(dataPath, ec)) {
        return fail(ErrorCode::InvalidInput,
                    name + ": BrainVision data file " + dataPath.string() + " is missing");
    }
    const std::uint64_t frame = static_cast<std::uint64_t>(channels) * bytes;
    if (dataSize == 0 || dataSize % frame != 0) {
        return fail(ErrorCode::InvalidInput, dataPath.string() + ": byte " +
                                                 std::to_string(dataSize) +
                                                 ": size is not a "
                                                 "whole number of " +
                                                 std::to_string(channels) + "-channel samples");
    }
    const std::string marker = get(common, "MarkerFile");
    if (!marker.empty() && !std::filesystem::is_regular_file(resolve(marker), ec)) {
        return fail(ErrorCode::InvalidInput,
                    name + ": BrainVision marker file " + resolve(marker).string() + " is missing");
    }
    return {};
}

} // namespace neurohand::engine::data::detail
