// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QSqlDatabase>
#include <QSqlError>
#include <QSqlQuery>
#include <QSqlRecord>
#include <QString>
#include <QUuid>
#include <QVariant>
#include <QVariantList>

#include <expected>
#include <vector>

namespace neurohand::test {

/// Every row that `sql` returns from the SQLite file `path`, read on a connection of its own
/// (as another program would read the records); the driver's error when it cannot be read.
inline std::expected<std::vector<QVariantList>, QString> rowsOf(const QString& path,
                                                                const QString& sql) {
    const QString name = QStringLiteral("rows_of_") + QUuid::createUuid().toString(QUuid::Id128);
    std::expected<std::vector<QVariantList>, QString> out{std::vector<QVariantList>{}};
    {
        QSqlDatabase db = QSqlDatabase::addDatabase(QStringLiteral("QSQLITE"), name);
        db.setDatabaseName(path);
        if (!db.open()) {
            out = std::unexpected(QStringLiteral("open %1: %2").arg(path, db.lastError().text()));
        } else {
            QSqlQuery q(db);
            if (!q.exec(sql)) {
                out = std::unexpected(QStringLiteral("%1: %2").arg(sql, q.lastError().text()));
            } else {
                while (q.next()) {
                    QVariantList row;
                    for (int c = 0; c < q.record().count(); ++c) {
                        row << q.value(c);
                    }
                    out->push_back(std::move(row));
                }
            }
        }
    }
    QSqlDatabase::removeDatabase(name);
    return out;
}

} // namespace neurohand::test
