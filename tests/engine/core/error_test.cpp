// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/error.h>
#include <neurohand/engine/version.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <set>
#include <string>

namespace neurohand {
namespace {

Result<int> parsePositive(int value) {
    if (value <= 0) {
        return fail(ErrorCode::InvalidInput, "value " + std::to_string(value) + " is not positive");
    }
    return value;
}

TEST(Error, MessageNamesTheCategoryAndTheDetail) {
    const Error error{ErrorCode::Io, "rec.gdf: byte 512: truncated header"};
    EXPECT_EQ(error.message(), "i/o: rec.gdf: byte 512: truncated header");
}

TEST(Error, EveryCodeHasADistinctName) {
    const ErrorCode codes[] = {ErrorCode::InvalidInput,   ErrorCode::Io,
                               ErrorCode::DeviceNotFound, ErrorCode::DeviceTimeout,
                               ErrorCode::ModelInvalid,   ErrorCode::Database,
                               ErrorCode::Safety};
    std::set<std::string_view> names;
    for (auto code : codes) {
        names.insert(toString(code));
    }
    EXPECT_EQ(names.size(), std::size(codes));
    EXPECT_EQ(names.count("unknown"), 0U);
}

TEST(Result, FailCarriesCodeAndDetail) {
    const auto bad = parsePositive(-3);
    ASSERT_FALSE(bad.has_value());
    EXPECT_EQ(bad.error().code, ErrorCode::InvalidInput);
    EXPECT_EQ(bad.error().detail, "value -3 is not positive");
    const auto good = parsePositive(7);
    ASSERT_TRUE(good.has_value());
    EXPECT_EQ(*good, 7);
}

TEST(Version, MatchesTheProjectVersionPattern) {
    const std::string version(versionString());
    ASSERT_FALSE(version.empty());
    EXPECT_EQ(std::count(version.begin(), version.end(), '.'), 2) << version;
}

} // namespace
} // namespace neurohand
