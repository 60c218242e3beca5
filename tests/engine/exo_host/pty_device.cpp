// SPDX-License-Identifier: GPL-3.0-or-later
#include "pty_device.h"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>

namespace neurohand::test {

RawPty openRawPty() {
    RawPty pty;
    char name[128] = {};
    if (openpty(&pty.master, &pty.slave, name, nullptr, nullptr) != 0) {
        throw std::runtime_error("openpty failed");
    }
    termios raw{};
    tcgetattr(pty.slave, &raw);
    cfmakeraw(&raw);
    tcsetattr(pty.slave, TCSANOW, &raw);
    pty.slavePath = name;
    fcntl(pty.master, F_SETFL, fcntl(pty.master, F_GETFL) | O_NONBLOCK);
    return pty;
}

PtyDevice::PtyDevice(const exo::FirmwareConfig& config, std::uint32_t seed)
    : m_start(std::chrono::steady_clock::now())
    , m_config(config)
    , m_rng(seed) {
    m_core.emplace(m_config, m_storage, exo::BootInfo{exo::ResetCause::PowerOn, seed}, 0);
    const RawPty pty = openRawPty();
    m_master = pty.master;
    m_slave = pty.slave; // never read: it only keeps the master from a hang-up
    m_slavePath = pty.slavePath;
    m_thread = std::jthread([this](const std::stop_token& stop) { run(stop); });
}

PtyDevice::~PtyDevice() {
    m_thread.request_stop();
    m_thread.join();
    std::lock_guard lock(m_mutex);
    if (!m_masterClosed) {
        ::close(m_master);
    }
    ::close(m_slave);
}

std::uint32_t PtyDevice::nowMs() const {
    return static_cast<std::uint32_t>(std::chrono::duration_cast<std::chrono::milliseconds>(
                                          std::chrono::steady_clock::now() - m_start)
                                          .count());
}

void PtyDevice::setFaults(const LinkFaults& faults) {
    std::lock_guard lock(m_mutex);
    m_faults = faults;
}

void PtyDevice::injectGarbage(std::size_t count) {
    std::vector<std::uint8_t> toHost(count);
    std::lock_guard lock(m_mutex);
    for (auto& b : toHost) {
        b = static_cast<std::uint8_t>(m_rng() % 4 == 0 ? exo::kStartByte : m_rng());
    }
    for (std::size_t i = 0; i < count; ++i) {
        m_pendingGarbageIn.push_back(
            static_cast<std::uint8_t>(m_rng() % 4 == 0 ? exo::kStartByte : m_rng()));
    }
    if (!m_masterClosed) {
        writeToHost(std::move(toHost));
    }
}

void PtyDevice::closeMaster() {
    std::lock_guard lock(m_mutex);
    if (!m_masterClosed) {
        ::close(m_master);
        m_masterClosed = true;
    }
}

void PtyDevice::simulateReset(exo::ResetCause cause) {
    std::lock_guard lock(m_mutex);
    m_core.emplace(m_config, m_storage, exo::BootInfo{cause, static_cast<std::uint32_t>(m_rng())},
                   nowMs());
    m_wasPowered.fill(false);
}

void PtyDevice::moveFingerByHand(std::size_t finger, std::uint16_t angleDeci) {
    std::lock_guard lock(m_mutex);
    if (finger < exo::kFingerCount && !m_core->servoPowered(finger)) {
        m_handDeci[finger] = angleDeci;
    }
}

void PtyDevice::blockFinger(std::size_t finger, bool blocked) {
    std::lock_guard lock(m_mutex);
    if (finger < exo::kFingerCount) {
        m_blocked[finger] = blocked;
    }
}

std::uint16_t PtyDevice::handAngleDeci(std::size_t finger) {
    std::lock_guard lock(m_mutex);
    return m_handDeci.at(finger);
}

std::uint16_t PtyDevice::maxPowerOnJumpDeci() {
    std::lock_guard lock(m_mutex);
    return m_maxJumpDeci;
}

std::vector<ReceivedFrame> PtyDevice::received() {
    std::lock_guard lock(m_mutex);
    return m_received;
}

void PtyDevice::deliverToCore(const std::uint8_t* data, std::size_t size, std::uint32_t now) {
    // Called with m_mutex held.
    const auto at = std::chrono::steady_clock::now();
    bool resetFirst = false;
    m_inboundLog.parse(data, size, [&](exo::ParseStatus s, const exo::Frame& f) {
        if (s == exo::ParseStatus::Frame && m_faults.resetBeforeNextSetTargets &&
            f.command == static_cast<std::uint8_t>(exo::Command::SetTargets)) {
            m_faults.resetBeforeNextSetTargets = false;
            resetFirst = true;
        }
        if (s == exo::ParseStatus::Frame) {
            m_received.push_back({static_cast<exo::Command>(f.command), f.seq, at});
            m_powerOnSeen =
                m_powerOnSeen || f.command == static_cast<std::uint8_t>(exo::Command::PowerOn);
        }
    });
    if (m_faults.refuseSetTargets) {
        m_refuseFilter.parse(data, size, [&](exo::ParseStatus s, const exo::Frame& f) {
            if (s != exo::ParseStatus::Frame) {
                return;
            }
            std::uint8_t frame[exo::kMaxFrameSize];
            if (f.command == static_cast<std::uint8_t>(exo::Command::SetTargets)) {
                const std::uint8_t nack[2] = {f.command,
                                              static_cast<std::uint8_t>(exo::NackCode::Faulted)};
                const std::size_t n =
                    exo::encodeFrame(f.seq, static_cast<std::uint8_t>(exo::Command::Nack), nack, 2,
                                     frame, sizeof frame);
                if (!m_masterClosed) {
                    writeToHost(std::vector<std::uint8_t>(frame, frame + n));
                }
                return;
            }
            const std::size_t n =
                exo::encodeFrame(f.seq, f.command, f.payload.data(), f.length, frame, sizeof frame);
            m_core->receive(frame, n, now);
        });
        followServos();
        return;
    }
    if (resetFirst) {
        m_core.emplace(m_config, m_storage,
                       exo::BootInfo{exo::ResetCause::Panic, static_cast<std::uint32_t>(m_rng())},
                       now);
        m_wasPowered.fill(false);
    }
    m_core->receive(data, size, now);
    followServos();
}

void PtyDevice::pressEStopButton() {
    std::lock_guard lock(m_mutex);
    m_core->emergencyStop();
}

void PtyDevice::holdEStopButton(bool held) {
    std::lock_guard lock(m_mutex);
    m_core->setEStopButton(held);
}

void PtyDevice::followServos() {
    // Called with m_mutex held.
    for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
        const bool powered = m_core->servoPowered(i);
        if (powered) {
            const auto out = m_core->outputDeci(i);
            if (!m_wasPowered[i]) {
                const auto jump = static_cast<std::uint16_t>(
                    std::abs(static_cast<int>(out) - static_cast<int>(m_handDeci[i])));
                m_maxJumpDeci = std::max(m_maxJumpDeci, jump);
            }
            if (!m_blocked[i]) {
                m_handDeci[i] = out;
            }
        }
        m_wasPowered[i] = powered;
    }
}

