// SPDX-License-Identifier: GPL-3.0-or-later
// NeuroHand exoskeleton firmware for an ESP32 board (Arduino-ESP32 core 2.x or 3.x), protocol
// version 2: five FS90MG servos driven by LEDC PWM, the portable core from engine/src/exo
// (protocol, limits, speed ramp, 250 ms heartbeat watchdog, latched e-stop, power-on rules, stall
// detection from position feedback) compiled in via neurohand_core.cpp, calibration in EEPROM,
// the boot counter and the e-stop latch in NVS (Preferences), a brown-out monitor on the servo
// supply, a normally-closed e-stop button and optional per-finger position feedback. See
// README.md (build with build.sh).
#include "calibration.h"

#include <neurohand/engine/exo/crc16.h>
#include <neurohand/engine/exo/firmware_core.h>
#include <neurohand/engine/exo/firmware_storage.h>

#include <Arduino.h>
#include <EEPROM.h>
#include <Preferences.h>
#include <esp_system.h>
#include <esp_task_wdt.h>
#if __has_include(<esp_random.h>)
#include <esp_random.h>
#endif

namespace exo = neurohand::engine::exo;

namespace {

// --- wiring (ESP32 DevKit), see README.md ---
constexpr uint8_t kServoPins[exo::kFingerCount] = {13, 12, 14, 27, 26};
// Position feedback (analogue output of a feedback servo) on ADC1 pins, -1 = not wired.
// ADC1 only (GPIO 32..39): ADC2 does not work while Wi-Fi is on and is not used here.
constexpr int8_t kFeedbackPins[exo::kFingerCount] = {-1, -1, -1, -1, -1};
constexpr uint8_t kServoRailPin = 33; // MOSFET gate: HIGH = 5 V servo rail on
// Servo supply sense: the 5 V supply BEFORE the rail MOSFET, through a 10 k / 10 k divider. Read
// after the switch, it would show 0 V whenever the servos are unpowered (at boot, after every
// e-stop) and latch BROWN_OUT each time.
constexpr uint8_t kSupplyAdcPin = 34;
constexpr uint8_t kEStopPin = 25; // NC button to GND, pull-up: HIGH = pressed or wire cut
constexpr uint8_t kLedPin = 2;
constexpr uint32_t kBaud = 115200;
constexpr uint32_t kTickMs = 10;
constexpr uint32_t kSupplyPeriodMs = 100;
constexpr uint32_t kPwmHz = 50;
constexpr uint8_t kPwmBits = 16;
constexpr uint32_t kPwmPeriodUs = 1000000UL / kPwmHz;

// --- EEPROM image (calibration) ---
constexpr uint32_t kMagic = 0x3245484EUL; // "NHE2": layout of protocol version 2
struct EepromImage {
    uint32_t magic;
    uint16_t revision;
    exo::FirmwareConfig config;
    calibration::ServoMap servos[exo::kFingerCount];
    uint16_t crc;
};

uint16_t imageCrc(const EepromImage& image) {
    return exo::crc16Ccitt(reinterpret_cast<const uint8_t*>(&image), offsetof(EepromImage, crc));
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
    // The wiring is not calibration: which fingers have feedback comes from the pin table.
    image.config.feedbackMask = 0;
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        if (kFeedbackPins[i] >= 0) {
            image.config.feedbackMask = static_cast<uint8_t>(image.config.feedbackMask | (1U << i));
        }
    }
    return image;
}

/// The core's non-volatile state in NVS: namespace "neurohand", keys "boot" (u32), "estop" (bool).
class NvsStorage final : public exo::FirmwareStorage {
public:
    exo::StorageLoad load(exo::PersistentState& out) noexcept override {
        if (!m_prefs.begin("neurohand", false)) {
            m_open = false;
            return exo::StorageLoad::Error;
        }
        m_open = true;
        if (!m_prefs.isKey("boot")) {
            return exo::StorageLoad::Blank;
        }
        out.bootCounter = m_prefs.getUInt("boot", 0);
        out.eStopLatched = m_prefs.getBool("estop", true);
        return exo::StorageLoad::Ok;
    }
    bool save(const exo::PersistentState& state) noexcept override {
        if (!m_open) {
            m_open = m_prefs.begin("neurohand", false);
            if (!m_open) {
                return false;
            }
        }
        const bool estop = m_prefs.putBool("estop", state.eStopLatched) == 1;
        const bool boot = m_prefs.putUInt("boot", state.bootCounter) == 4;
        return estop && boot;
    }

private:
    Preferences m_prefs;
    bool m_open = false;
};

