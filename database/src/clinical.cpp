// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/clinical.h>

#include <QJsonDocument>
#include <QJsonObject>

#include <array>
#include <utility>

namespace neurohand::db {

namespace {

using detail::run;

constexpr qsizetype kMaxTextLength = 2000;
constexpr qsizetype kMaxSessionNotesLength = 5000;
constexpr int kMaxRating = 10;

QVariant idValue(RowId id) {
    return QVariant::fromValue(static_cast<qlonglong>(id));
}

Error invalid(const QString& table, const QString& field, const QString& why) {
    return Error{ErrorCode::InvalidInput,
                 QStringLiteral("%1 field '%2': %3").arg(table, field, why).toStdString()};
}

constexpr std::array kScales = {
    std::pair{OutcomeScale::FuglMeyerUpperExtremity, "fma-ue"},
    std::pair{OutcomeScale::ActionResearchArmTest, "arat"},
    std::pair{OutcomeScale::BoxAndBlock, "bbt"},
};
constexpr std::array kEventTypes = {
    std::pair{AdverseEventType::SkinRedness, "skin-redness"},
    std::pair{AdverseEventType::SkinAbrasion, "skin-abrasion"},
    std::pair{AdverseEventType::Pain, "pain"},
    std::pair{AdverseEventType::Fatigue, "fatigue"},
    std::pair{AdverseEventType::Discomfort, "discomfort"},
    std::pair{AdverseEventType::Headache, "headache"},
    std::pair{AdverseEventType::Dizziness, "dizziness"},
    std::pair{AdverseEventType::MuscleSpasm, "muscle-spasm"},
    std::pair{AdverseEventType::DeviceMalfunction, "device-malfunction"},
    std::pair{AdverseEventType::Other, "other"},
};
constexpr std::array kSeverities = {
    std::pair{AdverseSeverity::Mild, "mild"},
    std::pair{AdverseSeverity::Moderate, "moderate"},
    std::pair{AdverseSeverity::Severe, "severe"},
};

template <class Enum, std::size_t N>
QString nameIn(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
    for (const auto& [e, name] : table) {
        if (e == value) {
            return QString::fromLatin1(name);
        }
    }
    return {};
}

template <class Enum, std::size_t N>
std::optional<Enum> valueIn(const std::array<std::pair<Enum, const char*>, N>& table,
                            const QString& text) {
    for (const auto& [e, name] : table) {
        if (text == QLatin1String(name)) {
            return e;
        }
    }
    return std::nullopt;
}

QJsonObject itemsJson(const std::map<QString, int>& items) {
    QJsonObject object;
    for (const auto& [key, value] : items) {
        object.insert(key, value);
    }
    return object;
}

QJsonValue optionalJson(const std::optional<int>& value) {
    return value ? QJsonValue(*value) : QJsonValue();
}

QJsonValue optionalJson(const std::optional<RowId>& value) {
    return value ? QJsonValue(static_cast<qint64>(*value)) : QJsonValue();
}

QVariant optionalInt(const std::optional<int>& value) {
    return value ? QVariant(*value) : QVariant(QMetaType::fromType<int>());
}

std::optional<int> optionalIntFromDb(const QVariant& value) {
    return value.isNull() ? std::nullopt : std::optional<int>(value.toInt());
}

QJsonObject toJson(const OutcomeMeasure& m) {
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(m.id)},
                       {QStringLiteral("patient_id"), static_cast<qint64>(m.patientId)},
                       {QStringLiteral("scale"), toDbString(m.scale)},
                       {QStringLiteral("assessed_on"), m.assessedOn.toString(Qt::ISODate)},
                       {QStringLiteral("total"), m.total},
                       {QStringLiteral("items"), itemsJson(m.items)},
                       {QStringLiteral("notes"), m.notes}};
}