exo::DeviceStatus PtyDevice::status() {
    std::lock_guard lock(m_mutex);
    return m_core->status(nowMs());
}

std::vector<TickRecord> PtyDevice::history() {
    std::lock_guard lock(m_mutex);
    return m_history;
}

exo::FrameParser::Stats PtyDevice::parserStats() {
    std::lock_guard lock(m_mutex);
    return m_core->parserStats();
}

void PtyDevice::writeToHost(std::vector<std::uint8_t> bytes) {
    // Called with m_mutex held. The pty buffer is far larger than our traffic; a short write
    // would only lose bytes, which the protocol tolerates.
    std::size_t done = 0;
    while (done < bytes.size()) {
        const ssize_t n = ::write(m_master, bytes.data() + done, bytes.size() - done);
        if (n <= 0) {
            if (n < 0 && errno == EINTR) {
                continue;
            }
            return;
        }
        done += static_cast<std::size_t>(n);
    }
}

void PtyDevice::run(const std::stop_token& stop) {
    std::uint32_t nextTickMs = 0; // the board reads its sensors once at boot, then every 10 ms
    std::vector<std::uint8_t> buffer(512);
    while (!stop.stop_requested()) {
        bool closed = false;
        {
            std::lock_guard lock(m_mutex);
            closed = m_masterClosed;
        }
        if (!closed) {
            pollfd pfd{m_master, POLLIN, 0};
            ::poll(&pfd, 1, 2);
        } else {
            std::this_thread::sleep_for(std::chrono::milliseconds(2)); // board clock, not a wait
        }
        std::lock_guard lock(m_mutex);
        const std::uint32_t now = nowMs();
        if (!m_pendingGarbageIn.empty()) {
            deliverToCore(m_pendingGarbageIn.data(), m_pendingGarbageIn.size(), now);
            m_pendingGarbageIn.clear();
        }
        if (!m_masterClosed) {
            const ssize_t n = ::read(m_master, buffer.data(), buffer.size());
            if (n > 0) {
                std::vector<std::uint8_t> chunk(buffer.begin(), buffer.begin() + n);
                std::uniform_real_distribution<double> u(0.0, 1.0);
                const bool drop = m_faults.deafen || u(m_rng) < m_faults.dropInbound;
                if (!drop) {
                    if (u(m_rng) < m_faults.corruptInbound) {
                        chunk[m_rng() % chunk.size()] ^=
                            static_cast<std::uint8_t>(1U << (m_rng() % 8));
                    }
                    deliverToCore(chunk.data(), chunk.size(), now);
                }
            }
        }
        if (now >= nextTickMs) {
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                m_core->reportMeasuredDeci(i, m_handDeci[i], now); // feedback fingers only
            }
            m_core->tick(now);
            followServos();
            nextTickMs = now + 10;
            TickRecord record;
            record.nowMs = now;
            record.heartbeatLive = m_core->heartbeatLive(now);
            record.powerMask = m_core->status(now).powerMask;
            for (std::size_t i = 0; i < exo::kFingerCount; ++i) {
                record.outputsDeg[i] = m_core->outputDeg(i);
            }
            m_history.push_back(record);
        }
        std::vector<std::uint8_t> out(m_core->pendingOutput());
        out.resize(m_core->takeOutput(out.data(), out.size()));
        if (!out.empty() && !m_masterClosed) {
            std::uniform_real_distribution<double> u(0.0, 1.0);
            if (u(m_rng) >= m_faults.dropOutbound) {
                if (u(m_rng) < m_faults.corruptOutbound) {
                    out[m_rng() % out.size()] ^= static_cast<std::uint8_t>(1U << (m_rng() % 8));
                }
                writeToHost(std::move(out));
            }
        }
        // After its answer went out (above): the e-stop button, or a reset.
        if (m_powerOnSeen && !m_afterPowerOnDone &&
            m_faults.afterFirstPowerOn != LinkFaults::AfterFirstPowerOn::Nothing) {
            m_afterPowerOnDone = true;
            if (m_faults.afterFirstPowerOn == LinkFaults::AfterFirstPowerOn::PressEStop) {
                m_core->emergencyStop();
            } else {
                m_core.emplace(
                    m_config, m_storage,
                    exo::BootInfo{exo::ResetCause::Software, static_cast<std::uint32_t>(m_rng())},
                    now);
                m_wasPowered.fill(false);
            }
        }
    }
}

} // namespace neurohand::test
