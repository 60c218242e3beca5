// SPDX-License-Identifier: GPL-3.0-or-later
// Exoskeleton link latency over a real pseudo-terminal pair (ExoController + QSerialPort on the
// slave, the firmware core on a thread on the master):
// - command → ACK round trip (setTargets until commandAcknowledged), P50 and P95;
// - decision → command written (ActiveMode::onDecision → setTargets → frame handed to the port);
// plus the CPU cost of the portable core (frame parsing, one control tick) for the MCU budget.
// Run: <build>/tests/bench/exo_bench
#include "pty_device.h"

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/exo/modes.h>

#include <QCoreApplication>
#include <QEventLoop>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <vector>

namespace {

namespace exo = neurohand::engine::exo;
using neurohand::engine::ExoController;

std::int64_t nowNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

double percentile(std::vector<double> v, double p) {
    if (v.empty()) {
        return 0.0;
    }
    std::sort(v.begin(), v.end());
    const auto k = static_cast<std::size_t>(p / 100.0 * static_cast<double>(v.size() - 1) + 0.5);
    return v[std::min(k, v.size() - 1)];
}

/// Processes events until `done` or 2 s pass; false on timeout.
template <class Pred>
bool spinUntil(Pred&& done) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
    while (!done()) {
        if (std::chrono::steady_clock::now() > deadline) {
            return false;
        }
        QCoreApplication::processEvents(QEventLoop::WaitForMoreEvents, 5);
    }
    return true;
}

struct Rig {
    neurohand::test::PtyDevice device;
    std::unique_ptr<ExoController> controller;

    bool setUp() {
        controller =
            std::make_unique<ExoController>(std::make_unique<neurohand::engine::SerialExoLink>(
                QString::fromStdString(device.slavePath()), 115200));
        bool connected = false;
        bool acked = false;
        QObject::connect(controller.get(), &ExoController::connected, controller.get(),
                         [&] { connected = true; });
        QObject::connect(controller.get(), &ExoController::commandAcknowledged, controller.get(),
                         [&] { acked = true; });
        if (!controller->start() || !spinUntil([&] { return connected; })) {
            return false;
        }
        // The pty hand is a test rig: powering it at the open angle needs no confirmation.
        if (!controller->powerOnOpen() || !spinUntil([&] { return acked; })) {
            return false;
        }
        acked = false;
        if (!controller->setMode(exo::DeviceMode::Active) || !spinUntil([&] { return acked; })) {
            return false;
        }
        controller->disconnect(controller.get());
        return true;
    }
};

void BM_CommandAckRoundTripPty(benchmark::State& state) {
    Rig rig;
    if (!rig.setUp()) {
        state.SkipWithError("could not connect over the pty");
        return;
    }
    bool acked = false;
    std::int64_t ackNs = 0;
    QObject::connect(rig.controller.get(), &ExoController::commandAcknowledged,
                     rig.controller.get(), [&] {
                         ackNs = nowNs();
                         acked = true;
                     });
    std::vector<double> samplesUs;
    exo::TargetsCommand cmd;
    cmd.speedDps = 30;
    std::uint16_t target = 100;
    for (auto _ : state) {
        target = target == 100 ? 110 : 100;
        cmd.targetsDeci.fill(target);
        acked = false;
        const std::int64_t t0 = nowNs();
        if (!rig.controller->setTargets(cmd) || !spinUntil([&] { return acked; })) {
            state.SkipWithError("no ACK");
            return;
        }
        const double us = static_cast<double>(ackNs - t0) / 1e3;
        samplesUs.push_back(us);
        state.SetIterationTime(us / 1e6);
    }
    state.counters["p50_us"] = percentile(samplesUs, 50.0);
    state.counters["p95_us"] = percentile(samplesUs, 95.0);
    state.counters["retransmissions"] = rig.controller->stats().retransmissions;
}
BENCHMARK(BM_CommandAckRoundTripPty)
    ->Iterations(400)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

