// SPDX-License-Identifier: GPL-3.0-or-later
// The bundled CAE model (resources/models/cae, the method's CAE + Real AdaBoost trained by
// neurohand-train on eegmmidb S001 R03+R07) loads, classifies real windows, and every kind of
// damage to it is refused.
#include "shared_data.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/windows_io.h>

#include <fcntl.h>
#include <gtest/gtest.h>
#include <linux/filter.h>
#include <linux/seccomp.h>
#include <stdio.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstddef>
#include <filesystem>
#include <fstream>
#include <optional>
#include <thread>

using namespace neurohand::engine;
using namespace neurohand::engine::model;
namespace fs = std::filesystem;

namespace {

class BundleTest : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("nh_bundle_test_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
        m_copy = m_dir / "bundle";
        fs::copy(NEUROHAND_CAE_MODEL_DIR, m_copy, fs::copy_options::recursive);
    }
    void TearDown() override { fs::remove_all(m_dir); }

    /// What writeBundle() needs to write `bundle` (the copy's) again.
    [[nodiscard]] BundleParts partsOf(const ModelBundle& bundle) const {
        BundleParts parts;
        parts.encoderOnnx = m_copy / kEncoderFile;
        parts.classifier = &bundle.classifier();
        parts.preprocess = bundle.preprocess();
        parts.info = bundle.info();
        return parts;
    }

    /// The copy loaded (kept in m_loaded) and written once at `target` with training.written =
    /// "first": the bundle an overwrite then replaces. Its parts, for the next write; nothing
    /// when either step failed.
    [[nodiscard]] std::optional<BundleParts> writeFirstBundle(const fs::path& target) {
        auto bundle = ModelBundle::load(m_copy);
        if (!bundle) {
            ADD_FAILURE() << bundle.error().detail;
            return std::nullopt;
        }
        m_loaded.emplace(std::move(*bundle));
        BundleParts parts = partsOf(*m_loaded);
        parts.info.training["written"] = "first";
        if (auto written = writeBundle(target, parts); !written) {
            ADD_FAILURE() << written.error().detail;
            return std::nullopt;
        }
        return parts;
    }

    void expectRefused(const std::string& part, const std::string& words) {
        auto bundle = ModelBundle::load(m_copy);
        ASSERT_FALSE(bundle) << "a damaged bundle was accepted";
        EXPECT_EQ(bundle.error().code, neurohand::ErrorCode::ModelInvalid);
        EXPECT_EQ(bundle.error().detail.rfind(part, 0), 0U) << bundle.error().detail;
        EXPECT_NE(bundle.error().detail.find(words), std::string::npos) << bundle.error().detail;
    }

    fs::path m_dir;
    std::optional<ModelBundle> m_loaded; ///< the bundle writeFirstBundle()'s parts point into
    fs::path m_copy;
};

TEST_F(BundleTest, CaeModelLoadsAndDecodesRealWindows) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R07.edf");
    auto bundle = ModelBundle::load(m_copy);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    EXPECT_EQ(bundle->info().channels, 12);
    EXPECT_EQ(bundle->info().samples, 250);
    EXPECT_EQ(bundle->info().classifierKind, "adaboost-real");
    EXPECT_EQ(bundle->info().trainingFiles.size(), 2U);
    EXPECT_EQ(bundle->preprocess().normMean.size(), 12U);
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions options;
    options.hopSec = 1.0;
    auto windows =
        loadLabelledWindows({neurohand::test::sharedDataFile("eegmmidb/S001/S001R07.edf")}, *rule,
                            bundle->preprocess(), options);
    ASSERT_TRUE(windows) << windows.error().detail;
    ASSERT_GT(windows->size(), 50U);
    std::size_t ones = 0;
    for (const auto& w : windows->samples) {
        auto label = bundle->predict(w);
        ASSERT_TRUE(label) << label.error().detail;
        ones += *label == 1 ? 1U : 0U;
    }
    // Both decisions occur on a real run (a constant decoder would be useless).
    EXPECT_GT(ones, 0U);
    EXPECT_LT(ones, windows->size());
}

