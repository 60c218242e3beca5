// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/exo/modes.h>

#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

namespace neurohand::app {

/// "Test the hand" of the first-run set-up: connects the exoskeleton on `port` ("simulated" or a
/// serial port), closes every finger slowly to `gripPercent` of its range, opens it again, and
/// reports whether the device did it (its status angles reached the target and came back).
/// The hand is left idle (relaxed) in every outcome. GUI thread.
///
/// Protocol version 2 boots the servos unpowered, and only the therapist may say where the fingers
/// are: when a servo is unpowered (or an e-stop/fault is latched), the test emits
/// handOpenConfirmationNeeded() and waits; confirmHandOpen() (the therapist confirmed "the hand is
/// open and relaxed") clears the latches, powers the servos at the open angle and goes on. With
/// Options::handOpenConfirmed the question was asked before start(). Nobody connected to the
/// signal and no prior confirmation: the test fails at once with a message saying so.
class HandTest : public QObject {
    Q_OBJECT
public:
    struct Options {
        double gripPercent = 40.0;      ///< how far the fingers close
        double speedDps = 15.0;         ///< slow: a first movement on a new patient's hand
        int timeoutMs = 30000;          ///< the whole test
        bool handOpenConfirmed = false; ///< the therapist already confirmed the hand is open
    };

    HandTest(QString port, Options options, QObject* parent = nullptr);
    ~HandTest() override;

    /// Starts the test; finished() follows exactly once.
    void start();
    /// The therapist confirmed that the hand is open and relaxed: clear, power at open, go on.
    void confirmHandOpen();
    /// The therapist declined: finished(false, ...).
    void cancel();
    /// STOP: the device's emergency stop (latched; the next test's confirmation releases it),
    /// then finished(false, ...).
    void emergencyStop();

Q_SIGNALS:
    void finished(bool ok, const QString& text);
    /// Ask the therapist to check that the hand is open and relaxed (see the class comment).
    void handOpenConfirmationNeeded();

private:
    void onConnected(const engine::exo::DeviceInfo& info);
    void powerAndMove();
    void move();
    void onStatus(const engine::exo::DeviceStatus& status);
    void finish(bool ok, const QString& text);

    enum class Phase { Connecting, AwaitingConfirmation, PoweringOn, Closing, Opening, Done };
    QString m_port;
    Options m_options;
    std::unique_ptr<engine::ExoController> m_exo;
    std::optional<engine::exo::HandLimits> m_limits;
    Phase m_phase = Phase::Connecting;
    std::uint16_t m_closedTargetDeci = 0; ///< index finger target when closed
    QTimer m_timeout;
    QTimer m_poll;
};

} // namespace neurohand::app
