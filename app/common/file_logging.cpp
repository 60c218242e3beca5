// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_logging.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <cstdio>
#include <memory>
#include <mutex>

namespace neurohand::app {

namespace {

struct LogState {
    std::mutex mutex;
    std::unique_ptr<QFile> file;
    QString path;
    qint64 maxBytes = 0;
    int keep = 0;
    QtMessageHandler previous = nullptr;
};

LogState& state() {
    static LogState s;
    return s;
}

const char* levelName(QtMsgType type) {
    switch (type) {
    case QtDebugMsg:
        return "debug";
    case QtInfoMsg:
        return "info";
    case QtWarningMsg:
        return "warning";
    case QtCriticalMsg:
        return "critical";
    case QtFatalMsg:
        return "fatal";
    }
    return "unknown";
}

// Caller holds the mutex.
void rotateLocked(LogState& s) {
    s.file->close();
    QFile::remove(QStringLiteral("%1.%2").arg(s.path).arg(s.keep));
    for (int i = s.keep - 1; i >= 1; --i) {
        QFile::rename(QStringLiteral("%1.%2").arg(s.path).arg(i),
                      QStringLiteral("%1.%2").arg(s.path).arg(i + 1));
    }
    QFile::rename(s.path, s.path + QStringLiteral(".1"));
    s.file->setFileName(s.path);
    if (!s.file->open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
        std::fprintf(stderr, "neurohand: cannot reopen log file %s\n", qPrintable(s.path));
    }
}

void handler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    const QByteArray line =
        QStringLiteral("%1 %2 %3: %4\n")
            .arg(QDateTime::currentDateTime().toString(Qt::ISODateWithMs),
                 QLatin1String(levelName(type)),
                 QLatin1String(context.category ? context.category : "default"), message)
            .toUtf8();
    auto& s = state();
    {
        const std::lock_guard lock(s.mutex);
        if (s.file && s.file->isOpen()) {
            s.file->write(line);
            s.file->flush();
            if (s.file->size() > s.maxBytes) {
                rotateLocked(s);
            }
        }
    }
    std::fwrite(line.constData(), 1, static_cast<std::size_t>(line.size()), stderr);
    if (type == QtFatalMsg) {
        std::abort();
    }
}

} // namespace

Result<void> installFileLogging(const QString& logFile, qint64 maxBytes, int keep) {
    const QFileInfo info(logFile);
    if (!QDir().mkpath(info.absolutePath())) {
        return fail(ErrorCode::Io,
                    QStringLiteral("%1: cannot create log folder").arg(logFile).toStdString());
    }
    auto file = std::make_unique<QFile>(logFile);
    if (!file->open(QIODevice::WriteOnly | QIODevice::Append | QIODevice::Text)) {
        return fail(ErrorCode::Io, QStringLiteral("%1: cannot open log file: %2")
                                       .arg(logFile, file->errorString())
                                       .toStdString());
    }
    auto& s = state();
    {
        const std::lock_guard lock(s.mutex);
        s.file = std::move(file);
        s.path = logFile;
        s.maxBytes = maxBytes;
        s.keep = qMax(1, keep);
    }
    s.previous = qInstallMessageHandler(handler);
    return {};
}

void uninstallFileLogging() {
    auto& s = state();
    qInstallMessageHandler(s.previous);
    const std::lock_guard lock(s.mutex);
    s.file.reset();
}

} // namespace neurohand::app