QJsonObject toJson(const SessionNotes& n) {
    return QJsonObject{{QStringLiteral("session_id"), static_cast<qint64>(n.sessionId)},
                       {QStringLiteral("notes"), n.notes},
                       {QStringLiteral("fatigue_before"), optionalJson(n.fatigueBefore)},
                       {QStringLiteral("fatigue_after"), optionalJson(n.fatigueAfter)},
                       {QStringLiteral("pain_before"), optionalJson(n.painBefore)},
                       {QStringLiteral("pain_after"), optionalJson(n.painAfter)}};
}

QJsonObject toJson(const AdverseEvent& e) {
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(e.id)},
                       {QStringLiteral("patient_id"), static_cast<qint64>(e.patientId)},
                       {QStringLiteral("session_id"), optionalJson(e.sessionId)},
                       {QStringLiteral("occurred_at"), detail::timeToDb(e.occurredAt).toString()},
                       {QStringLiteral("event_type"), toDbString(e.type)},
                       {QStringLiteral("severity"), toDbString(e.severity)},
                       {QStringLiteral("description"), e.description},
                       {QStringLiteral("action_taken"), e.actionTaken}};
}

QJsonObject toJson(const TherapyPlan& p) {
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(p.id)},
                       {QStringLiteral("patient_id"), static_cast<qint64>(p.patientId)},
                       {QStringLiteral("starts_on"), p.startsOn.toString(Qt::ISODate)},
                       {QStringLiteral("sessions_per_week"), p.sessionsPerWeek},
                       {QStringLiteral("runs_per_session"), p.runsPerSession},
                       {QStringLiteral("minutes_per_run"), p.minutesPerRun},
                       {QStringLiteral("total_sessions"), p.totalSessions},
                       {QStringLiteral("notes"), p.notes}};
}

