// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli exo: talk to the exoskeleton (or the simulated one): status, e-stop, clear,
// power-on at the open angle, and a single slow passive flexion/extension to check a fitted
// device. Powering the servos is always the operator's explicit request (docs/exo-protocol.md).
#include "commands.h"

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/exo/modes.h>

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QEventLoop>
#include <QTextStream>
#include <QTimer>

#include <algorithm>
#include <chrono>
#include <optional>

namespace neurohand::cli {

namespace {

namespace exo = engine::exo;
using engine::ExoController;

std::int64_t steadyNs() {
    return std::chrono::duration_cast<std::chrono::nanoseconds>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
}

QString faultText(std::uint16_t faults) {
    QStringList names;
    const std::pair<std::uint16_t, const char*> bits[] = {{exo::kFaultRangeLimit, "range-limit"},
                                                          {exo::kFaultStall, "stall"},
                                                          {exo::kFaultWatchdog, "watchdog"},
                                                          {exo::kFaultEStop, "e-stop"},
                                                          {exo::kFaultBrownOut, "brown-out"}};
    for (const auto& [bit, name] : bits) {
        if ((faults & bit) != 0) {
            names << QString::fromLatin1(name);
        }
    }
    return names.isEmpty() ? QStringLiteral("none") : names.join(QLatin1Char(','));
}

QString anglesText(const std::array<std::uint16_t, exo::kFingerCount>& deci) {
    QStringList parts;
    for (const auto a : deci) {
        parts << QString::number(a / 10.0, 'f', 1);
    }
    return parts.join(QLatin1Char(' '));
}

void printStatus(QTextStream& out, const exo::DeviceInfo& info, const exo::DeviceStatus& s,
                 const QString& link) {
    out << "link " << link << '\n'
        << "firmware " << int{info.firmwareVersion[0]} << '.' << int{info.firmwareVersion[1]} << '.'
        << int{info.firmwareVersion[2]} << " protocol " << int{info.protocolVersion} << '\n'
        << "boot " << info.boot.counter << ' ' << QString::number(info.boot.nonce, 16)
        << " reset-cause " << exo::resetCauseName(info.resetCause) << '\n'
        << "stall-detection "
        << (exo::stallDetectionAvailable(info) ? QStringLiteral("on") : QStringLiteral("off"))
        << '\n';
    QStringList limits;
    for (const auto& l : info.limits) {
        limits << QStringLiteral("%1-%2")
                      .arg(l.minDeci / 10.0, 0, 'f', 1)
                      .arg(l.maxDeci / 10.0, 0, 'f', 1);
    }
    out << "limits-deg " << limits.join(QLatin1Char(' ')) << '\n'
        << "speed-cap-dps " << info.speedCapDps << " relax-dps " << info.relaxSpeedDps << '\n'
        << "angles-deg " << anglesText(s.anglesDeci) << '\n'
        << "targets-deg " << anglesText(s.targetsDeci) << '\n'
        << "mode " << exo::modeName(s.mode) << '\n'
        << "motion " << exo::motionName(s.motion) << '\n'
        << "power " << QString::number(s.powerMask, 2).rightJustified(5, QLatin1Char('0')) << '\n'
        << "faults " << faultText(s.faults) << '\n';
}

/// Runs the event loop until `done` or `timeoutMs`; false on timeout.
template <class Pred>
bool waitFor(Pred&& done, int timeoutMs) {
    QEventLoop loop;
    QTimer poll;
    QTimer deadline;
    deadline.setSingleShot(true);
    bool timedOut = false;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done()) {
            loop.quit();
        }
    });
    QObject::connect(&deadline, &QTimer::timeout, &loop, [&] {
        timedOut = true;
        loop.quit();
    });
    if (done()) {
        return true;
    }
    poll.start(5);
    deadline.start(timeoutMs);
    loop.exec();
    return !timedOut || done();
}

