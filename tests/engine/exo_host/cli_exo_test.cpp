// SPDX-License-Identifier: GPL-3.0-or-later
// `neurohand-cli exo` as a process against the firmware core on a real pseudo-terminal.
#include "pty_device.h"

#include <QProcess>

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <thread>

namespace neurohand::test {
namespace {

struct Run {
    int exitCode = -1;
    QString out;
    QString err;
};

Run runCli(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(NEUROHAND_CLI_PATH), args);
    Run r;
    if (!p.waitForFinished(30'000)) {
        p.kill();
        p.waitForFinished();
        return r;
    }
    r.exitCode = p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
    r.out = QString::fromUtf8(p.readAllStandardOutput());
    r.err = QString::fromUtf8(p.readAllStandardError());
    return r;
}

TEST(CliExo, StatusOverAPtyPrintsTheDeviceLimits) {
    PtyDevice device;
    const auto r = runCli({QStringLiteral("exo"), QStringLiteral("--port"),
                           QString::fromStdString(device.slavePath()), QStringLiteral("status")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("limits-deg 0.0-120.0 0.0-120.0")))
        << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("faults none"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("power 00000"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("protocol 2"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("stall-detection off"))) << r.out.toStdString();
    EXPECT_EQ(device.status().powerMask, 0); // a status query powers nothing
}

TEST(CliExo, TestMoveRefusesUnpoweredServosWithoutTheOperatorsConfirmation) {
    PtyDevice device;
    const auto r =
        runCli({QStringLiteral("exo"), QStringLiteral("--port"),
                QString::fromStdString(device.slavePath()), QStringLiteral("test-move")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("open and relaxed"))) << r.err.toStdString();
    EXPECT_EQ(device.status().powerMask, 0);
    EXPECT_EQ(device.status().anglesDeci[0], 0);
}

TEST(CliExo, TestMoveFlexesToTheRangeAndReturnsOpen) {
    PtyDevice device;
    const auto r = runCli({QStringLiteral("exo"), QStringLiteral("--port"),
                           QString::fromStdString(device.slavePath()), QStringLiteral("--range"),
                           QStringLiteral("25"), QStringLiteral("--speed"), QStringLiteral("40"),
                           QStringLiteral("--hand-open-confirmed"), QStringLiteral("test-move")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    float peak = 0.0F;
    for (const auto& tick : device.history()) {
        peak = std::max(peak, tick.outputsDeg[0]);
    }
    EXPECT_NEAR(peak, 30.0F, 0.05F); // 25 % of 120°
    EXPECT_EQ(device.status().anglesDeci[0], 0);
    EXPECT_EQ(device.status().mode, engine::exo::DeviceMode::Idle);
}

TEST(CliExo, TestMoveAboveTheHandsSpeedCapIsRefusedNotClamped) {
    PtyDevice device; // speed cap 60 deg/s
    const auto r = runCli({QStringLiteral("exo"), QStringLiteral("--port"),
                           QString::fromStdString(device.slavePath()), QStringLiteral("--speed"),
                           QStringLiteral("61"), QStringLiteral("--hand-open-confirmed"),
                           QStringLiteral("test-move")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("above this hand's speed cap of 60 deg/s")))
        << r.err.toStdString();
    EXPECT_EQ(device.status().powerMask, 0); // refused before anything was powered
}

TEST(CliExo, TestMoveStopsWhenTheHandControllerRestartsAndLatchesNothing) {
    // It had gone on sending targets to the restarted controller (refused), then an ESTOP that
    // latched a hand whose servos the restart had already switched off.
    PtyDevice device;
    QProcess p;
    p.start(QStringLiteral(NEUROHAND_CLI_PATH),
            {QStringLiteral("exo"), QStringLiteral("--port"),
             QString::fromStdString(device.slavePath()), QStringLiteral("--range"),
             QStringLiteral("100"), QStringLiteral("--speed"), QStringLiteral("20"),
             QStringLiteral("--hand-open-confirmed"), QStringLiteral("test-move")});
    ASSERT_TRUE(p.waitForStarted());
    // Reset once the hand is under way.
    for (int i = 0; i < 300 && device.status().anglesDeci[0] < 100; ++i) {
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_GE(device.status().anglesDeci[0], 100);
    device.simulateReset(engine::exo::ResetCause::BrownOut);
    ASSERT_TRUE(p.waitForFinished(30'000));
    const QString err = QString::fromUtf8(p.readAllStandardError());
    EXPECT_EQ(p.exitCode(), 1);
    EXPECT_TRUE(err.contains(QStringLiteral("test-move stopped: the hand controller restarted")))
        << err.toStdString();
    const auto s = device.status();
    EXPECT_EQ(s.faults & engine::exo::kFaultEStop, 0) << "an e-stop was latched";
    EXPECT_EQ(s.powerMask, 0);
}

TEST(CliExo, EStopThenClearOverAPty) {
    PtyDevice device;
    const QString port = QString::fromStdString(device.slavePath());
    auto r =
        runCli({QStringLiteral("exo"), QStringLiteral("--port"), port, QStringLiteral("estop")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_NE(device.status().faults & engine::exo::kFaultEStop, 0);
    r = runCli(
        {QStringLiteral("exo"), QStringLiteral("--port"), port, QStringLiteral("test-move")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1) << r.err.toStdString();
    r = runCli(
        {QStringLiteral("exo"), QStringLiteral("--port"), port, QStringLiteral("clear-estop")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(device.status().faults & engine::exo::kFaultEStop, 0);
    EXPECT_EQ(device.status().powerMask, 0); // cleared, not re-powered
    r = runCli({QStringLiteral("exo"), QStringLiteral("--port"), port, QStringLiteral("power-on")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(device.status().powerMask, 0x1F);
    EXPECT_EQ(device.maxPowerOnJumpDeci(), 0);
}

TEST(CliExo, MissingPortIsAUsageError) {
    const auto r = runCli({QStringLiteral("exo"), QStringLiteral("status")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(r.err.count(QLatin1Char('\n')), 1);
}

} // namespace
} // namespace neurohand::test