TEST_F(BundleTest, TheFingerprintIsOfTheModelFileThatWasLoadedNotOfTheFileNow) {
    auto bundle = ModelBundle::load(m_copy);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    const auto onDisk = sha256OfFile(m_copy / kModelFile);
    ASSERT_TRUE(onDisk) << onDisk.error().detail;
    EXPECT_EQ(bundle->fingerprint(), *onDisk);
    ASSERT_EQ(bundle->fingerprint().size(), 64U);
    // model.json edited after the load: the loaded bundle still names what it decodes with.
    std::ofstream(m_copy / kModelFile, std::ios::app) << ' ';
    const auto edited = sha256OfFile(m_copy / kModelFile);
    ASSERT_TRUE(edited) << edited.error().detail;
    EXPECT_NE(*edited, *onDisk);
    EXPECT_EQ(bundle->fingerprint(), *onDisk);
    auto again = ModelBundle::load(m_copy);
    ASSERT_TRUE(again) << again.error().detail; // a space does not change what it means
    EXPECT_EQ(again->fingerprint(), *edited);
}

TEST_F(BundleTest, MissingPartIsRefused) {
    fs::remove(m_copy / kClassifierFile);
    expectRefused(kClassifierFile, "missing");
}

TEST_F(BundleTest, ChangedEncoderIsRefused) {
    std::ofstream(m_copy / kEncoderFile, std::ios::app | std::ios::binary) << '\0';
    expectRefused(kEncoderFile, "changed");
}

TEST_F(BundleTest, ChangedPreprocessingIsRefused) {
    std::ofstream(m_copy / kPreprocessFile, std::ios::app) << ' ';
    expectRefused(kPreprocessFile, "changed");
}

TEST_F(BundleTest, CorruptModelJsonIsRefused) {
    std::ofstream(m_copy / kModelFile, std::ios::trunc) << "{\"format_version\": 1, \"created";
    expectRefused(kModelFile, "corrupt JSON at byte");
}

TEST_F(BundleTest, WrongChannelCountIsRefused) {
    std::ifstream in(m_copy / kModelFile);
    nlohmann::json j = nlohmann::json::parse(in);
    in.close();
    j["channels"] = 14;
    std::ofstream(m_copy / kModelFile, std::ios::trunc) << j.dump(2);
    expectRefused(kPreprocessFile, "12 channels, model.json says 14");
}

TEST_F(BundleTest, WritingIsAtomic) {
    auto bundle = ModelBundle::load(m_copy);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    BundleParts parts = partsOf(*bundle);
    const fs::path target = m_dir / "rewritten";
    ASSERT_TRUE(writeBundle(target, parts)) << "writing a copy failed";
    EXPECT_TRUE(ModelBundle::load(target));
    EXPECT_FALSE(writeBundle(target, parts)) << "an existing bundle was overwritten";
    // A part that cannot be produced: nothing is left behind, not even a temporary folder.
    parts.encoderOnnx = m_dir / "no-such-encoder.onnx";
    const fs::path failed = m_dir / "failed";
    ASSERT_FALSE(writeBundle(failed, parts));
    EXPECT_FALSE(fs::exists(failed));
    for (const auto& entry : fs::directory_iterator(m_dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".failed.partial"), std::string::npos);
    }
    // A part written but not usable (what a full disk leaves under a writer that does not say
    // so): the bundle is read back before it is put in place, and nothing replaces the old one.
    parts.encoderOnnx = m_copy / kModelFile; // copies fine, is no ONNX model
    auto unusable = writeBundle(target, parts, true);
    ASSERT_FALSE(unusable);
    EXPECT_NE(unusable.error().detail.find("does not read back"), std::string::npos)
        << unusable.error().detail;
    EXPECT_TRUE(ModelBundle::load(target)) << "the good bundle was replaced";
    for (const auto& entry : fs::directory_iterator(m_dir)) {
        EXPECT_EQ(entry.path().filename().string().find(".rewritten.partial"), std::string::npos);
    }
}