/// Does patient `patientId` exist? InvalidInput naming `table` when not.
Result<void> requirePatient(const Connection& connection, RowId patientId, const QString& table,
                            const QString& what) {
    auto q = run(connection, QStringLiteral("SELECT id FROM patients WHERE id = ?"),
                 {idValue(patientId)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next()) {
        return std::unexpected(invalid(table, QStringLiteral("patient_id"),
                                       QStringLiteral("no patient with id %1").arg(patientId)));
    }
    return {};
}

/// The transaction, the actor check, the INSERT and its audit row, the commit.
template <class Row>
Result<Row> insertAudited(const Connection& connection, const Actor& actor, const QString& table,
                          const QString& sql, const QVariantList& values, Row stored,
                          RowId patientId, const QString& what) {
    auto transaction = detail::Transaction::begin(connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(connection, actor, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = requirePatient(connection, patientId, table, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto id = detail::insertReturningId(connection, sql, values, what);
    if (!id) {
        return std::unexpected(id.error());
    }
    stored.id = *id;
    if (auto ok = detail::writeAudit(connection, actor, QStringLiteral("create"), table, stored.id,
                                     std::nullopt, toJson(stored));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return stored;
}

Result<void> checkText(const QString& table, const QString& field, const QString& text,
                       qsizetype maximum) {
    if (text.size() > maximum) {
        return std::unexpected(
            invalid(table, field, QStringLiteral("longer than %1 characters").arg(maximum)));
    }
    return {};
}

Result<void> checkRating(const QString& field, const std::optional<int>& rating) {
    if (rating && (*rating < 0 || *rating > kMaxRating)) {
        return std::unexpected(invalid(QStringLiteral("session notes"), field,
                                       QStringLiteral("%1 is outside 0..10").arg(*rating)));
    }
    return {};
}

Result<void> checkRange(const QString& table, const QString& field, int value, int low, int high) {
    if (value < low || value > high) {
        return std::unexpected(invalid(
            table, field, QStringLiteral("%1 is outside %2..%3").arg(value).arg(low).arg(high)));
    }
    return {};
}

OutcomeMeasure outcomeFrom(const QSqlQuery& q) {
    OutcomeMeasure m;
    m.id = q.value(0).toLongLong();
    m.patientId = q.value(1).toLongLong();
    m.therapistId = detail::optionalIdFromDb(q.value(2));
    m.scale = outcomeScaleFromDb(q.value(3).toString()).value_or(OutcomeScale::BoxAndBlock);
    m.assessedOn = detail::dateFromDb(q.value(4));
    m.total = q.value(5).toInt();
    const QJsonObject items = QJsonDocument::fromJson(q.value(6).toString().toUtf8()).object();
    for (auto it = items.begin(); it != items.end(); ++it) {
        m.items[it.key()] = it.value().toInt();
    }
    m.notes = q.value(7).toString();
    m.createdAt = detail::timeFromDb(q.value(8));
    return m;
}

SessionNotes notesFrom(const QSqlQuery& q) {
    SessionNotes n;
    n.sessionId = q.value(0).toLongLong();
    n.notes = q.value(1).toString();
    n.fatigueBefore = optionalIntFromDb(q.value(2));
    n.fatigueAfter = optionalIntFromDb(q.value(3));
    n.painBefore = optionalIntFromDb(q.value(4));
    n.painAfter = optionalIntFromDb(q.value(5));
    n.updatedAt = detail::timeFromDb(q.value(6));
    return n;
}

AdverseEvent adverseEventFrom(const QSqlQuery& q) {
    AdverseEvent e;
    e.id = q.value(0).toLongLong();
    e.patientId = q.value(1).toLongLong();
    e.sessionId = detail::optionalIdFromDb(q.value(2));
    e.therapistId = detail::optionalIdFromDb(q.value(3));
    e.occurredAt = detail::timeFromDb(q.value(4));
    e.type = adverseEventTypeFromDb(q.value(5).toString()).value_or(AdverseEventType::Other);
    e.severity = adverseSeverityFromDb(q.value(6).toString()).value_or(AdverseSeverity::Severe);
    e.description = q.value(7).toString();
    e.actionTaken = q.value(8).toString();
    e.createdAt = detail::timeFromDb(q.value(9));
    return e;
}

TherapyPlan planFrom(const QSqlQuery& q) {
    TherapyPlan p;
    p.id = q.value(0).toLongLong();
    p.patientId = q.value(1).toLongLong();
    p.therapistId = detail::optionalIdFromDb(q.value(2));
    p.startsOn = detail::dateFromDb(q.value(3));
    p.sessionsPerWeek = q.value(4).toInt();
    p.runsPerSession = q.value(5).toInt();
    p.minutesPerRun = q.value(6).toInt();
    p.totalSessions = q.value(7).toInt();
    p.notes = q.value(8).toString();
    p.createdAt = detail::timeFromDb(q.value(9));
    return p;
}

const QString kOutcomeColumns = QStringLiteral(
    "id, patient_id, therapist_id, scale, assessed_on, total, items_json, notes, created_at");
const QString kNotesColumns =
    QStringLiteral("n.session_id, n.notes, n.fatigue_before, n.fatigue_after, n.pain_before, "
                   "n.pain_after, n.updated_at");
const QString kEventColumns =
    QStringLiteral("id, patient_id, session_id, therapist_id, occurred_at, event_type, severity, "
                   "description, action_taken, created_at");
const QString kPlanColumns =
    QStringLiteral("id, patient_id, therapist_id, starts_on, sessions_per_week, runs_per_session, "
                   "minutes_per_run, total_sessions, notes, created_at");

} // namespace

QString toDbString(OutcomeScale scale) {
    return nameIn(kScales, scale);
}
std::optional<OutcomeScale> outcomeScaleFromDb(const QString& text) {
    return valueIn(kScales, text);
}
QString toDbString(AdverseEventType type) {
    return nameIn(kEventTypes, type);
}
QString toDbString(AdverseSeverity severity) {
    return nameIn(kSeverities, severity);
}
std::optional<AdverseEventType> adverseEventTypeFromDb(const QString& text) {
    return valueIn(kEventTypes, text);
}
std::optional<AdverseSeverity> adverseSeverityFromDb(const QString& text) {
    return valueIn(kSeverities, text);
}

std::vector<AdverseEventType> adverseEventTypes() {
    std::vector<AdverseEventType> types;
    for (const auto& entry : kEventTypes) {
        types.push_back(entry.first);
    }
    return types;
}

std::vector<OutcomeItem> outcomeItems(OutcomeScale scale) {
    switch (scale) {
    case OutcomeScale::FuglMeyerUpperExtremity:
        return {{"A", "A. Shoulder, elbow, forearm", 36, true},
                {"B", "B. Wrist", 10, true},
                {"C", "C. Hand", 14, true},
                {"D", "D. Coordination and speed", 6, true}};
    case OutcomeScale::ActionResearchArmTest:
        return {{"grasp", "Grasp", 18, true},
                {"grip", "Grip", 12, true},
                {"pinch", "Pinch", 18, true},
                {"gross", "Gross movement", 9, true}};
    case OutcomeScale::BoxAndBlock:
        return {{"affected", "Affected hand (blocks in 60 s)", 150, true},
                {"unaffected", "Unaffected hand (blocks in 60 s)", 150, false}};
    }
    return {};
}

int outcomeMaximum(OutcomeScale scale) {
    int maximum = 0;
    for (const auto& item : outcomeItems(scale)) {
        maximum += item.inTotal ? item.maximum : 0;
    }
    return maximum;
}

Result<OutcomeMeasure> ClinicalRepository::validate(const OutcomeMeasure& measure) {
    const QString table = QStringLiteral("outcome");
    if (!measure.assessedOn.isValid()) {
        return std::unexpected(
            invalid(table, QStringLiteral("assessed_on"), QStringLiteral("no date given")));
    }
    if (measure.assessedOn > QDate::currentDate()) {
        return std::unexpected(invalid(table, QStringLiteral("assessed_on"),
                                       measure.assessedOn.toString(Qt::ISODate) +
                                           QStringLiteral(" is in the future")));
    }
    const auto items = outcomeItems(measure.scale);
    for (const auto& [key, value] : measure.items) {
        const bool known = std::any_of(items.begin(), items.end(), [&key](const OutcomeItem& i) {
            return key == QLatin1String(i.key);
        });
        if (!known) {
            return std::unexpected(invalid(
                table, key,
                QStringLiteral("not an item of %1").arg(toDbString(measure.scale).toUpper())));
        }
    }
    OutcomeMeasure checked = measure;
    checked.total = 0;
    for (const auto& item : items) {
        const QString key = QString::fromLatin1(item.key);
        const auto it = measure.items.find(key);
        if (it == measure.items.end()) {
            if (item.inTotal) {
                return std::unexpected(
                    invalid(table, key, QStringLiteral("missing (0..%1)").arg(item.maximum)));
            }
            continue;
        }
        if (auto ok = checkRange(table, key, it->second, 0, item.maximum); !ok) {
            return std::unexpected(ok.error());
        }
        checked.total += item.inTotal ? it->second : 0;
    }
    if (auto ok = checkText(table, QStringLiteral("notes"), measure.notes, kMaxTextLength); !ok) {
        return std::unexpected(ok.error());
    }
    return checked;
}

Result<void> ClinicalRepository::validate(const SessionNotes& notes) {
    for (const auto& [field, rating] :
         {std::pair{QStringLiteral("fatigue_before"), notes.fatigueBefore},
          std::pair{QStringLiteral("fatigue_after"), notes.fatigueAfter},
          std::pair{QStringLiteral("pain_before"), notes.painBefore},
          std::pair{QStringLiteral("pain_after"), notes.painAfter}}) {
        if (auto ok = checkRating(field, rating); !ok) {
            return ok;
        }
    }
    return checkText(QStringLiteral("session notes"), QStringLiteral("notes"), notes.notes,
                     kMaxSessionNotesLength);
}

Result<void> ClinicalRepository::validate(const AdverseEvent& event) {
    const QString table = QStringLiteral("adverse event");
    if (event.occurredAt.isValid() &&
        event.occurredAt > QDateTime::currentDateTimeUtc().addSecs(60)) {
        return std::unexpected(
            invalid(table, QStringLiteral("occurred_at"), QStringLiteral("is in the future")));
    }
    if (event.type == AdverseEventType::Other && event.description.trimmed().isEmpty()) {
        return std::unexpected(invalid(table, QStringLiteral("description"),
                                       QStringLiteral("required for the type 'other'")));
    }
    if (auto ok =
            checkText(table, QStringLiteral("description"), event.description, kMaxTextLength);
        !ok) {
        return ok;
    }
    return checkText(table, QStringLiteral("action_taken"), event.actionTaken, kMaxTextLength);
}

Result<void> ClinicalRepository::validate(const TherapyPlan& plan) {
    const QString table = QStringLiteral("therapy plan");
    if (!plan.startsOn.isValid()) {
        return std::unexpected(
            invalid(table, QStringLiteral("starts_on"), QStringLiteral("no date given")));
    }
    for (const auto& [field, value, high] :
         {std::tuple{QStringLiteral("sessions_per_week"), plan.sessionsPerWeek, 14},
          std::tuple{QStringLiteral("runs_per_session"), plan.runsPerSession, 10},
          std::tuple{QStringLiteral("minutes_per_run"), plan.minutesPerRun, 60},
          std::tuple{QStringLiteral("total_sessions"), plan.totalSessions, 500}}) {
        if (auto ok = checkRange(table, field, value, 1, high); !ok) {
            return ok;
        }
    }
    return checkText(table, QStringLiteral("notes"), plan.notes, kMaxTextLength);
}

Result<OutcomeMeasure> ClinicalRepository::addOutcome(const Actor& actor,
                                                      const OutcomeMeasure& measure) {
    auto checked = validate(measure);
    if (!checked) {
        return std::unexpected(checked.error());
    }
    OutcomeMeasure stored = *checked;
    stored.therapistId = actor.therapistId;
    stored.createdAt = detail::nowUtc();
    const QString json =
        QString::fromUtf8(QJsonDocument(itemsJson(stored.items)).toJson(QJsonDocument::Compact));
    return insertAudited(
        m_connection, actor, QStringLiteral("outcome_measures"),
        QStringLiteral("INSERT INTO outcome_measures (patient_id, therapist_id, scale, "
                       "assessed_on, total, items_json, notes, created_at) VALUES (?, ?, ?, ?, "
                       "?, ?, ?, ?)"),
        {idValue(stored.patientId), detail::optionalId(stored.therapistId),
         toDbString(stored.scale), detail::dateToDb(stored.assessedOn), stored.total, json,
         stored.notes, detail::timeToDb(stored.createdAt)},
        stored, stored.patientId,
        QStringLiteral("store %1 of patient %2")
            .arg(toDbString(stored.scale))
            .arg(stored.patientId));
}

Result<void> ClinicalRepository::removeOutcome(const Actor& actor, RowId id) {
    const QString what = QStringLiteral("delete outcome measure %1").arg(id);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, actor, false, what); !ok) {
        return ok;
    }
    auto q =
        run(m_connection,
            QStringLiteral("SELECT %1 FROM outcome_measures WHERE id = ?").arg(kOutcomeColumns),
            {idValue(id)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next()) {
        return std::unexpected(invalid(QStringLiteral("outcome"), QStringLiteral("id"),
                                       QStringLiteral("no outcome measure %1").arg(id)));
    }
    const OutcomeMeasure before = outcomeFrom(*q);
    if (auto ok = run(m_connection, QStringLiteral("DELETE FROM outcome_measures WHERE id = ?"),
                      {idValue(id)}, what);
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = detail::writeAudit(m_connection, actor, QStringLiteral("delete"),
                                     QStringLiteral("outcome_measures"), id, toJson(before),
                                     std::nullopt);
        !ok) {
        return ok;
    }
    return transaction->commit();
}

Result<std::vector<OutcomeMeasure>> ClinicalRepository::outcomesOf(RowId patientId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT %1 FROM outcome_measures WHERE patient_id = ? ORDER BY "
                       "assessed_on, id")
            .arg(kOutcomeColumns),
        {idValue(patientId)}, QStringLiteral("read outcome measures of patient %1").arg(patientId),
        outcomeFrom);
}

Result<SessionNotes> ClinicalRepository::saveNotes(const Actor& actor, const SessionNotes& notes) {
    if (auto ok = validate(notes); !ok) {
        return std::unexpected(ok.error());
    }
    const QString what = QStringLiteral("save the notes of session %1").arg(notes.sessionId);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, actor, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto session = run(m_connection, QStringLiteral("SELECT id FROM sessions WHERE id = ?"),
                       {idValue(notes.sessionId)}, what);
    if (!session) {
        return std::unexpected(session.error());
    }
    if (!session->next()) {
        return std::unexpected(invalid(QStringLiteral("session notes"),
                                       QStringLiteral("session_id"),
                                       QStringLiteral("no session %1").arg(notes.sessionId)));
    }
    auto existing = run(
        m_connection,
        QStringLiteral("SELECT %1 FROM session_notes n WHERE n.session_id = ?").arg(kNotesColumns),
        {idValue(notes.sessionId)}, what);
    if (!existing) {
        return std::unexpected(existing.error());
    }
    std::optional<QJsonObject> before;
    if (existing->next()) {
        before = toJson(notesFrom(*existing));
    }
    SessionNotes stored = notes;
    stored.updatedAt = detail::nowUtc();
    const QVariantList values = {stored.notes,
                                 optionalInt(stored.fatigueBefore),
                                 optionalInt(stored.fatigueAfter),
                                 optionalInt(stored.painBefore),
                                 optionalInt(stored.painAfter),
                                 detail::timeToDb(stored.updatedAt),
                                 idValue(stored.sessionId)};
    const QString sql =
        before ? QStringLiteral("UPDATE session_notes SET notes = ?, fatigue_before = ?, "
                                "fatigue_after = ?, pain_before = ?, pain_after = ?, "
                                "updated_at = ? WHERE session_id = ?")
               : QStringLiteral("INSERT INTO session_notes (notes, fatigue_before, "
                                "fatigue_after, pain_before, pain_after, updated_at, session_id) "
                                "VALUES (?, ?, ?, ?, ?, ?, ?)");
    if (auto ok = run(m_connection, sql, values, what); !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = detail::writeAudit(
            m_connection, actor, before ? QStringLiteral("update") : QStringLiteral("create"),
            QStringLiteral("session_notes"), stored.sessionId, before, toJson(stored));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return stored;
}

Result<std::optional<SessionNotes>> ClinicalRepository::notesOf(RowId sessionId) const {
    return detail::selectFirst(
        m_connection,
        QStringLiteral("SELECT %1 FROM session_notes n WHERE n.session_id = ?").arg(kNotesColumns),
        {idValue(sessionId)}, QStringLiteral("read the notes of session %1").arg(sessionId),
        notesFrom);
}

Result<std::map<RowId, SessionNotes>> ClinicalRepository::notesOfPatient(RowId patientId) const {
    auto q = run(m_connection,
                 QStringLiteral("SELECT %1 FROM session_notes n JOIN sessions s ON s.id = "
                                "n.session_id WHERE s.patient_id = ?")
                     .arg(kNotesColumns),
                 {idValue(patientId)},
                 QStringLiteral("read the session notes of patient %1").arg(patientId));
    if (!q) {
        return std::unexpected(q.error());
    }
    std::map<RowId, SessionNotes> notes;
    while (q->next()) {
        SessionNotes n = notesFrom(*q);
        notes.emplace(n.sessionId, std::move(n));
    }
    return notes;
}

Result<AdverseEvent> ClinicalRepository::addAdverseEvent(const Actor& actor,
                                                         const AdverseEvent& event) {
    if (auto ok = validate(event); !ok) {
        return std::unexpected(ok.error());
    }
    AdverseEvent stored = event;
    if (!stored.occurredAt.isValid()) {
        stored.occurredAt = detail::nowUtc();
    }
    stored.therapistId = actor.therapistId;
    stored.createdAt = detail::nowUtc();
    const QString what =
        QStringLiteral("store an adverse event of patient %1").arg(event.patientId);
    if (stored.sessionId) {
        auto owner =
            run(m_connection, QStringLiteral("SELECT patient_id FROM sessions WHERE id = ?"),
                {idValue(*stored.sessionId)}, what);
        if (!owner) {
            return std::unexpected(owner.error());
        }
        if (!owner->next() || owner->value(0).toLongLong() != stored.patientId) {
            return std::unexpected(
                invalid(QStringLiteral("adverse event"), QStringLiteral("session_id"),
                        QStringLiteral("session %1 is not a session of patient %2")
                            .arg(*stored.sessionId)
                            .arg(stored.patientId)));
        }
    }
    return insertAudited(
        m_connection, actor, QStringLiteral("adverse_events"),
        QStringLiteral("INSERT INTO adverse_events (patient_id, session_id, therapist_id, "
                       "occurred_at, event_type, severity, description, action_taken, "
                       "created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {idValue(stored.patientId), detail::optionalId(stored.sessionId),
         detail::optionalId(stored.therapistId), detail::timeToDb(stored.occurredAt),
         toDbString(stored.type), toDbString(stored.severity), stored.description,
         stored.actionTaken, detail::timeToDb(stored.createdAt)},
        stored, stored.patientId, what);
}

Result<std::vector<AdverseEvent>> ClinicalRepository::adverseEventsOf(RowId patientId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT %1 FROM adverse_events WHERE patient_id = ? ORDER BY "
                       "occurred_at, id")
            .arg(kEventColumns),
        {idValue(patientId)},
        QStringLiteral("read the adverse events of patient %1").arg(patientId), adverseEventFrom);
}