/// Sends one command and waits for its ACK. Returns an error text, or nothing on success.
template <class Send>
std::optional<QString> command(ExoController& c, Send&& send, int timeoutMs) {
    bool acked = false;
    std::optional<QString> failure;
    const auto a =
        QObject::connect(&c, &ExoController::commandAcknowledged, &c, [&] { acked = true; });
    const auto f =
        QObject::connect(&c, &ExoController::commandFailed, &c, [&](exo::Command, const Error& e) {
            failure = QString::fromStdString(e.message());
        });
    const auto queued = send();
    if (!queued) {
        failure = QString::fromStdString(queued.error().message());
    } else if (!waitFor([&] { return acked || failure.has_value(); }, timeoutMs)) {
        failure = QStringLiteral("no acknowledgement within %1 ms").arg(timeoutMs);
    }
    QObject::disconnect(a);
    QObject::disconnect(f);
    return failure;
}

int testMove(ExoController& c, double rangePercent, double speedDps, int timeoutMs,
             bool handOpenConfirmed, QTextStream& out) {
    // Above the hand's own cap it would move at the cap instead: say so rather than test
    // something else than asked.
    if (speedDps > c.deviceInfo()->speedCapDps) {
        return reportError(QStringLiteral("exo: --speed %1 is above this hand's speed cap of %2 "
                                          "deg/s")
                               .arg(speedDps)
                               .arg(c.deviceInfo()->speedCapDps),
                           kExitUsage);
    }
    if (c.lastStatus() && (c.lastStatus()->faults & exo::kBlockingFaults) != 0) {
        return reportError(QStringLiteral("exo: device reports faults (%1); clear them first")
                               .arg(faultText(c.lastStatus()->faults)),
                           kExitFailure);
    }
    if (c.lastStatus() && !exo::allPowered(*c.lastStatus())) {
        if (!handOpenConfirmed) {
            return reportError(
                QStringLiteral("exo: servos unpowered; check that the hand is open and relaxed, "
                               "then run power-on or add --hand-open-confirmed"),
                kExitFailure);
        }
        if (auto e = command(
                c, [&] { return c.powerOnOpen(); }, timeoutMs)) {
            return reportError(QStringLiteral("exo: power-on: %1").arg(*e), kExitFailure);
        }
    }
    if (auto e = command(
            c, [&] { return c.setMode(exo::DeviceMode::PassiveAssist); }, timeoutMs)) {
        return reportError(QStringLiteral("exo: set mode: %1").arg(*e), kExitFailure);
    }
    const auto limits = exo::HandLimits::fromDeviceInfo(*c.deviceInfo());
    double widest = 0.0;
    for (const auto& f : limits.fingers) {
        widest = std::max(widest, (f.maxDeci - f.minDeci) / 10.0);
    }
    const double pace = widest * rangePercent / 100.0 / std::max(1.0, speedDps);
    exo::PassiveAssistMode mode(limits, {pace, 0.5, rangePercent, 1});
    out << "test-move: flex to " << rangePercent << " % at " << mode.speedDps()
        << " deg/s, hold 0.5 s, extend\n";
    out.flush();
    std::optional<QString> failure;
    const auto f =
        QObject::connect(&c, &ExoController::commandFailed, &c, [&](exo::Command, const Error& e) {
            failure = QString::fromStdString(e.message());
        });
    const auto r = QObject::connect(
        &c, &ExoController::faultsRaised, &c, [&](std::uint16_t fresh, std::uint16_t) {
            if ((fresh & exo::kBlockingFaults) != 0) {
                failure = QStringLiteral("device fault: %1").arg(faultText(fresh));
            }
        });
    std::uint16_t peakDeci = 0;
    const auto p =
        QObject::connect(&c, &ExoController::statusReceived, &c, [&](const exo::DeviceStatus& s) {
            for (const auto a : s.anglesDeci) {
                peakDeci = std::max(peakDeci, a);
            }
        });
    const auto d = QObject::connect(&c, &ExoController::disconnected, &c, [&](const QString& why) {
        failure = QStringLiteral("disconnected: %1").arg(why);
    });
    // A restarted controller has every servo off and forgot the movement: stop here (sending
    // it targets would only be refused, and an e-stop would latch a hand that is already off).
    bool restarted = false;
    const auto rs =
        QObject::connect(&c, &ExoController::deviceRestarted, &c, [&](const QString& why) {
            restarted = true;
            failure =
                QStringLiteral("the hand controller restarted (%1); its servos are off").arg(why);
        });
    const bool finished = waitFor(
        [&] {
            if (failure || mode.finished()) {
                return true;
            }
            if (auto cmd = mode.update(steadyNs())) {
                if (auto queued = c.setTargets(*cmd); !queued) {
                    failure = QString::fromStdString(queued.error().message());
                }
            }
            return false;
        },
        120'000);
    QObject::disconnect(f);
    QObject::disconnect(r);
    QObject::disconnect(d);
    QObject::disconnect(p);
    QObject::disconnect(rs);
    if (restarted) {
        return reportError(QStringLiteral("exo: test-move stopped: %1").arg(*failure),
                           kExitFailure);
    }
    if (failure || !finished) {
        const auto stopped = c.emergencyStop();
        return reportError(
            QStringLiteral("exo: test-move aborted (%1): %2")
                .arg(stopped ? QStringLiteral("e-stop sent")
                             : QStringLiteral("e-stop NOT sent: %1")
                                   .arg(QString::fromStdString(stopped.error().message())),
                     failure.value_or(QStringLiteral("timed out"))),
            kExitFailure);
    }
    // Let the final status arrive, then leave the device idle (relaxed).
    if (auto e = command(
            c, [&] { return c.setMode(exo::DeviceMode::Idle); }, timeoutMs)) {
        return reportError(QStringLiteral("exo: test-move done, but idle was refused (the "
                                          "device's watchdog relaxes the hand): %1")
                               .arg(*e),
                           kExitFailure);
    }
    out << "test-move: done, peak-deg " << QString::number(peakDeci / 10.0, 'f', 1)
        << ", angles-deg "
        << (c.lastStatus() ? anglesText(c.lastStatus()->anglesDeci) : QStringLiteral("?")) << '\n';
    return kExitOk;
}

} // namespace