TEST_F(BundleTest, OverwritingIsOneStepAndAKillAtAnyMomentLeavesAWholeBundle) {
    const fs::path target = m_dir / "calibrated";
    auto first = writeFirstBundle(target);
    ASSERT_TRUE(first);
    BundleParts parts = *first;
    parts.info.training["written"] = "second";
    ASSERT_TRUE(writeBundle(target, parts, true));
    auto replaced = ModelBundle::load(target);
    ASSERT_TRUE(replaced) << replaced.error().detail;
    EXPECT_EQ(replaced->info().training.value("written", ""), "second");

    // --overwrite replaces a bundle, never a folder of something else or a file.
    const fs::path notes = m_dir / "notes";
    fs::create_directories(notes / "sub");
    std::ofstream(notes / "notes.txt") << "keep me";
    auto notABundle = writeBundle(notes, parts, true);
    ASSERT_FALSE(notABundle);
    EXPECT_NE(notABundle.error().detail.find("is not a model bundle"), std::string::npos)
        << notABundle.error().detail;
    EXPECT_TRUE(fs::exists(notes / "notes.txt"));
    EXPECT_TRUE(fs::exists(notes / "sub"));
    std::ofstream(m_dir / "plain-file") << "x";
    EXPECT_FALSE(writeBundle(m_dir / "plain-file", parts, true));
    EXPECT_TRUE(fs::is_regular_file(m_dir / "plain-file"));

    // Leftovers of writes killed long ago are removed by the next write; one under way (young)
    // is left alone.
    const fs::path stale = m_dir / ".calibrated.partial-1";
    const fs::path staleOld = m_dir / ".calibrated.partial-2.old";
    const fs::path young = m_dir / ".calibrated.partial-3";
    for (const auto& p : {stale, staleOld, young}) {
        fs::create_directory(p);
        std::ofstream(p / kModelFile) << "{";
    }
    const auto twoHoursAgo = fs::file_time_type::clock::now() - std::chrono::hours(2);
    fs::last_write_time(stale, twoHoursAgo);
    fs::last_write_time(staleOld, twoHoursAgo);
    ASSERT_TRUE(writeBundle(target, parts, true));
    EXPECT_FALSE(fs::exists(stale));
    EXPECT_FALSE(fs::exists(staleOld));
    EXPECT_TRUE(fs::exists(young));
    fs::remove_all(young);

    // `calibrate --overwrite` killed at any moment of its write: the target is always a whole
    // bundle, the old one or the new one, never missing (the old code removed the old bundle
    // before the new one took its name).
    int killedMidWrite = 0;
    for (int round = 0; round < 24; ++round) {
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            for (;;) {
                (void)writeBundle(target, parts, true);
            }
        }
        std::this_thread::sleep_for(std::chrono::microseconds(3000 + 1700 * round));
        ::kill(child, SIGKILL);
        int status = 0;
        ::waitpid(child, &status, 0);
        killedMidWrite += WIFSIGNALED(status) ? 1 : 0;
        auto after = ModelBundle::load(target);
        ASSERT_TRUE(after) << "round " << round << ": " << after.error().detail;
    }
    EXPECT_EQ(killedMidWrite, 24);
}

/// From here on, this process's renameat2 with RENAME_EXCHANGE fails with EINVAL, as it does on
/// a file system without the exchange (vfat, older NFS): a seccomp filter, the kernel's own
/// refusal. False when the filter cannot be installed.
bool refuseRenameExchange() {
    sock_filter filter[] = {
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, nr)),
        BPF_JUMP(BPF_JMP | BPF_JEQ | BPF_K, __NR_renameat2, 0, 3),
        // The flags argument's low word (little-endian: the first of its two words).
        BPF_STMT(BPF_LD | BPF_W | BPF_ABS, offsetof(seccomp_data, args) + 4 * sizeof(__u64)),
        BPF_JUMP(BPF_JMP | BPF_JSET | BPF_K, RENAME_EXCHANGE, 0, 1),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ERRNO | (EINVAL & SECCOMP_RET_DATA)),
        BPF_STMT(BPF_RET | BPF_K, SECCOMP_RET_ALLOW),
    };
    const sock_fprog program = {static_cast<unsigned short>(std::size(filter)), filter};
    return ::prctl(PR_SET_NO_NEW_PRIVS, 1, 0, 0, 0) == 0 &&
           ::prctl(PR_SET_SECCOMP, SECCOMP_MODE_FILTER, &program) == 0;
}