Result<TherapyPlan> ClinicalRepository::setPlan(const Actor& actor, const TherapyPlan& plan) {
    if (auto ok = validate(plan); !ok) {
        return std::unexpected(ok.error());
    }
    TherapyPlan stored = plan;
    stored.therapistId = actor.therapistId;
    stored.createdAt = detail::nowUtc();
    return insertAudited(
        m_connection, actor, QStringLiteral("therapy_plans"),
        QStringLiteral("INSERT INTO therapy_plans (patient_id, therapist_id, starts_on, "
                       "sessions_per_week, runs_per_session, minutes_per_run, total_sessions, "
                       "notes, created_at) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {idValue(stored.patientId), detail::optionalId(stored.therapistId),
         detail::dateToDb(stored.startsOn), stored.sessionsPerWeek, stored.runsPerSession,
         stored.minutesPerRun, stored.totalSessions, stored.notes,
         detail::timeToDb(stored.createdAt)},
        stored, stored.patientId,
        QStringLiteral("store the therapy plan of patient %1").arg(stored.patientId));
}

Result<std::optional<TherapyPlan>> ClinicalRepository::planOn(RowId patientId,
                                                              const QDate& day) const {
    return detail::selectFirst(
        m_connection,
        QStringLiteral("SELECT %1 FROM therapy_plans WHERE patient_id = ? AND starts_on "
                       "<= ? ORDER BY starts_on DESC, id DESC LIMIT 1")
            .arg(kPlanColumns),
        {idValue(patientId), detail::dateToDb(day)},
        QStringLiteral("read the therapy plan of patient %1").arg(patientId), planFrom);
}

Result<std::vector<TherapyPlan>> ClinicalRepository::plansOf(RowId patientId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT %1 FROM therapy_plans WHERE patient_id = ? ORDER BY starts_on, id")
            .arg(kPlanColumns),
        {idValue(patientId)}, QStringLiteral("read the therapy plans of patient %1").arg(patientId),
        planFrom);
}

} // namespace neurohand::db
