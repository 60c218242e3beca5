// SPDX-License-Identifier: GPL-3.0-or-later
// Bad input: every case gives a clear InvalidInput/Io error, never a crash. The EDF files are
// built here byte by byte (EDF spec: 256-byte fixed header + 256 bytes per signal).
#include "neurohand/engine/data/reader.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <vector>

namespace neurohand::engine::data {
namespace {

std::string pad(const std::string& s, std::size_t n) {
    std::string out = s.substr(0, n);
    out.resize(n, ' ');
    return out;
}

/// A valid 2-signal EDF: `records` records of 1 s, 4 samples per record per signal.
std::string makeEdf(int records = 2, const std::string& duration = "1",
                    const std::string& spr = "4") {
    const int ns = 2;
    std::string h;
    h += pad("0", 8);
    h += pad("X X X X", 80);
    h += pad("Startdate X X X X", 80);
    h += "01.01.26";
    h += "00.00.00";
    h += pad(std::to_string(256 * (ns + 1)), 8);
    h += pad("", 44);
    h += pad(std::to_string(records), 8);
    h += pad(duration, 8);
    h += pad(std::to_string(ns), 4);
    const char* labels[] = {"C3", "C4"};
    for (const char* l : labels)
        h += pad(l, 16);
    for (int i = 0; i < ns; ++i)
        h += pad("AgAgCl", 80);
    for (int i = 0; i < ns; ++i)
        h += pad("uV", 8);
    for (int i = 0; i < ns; ++i)
        h += pad("-3276.8", 8);
    for (int i = 0; i < ns; ++i)
        h += pad("3276.7", 8);
    for (int i = 0; i < ns; ++i)
        h += pad("-32768", 8);
    for (int i = 0; i < ns; ++i)
        h += pad("32767", 8);
    for (int i = 0; i < ns; ++i)
        h += pad("", 80);
    for (int i = 0; i < ns; ++i)
        h += pad(spr, 8);
    for (int i = 0; i < ns; ++i)
        h += pad("", 32);
    const int n = std::max(0, std::atoi(spr.c_str()));
    for (int r = 0; r < records; ++r) {
        for (int s = 0; s < ns; ++s) {
            for (int k = 0; k < n; ++k) {
                const std::int16_t v = static_cast<std::int16_t>(100 * s + 10 * r + k);
                char b[2];
                std::memcpy(b, &v, 2);
                h.append(b, 2);
            }
        }
    }
    return h;
}

/// A minimal XDF file (LabRecorder layout): file header, one EEG stream of 2 float32 channels at
/// 250 Hz with `values` (sample-major), and its footer.
std::string makeXdf(const std::vector<float>& values) {
    const auto chunk = [](std::uint16_t tag, const std::string& body) {
        std::string c(1, '\x04');
        const auto len = static_cast<std::uint32_t>(body.size() + 2);
        c.append(reinterpret_cast<const char*>(&len), 4);
        c.append(reinterpret_cast<const char*>(&tag), 2);
        return c + body;
    };
    const std::uint32_t id = 1;
    const std::string sid(reinterpret_cast<const char*>(&id), 4);
    std::string x = "XDF:";
    x += chunk(1, "<?xml version=\"1.0\"?><info><version>1.0</version></info>");
    x += chunk(2, sid + "<?xml version=\"1.0\"?><info><name>t</name><type>EEG</type>"
                        "<channel_count>2</channel_count><nominal_srate>250</nominal_srate>"
                        "<channel_format>float32</channel_format></info>");
    std::string samples = sid;
    samples += '\x01';
    samples += static_cast<char>(values.size() / 2);
    for (std::size_t i = 0; i + 1 < values.size(); i += 2) {
        samples += '\x08';
        const double stamp = 10.0 + static_cast<double>(i / 2) / 250.0;
        samples.append(reinterpret_cast<const char*>(&stamp), 8);
        samples.append(reinterpret_cast<const char*>(&values[i]), 8);
    }
    x += chunk(3, samples);
    x += chunk(6, sid + "<?xml version=\"1.0\"?><info><first_timestamp>10</first_timestamp>"
                        "</info>");
    return x;
}

class BadFiles : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = std::filesystem::temp_directory_path() /
                (std::string("nh_bad_") +
                 ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::filesystem::path write(const std::string& name, const std::string& bytes) {
        const auto p = m_dir / name;
        std::ofstream(p, std::ios::binary) << bytes;
        return p;
    }
    std::filesystem::path m_dir;
};

TEST_F(BadFiles, ValidSyntheticEdfReads) {
    const auto rec = readRecording(write("ok.edf", makeEdf()));
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->channelCount(), 2);
    EXPECT_EQ(rec->sampleCount(), 8);
    EXPECT_DOUBLE_EQ(rec->sampleRateHz, 4.0);
    EXPECT_NEAR(rec->samplesUv(1, 5), 11.1F, 1e-3F); // digital 111 × 0.1 µV (record 1, k = 1)
}

TEST_F(BadFiles, TruncatedHeaderNamesTheByteOffset) {
    const auto rec = readRecording(write("t.edf", makeEdf().substr(0, 300)));
    ASSERT_FALSE(rec);
    EXPECT_EQ(rec.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(rec.error().detail.find("byte 300: truncated header"), std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, TruncatedDataIsReported) {
    const std::string full = makeEdf(3);
    const auto rec = readRecording(write("d.edf", full.substr(0, full.size() - 5)));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("truncated data"), std::string::npos) << rec.error().detail;
}

TEST_F(BadFiles, InconsistentHeaderSizeIsReported) {
    std::string e = makeEdf();
    e.replace(184, 8, pad("512", 8));
    const auto rec = readRecording(write("i.edf", e));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("byte 184: header size '512' inconsistent with 2 signals"),
              std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, SampleRateZeroIsReported) {
    auto rec = readRecording(write("z.edf", makeEdf(2, "0")));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("byte 244: record duration 0 gives a sample rate of 0"),
              std::string::npos)
        << rec.error().detail;
    rec = readRecording(write("s.edf", makeEdf(2, "1", "0")));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("sample rate 0"), std::string::npos) << rec.error().detail;
}