TEST_F(BundleTest, AReadOnlyOldBundleIsReplacedAndRemovedAlsoForAUserOtherThanRoot) {
    // An administrator made the installed bundle read-only; a calibration replaces it. The old
    // one, swapped under the temporary name, could not be removed by a user without root: a
    // ".bundle.partial-*" folder stayed behind. Root ignores permissions, so as root the write
    // runs in a child that has become "nobody".
    const fs::path target = m_dir / "installed";
    auto parts = writeFirstBundle(target);
    ASSERT_TRUE(parts);
    for (const auto& entry : fs::recursive_directory_iterator(target)) {
        fs::permissions(entry.path(),
                        fs::perms::owner_read | fs::perms::group_read | fs::perms::others_read);
    }
    fs::permissions(target, fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                fs::perms::group_exec | fs::perms::others_read |
                                fs::perms::others_exec);
    parts->info.training["written"] = "second";
    const auto leftovers = [this] {
        int n = 0;
        for (const auto& entry : fs::directory_iterator(m_dir)) {
            n += entry.path().filename().string().starts_with(".installed.partial-") ? 1 : 0;
        }
        return n;
    };
    if (::geteuid() == 0) {
        constexpr uid_t kNobody = 65534;
        ASSERT_EQ(::chown(m_dir.c_str(), kNobody, kNobody), 0);
        for (const auto& entry : fs::recursive_directory_iterator(m_dir)) {
            ASSERT_EQ(::lchown(entry.path().c_str(), kNobody, kNobody), 0) << entry.path();
        }
        const pid_t child = ::fork();
        ASSERT_GE(child, 0);
        if (child == 0) {
            if (::setgid(kNobody) != 0 || ::setuid(kNobody) != 0) {
                ::_exit(3);
            }
            const bool written = writeBundle(target, *parts, true).has_value();
            ::_exit(!written ? 1 : leftovers() != 0 ? 2 : 0);
        }
        int status = 0;
        ASSERT_EQ(::waitpid(child, &status, 0), child);
        ASSERT_TRUE(WIFEXITED(status));
        EXPECT_EQ(WEXITSTATUS(status), 0)
            << "1: the write failed, 2: the old bundle was left behind, 3: no user nobody";
    } else {
        ASSERT_TRUE(writeBundle(target, *parts, true));
        EXPECT_EQ(leftovers(), 0);
    }
    EXPECT_EQ(leftovers(), 0);
    auto replaced = ModelBundle::load(target);
    ASSERT_TRUE(replaced) << replaced.error().detail;
    EXPECT_EQ(replaced->info().training.value("written", ""), "second");
}

TEST_F(BundleTest, WithoutTheExchangeOverwritingStillReplacesTheBundleAndLeavesNothingBehind) {
    const fs::path target = m_dir / "calibrated";
    auto first = writeFirstBundle(target);
    ASSERT_TRUE(first);
    BundleParts parts = *first;
    // In a child, so that the filter stays there: exit 0 when the overwrite succeeded on the
    // fallback path, 2 when the filter could not be installed, 3 when it let the exchange by.
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
        if (!refuseRenameExchange()) {
            ::_exit(2);
        }
        const fs::path a = m_dir / "probe-a";
        const fs::path b = m_dir / "probe-b";
        fs::create_directory(a);
        fs::create_directory(b);
        if (::renameat2(AT_FDCWD, a.c_str(), AT_FDCWD, b.c_str(), RENAME_EXCHANGE) == 0 ||
            errno != EINVAL) {
            ::_exit(3);
        }
        fs::remove(a);
        fs::remove(b);
        parts.info.training["written"] = "second";
        ::_exit(writeBundle(target, parts, true) ? 0 : 1);
    }
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFEXITED(status));
    if (WEXITSTATUS(status) == 2) {
        GTEST_SKIP() << "seccomp filters cannot be installed here";
    }
    ASSERT_NE(WEXITSTATUS(status), 3) << "the filter let RENAME_EXCHANGE through";
    ASSERT_EQ(WEXITSTATUS(status), 0) << "the overwrite failed without the exchange";
    auto replaced = ModelBundle::load(target);
    ASSERT_TRUE(replaced) << replaced.error().detail;
    EXPECT_EQ(replaced->info().training.value("written", ""), "second");
    // The old bundle stepped aside and was removed once the new one had its name.
    for (const auto& entry : fs::directory_iterator(m_dir)) {
        const std::string name = entry.path().filename().string();
        EXPECT_EQ(name.find(".partial"), std::string::npos) << name << " was left behind";
    }
}

} // namespace
