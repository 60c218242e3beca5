// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/devices/serial_exo_link.h>
#include <neurohand/engine/devices/simulated_exo.h>

#include <QFileInfo>
#include <QLoggingCategory>

#include <string>

namespace neurohand::engine {

namespace {
// Warnings only by default: a pseudo-terminal refusing the modem-line ioctls is not news.
Q_LOGGING_CATEGORY(lcSerial, "neurohand.engine.exo.serial", QtWarningMsg)
} // namespace

std::unique_ptr<ExoLink> makeExoLink(const QString& port, qint32 baudRate) {
    if (port.isEmpty() || port == QLatin1String("simulated")) {
        return std::make_unique<SimulatedExoLink>();
    }
    return std::make_unique<SerialExoLink>(port, baudRate);
}

SerialExoLink::SerialExoLink(QString portName, qint32 baudRate, QObject* parent)
    : ExoLink(parent)
    , m_portName(std::move(portName))
    , m_baudRate(baudRate)
    , m_port(this) {
    connect(&m_port, &QSerialPort::readyRead, this, &SerialExoLink::onReadyRead);
    connect(&m_port, &QSerialPort::errorOccurred, this, &SerialExoLink::onError);
}

SerialExoLink::~SerialExoLink() {
    close();
}

Result<void> SerialExoLink::open() {
    if (m_port.isOpen()) {
        return {};
    }
    if (!QFileInfo::exists(m_portName)) {
        return fail(ErrorCode::DeviceNotFound,
                    "serial port " + m_portName.toStdString() + ": no such device");
    }
    m_port.setPortName(m_portName);
    if (!m_port.open(QIODevice::ReadWrite)) {
        // Qt locks the port (a LCK.. file): a second program on the same hand is refused here.
        // That refusal lasts as long as the other program runs, so it is not an I/O fault to
        // retry: the session does not start on it.
        const bool refused = m_port.error() == QSerialPort::PermissionError;
        const std::string hint = refused ? " (another program may be using the hand, or this "
                                           "user may not use the port: group dialout)"
                                         : "";
        const std::string why = m_port.errorString().toStdString();
        m_port.clearError();
        return fail(refused ? ErrorCode::DeviceBusy : ErrorCode::Io,
                    "serial port " + m_portName.toStdString() + ": " + why + hint);
    }
    const bool configured =
        m_port.setBaudRate(m_baudRate) && m_port.setDataBits(QSerialPort::Data8) &&
        m_port.setParity(QSerialPort::NoParity) && m_port.setStopBits(QSerialPort::OneStop) &&
        m_port.setFlowControl(QSerialPort::NoFlowControl);
    if (!configured) {
        const std::string why = m_port.errorString().toStdString();
        m_port.close();
        return fail(ErrorCode::Io, "serial port " + m_portName.toStdString() +
                                       ": cannot set 8N1 at " + std::to_string(m_baudRate) +
                                       " baud: " + why);
    }
    // RTS first: on an ESP32 DevKit, RTS asserted without DTR pulls EN low (reset). Linux raised
    // both on open; dropping DTR first would pass through exactly that state. On a
    // pseudo-terminal these calls are not supported and fail harmlessly.
    const bool rtsOff = m_port.setRequestToSend(false);
    const bool dtrOff = m_port.setDataTerminalReady(false);
    if (!rtsOff || !dtrOff) {
        qCDebug(lcSerial) << "cannot de-assert RTS/DTR on" << m_portName << ":"
                          << m_port.errorString();
        m_port.clearError();
    }
    m_port.clear(); // stale bytes from before the open
    return {};
}

void SerialExoLink::close() {
    if (m_port.isOpen()) {
        m_port.close();
    }
}

bool SerialExoLink::isOpen() const {
    return m_port.isOpen();
}

Result<void> SerialExoLink::write(const QByteArray& bytes) {
    if (!m_port.isOpen()) {
        return fail(ErrorCode::Io, "serial port " + m_portName.toStdString() + " is closed");
    }
    if (m_port.write(bytes) != bytes.size()) {
        return fail(ErrorCode::Io, "serial port " + m_portName.toStdString() + ": " +
                                       m_port.errorString().toStdString());
    }
    m_port.flush(); // hand the frame to the driver now, not on the next event-loop turn
    return {};
}

QString SerialExoLink::description() const {
    return QStringLiteral("serial %1 @%2").arg(m_portName).arg(m_baudRate);
}

void SerialExoLink::onReadyRead() {
    const QByteArray bytes = m_port.readAll();
    if (!bytes.isEmpty()) {
        Q_EMIT bytesReceived(bytes);
    }
}

void SerialExoLink::onError(QSerialPort::SerialPortError error) {
    switch (error) {
    case QSerialPort::ResourceError:
    case QSerialPort::ReadError:
    case QSerialPort::WriteError:
    case QSerialPort::PermissionError:
    case QSerialPort::DeviceNotFoundError: {
        if (!m_port.isOpen()) {
            return; // raised inside open(): open() reports it with its text
        }
        const QString reason =
            QStringLiteral("serial port %1: %2").arg(m_portName, m_port.errorString());
        m_port.clearError();
        if (m_port.isOpen()) {
            m_port.close();
        }
        Q_EMIT linkLost(reason);
        return;
    }
    default:
        return;
    }
}

} // namespace neurohand::engine
