// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/exo/firmware_core.h>

#include <QElapsedTimer>
#include <QTimer>

namespace neurohand::engine {

/// The simulated exoskeleton: the real firmware core (FirmwareCore) running in-process, ticked
/// every `tickMs` by a QTimer against a steady clock, its servo outputs taken as the finger
/// angles. Used for demos, therapist training and CLI checks without hardware.
/// Replies are delivered asynchronously (queued), as from a real port.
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
    [[nodiscard]] const exo::FirmwareCore& core() const noexcept { return m_core; }
    /// Hardware hooks of the simulated board (a demo "stall" or "brown-out" button).
    void reportStall(std::size_t finger);
    void reportSupplyMv(std::uint16_t supplyMv);

private:
    [[nodiscard]] std::uint32_t nowMs() const;
    void onTick();
    void flushOutput();

    exo::FirmwareCore m_core;
    QElapsedTimer m_clock;
    QTimer m_tickTimer;
    bool m_open = false;
    bool m_flushQueued = false;
};

} // namespace neurohand::engine
