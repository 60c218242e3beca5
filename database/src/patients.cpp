// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/repositories.h>

#include <QJsonObject>
#include <QRegularExpression>

namespace neurohand::db {

namespace {

using detail::run;

constexpr int kMaxNameLength = 200;
constexpr int kMaxNotesLength = 20000;
constexpr int kEarliestBirthYear = 1900;

Error invalid(const QString& field, const QString& why) {
    return Error{ErrorCode::InvalidInput,
                 QStringLiteral("patient field '%1': %2").arg(field, why).toStdString()};
}

QJsonObject toJson(const Patient& patient) {
    const auto& f = patient.fields;
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(patient.id)},
                       {QStringLiteral("code"), f.code},
                       {QStringLiteral("name"), f.name},
                       {QStringLiteral("birth_year"), f.birthYear},
                       {QStringLiteral("affected_hand"), toDbString(f.affectedHand)},
                       {QStringLiteral("stroke_date"),
                        f.strokeDate.isValid() ? f.strokeDate.toString(Qt::ISODate) : QString()},
                       {QStringLiteral("notes"), f.notes}};
}

const QString kColumns = QStringLiteral(
    "id, code, name, birth_year, affected_hand, stroke_date, notes, created_at, updated_at");

Patient patientFrom(const QSqlQuery& q) {
    Patient p;
    p.id = q.value(0).toLongLong();
    p.fields.code = q.value(1).toString();
    p.fields.name = q.value(2).toString();
    p.fields.birthYear = q.value(3).toInt();
    p.fields.affectedHand = affectedHandFromDb(q.value(4).toString()).value_or(AffectedHand::Right);
    p.fields.strokeDate = detail::dateFromDb(q.value(5));
    p.fields.notes = q.value(6).toString();
    p.createdAt = detail::timeFromDb(q.value(7));
    p.updatedAt = detail::timeFromDb(q.value(8));
    return p;
}

/// Is `code` used by a patient other than `exceptId`?
Result<bool> codeTaken(const Connection& connection, const QString& code, RowId exceptId) {
    auto q = run(connection, QStringLiteral("SELECT id FROM patients WHERE code = ? AND id <> ?"),
                 {code, QVariant::fromValue(static_cast<qlonglong>(exceptId))},
                 QStringLiteral("look up patient code %1").arg(code));
    if (!q) {
        return std::unexpected(q.error());
    }
    return q->next();
}

} // namespace

Result<void> PatientRepository::validate(const PatientInput& input) {
    static const QRegularExpression kCode(QStringLiteral("^[A-Za-z0-9_-]{1,32}$"));
    if (!kCode.match(input.code).hasMatch()) {
        return std::unexpected(invalid(
            QStringLiteral("code"),
            QStringLiteral("'%1' must be 1..32 letters, digits, '-' or '_'").arg(input.code)));
    }
    if (input.name.trimmed().isEmpty() || input.name.size() > kMaxNameLength) {
        return std::unexpected(
            invalid(QStringLiteral("name"), QStringLiteral("must be 1..200 characters")));
    }
    const int thisYear = QDate::currentDate().year();
    if (input.birthYear < kEarliestBirthYear || input.birthYear > thisYear) {
        return std::unexpected(
            invalid(QStringLiteral("birth_year"), QStringLiteral("%1 is not between %2 and %3")
                                                      .arg(input.birthYear)
                                                      .arg(kEarliestBirthYear)
                                                      .arg(thisYear)));
    }
    if (input.strokeDate.isValid()) {
        if (input.strokeDate > QDate::currentDate()) {
            return std::unexpected(
                invalid(QStringLiteral("stroke_date"), input.strokeDate.toString(Qt::ISODate) +
                                                           QStringLiteral(" is in the future")));
        }
        if (input.strokeDate.year() < input.birthYear) {
            return std::unexpected(invalid(QStringLiteral("stroke_date"),
                                           input.strokeDate.toString(Qt::ISODate) +
                                               QStringLiteral(" is before the birth year")));
        }
    }
    if (input.notes.size() > kMaxNotesLength) {
        return std::unexpected(
            invalid(QStringLiteral("notes"), QStringLiteral("longer than 20000 characters")));
    }
    return {};
}

