// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_link.h>

#include <QSerialPort>

namespace neurohand::engine {

/// ExoLink over QSerialPort: 8N1, no flow control. A tty or pseudo-terminal path works
/// ("/dev/ttyUSB0", "/dev/pts/3"). ResourceError / read errors become linkLost().
///
/// open() de-asserts RTS and then DTR right after opening. Limits (docs/deployment.md): Linux
/// itself raises DTR and RTS when a tty is opened, before any program can act, so this cannot
/// prevent that edge; on an ESP32 DevKit's auto-reset circuit, both lines asserted together do not
/// reset the chip, and dropping RTS before DTR avoids the one combination (RTS without DTR) that
/// does. A USB-serial driver that raises the lines one after the other can still reset the board;
/// the firmware makes that safe and visible (boots unpowered, latch kept, new boot identity).
class SerialExoLink final : public ExoLink {
    Q_OBJECT
public:
    explicit SerialExoLink(QString portName, qint32 baudRate = kExoDefaultBaudRate,
                           QObject* parent = nullptr);
    ~SerialExoLink() override;

    [[nodiscard]] Result<void> open() override;
    void close() override;
    [[nodiscard]] bool isOpen() const override;
    [[nodiscard]] Result<void> write(const QByteArray& bytes) override;
    [[nodiscard]] QString description() const override;

private:
    void onReadyRead();
    void onError(QSerialPort::SerialPortError error);

    QString m_portName;
    qint32 m_baudRate;
    QSerialPort m_port;
};

} // namespace neurohand::engine
