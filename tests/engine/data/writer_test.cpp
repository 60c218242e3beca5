// SPDX-License-Identifier: GPL-3.0-or-later
// Round trip: write GDF 2 through BioSig, read it back through readRecording (BioSig), compare
// every sample (float32: bit-exact) and every event.
#include "neurohand/engine/data/reader.h"
#include "neurohand/engine/data/writer.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <limits>
#include <numbers>

namespace neurohand::engine::data {
namespace {

Recording session(Eigen::Index samples) {
    Recording rec;
    rec.channelLabels = {"F7", "F3", "FC5", "T7"};
    rec.sampleRateHz = 128.0;
    rec.samplesUv.resize(4, samples);
    for (Eigen::Index r = 0; r < 4; ++r) {
        for (Eigen::Index c = 0; c < samples; ++c) {
            rec.samplesUv(r, c) = static_cast<float>(
                (r + 1) * 37.25 * std::sin(2.0 * std::numbers::pi * 9.0 * c / 128.0) + r * 0.001);
        }
    }
    rec.events = {{0.5, 0.0, 1, "cue: rest"},      {1.0, 2.0, 2, "cue: move"},
                  {3.0, 0.25, 3, "decision move"}, {3.5, 0.0, 4, "exo close"},
                  {4.0, 1.0, 2, "cue: move"},      {5.0, 0.0, 77, ""}};
    return rec;
}

std::filesystem::path tempFile(const char* name) {
    return std::filesystem::temp_directory_path() /
           (std::string("nh_writer_") +
            ::testing::UnitTest::GetInstance()->current_test_info()->name() + name);
}

void roundTrip(const Recording& rec) {
    const auto path = tempFile(".gdf");
    ASSERT_TRUE(writeRecording(rec, path));
    const auto back = readRecording(path);
    std::filesystem::remove(path);
    ASSERT_TRUE(back) << back.error().message();
    EXPECT_TRUE(back->format.starts_with("GDF 2.")) << back->format;
    EXPECT_EQ(back->channelLabels, rec.channelLabels);
    EXPECT_DOUBLE_EQ(back->sampleRateHz, rec.sampleRateHz);
    ASSERT_EQ(back->sampleCount(), rec.sampleCount());
    EXPECT_EQ(back->samplesUv, rec.samplesUv); // float32 storage: exact
    ASSERT_EQ(back->events.size(), rec.events.size());
    for (std::size_t i = 0; i < rec.events.size(); ++i) {
        const auto& want = rec.events[i];
        const auto& got = back->events[i];
        EXPECT_DOUBLE_EQ(got.onsetSec, want.onsetSec) << i;
        EXPECT_DOUBLE_EQ(got.durationSec, want.durationSec) << i;
        EXPECT_EQ(got.label, want.label.empty() ? std::to_string(want.code) : want.label) << i;
    }
}

TEST(WriteRecording, Gdf2RoundTripKeepsSamplesAndEvents) {
    roundTrip(session(6 * 128));
}

TEST(WriteRecording, LengthThatIsNotWholeSecondsRoundTrips) {
    roundTrip(session(6 * 128 + 37));
}

TEST(WriteRecording, RejectsEmptyAndNonFiniteRecordings) {
    Recording empty;
    empty.sampleRateHz = 128.0;
    EXPECT_FALSE(writeRecording(empty, tempFile(".gdf")));
    Recording bad = session(128);
    bad.samplesUv(1, 5) = std::numeric_limits<float>::infinity();
    const auto r = writeRecording(bad, tempFile(".gdf"));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
    Recording late = session(128);
    late.events.push_back({-1.0, 0.0, 1, "x"});
    EXPECT_FALSE(writeRecording(late, tempFile(".gdf")));
}

TEST(WriteRecording, UnwritablePathIsAnIoError) {
    const auto r = writeRecording(session(128), "/nonexistent-dir/x.gdf");
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::Io);
}

TEST(WriteRecording, AFileTheDiskDidNotTakeIsAnIoErrorNotASavedRecording) {
    // A file size limit stands in for a full disk (root ignores permissions, not this limit):
    // in a child process, so that the limit stays there.
    const auto path = tempFile(".gdf");
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        std::signal(SIGXFSZ, SIG_IGN); // the write fails with EFBIG instead of a signal
        const rlimit limit{16 * 1024, 16 * 1024};
        ::setrlimit(RLIMIT_FSIZE, &limit);
        const auto r = writeRecording(session(600 * 128), path); // 1.2 MB of samples
        ::_exit(r ? 1 : (r.error().code == ErrorCode::Io ? 0 : 2));
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    std::filesystem::remove(path);
    ASSERT_TRUE(WIFEXITED(status));
    EXPECT_EQ(WEXITSTATUS(status), 0) << "1: reported as written; 2: not an Io error";
}

} // namespace
} // namespace neurohand::engine::data
