// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>

#include <QByteArray>
#include <QObject>
#include <QString>

#include <memory>

namespace neurohand::engine {

/// A byte pipe to an exoskeleton: a serial port, or the in-process simulated hand.
/// Lives in the thread of its ExoController; every method and signal is in that thread.
class ExoLink : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;
    ~ExoLink() override = default;

    /// Opens the link. Errors: DeviceNotFound (no such port), Io (permission, settings).
    [[nodiscard]] virtual Result<void> open() = 0;
    /// Closes the link; idempotent. Emits nothing.
    virtual void close() = 0;
    [[nodiscard]] virtual bool isOpen() const = 0;
    /// Queues `bytes` and pushes them to the device without blocking. Error: Io.
    [[nodiscard]] virtual Result<void> write(const QByteArray& bytes) = 0;
    /// "serial /dev/ttyUSB0 @115200", "simulated".
    [[nodiscard]] virtual QString description() const = 0;

Q_SIGNALS:
    /// Bytes arrived from the device.
    void bytesReceived(const QByteArray& bytes);
    /// The link broke by itself (device unplugged, port closed at the other end).
    void linkLost(const QString& reason);
};

/// Baud rate of the exoskeleton's serial line (docs/exo-protocol.md, "Physical layer").
inline constexpr qint32 kExoDefaultBaudRate = 115200;

/// The one place that picks an exoskeleton link. Opens nothing yet: "simulated" (or an empty
/// name) gives the in-process simulated exoskeleton, anything else a serial port path at
/// `baudRate`.
[[nodiscard]] std::unique_ptr<ExoLink> makeExoLink(const QString& port,
                                                   qint32 baudRate = kExoDefaultBaudRate);

} // namespace neurohand::engine
