// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Portable firmware core (C++17, no heap): the non-volatile state of the device. The sketch keeps
// it in ESP32 NVS (Preferences), the simulated exoskeleton and the tests in memory.

#include <cstdint>

namespace neurohand::engine::exo {

/// What survives a reset of the board (docs/exo-protocol.md, "Non-volatile state").
struct PersistentState {
    std::uint32_t bootCounter = 0; ///< incremented and saved at every boot
    bool eStopLatched = false;     ///< the e-stop latch: a reset while latched stays latched
};

/// Result of FirmwareStorage::load().
enum class StorageLoad : std::uint8_t {
    Ok,    ///< `out` holds the stored state
    Blank, ///< nothing stored yet (first boot after an erase): the core starts unlatched
    Error, ///< unreadable: the core starts with the e-stop latched (fail safe)
};

/// Non-volatile storage of PersistentState. Called only from the core's thread; save() is called
/// at boot and whenever the latch changes (rarely), never in a control loop. Not owned by the
/// core: it must outlive it, and a new core over the same storage models a reset.
class FirmwareStorage {
public:
    [[nodiscard]] virtual StorageLoad load(PersistentState& out) noexcept = 0;
    /// Returns false when the write failed; the core retries at every tick until it succeeds.
    [[nodiscard]] virtual bool save(const PersistentState& state) noexcept = 0;

protected:
    FirmwareStorage() = default;
    FirmwareStorage(const FirmwareStorage&) = default;
    FirmwareStorage& operator=(const FirmwareStorage&) = default;
    ~FirmwareStorage() = default; // not deleted through this interface (no heap on the board)
};

/// Storage in RAM, for the simulated exoskeleton and the tests: it survives a new FirmwareCore
/// (a simulated reset), not the process. `failWrites` makes save() fail (tests).
class MemoryFirmwareStorage final : public FirmwareStorage {
public:
    [[nodiscard]] StorageLoad load(PersistentState& out) noexcept override {
        if (!m_written) {
            return StorageLoad::Blank;
        }
        out = m_state;
        return StorageLoad::Ok;
    }
    [[nodiscard]] bool save(const PersistentState& state) noexcept override {
        if (failWrites) {
            return false;
        }
        m_state = state;
        m_written = true;
        ++writes;
        return true;
    }
    [[nodiscard]] const PersistentState& state() const noexcept { return m_state; }

    bool failWrites = false;
    std::uint32_t writes = 0;

private:
    PersistentState m_state;
    bool m_written = false;
};

} // namespace neurohand::engine::exo
