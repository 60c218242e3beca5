// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/firmware_storage.h>

#include <QElapsedTimer>
#include <QTimer>

#include <array>
#include <optional>

namespace neurohand::engine {

/// The simulated exoskeleton: the real firmware core (FirmwareCore, protocol version 2) running
/// in-process over in-memory non-volatile storage, ticked every `tickMs` by a QTimer against a
/// steady clock, its servo outputs taken as the finger angles. Like the real device it boots with
/// every servo unpowered and needs HELLO, a heartbeat and POWER_ON before it moves. Used for
/// demos, therapist training and CLI checks without hardware.
///
/// It also models the hand itself: a powered servo takes its finger with it; an unpowered finger
/// stays where it is until moveFingerByHand(). Fingers in `config.feedbackMask` report that
/// position as their measured angle. Replies are delivered asynchronously (queued), as from a
/// real port. One thread: the thread of the controller that owns it.
class SimulatedExoLink final : public ExoLink {
    Q_OBJECT
public:
    explicit SimulatedExoLink(const exo::FirmwareConfig& config = {}, int tickMs = 10,
                              QObject* parent = nullptr);

    [[nodiscard]] Result<void> open() override;
    void close() override;
    [[nodiscard]] bool isOpen() const override { return m_open; }
    [[nodiscard]] Result<void> write(const QByteArray& bytes) override;
    [[nodiscard]] QString description() const override;

    /// The simulated firmware, for display (finger angles). Same thread as the link.
    [[nodiscard]] const exo::FirmwareCore& core() const noexcept { return *m_core; }
    /// Hardware hooks of the simulated board (demo "stall", "brown-out", "e-stop button").
    void reportStall(std::size_t finger);
    void reportSupplyMv(std::uint16_t supplyMv);
    void pressEStopButton();
    /// A reset of the board (watchdog, supply dip, EN pin): a new core over the same storage,
    /// so a latched e-stop stays latched and every servo boots unpowered. Bytes in flight are
    /// lost; the host learns of it from HELLO_REQUIRED or the new boot identity.
    void simulateReset(exo::ResetCause cause = exo::ResetCause::Watchdog);
    /// Someone moves an unpowered finger (ignored while its servo is powered: it holds).
    void moveFingerByHand(std::size_t finger, std::uint16_t angleDeci);
    /// Where the finger physically is, 0.1°.
    [[nodiscard]] std::uint16_t handAngleDeci(std::size_t finger) const noexcept;
    /// Largest |servo output − finger position| at any power-on so far, 0.1°: how far a servo
    /// jumped when it was powered (0 when every POWER_ON matched the hand).
    [[nodiscard]] std::uint16_t maxPowerOnJumpDeci() const noexcept { return m_maxJumpDeci; }
    [[nodiscard]] const exo::MemoryFirmwareStorage& storage() const noexcept { return m_storage; }

private:
    [[nodiscard]] std::uint32_t nowMs() const;
    void boot(exo::ResetCause cause);
    void followServos();
    void onTick();
    void flushOutput();

    exo::FirmwareConfig m_config;
    exo::MemoryFirmwareStorage m_storage; // outlives every core (declared before it)
    std::optional<exo::FirmwareCore> m_core;
    std::array<std::uint16_t, exo::kFingerCount> m_handDeci{};
    std::array<bool, exo::kFingerCount> m_wasPowered{};
    std::uint16_t m_maxJumpDeci = 0;
    std::uint32_t m_bootNonce = 0;
    QElapsedTimer m_clock;
    QTimer m_tickTimer;
    bool m_open = false;
    bool m_flushQueued = false;
};

} // namespace neurohand::engine
