// SPDX-License-Identifier: GPL-3.0-or-later
// `neurohand-cli info FILE [--json]` run as a process: output on real files, exit 2 with one
// line on stderr for bad input.
#include "shared_data.h"

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

namespace {

struct Run {
    int exitCode = -1;
    std::string out;
    std::string err;
};

std::string slurp(const std::filesystem::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

Run runCli(const std::string& args) {
    const auto dir = std::filesystem::temp_directory_path();
    const std::string tag = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    const auto out = dir / ("nh_cli_info_" + tag + ".out");
    const auto err = dir / ("nh_cli_info_" + tag + ".err");
    const std::string cmd = std::string("'") + NEUROHAND_CLI_PATH + "' info " + args + " >'" +
                            out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(cmd.c_str());
    Run r;
    r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.out = slurp(out);
    r.err = slurp(err);
    std::filesystem::remove(out);
    std::filesystem::remove(err);
    return r;
}

long lines(const std::string& s) {
    return static_cast<long>(std::count(s.begin(), s.end(), '\n'));
}

TEST(CliInfo, PrintsFormatChannelsRateLengthAndEvents) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const auto r =
        runCli("'" + neurohand::test::sharedDataFile("eegmmidb/S001/S001R03.edf").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_NE(r.out.find("format    EDF+\n"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("channels  64: Fc5. Fc3."), std::string::npos);
    EXPECT_NE(r.out.find("rate      160 Hz\n"), std::string::npos);
    EXPECT_NE(r.out.find("samples   20000\n"), std::string::npos);
    EXPECT_NE(r.out.find("duration  125.000 s\n"), std::string::npos);
    EXPECT_NE(r.out.find("events    30 (T0 15, T1 8, T2 7)\n"), std::string::npos);
    EXPECT_NE(r.out.find("  onset 4.200 s  duration 4.100 s  T2\n"), std::string::npos);
    EXPECT_TRUE(r.err.empty());
}

TEST(CliInfo, JsonOutputParses) {
    NEUROHAND_REQUIRE_DATA("formats/test.bdf");
    const auto r =
        runCli("--json '" + neurohand::test::sharedDataFile("formats/test.bdf").string() + "'");
    ASSERT_EQ(r.exitCode, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j.at("format"), "BDF");
    EXPECT_EQ(j.at("channel_count"), 16);
    EXPECT_EQ(j.at("sample_rate_hz"), 256.0);
    EXPECT_EQ(j.at("samples"), 15360);
    EXPECT_EQ(j.at("events").at("count"), 41);
    EXPECT_EQ(j.at("events").at("first").size(), 5U);
}

TEST(CliInfo, BadInputExitsTwoWithOneLine) {
    const auto dir = std::filesystem::temp_directory_path();
    const auto text = dir / "nh_cli_info_not_eeg.edf";
    std::ofstream(text) << "0       this is not an EDF header\n";
    for (const std::string& args : {std::string("'") + text.string() + "'",
                                    std::string("/nonexistent/file.edf"), std::string("")}) {
        const auto r = runCli(args);
        EXPECT_EQ(r.exitCode, 2) << args;
        EXPECT_TRUE(r.out.empty()) << args;
        EXPECT_EQ(lines(r.err), 1) << r.err;
        EXPECT_EQ(r.err.rfind("neurohand-cli: info: ", 0), 0U) << r.err;
    }
    std::filesystem::remove(text);
}

} // namespace
