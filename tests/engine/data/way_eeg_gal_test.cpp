// SPDX-License-Identifier: GPL-3.0-or-later
// WAY-EEG-GAL Kaggle layout: files written here in exactly that layout (id + 32 channels, and
// id + 6 event columns), small enough to check by hand.
#include "neurohand/engine/data/reader.h"
#include "neurohand/engine/data/way_eeg_gal.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

namespace neurohand::engine::data {
namespace {

const char* const kChannels[] = {"Fp1", "Fp2", "F7",  "F3",  "Fz",  "F4",   "F8", "FC5",
                                 "FC1", "FC2", "FC6", "T7",  "C3",  "Cz",   "C4", "T8",
                                 "TP9", "CP5", "CP1", "CP2", "CP6", "TP10", "P7", "P3",
                                 "Pz",  "P4",  "P8",  "PO9", "O1",  "Oz",   "O2", "PO10"};

/// Writes subj1_series1_data.csv / _events.csv with `rows` samples: channel k of sample i is
/// i + k / 100; FirstDigitTouch is 1 on samples [touchFrom, touchTo).
void writeSeries(const std::filesystem::path& dir, int rows, int touchFrom, int touchTo,
                 bool withEvents = true) {
    std::ofstream data(dir / "subj1_series1_data.csv");
    data << "id";
    for (const char* c : kChannels) {
        data << ',' << c;
    }
    data << '\n';
    for (int i = 0; i < rows; ++i) {
        data << "subj1_series1_" << i;
        for (int k = 0; k < 32; ++k) {
            data << ',' << i + k / 100.0;
        }
        data << '\n';
    }
    if (!withEvents) {
        return;
    }
    std::ofstream events(dir / "subj1_series1_events.csv");
    events << "id,HandStart,FirstDigitTouch,BothStartLoadPhase,LiftOff,Replace,BothReleased\n";
    for (int i = 0; i < rows; ++i) {
        const int touch = i >= touchFrom && i < touchTo ? 1 : 0;
        events << "subj1_series1_" << i << ",0," << touch << ",0,0,0,0\r\n";
    }
}

class WayEegGalFiles : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir =
            std::filesystem::temp_directory_path() /
            ("nh_wayeeggal_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
             "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
        std::filesystem::remove_all(m_dir);
        std::filesystem::create_directories(m_dir);
    }
    void TearDown() override { std::filesystem::remove_all(m_dir); }
    std::filesystem::path m_dir;
};

TEST_F(WayEegGalFiles, ReadsChannelsSamplesAndEventRuns) {
    writeSeries(m_dir, 400, 100, 250);
    const auto rec = readRecording(m_dir / "subj1_series1_data.csv");
    ASSERT_TRUE(rec) << rec.error().message();
    EXPECT_EQ(rec->format, "WAY-EEG-GAL CSV");
    EXPECT_EQ(rec->channelCount(), 32);
    EXPECT_EQ(rec->channelLabels[2], "F7");
    EXPECT_EQ(rec->channelLabels[31], "PO10");
    EXPECT_EQ(rec->sampleRateHz, 500.0);
    EXPECT_EQ(rec->sampleCount(), 400);
    EXPECT_FLOAT_EQ(rec->samplesUv(5, 7), 7.05F);
    ASSERT_EQ(rec->events.size(), 1U);
    EXPECT_EQ(rec->events[0].label, "FirstDigitTouch");
    EXPECT_EQ(rec->events[0].code, 2);
    EXPECT_DOUBLE_EQ(rec->events[0].onsetSec, 0.2);
    EXPECT_DOUBLE_EQ(rec->events[0].durationSec, 0.3);
}

TEST_F(WayEegGalFiles, MissingEventsFileIsNamed) {
    writeSeries(m_dir, 10, 0, 0, false);
    const auto rec = readRecording(m_dir / "subj1_series1_data.csv");
    ASSERT_FALSE(rec);
    EXPECT_EQ(rec.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(rec.error().detail.find("subj1_series1_events.csv is missing"), std::string::npos)
        << rec.error().detail;
}

TEST(CsvRowReader, WrongColumnCountNamesFileAndLine) {
    std::istringstream in("id,a,b\nx_0,1,2\nx_1,1\n");
    CsvRowReader reader(in, "s_data.csv");
    ASSERT_TRUE(reader.readHeader());
    std::string id;
    std::vector<float> v;
    auto first = reader.next(id, v);
    ASSERT_TRUE(first && *first);
    EXPECT_EQ(id, "x_0");
    EXPECT_EQ(v, (std::vector<float>{1.0F, 2.0F}));
    const auto second = reader.next(id, v);
    ASSERT_FALSE(second);
    EXPECT_EQ(second.error().detail, "s_data.csv:3: row has 2 columns, header has 3");
}

TEST(CsvRowReader, NonNumbersAndNonFiniteValuesAreErrors) {
    for (const char* bad : {"x,1,abc\n", "x,1,nan\n", "x,1,inf\n", "x,1,\n", "x,1,1e999\n"}) {
        std::istringstream in(std::string("id,a,b\n") + bad);
        CsvRowReader reader(in, "f.csv");
        ASSERT_TRUE(reader.readHeader());
        std::string id;
        std::vector<float> v;
        const auto r = reader.next(id, v);
        ASSERT_FALSE(r) << bad;
        EXPECT_NE(r.error().detail.find("f.csv:2: column 3"), std::string::npos)
            << r.error().detail;
    }
}

TEST(CsvRowReader, HeaderMustStartWithId) {
    std::istringstream in("time,a\n");
    CsvRowReader reader(in, "f.csv");
    const auto r = reader.readHeader();
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("f.csv:1:"), std::string::npos);
    std::istringstream empty("");
    CsvRowReader emptyReader(empty, "e.csv");
    EXPECT_FALSE(emptyReader.readHeader());
}

TEST(ReadWayEegGal, MismatchedRowIdsAndLengthsAreErrors) {
    std::istringstream data("id,C3\ns_0,1\ns_1,2\n");
    std::istringstream events("id,HandStart,FirstDigitTouch,BothStartLoadPhase,LiftOff,Replace,"
                              "BothReleased\ns_0,0,0,0,0,0,0\ns_2,0,0,0,0,0,0\n");
    auto r = readWayEegGal(data, "d.csv", events, "e.csv");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("e.csv:3: row id 's_2' differs"), std::string::npos)
        << r.error().detail;

    std::istringstream data2("id,C3\ns_0,1\ns_1,2\n");
    std::istringstream events2("id,HandStart,FirstDigitTouch,BothStartLoadPhase,LiftOff,Replace,"
                               "BothReleased\ns_0,0,0,0,0,0,0\n");
    r = readWayEegGal(data2, "d.csv", events2, "e.csv");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("e.csv:3: file ends after 1 rows"), std::string::npos)
        << r.error().detail;

    std::istringstream data3("id,C3\ns_0,1\n");
    std::istringstream events3("id,HandStart,FirstDigitTouch,BothStartLoadPhase,LiftOff,Replace,"
                               "BothReleased\ns_0,0,2,0,0,0,0\n");
    r = readWayEegGal(data3, "d.csv", events3, "e.csv");
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().detail.find("must be 0 or 1"), std::string::npos);
}

} // namespace
} // namespace neurohand::engine::data