int runExo(const QStringList& arguments) {
    QCommandLineParser parser;
    parser.setApplicationDescription(
        QStringLiteral("Talk to the hand exoskeleton.\n\n"
                       "Actions:\n"
                       "  status        print device info, finger angles, mode and faults\n"
                       "  estop         latch the emergency stop (servos unpowered)\n"
                       "  clear-estop   release the emergency stop (the hand does not move)\n"
                       "  clear-faults  clear latched watchdog, stall and brown-out faults\n"
                       "  power-on      power the servos at the open angle (only when the hand\n"
                       "                is open and relaxed: nothing else powers them)\n"
                       "  test-move     one slow passive flexion and extension"));
    parser.addHelpOption();
    const QCommandLineOption port(QStringLiteral("port"),
                                  QStringLiteral("Serial port path, or 'simulated'."),
                                  QStringLiteral("PATH"));
    const QCommandLineOption baud(
        QStringLiteral("baud"), QStringLiteral("Baud rate (%1).").arg(engine::kExoDefaultBaudRate),
        QStringLiteral("N"), QString::number(engine::kExoDefaultBaudRate));
    const QCommandLineOption handOpen(
        QStringLiteral("hand-open-confirmed"),
        QStringLiteral("test-move: the hand is open and relaxed; power unpowered servos there."));
    const QCommandLineOption timeout(QStringLiteral("timeout-ms"),
                                     QStringLiteral("Connect/acknowledge timeout (3000)."),
                                     QStringLiteral("MS"), QStringLiteral("3000"));
    const QCommandLineOption range(QStringLiteral("range"),
                                   QStringLiteral("test-move: percent of the range (30)."),
                                   QStringLiteral("PCT"), QStringLiteral("30"));
    const QCommandLineOption speed(QStringLiteral("speed"),
                                   QStringLiteral("test-move: speed in deg/s (20)."),
                                   QStringLiteral("DPS"), QStringLiteral("20"));
    parser.addOptions({port, baud, timeout, range, speed, handOpen});
    parser.addPositionalArgument(
        QStringLiteral("action"),
        QStringLiteral("status | estop | clear-estop | clear-faults | power-on | test-move"));
    if (const auto exit = parseCommandLine(parser, arguments)) {
        return *exit;
    }
    const QStringList positional = parser.positionalArguments();
    if (positional.size() != 1) {
        return usageError(
            positional.isEmpty()
                ? QStringLiteral("exo: missing action (see exo --help)")
                : QStringLiteral("exo: unexpected argument '%1'").arg(positional.at(1)));
    }
    const QString action = positional.constFirst();
    const QStringList actions = {QStringLiteral("status"),      QStringLiteral("estop"),
                                 QStringLiteral("clear-estop"), QStringLiteral("clear-faults"),
                                 QStringLiteral("power-on"),    QStringLiteral("test-move")};
    if (!actions.contains(action)) {
        return usageError(QStringLiteral("exo: unknown action '%1' (see exo --help)").arg(action));
    }
    if (!parser.isSet(port) || parser.value(port).isEmpty()) {
        return usageError(QStringLiteral("exo: --port PATH|simulated is required"));
    }
    bool ok = false;
    const int baudRate = parser.value(baud).toInt(&ok);
    if (!ok || baudRate <= 0) {
        return usageError(
            QStringLiteral("exo: --baud '%1' is not a positive integer").arg(parser.value(baud)));
    }
    const int timeoutMs = parser.value(timeout).toInt(&ok);
    if (!ok || timeoutMs < 100 || timeoutMs > 60'000) {
        return usageError(
            QStringLiteral("exo: --timeout-ms '%1' must be 100..60000").arg(parser.value(timeout)));
    }
    const double rangePercent = parser.value(range).toDouble(&ok);
    if (!ok || rangePercent <= 0.0 || rangePercent > 100.0) {
        return usageError(
            QStringLiteral("exo: --range '%1' must be in (0, 100]").arg(parser.value(range)));
    }
    const double speedDps = parser.value(speed).toDouble(&ok);
    if (!ok || speedDps < 1.0 || speedDps > exo::kMaxSpeedCapDps) {
        return usageError(QStringLiteral("exo: --speed '%1' must be 1..%2 deg/s")
                              .arg(parser.value(speed))
                              .arg(exo::kMaxSpeedCapDps));
    }

    engine::ExoControllerOptions options;
    options.autoReconnect = false;
    ExoController controller(engine::makeExoLink(parser.value(port), baudRate), options);
    std::optional<QString> connectError;
    QObject::connect(&controller, &ExoController::connectionFailed, &controller,
                     [&](const Error& e) { connectError = QString::fromStdString(e.message()); });
    if (auto started = controller.start(); !started) {
        return reportError(
            QStringLiteral("exo: %1").arg(QString::fromStdString(started.error().message())),
            kExitFailure);
    }
    if (!waitFor([&] { return controller.lastStatus().has_value() || connectError; }, timeoutMs) ||
        connectError) {
        return reportError(QStringLiteral("exo: %1").arg(
                               connectError.value_or(QStringLiteral("no reply from %1 within %2 ms")
                                                         .arg(controller.link().description())
                                                         .arg(timeoutMs))),
                           kExitFailure);
    }
    QTextStream out(stdout);
    const QString link = controller.link().description();
    int rc = kExitOk;
    if (action == QLatin1String("status")) {
        printStatus(out, *controller.deviceInfo(), *controller.lastStatus(), link);
    } else if (action == QLatin1String("estop")) {
        if (auto e = command(
                controller, [&] { return controller.emergencyStop(); }, timeoutMs)) {
            rc = reportError(QStringLiteral("exo: e-stop: %1").arg(*e), kExitFailure);
        } else {
            out << "e-stop latched\n";
        }
    } else if (action == QLatin1String("clear-estop")) {
        if (auto e = command(
                controller, [&] { return controller.clearEmergencyStop(); }, timeoutMs)) {
            rc = reportError(QStringLiteral("exo: clear-estop: %1").arg(*e), kExitFailure);
        } else {
            out << "e-stop cleared (servos stay unpowered until power-on)\n";
        }
    } else if (action == QLatin1String("clear-faults")) {
        if (auto e = command(
                controller, [&] { return controller.clearFaults(); }, timeoutMs)) {
            rc = reportError(QStringLiteral("exo: clear-faults: %1").arg(*e), kExitFailure);
        } else {
            out << "faults cleared\n";
        }
    } else if (action == QLatin1String("power-on")) {
        if (auto e = command(
                controller, [&] { return controller.powerOnOpen(); }, timeoutMs)) {
            rc = reportError(QStringLiteral("exo: power-on: %1").arg(*e), kExitFailure);
        } else {
            out << "servos powered at the open angle\n";
        }
    } else {
        rc = testMove(controller, rangePercent, speedDps, timeoutMs, parser.isSet(handOpen), out);
    }
    out.flush();
    controller.stop();
    return rc;
}

} // namespace neurohand::cli