exo::ResetCause resetCause() {
    switch (esp_reset_reason()) {
    case ESP_RST_POWERON:
        return exo::ResetCause::PowerOn; // on the ESP32 also the EN pin (DTR/RTS auto-reset)
    case ESP_RST_EXT:
        return exo::ResetCause::External;
    case ESP_RST_SW:
        return exo::ResetCause::Software;
    case ESP_RST_PANIC:
        return exo::ResetCause::Panic;
    case ESP_RST_INT_WDT:
    case ESP_RST_TASK_WDT:
    case ESP_RST_WDT:
        return exo::ResetCause::Watchdog;
    case ESP_RST_BROWNOUT:
        return exo::ResetCause::BrownOut;
    default:
        return exo::ResetCause::Unknown;
    }
}

EepromImage g_image;
NvsStorage g_storage;
exo::FirmwareCore* g_core = nullptr;
uint32_t g_lastTickMs = 0;
uint32_t g_lastSupplyMs = 0;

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

/// An unpowered servo gets no pulses at all (duty 0: it goes limp and can be moved by hand), and
/// with no servo powered the rail MOSFET is off. A servo gets pulses only after the core powered
/// it through POWER_ON, at the angle the core then holds.
void driveServos() {
    bool anyPowered = false;
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        if (g_core->servoPowered(i)) {
            pwmWriteUs(i, pulseFor(i, g_core->outputDeg(i)));
            anyPowered = true;
        } else {
            pwmWriteUs(i, 0);
        }
    }
    digitalWrite(kServoRailPin, anyPowered ? HIGH : LOW);
}

/// Position feedback → finger angle (0.1°) through the calibrated feedback voltages.
void readFeedback(uint32_t now) {
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        if (kFeedbackPins[i] < 0) {
            continue;
        }
        const auto& map = g_image.servos[i];
        const float mv = static_cast<float>(analogReadMilliVolts(kFeedbackPins[i]));
        const float span =
            static_cast<float>(map.feedbackMvAt180) - static_cast<float>(map.feedbackMvAt0);
        if (span == 0.0F) {
            continue; // not calibrated: no reading, so the core refuses POWER_ON / stalls
        }
        float servoDeg = (mv - static_cast<float>(map.feedbackMvAt0)) * 180.0F / span;
        servoDeg = servoDeg < 0.0F ? 0.0F : (servoDeg > 180.0F ? 180.0F : servoDeg);
        const float fingerDeg = map.reversed ? 180.0F - servoDeg : servoDeg;
        g_core->reportMeasuredDeci(i, static_cast<uint16_t>(fingerDeg * 10.0F + 0.5F), now);
    }
}

void startHardwareWatchdog() {
    // A hung loop resets the board; after the reset every servo is unpowered and a latched
    // e-stop is still latched (NVS), and the host sees the new boot identity.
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
    // Servos off before anything else: rail off, no pulses.
    pinMode(kServoRailPin, OUTPUT);
    digitalWrite(kServoRailPin, LOW);
    pinMode(kEStopPin, INPUT_PULLUP);
    pinMode(kLedPin, OUTPUT);
    Serial.begin(kBaud);
    g_image = loadCalibration();
    static exo::FirmwareCore core(g_image.config, g_storage,
                                  exo::BootInfo{resetCause(), esp_random()}, millis());
    g_core = &core;
    for (size_t i = 0; i < exo::kFingerCount; ++i) {
        pwmAttach(i);
    }
    driveServos(); // every servo unpowered: duty 0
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
    // Pressed (or its wire cut) latches, and no CLEAR_ESTOP is accepted until it is released.
    g_core->setEStopButton(digitalRead(kEStopPin) == HIGH);
    if (now - g_lastSupplyMs >= kSupplyPeriodMs) {
        g_lastSupplyMs = now;
        g_core->reportSupplyMv(static_cast<uint16_t>(analogReadMilliVolts(kSupplyAdcPin) * 2));
    }
    if (now - g_lastTickMs >= kTickMs) {
        g_lastTickMs = now;
        readFeedback(now);
        g_core->tick(now);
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
