// SPDX-License-Identifier: GPL-3.0-or-later
// NeuroHand exoskeleton firmware for an ESP32 board (Arduino-ESP32 core 2.x or 3.x): five FS90MG
// servos driven by LEDC PWM, the portable core from engine/src/exo (protocol, limits, speed ramp,
// 250 ms heartbeat watchdog, latched e-stop) compiled in via neurohand_core.cpp, calibrated limits
// in EEPROM, a supply-voltage brown-out monitor, a normally-closed e-stop button and an optional
// per-finger position feedback for stall detection. See README.md (build with build.sh).
#include "calibration.h"

#include <neurohand/engine/exo/crc16.h>
#include <neurohand/engine/exo/firmware_core.h>

#include <Arduino.h>
#include <EEPROM.h>
#include <esp_task_wdt.h>

namespace exo = neurohand::engine::exo;

namespace {

// --- wiring (ESP32 DevKit) ---
constexpr uint8_t kServoPins[exo::kFingerCount] = {13, 12, 14, 27, 26};
constexpr int8_t kFeedbackPins[exo::kFingerCount] = {-1, -1, -1, -1, -1}; // ADC pins, -1 = none
constexpr uint8_t kServoRailPin = 33;  // MOSFET gate: HIGH = 5 V servo rail on
constexpr uint8_t kSupplyAdcPin = 34;  // servo rail through a 10 k / 10 k divider
constexpr uint8_t kEStopPin = 25;      // NC button to GND, pull-up: HIGH = pressed or wire cut
constexpr uint8_t kLedPin = 2;
constexpr uint32_t kBaud = 115200;
constexpr uint32_t kTickMs = 10;
constexpr uint32_t kSupplyPeriodMs = 100;
constexpr uint32_t kPwmHz = 50;
constexpr uint8_t kPwmBits = 16;
constexpr uint32_t kPwmPeriodUs = 1000000UL / kPwmHz;
constexpr float kStallErrorDeg = 15.0F;
constexpr uint32_t kStallMs = 300;

// --- EEPROM image ---
constexpr uint32_t kMagic = 0x4E484558UL; // "NHEX"
struct EepromImage {
    uint32_t magic;
    uint16_t revision;
    exo::FirmwareConfig config;
    calibration::ServoMap servos[exo::kFingerCount];
    uint16_t crc;
};

uint16_t imageCrc(const EepromImage& image) {
    return exo::crc16Ccitt(reinterpret_cast<const uint8_t*>(&image),
                           offsetof(EepromImage, crc));
}

EepromImage loadCalibration() {
    EEPROM.begin(sizeof(EepromImage));
    EepromImage image;
    EEPROM.get(0, image);
    const bool valid = image.magic == kMagic && image.crc == imageCrc(image);
    if (!valid || image.revision != calibration::kCalibrationRevision) {
        image.magic = kMagic;
        image.revision = calibration::kCalibrationRevision;
        image.config = calibration::firmwareConfig();
        for (size_t i = 0; i < exo::kFingerCount; ++i) {
            image.servos[i] = calibration::kServoMaps[i];
        }
        image.crc = imageCrc(image);
        EEPROM.put(0, image);
        EEPROM.commit();
    }
    return image;
}

EepromImage g_image;
exo::FirmwareCore* g_core = nullptr;
uint32_t g_lastTickMs = 0;
uint32_t g_lastSupplyMs = 0;
uint32_t g_stallSinceMs[exo::kFingerCount] = {};

void pwmAttach(size_t finger) {
#if ESP_ARDUINO_VERSION_MAJOR >= 3
    ledcAttach(kServoPins[finger], kPwmHz, kPwmBits);
#else
    ledcSetup(static_cast<uint8_t>(finger), kPwmHz, kPwmBits);
    ledcAttachPin(kServoPins[finger], static_cast<uint8_t>(finger));
#endif
}

void pwmWriteUs(size_t finger, uint32_t pulseUs) {
    const uint32_t duty = pulseUs * ((1UL << kPwmBits) - 1) / kPwmPeriodUs;
#if ESP_ARDUINO_VERSION_MAJOR >= 3
    ledcWrite(kServoPins[finger], duty);
#else
    ledcWrite(static_cast<uint8_t>(finger), duty);
#endif
}

/// Finger angle (°) → pulse width (µs) through the calibrated map of that servo.
uint32_t pulseFor(size_t finger, float fingerDeg) {
    const auto& map = g_image.servos[finger];
    const float servoDeg = map.reversed ? 180.0F - fingerDeg : fingerDeg;
    const float span = static_cast<float>(map.pulseAt180Us) - static_cast<float>(map.pulseAt0Us);
    return static_cast<uint32_t>(static_cast<float>(map.pulseAt0Us) + span * servoDeg / 180.0F +
                                 0.5F);
}

void driveServos() {
    bool anyPowered = false;
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        if (g_core->servoPowered(i)) {
            pwmWriteUs(i, pulseFor(i, g_core->outputDeg(i)));
            anyPowered = true;
        } else {
            pwmWriteUs(i, 0); // no pulses: the servo stops driving
        }
    }
    digitalWrite(kServoRailPin, anyPowered ? HIGH : LOW);
}