Result<Patient> PatientRepository::create(const Actor& actor, const PatientInput& input) {
    if (auto ok = validate(input); !ok) {
        return std::unexpected(ok.error());
    }
    const QString what = QStringLiteral("create patient %1").arg(input.code);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, actor, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto taken = codeTaken(m_connection, input.code, 0);
    if (!taken) {
        return std::unexpected(taken.error());
    }
    if (*taken) {
        return std::unexpected(
            invalid(QStringLiteral("code"),
                    QStringLiteral("a patient with code '%1' already exists").arg(input.code)));
    }
    Patient patient;
    patient.fields = input;
    patient.createdAt = patient.updatedAt = detail::nowUtc();
    auto id = detail::insertReturningId(
        m_connection,
        QStringLiteral("INSERT INTO patients (code, name, birth_year, affected_hand, stroke_date, "
                       "notes, created_at, updated_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?)"),
        {input.code, input.name, input.birthYear, toDbString(input.affectedHand),
         detail::dateToDb(input.strokeDate), input.notes, detail::timeToDb(patient.createdAt),
         detail::timeToDb(patient.updatedAt)},
        what);
    if (!id) {
        return std::unexpected(id.error());
    }
    patient.id = *id;
    if (auto ok = detail::writeAudit(m_connection, actor, QStringLiteral("create"),
                                     QStringLiteral("patients"), patient.id, std::nullopt,
                                     toJson(patient));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return patient;
}

Result<Patient> PatientRepository::update(const Actor& actor, RowId id, const PatientInput& input) {
    if (auto ok = validate(input); !ok) {
        return std::unexpected(ok.error());
    }
    const QString what = QStringLiteral("update patient %1").arg(input.code);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, actor, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto before = findById(id);
    if (!before) {
        return std::unexpected(before.error());
    }
    if (!*before) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no patient with id %2").arg(what).arg(id).toStdString());
    }
    auto taken = codeTaken(m_connection, input.code, id);
    if (!taken) {
        return std::unexpected(taken.error());
    }
    if (*taken) {
        return std::unexpected(
            invalid(QStringLiteral("code"),
                    QStringLiteral("a patient with code '%1' already exists").arg(input.code)));
    }
    Patient after = **before;
    after.fields = input;
    after.updatedAt = detail::nowUtc();
    auto q =
        run(m_connection,
            QStringLiteral("UPDATE patients SET code = ?, name = ?, birth_year = ?, "
                           "affected_hand = ?, stroke_date = ?, notes = ?, updated_at = ? "
                           "WHERE id = ?"),
            {input.code, input.name, input.birthYear, toDbString(input.affectedHand),
             detail::dateToDb(input.strokeDate), input.notes, detail::timeToDb(after.updatedAt),
             QVariant::fromValue(static_cast<qlonglong>(id))},
            what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (auto ok =
            detail::writeAudit(m_connection, actor, QStringLiteral("update"),
                               QStringLiteral("patients"), id, toJson(**before), toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return after;
}

Result<void> PatientRepository::remove(const Actor& actor, RowId id) {
    const QString what = QStringLiteral("delete patient %1").arg(id);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    // The actor's role as it is now (not as cached at login): administrators only.
    if (auto ok = detail::checkActor(m_connection, actor, true, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto before = findById(id);
    if (!before) {
        return std::unexpected(before.error());
    }
    if (!*before) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no patient with id %2").arg(what).arg(id).toStdString());
    }
    auto q = run(m_connection, QStringLiteral("DELETE FROM patients WHERE id = ?"),
                 {QVariant::fromValue(static_cast<qlonglong>(id))}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (auto ok =
            detail::writeAudit(m_connection, actor, QStringLiteral("delete"),
                               QStringLiteral("patients"), id, toJson(**before), std::nullopt);
        !ok) {
        return std::unexpected(ok.error());
    }
    return transaction->commit();
}

Result<std::optional<Patient>> PatientRepository::findById(RowId id) const {
    return detail::selectFirst(m_connection,
                               QStringLiteral("SELECT %1 FROM patients WHERE id = ?").arg(kColumns),
                               {QVariant::fromValue(static_cast<qlonglong>(id))},
                               QStringLiteral("read patient %1").arg(id), patientFrom);
}

Result<std::optional<Patient>> PatientRepository::findByCode(const QString& code) const {
    return detail::selectFirst(
        m_connection, QStringLiteral("SELECT %1 FROM patients WHERE code = ?").arg(kColumns),
        {code}, QStringLiteral("read patient %1").arg(code), patientFrom);
}

Result<std::vector<Patient>> PatientRepository::list() const {
    return detail::selectAll(m_connection,
                             QStringLiteral("SELECT %1 FROM patients ORDER BY code").arg(kColumns),
                             {}, QStringLiteral("list patients"), patientFrom);
}

Result<void> AuditLogRepository::record(const Actor& actor, const QString& action,
                                        const QString& entity, const QJsonObject& detail) {
    const QString what = QStringLiteral("log '%1' on '%2'").arg(action, entity);
    if (action.isEmpty() || action.size() > 64 || entity.isEmpty() || entity.size() > 64) {
        return fail(ErrorCode::InvalidInput,
                    (what + QStringLiteral(": fields 'action' and 'entity' must be 1..64 "
                                           "characters"))
                        .toStdString());
    }
    return detail::writeAuditEntry(m_connection, actor, action, entity, std::nullopt, detail, what);
}

Result<void> AuditLogRepository::recordDatabaseLocationChange(const Actor& actor,
                                                              const QString& from,
                                                              const QString& to) {
    const QString what = QStringLiteral("change the database location");
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, actor, true, what); !ok) {
        return ok;
    }
    if (auto ok = detail::writeAudit(
            m_connection, actor, QStringLiteral("database-location"), QStringLiteral("settings"),
            std::nullopt, QJsonObject{{QStringLiteral("location"), locationWithoutPassword(from)}},
            QJsonObject{{QStringLiteral("location"), locationWithoutPassword(to)}});
        !ok) {
        return ok;
    }
    return transaction->commit();
}

Result<std::vector<AuditEntry>> AuditLogRepository::recent(int limit, const QString& entity) const {
    const QString where = entity.isEmpty() ? QString() : QStringLiteral(" WHERE entity = ?");
    QVariantList values;
    if (!entity.isEmpty()) {
        values << entity;
    }
    values << limit;
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT id, at, actor_id, actor, action, entity, entity_id, "
                       "before_json, after_json FROM audit_log%1 ORDER BY id DESC LIMIT ?")
            .arg(where),
        values, QStringLiteral("read audit log"), [](const QSqlQuery& row) {
            AuditEntry e;
            e.id = row.value(0).toLongLong();
            e.at = detail::timeFromDb(row.value(1));
            e.actorId = detail::optionalIdFromDb(row.value(2));
            e.actor = row.value(3).toString();
            e.action = row.value(4).toString();
            e.entity = row.value(5).toString();
            e.entityId = detail::optionalIdFromDb(row.value(6));
            e.beforeJson = row.value(7).toString();
            e.afterJson = row.value(8).toString();
            return e;
        });
}

} // namespace neurohand::db
