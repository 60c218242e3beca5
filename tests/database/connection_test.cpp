// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/db/connection.h>

#include <QCoreApplication>
#include <QDir>
#include <QSqlQuery>
#include <QTemporaryDir>
#include <QVariant>

#include <gtest/gtest.h>

namespace neurohand::db {
namespace {

TEST(SqliteConnection, OpensWithForeignKeysAndWriteAheadLog) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    const QString name = QStringLiteral("connection_test_pragmas");
    {
        auto db = openSqlite(dir.filePath(QStringLiteral("sub/records.sqlite")), name);
        ASSERT_TRUE(db.has_value()) << db.error().message();
        QSqlQuery fk(*db);
        ASSERT_TRUE(fk.exec(QStringLiteral("PRAGMA foreign_keys")) && fk.next());
        EXPECT_EQ(fk.value(0).toInt(), 1);
        QSqlQuery wal(*db);
        ASSERT_TRUE(wal.exec(QStringLiteral("PRAGMA journal_mode")) && wal.next());
        EXPECT_EQ(wal.value(0).toString(), QStringLiteral("wal"));
    }
    closeConnection(name);
    EXPECT_FALSE(QSqlDatabase::contains(name));
}

TEST(SqliteConnection, UnopenableFileIsADatabaseErrorNamingTheFile) {
    QTemporaryDir dir;
    ASSERT_TRUE(dir.isValid());
    // A folder where the database file should be cannot be opened as SQLite.
    const QString path = dir.filePath(QStringLiteral("is_a_folder"));
    ASSERT_TRUE(QDir().mkpath(path));
    auto db = openSqlite(path, QStringLiteral("connection_test_folder"));
    ASSERT_FALSE(db.has_value());
    EXPECT_TRUE(db.error().code == ErrorCode::Database) << db.error().message();
    EXPECT_NE(db.error().detail.find("is_a_folder"), std::string::npos) << db.error().detail;
    EXPECT_FALSE(QSqlDatabase::contains(QStringLiteral("connection_test_folder")));
}

} // namespace
} // namespace neurohand::db