void checkStall(uint32_t now) {
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        if (kFeedbackPins[i] < 0 || !g_core->servoPowered(i)) {
            g_stallSinceMs[i] = 0;
            continue;
        }
        // Feedback: the servo's potentiometer wiper, 0..3.3 V over servo 0..180°.
        const float servoDeg = analogReadMilliVolts(kFeedbackPins[i]) * 180.0F / 3300.0F;
        const float fingerDeg = g_image.servos[i].reversed ? 180.0F - servoDeg : servoDeg;
        const float error = fabsf(fingerDeg - g_core->outputDeg(i));
        if (error < kStallErrorDeg) {
            g_stallSinceMs[i] = 0;
        } else if (g_stallSinceMs[i] == 0) {
            g_stallSinceMs[i] = now;
        } else if (now - g_stallSinceMs[i] >= kStallMs) {
            g_core->reportStall(i);
            g_stallSinceMs[i] = 0;
        }
    }
}

void startHardwareWatchdog() {
    // A hung loop resets the board; after reset the hand starts open and idle.
#if ESP_ARDUINO_VERSION_MAJOR >= 3
    const esp_task_wdt_config_t config = {2000, 0, true};
    esp_task_wdt_reconfigure(&config);
#else
    esp_task_wdt_init(2, true);
#endif
    esp_task_wdt_add(nullptr);
}

} // namespace

void setup() {
    pinMode(kServoRailPin, OUTPUT);
    digitalWrite(kServoRailPin, LOW);
    pinMode(kEStopPin, INPUT_PULLUP);
    pinMode(kLedPin, OUTPUT);
    Serial.begin(kBaud);
    g_image = loadCalibration();
    static exo::FirmwareCore core(g_image.config, millis());
    g_core = &core;
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        pwmAttach(i);
    }
    driveServos();
    startHardwareWatchdog();
    g_lastTickMs = millis();
}

void loop() {
    esp_task_wdt_reset();
    const uint32_t now = millis();
    uint8_t rx[64];
    while (Serial.available() > 0) {
        const size_t n = Serial.readBytes(rx, min(static_cast<int>(sizeof rx), Serial.available()));
        g_core->receive(rx, n, now);
    }
    if (digitalRead(kEStopPin) == HIGH) {
        g_core->emergencyStop();
    }
    if (now - g_lastSupplyMs >= kSupplyPeriodMs) {
        g_lastSupplyMs = now;
        g_core->reportSupplyMv(static_cast<uint16_t>(analogReadMilliVolts(kSupplyAdcPin) * 2));
    }
    if (now - g_lastTickMs >= kTickMs) {
        g_lastTickMs = now;
        g_core->tick(now);
        checkStall(now);
        driveServos();
        // LED: steady = heartbeat live; fast blink = invalid calibration fell back to defaults.
        const bool blink = !g_core->configValid() && ((now / 100) % 2 == 0);
        digitalWrite(kLedPin, g_core->heartbeatLive(now) != blink ? HIGH : LOW);
    }
    uint8_t tx[128];
    for (size_t n = g_core->takeOutput(tx, sizeof tx); n > 0;
         n = g_core->takeOutput(tx, sizeof tx)) {
        Serial.write(tx, n);
    }
}