TEST_F(BadFiles, GarbageNumberOfSignals) {
    std::string e = makeEdf();
    e.replace(252, 4, "ab  ");
    const auto rec = readRecording(write("n.edf", e));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("byte 252: number of signals 'ab'"), std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, NotEegAtAll) {
    const auto rec = readRecording(write("notes.txt", "Shopping list: milk, eggs, bread\n"));
    ASSERT_FALSE(rec);
    EXPECT_EQ(rec.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(rec.error().detail.find("not an EEG file in a supported format"), std::string::npos)
        << rec.error().detail;
    const auto empty = readRecording(write("empty.edf", ""));
    ASSERT_FALSE(empty);
    EXPECT_NE(empty.error().detail.find("empty file"), std::string::npos);
}

TEST_F(BadFiles, MissingFileIsAnIoError) {
    const auto rec = readRecording(m_dir / "nope.edf");
    ASSERT_FALSE(rec);
    EXPECT_EQ(rec.error().code, ErrorCode::Io);
}

TEST_F(BadFiles, TruncatedXdfIsReportedWithOffset) {
    std::string x = "XDF:";
    x += '\x01';
    x += '\x05'; // length 5 = tag (2) + 3 bytes, but the file ends early
    x += '\x01';
    x += '\x00';
    x += "<i";
    const auto rec = readRecording(write("t.xdf", x));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("byte 4: bad or truncated XDF chunk length"),
              std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, CsvThatIsNotWayEegGal) {
    const auto rec = readRecording(write("table.csv", "a,b\n1,2\n"));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("_data.csv"), std::string::npos);
}

TEST_F(BadFiles, XdfWithNaNSampleNamesChannelAndSample) {
    const auto ok = readRecording(write("ok.xdf", makeXdf({1.0F, 2.0F, 3.0F, 4.0F, 5.0F, 6.0F})));
    ASSERT_TRUE(ok) << ok.error().message();
    EXPECT_EQ(ok->channelCount(), 2);
    EXPECT_EQ(ok->sampleCount(), 3);
    EXPECT_FLOAT_EQ(ok->samplesUv(1, 2), 6.0F);
    const auto rec = readRecording(
        write("nan.xdf",
              makeXdf({1.0F, 2.0F, 3.0F, std::numeric_limits<float>::quiet_NaN(), 5.0F, 6.0F})));
    ASSERT_FALSE(rec);
    EXPECT_EQ(rec.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(rec.error().detail.find("channel 'Ch2' sample 1 (t = 0.004000 s) is NaN"),
              std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, XdfWithBrokenStreamHeaderXml) {
    std::string x = makeXdf({1.0F, 2.0F});
    const auto at = x.find("<info><name>");
    x[at + 5] = '\x7f'; // "<info\x7f" is not well-formed
    const auto rec = readRecording(write("xml.xdf", x));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("XDF stream header XML"), std::string::npos)
        << rec.error().detail;
}

TEST_F(BadFiles, BrainVisionWithoutItsDataFile) {
    const auto rec = readRecording(
        write("x.vhdr", "Brain Vision Data Exchange Header File Version 1.0\r\n[Common Infos]\r\n"
                        "DataFile=x.eeg\r\nDataFormat=BINARY\r\nNumberOfChannels=2\r\n"
                        "SamplingInterval=4000\r\n[Binary Infos]\r\nBinaryFormat=INT_16\r\n"));
    ASSERT_FALSE(rec);
    EXPECT_NE(rec.error().detail.find("data file"), std::string::npos) << rec.error().detail;
    EXPECT_NE(rec.error().detail.find("is missing"), std::string::npos);
}

} // namespace
} // namespace neurohand::engine::data
