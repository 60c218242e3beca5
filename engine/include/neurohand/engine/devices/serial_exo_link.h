// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_link.h>

#include <QSerialPort>

namespace neurohand::engine {

/// ExoLink over QSerialPort: 8N1, no flow control. A tty or pseudo-terminal path works
/// ("/dev/ttyUSB0", "/dev/pts/3"). ResourceError / read errors become linkLost().
class SerialExoLink final : public ExoLink {
    Q_OBJECT
public:
    SerialExoLink(QString portName, qint32 baudRate, QObject* parent = nullptr);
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