void BM_DecisionToCommandWrittenPty(benchmark::State& state) {
    Rig rig;
    if (!rig.setUp()) {
        state.SkipWithError("could not connect over the pty");
        return;
    }
    std::int64_t writtenNs = 0;
    bool acked = false;
    QObject::connect(rig.controller.get(), &ExoController::commandWritten, rig.controller.get(),
                     [&](exo::Command command, std::int64_t ns) {
                         if (command == exo::Command::SetTargets) {
                             writtenNs = ns;
                         }
                     });
    QObject::connect(rig.controller.get(), &ExoController::commandAcknowledged,
                     rig.controller.get(), [&] { acked = true; });
    exo::ActiveMode mode(exo::HandLimits::fromDeviceInfo(*rig.controller->deviceInfo()),
                         {0, 10.0, 30.0});
    std::vector<double> samplesUs;
    bool move = true;
    for (auto _ : state) {
        acked = false;
        writtenNs = 0;
        neurohand::engine::Decision decision{move, move ? 0.9 : 0.1, nowNs(), {}};
        move = !move;
        const std::int64_t t0 = nowNs();
        const auto cmd = mode.onDecision(decision, t0);
        if (!cmd || !rig.controller->setTargets(*cmd) || writtenNs == 0) {
            state.SkipWithError("decision did not produce a written command");
            return;
        }
        const double us = static_cast<double>(writtenNs - t0) / 1e3;
        samplesUs.push_back(us);
        state.SetIterationTime(us / 1e6);
        if (!spinUntil([&] { return acked; })) { // one command in flight at a time
            state.SkipWithError("no ACK");
            return;
        }
    }
    state.counters["p50_us"] = percentile(samplesUs, 50.0);
    state.counters["p95_us"] = percentile(samplesUs, 95.0);
}
BENCHMARK(BM_DecisionToCommandWrittenPty)
    ->Iterations(400)
    ->Repetitions(5)
    ->ReportAggregatesOnly(true)
    ->UseManualTime()
    ->Unit(benchmark::kMicrosecond);

void BM_FrameParseSetTargets(benchmark::State& state) {
    exo::TargetsCommand cmd;
    cmd.targetsDeci.fill(600);
    cmd.speedDps = 40;
    std::uint8_t payload[exo::kSetTargetsSize];
    exo::encodeTargets(cmd, payload);
    std::uint8_t frame[exo::kMaxFrameSize];
    const std::size_t n = exo::encodeFrame(1, 3, payload, sizeof payload, frame, sizeof frame);
    exo::FrameParser parser;
    std::size_t frames = 0;
    for (auto _ : state) {
        parser.parse(frame, n, [&](exo::ParseStatus s, const exo::Frame&) {
            frames += s == exo::ParseStatus::Frame ? 1 : 0;
        });
    }
    benchmark::DoNotOptimize(frames);
    state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * n));
}
BENCHMARK(BM_FrameParseSetTargets)->Repetitions(5)->ReportAggregatesOnly(true);

void BM_FirmwareTickFiveMovingFingers(benchmark::State& state) {
    exo::MemoryFirmwareStorage storage;
    exo::FirmwareCore core(exo::FirmwareConfig{}, storage, {}, 0);
    std::uint32_t now = 0;
    std::uint8_t bytes[exo::kMaxFrameSize];
    std::uint8_t sink[512];
    const auto send = [&](std::uint8_t seq, exo::Command c, const std::uint8_t* p, std::size_t s) {
        const std::size_t n =
            exo::encodeFrame(seq, static_cast<std::uint8_t>(c), p, s, bytes, sizeof bytes);
        core.receive(bytes, n, now);
        while (core.takeOutput(sink, sizeof sink) > 0) {
        }
    };
    const std::uint8_t active = 1;
    const std::uint8_t version = exo::kProtocolVersion;
    std::uint8_t open[exo::kPowerOnSize];
    exo::encodePowerOn({}, open);
    send(1, exo::Command::Hello, &version, 1);
    send(2, exo::Command::Heartbeat, nullptr, 0);
    send(3, exo::Command::PowerOn, open, sizeof open);
    send(4, exo::Command::SetMode, &active, 1);
    exo::TargetsCommand cmd;
    std::uint8_t payload[exo::kSetTargetsSize];
    std::uint8_t seq = 5;
    for (auto _ : state) {
        // Every 100 ticks (1 s) a heartbeat and a new target keep all five fingers moving.
        if (now % 1000 == 0) {
            cmd.targetsDeci.fill((now / 1000) % 2 == 0 ? 1200 : 0);
            cmd.speedDps = 60;
            exo::encodeTargets(cmd, payload);
            send(seq++, exo::Command::Heartbeat, nullptr, 0);
            send(seq++, exo::Command::SetTargets, payload, sizeof payload);
        } else if (now % 50 == 0) {
            send(seq++, exo::Command::Heartbeat, nullptr, 0);
        }
        now += 10;
        core.tick(now);
        benchmark::DoNotOptimize(core.outputDeg(0));
    }
}
BENCHMARK(BM_FirmwareTickFiveMovingFingers)->Repetitions(5)->ReportAggregatesOnly(true);

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
