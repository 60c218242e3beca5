// SPDX-License-Identifier: GPL-3.0-or-later
#include "file_logging.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QTemporaryDir>

#include <gtest/gtest.h>

Q_LOGGING_CATEGORY(lcLoggingTest, "neurohand.test")

namespace neurohand::app {
namespace {

TEST(FileLogging, WritesCategoryAndMessageToTheFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("logs/neurohand.log"));
    ASSERT_TRUE(installFileLogging(path).has_value());
    qCWarning(lcLoggingTest) << "electrode O1 lost contact";
    uninstallFileLogging();
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    EXPECT_TRUE(text.contains(QStringLiteral("warning neurohand.test: electrode O1 lost contact")))
        << text.toStdString();
}

TEST(FileLogging, RotatesPastTheSizeLimitAndKeepsAtMostTheConfiguredFiles) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString path = dir.filePath(QStringLiteral("neurohand.log"));
    ASSERT_TRUE(installFileLogging(path, 200, 2).has_value());
    for (int i = 0; i < 40; ++i) {
        qCInfo(lcLoggingTest) << "line" << i << "of a long enough log message";
    }
    uninstallFileLogging();
    EXPECT_TRUE(QFile::exists(path));
    EXPECT_TRUE(QFile::exists(path + QStringLiteral(".1")));
    EXPECT_TRUE(QFile::exists(path + QStringLiteral(".2")));
    EXPECT_FALSE(QFile::exists(path + QStringLiteral(".3")));
    EXPECT_LE(QFileInfo(path + QStringLiteral(".1")).size(), 400);
    // The newest line is in the current file.
    QFile current(path);
    ASSERT_TRUE(current.open(QIODevice::ReadOnly));
    QFile previous(path + QStringLiteral(".1"));
    ASSERT_TRUE(previous.open(QIODevice::ReadOnly));
    const QString both = QString::fromUtf8(previous.readAll() + current.readAll());
    EXPECT_TRUE(both.contains(QStringLiteral("line 39 "))) << both.toStdString();
}

TEST(FileLogging, UnwritableFolderIsAnIoError) {
    const auto result = installFileLogging(QStringLiteral("/proc/neurohand/x.log"));
    ASSERT_FALSE(result.has_value());
    EXPECT_EQ(result.error().code, ErrorCode::Io);
    EXPECT_NE(result.error().detail.find("/proc/neurohand/x.log"), std::string::npos);
}

} // namespace
} // namespace neurohand::app
