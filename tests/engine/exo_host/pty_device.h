// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// The far end of a real pseudo-terminal pair: the firmware core served by a thread that reads
// and writes the master side, with switchable link faults (corruption, drops, garbage, a pulled
// cable, lost heartbeats). The host opens the slave path with QSerialPort.

#include <neurohand/engine/exo/firmware_core.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <mutex>
#include <optional>
#include <random>
#include <stop_token>
#include <string>
#include <thread>
#include <vector>

namespace neurohand::test {

namespace exo = neurohand::engine::exo;

/// A pseudo-terminal pair in raw mode, its master non-blocking: the device side reads and
/// writes `master`; the host opens `slavePath`. `slave` stays open so that the master sees no
/// hang-up before the host opens the port. Throws std::runtime_error when none can be had.
struct RawPty {
    int master = -1;
    int slave = -1;
    std::string slavePath;
};
[[nodiscard]] RawPty openRawPty();

/// Link faults applied by the device thread. All probabilities are per read/write chunk.
struct LinkFaults {
    double corruptInbound = 0.0;  ///< flip one bit in a chunk from the host
    double corruptOutbound = 0.0; ///< flip one bit in a chunk to the host
    double dropInbound = 0.0;     ///< discard a chunk from the host
    double dropOutbound = 0.0;    ///< discard a reply to the host
    bool deafen = false;          ///< discard everything from the host (heartbeat loss)
    /// The device answers every SET_TARGETS with NACK FAULTED instead of moving (a board that
    /// refuses motion); everything else reaches the firmware.
    bool refuseSetTargets = false;
    /// What happens once, right after the device answered its first POWER_ON: nothing, the
    /// board's e-stop button pressed, or the controller resetting (a new boot, unpowered).
    enum class AfterFirstPowerOn { Nothing, PressEStop, Reset };
    AfterFirstPowerOn afterFirstPowerOn = AfterFirstPowerOn::Nothing;
    /// The controller resets just before the next SET_TARGETS reaches it (once): the host
    /// first learns of the restart from that command's NACK HELLO_REQUIRED.
    bool resetBeforeNextSetTargets = false;
};

/// One control tick as seen by the device.
struct TickRecord {
    std::uint32_t nowMs = 0;
    bool heartbeatLive = false;
    std::array<float, exo::kFingerCount> outputsDeg{};
    std::uint8_t powerMask = 0;
};

/// A valid frame the firmware received, with its arrival time (steady clock).
struct ReceivedFrame {
    exo::Command command{};
    std::uint8_t seq = 0;
    std::chrono::steady_clock::time_point at;
};

class PtyDevice {
public:
    explicit PtyDevice(const exo::FirmwareConfig& config = {}, std::uint32_t seed = 1);
    ~PtyDevice();
    PtyDevice(const PtyDevice&) = delete;
    PtyDevice& operator=(const PtyDevice&) = delete;

    /// Path of the slave side, for QSerialPort ("/dev/pts/N").
    [[nodiscard]] const std::string& slavePath() const { return m_slavePath; }

    void setFaults(const LinkFaults& faults);
    /// Writes `count` random bytes to the host and feeds `count` random bytes to the firmware.
    void injectGarbage(std::size_t count);
    /// Closes the master side (the cable is pulled); the board keeps running without I/O.
    void closeMaster();

    /// A reset of the board: a new firmware core over the same (in-memory) non-volatile storage.
    void simulateReset(exo::ResetCause cause);
    /// The patient or therapist moves an unpowered finger (ignored while powered).
    void moveFingerByHand(std::size_t finger, std::uint16_t angleDeci);
    /// The finger is held where it is (the patient's hand, a catch): it no longer follows its
    /// servo, so a feedback finger's reading stays behind its output (a stall).
    void blockFinger(std::size_t finger, bool blocked);
    /// Where the finger physically is (a powered servo takes it along), 0.1°.
    [[nodiscard]] std::uint16_t handAngleDeci(std::size_t finger);
    /// Largest |servo output − finger position| at a power-on so far, 0.1°.
    [[nodiscard]] std::uint16_t maxPowerOnJumpDeci();
    [[nodiscard]] std::vector<ReceivedFrame> received();
    /// The board's own e-stop button is pressed (FirmwareCore::emergencyStop).
    void pressEStopButton();
    /// The board's e-stop button held down (true) or let go (FirmwareCore::setEStopButton):
    /// while it is held, CLEAR_ESTOP is refused.
    void holdEStopButton(bool held);

    [[nodiscard]] exo::DeviceStatus status();
    [[nodiscard]] std::vector<TickRecord> history();
    [[nodiscard]] exo::FrameParser::Stats parserStats();
    [[nodiscard]] std::uint32_t nowMs() const;

private:
    void run(const std::stop_token& stop);
    void writeToHost(std::vector<std::uint8_t> bytes);
    void deliverToCore(const std::uint8_t* data, std::size_t size, std::uint32_t now);
    void followServos();

    int m_master = -1;
    int m_slave = -1;
    std::string m_slavePath;
    std::chrono::steady_clock::time_point m_start;
    std::mutex m_mutex; // guards everything below
    exo::MemoryFirmwareStorage m_storage;
    exo::FirmwareConfig m_config;
    std::optional<exo::FirmwareCore> m_core;
    LinkFaults m_faults;
    std::mt19937 m_rng;
    std::vector<TickRecord> m_history;
    bool m_powerOnSeen = false; ///< a POWER_ON reached the core (afterFirstPowerOn)
    bool m_afterPowerOnDone = false;
    exo::FrameParser m_inboundLog;
    exo::FrameParser m_refuseFilter; ///< splits frames while refuseSetTargets is on
    std::vector<ReceivedFrame> m_received;
    std::array<std::uint16_t, exo::kFingerCount> m_handDeci{};
    std::array<bool, exo::kFingerCount> m_wasPowered{};
    std::array<bool, exo::kFingerCount> m_blocked{};
    std::uint16_t m_maxJumpDeci = 0;
    std::vector<std::uint8_t> m_pendingGarbageIn;
    bool m_masterClosed = false;
    std::jthread m_thread; // last: starts after everything it uses exists
};

} // namespace neurohand::test
