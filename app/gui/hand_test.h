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
class HandTest : public QObject {
    Q_OBJECT
public:
    struct Options {
        double gripPercent = 40.0; ///< how far the fingers close
        double speedDps = 15.0;    ///< slow: a first movement on a new patient's hand
        int timeoutMs = 30000;     ///< the whole test
    };

    HandTest(QString port, Options options, QObject* parent = nullptr);
    ~HandTest() override;

    /// Starts the test; finished() follows exactly once.
    void start();

Q_SIGNALS:
    void finished(bool ok, const QString& text);

private:
    void onConnected(const engine::exo::DeviceInfo& info);
    void onStatus(const engine::exo::DeviceStatus& status);
    void finish(bool ok, const QString& text);

    enum class Phase { Connecting, Closing, Opening, Done };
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
