// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

// Per-hand calibration, written to EEPROM on the first boot after kCalibrationRevision changes.
// Edit for each fitted hand, bump the revision, flash. Afterwards EEPROM is authoritative.

#include <neurohand/engine/exo/firmware_core.h>

#include <stdint.h>

namespace calibration {

constexpr uint16_t kCalibrationRevision = 2;

/// Pulse mapping of one finger's servo: pulse width at servo 0° and at servo 180°, whether the
/// servo is mounted mirrored (finger angle a drives the servo to 180° − a), and — for a servo with
/// position feedback (FS90-FB-style analogue output, see README.md) — the feedback voltage at
/// servo 0° and at servo 180° (measure them in the calibration step; 0/0 when not wired).
struct ServoMap {
    uint16_t pulseAt0Us;
    uint16_t pulseAt180Us;
    uint8_t reversed;
    uint16_t feedbackMvAt0;
    uint16_t feedbackMvAt180;
};

// FS90MG: ~500 µs at 0°, ~2500 µs at 180° (measure each servo: they differ by ±50 µs).
// Feedback defaults: a 0.3–3.0 V output over 0–180° (measure yours).
// Order: thumb, index, middle, ring, little.
constexpr ServoMap kServoMaps[neurohand::engine::exo::kFingerCount] = {{500, 2500, 0, 300, 3000},
                                                                       {500, 2500, 0, 300, 3000},
                                                                       {500, 2500, 0, 300, 3000},
                                                                       {500, 2500, 1, 300, 3000},
                                                                       {500, 2500, 1, 300, 3000}};

/// Limits in 0.1° of finger angle: 0 = fully open. FS90MG usable range 120° per finger.
inline neurohand::engine::exo::FirmwareConfig firmwareConfig() {
    neurohand::engine::exo::FirmwareConfig c;
    for (auto& limit : c.limits) {
        limit.minDeci = 0;
        limit.maxDeci = 1200;
    }
    c.speedCapDps = 60;   // °/s: a full 120° closure takes 2 s
    c.relaxSpeedDps = 30; // °/s: watchdog relax
    c.accelerationDps2 = 240;
    c.heartbeatTimeoutMs = 250;
    c.brownOutMv = 4300; // 5 V servo supply, measured before the rail switch (3000..5000 allowed)
    return c;
}

} // namespace calibration
