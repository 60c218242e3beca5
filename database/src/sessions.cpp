// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/repositories.h>

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRandomGenerator>
#include <QRegularExpression>
#include <QSysInfo>

#include <cmath>

namespace neurohand::db {

namespace {

using detail::run;

QVariant idValue(RowId id) {
    return QVariant::fromValue(static_cast<qlonglong>(id));
}

Error invalid(const QString& what, const QString& why) {
    return Error{ErrorCode::InvalidInput, QStringLiteral("%1: %2").arg(what, why).toStdString()};
}

QJsonObject toJson(const Session& s) {
    return QJsonObject{
        {QStringLiteral("id"), static_cast<qint64>(s.id)},
        {QStringLiteral("patient_id"), static_cast<qint64>(s.start.patientId)},
        {QStringLiteral("therapist_id"), s.start.therapistId
                                             ? QJsonValue(static_cast<qint64>(*s.start.therapistId))
                                             : QJsonValue()},
        {QStringLiteral("mode"), toDbString(s.start.mode)},
        {QStringLiteral("eeg_device"), s.start.eegDevice},
        {QStringLiteral("exo_device"), s.start.exoDevice},
        {QStringLiteral("model_bundle_hash"), s.start.modelBundleHash},
        {QStringLiteral("station"), s.station},
        {QStringLiteral("started_at"), detail::timeToDb(s.start.startedAt).toString()},
        {QStringLiteral("ended_at"), detail::timeToDb(s.endedAt).toString()},
        {QStringLiteral("status"), toDbString(s.status)},
        {QStringLiteral("end_cause"), s.endCause == SessionEndCause::Unknown
                                          ? QJsonValue()
                                          : QJsonValue(toDbString(s.endCause))},
        {QStringLiteral("lease_holder"), s.start.leaseHolder}};
}

QJsonObject toJson(const TrialRecord& t) {
    return QJsonObject{
        {QStringLiteral("id"), static_cast<qint64>(t.id)},
        {QStringLiteral("session_id"), static_cast<qint64>(t.sessionId)},
        {QStringLiteral("trial_index"), t.index},
        {QStringLiteral("cue"), toDbString(t.cue)},
        {QStringLiteral("decoded"), toDbString(t.decoded)},
        {QStringLiteral("latency_ms"), t.latencyMs},
        {QStringLiteral("correct"), t.correct ? QJsonValue(*t.correct) : QJsonValue()},
        {QStringLiteral("hand_closed_by"),
         t.handClosedBy ? QJsonValue(toDbString(*t.handClosedBy)) : QJsonValue()}};
}

QJsonObject toJson(const CalibrationRecord& c) {
    QJsonArray removed;
    for (int component : c.icaComponentsRemoved) {
        removed.append(component);
    }
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(c.id)},
                       {QStringLiteral("session_id"), static_cast<qint64>(c.sessionId)},
                       {QStringLiteral("trials"), c.trials},
                       {QStringLiteral("accuracy"), c.accuracy},
                       {QStringLiteral("accuracy_ci_low"), c.accuracyCiLow},
                       {QStringLiteral("accuracy_ci_high"), c.accuracyCiHigh},
                       {QStringLiteral("ica_components_removed"), removed},
                       {QStringLiteral("accepted"), c.accepted},
                       {QStringLiteral("bundle_path"), c.bundlePath},
                       {QStringLiteral("base_accuracy"), c.baseAccuracy},
                       {QStringLiteral("base_accuracy_ci_low"), c.baseAccuracyCiLow},
                       {QStringLiteral("base_accuracy_ci_high"), c.baseAccuracyCiHigh},
                       {QStringLiteral("decoder"), c.decoder},
                       {QStringLiteral("bundle_hash"), c.bundleHash}};
}

QJsonObject toJson(const ExoEvent& e) {
    return QJsonObject{{QStringLiteral("id"), static_cast<qint64>(e.id)},
                       {QStringLiteral("session_id"), static_cast<qint64>(e.sessionId)},
                       {QStringLiteral("trial_id"),
                        e.trialId ? QJsonValue(static_cast<qint64>(*e.trialId)) : QJsonValue()},
                       {QStringLiteral("kind"), e.kind},
                       {QStringLiteral("detail"), e.detail}};
}

const QString kSessionColumns = QStringLiteral(
    "id, patient_id, therapist_id, mode, eeg_device, exo_device, model_bundle_hash, station, "
    "started_at, ended_at, status, notes, lease_holder, lease_renewed_at, mode_chosen, "
    "end_cause");

Session sessionFrom(const QSqlQuery& q) {
    Session s;
    s.id = q.value(0).toLongLong();
    s.start.patientId = q.value(1).toLongLong();
    s.start.therapistId = detail::optionalIdFromDb(q.value(2));
    s.start.mode = sessionModeFromDb(q.value(3).toString()).value_or(SessionMode::Active);
    s.start.eegDevice = q.value(4).toString();
    s.start.exoDevice = q.value(5).toString();
    s.start.modelBundleHash = q.value(6).toString();
    s.station = q.value(7).toString();
    s.start.startedAt = detail::timeFromDb(q.value(8));
    s.endedAt = detail::timeFromDb(q.value(9));
    s.status = sessionStatusFromDb(q.value(10).toString()).value_or(SessionStatus::Interrupted);
    s.start.notes = q.value(11).toString();
    s.start.leaseHolder = q.value(12).toString();
    s.leaseRenewedAt = detail::timeFromDb(q.value(13));
    if (auto chosen = sessionModeFromDb(q.value(14).toString())) {
        s.start.mode = *chosen;
    } else {
        s.modeAsChosen = false; // stored before schema version 6
    }
    s.endCause = sessionEndCauseFromDb(q.value(15).toString());
    return s;
}

constexpr qsizetype kMaxLeaseHolderLength = 200;

QDateTime leaseCutoff(const QDateTime& serverNow) {
    return serverNow.addSecs(-kLeaseStaleAfter.count());
}

QString describeLease(const QString& station, const QString& holder, const QDateTime& renewedAt,
                      const QDateTime& serverNow) {
    return QStringLiteral("station %1 (lease holder %2, renewed %3 s ago)")
        .arg(station, holder)
        .arg(static_cast<double>(renewedAt.msecsTo(serverNow)) / 1000.0, 0, 'f', 1);
}

bool isProbability(double p) {
    return std::isfinite(p) && p >= 0.0 && p <= 1.0;
}

Result<void> validateTrial(const TrialRecord& t, const QString& what) {
    if (t.index < 0) {
        return std::unexpected(invalid(what, QStringLiteral("field 'index' must be >= 0")));
    }
    if (t.cue == Intent::None) {
        return std::unexpected(invalid(what, QStringLiteral("field 'cue' must be rest or move")));
    }
    if (!isProbability(t.probabilityMean) || !isProbability(t.probabilityMin) ||
        !isProbability(t.probabilityMax) || t.probabilityMin > t.probabilityMax) {
        return std::unexpected(invalid(
            what, QStringLiteral("fields 'probability_*' must lie in 0..1 with min <= max")));
    }
    if (!std::isfinite(t.latencyMs) || t.latencyMs < 0.0 || !std::isfinite(t.onsetSec) ||
        t.windows < 0) {
        return std::unexpected(invalid(
            what, QStringLiteral("fields 'latency_ms', 'onset_sec', 'windows' must be >= 0")));
    }
    return {};
}

// How every row of this file is added: the INSERT, the audit entry of the new row (with its
// id), the commit of `transaction`. Returns `stored` with its id.
template <class Row>
Result<Row> insertAudited(const Connection& connection, detail::Transaction& transaction,
                          const Actor& actor, const QString& table, const QString& sql,
                          const QVariantList& values, Row stored, const QString& what) {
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
    if (auto ok = transaction.commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return stored;
}

} // namespace

QString makeLeaseHolder(const QString& station) {
    const quint64 token = QRandomGenerator::system()->generate64();
    return QStringLiteral("%1:%2:%3")
        .arg(station)
        .arg(QCoreApplication::applicationPid())
        .arg(token, 16, 16, QLatin1Char('0'));
}

SessionRepository::SessionRepository(Connection connection, QString station)
    : m_connection(std::move(connection))
    , m_station(station.isEmpty() ? QSysInfo::machineHostName() : std::move(station)) {}

Result<Session> SessionRepository::begin(const Actor& actor, const SessionStart& start) {
    const QString what = QStringLiteral("begin session of patient %1").arg(start.patientId);
    if (start.eegDevice.isEmpty()) {
        return std::unexpected(invalid(what, QStringLiteral("field 'eeg_device' is empty")));
    }
    if (start.leaseHolder.size() > kMaxLeaseHolderLength) {
        return std::unexpected(
            invalid(what, QStringLiteral("field 'lease_holder' is longer than %1 characters")
                              .arg(kMaxLeaseHolderLength)));
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (m_connection.backend() == Backend::Postgres) {
        // Serialises begin() between stations (SQLite: BEGIN IMMEDIATE already does): two
        // programs starting at once cannot both see "no live lease". The mode conflicts with
        // itself and with row writes to sessions, not with reads or with trial inserts.
        if (auto ok = detail::runPlain(
                m_connection, QStringLiteral("LOCK TABLE sessions IN SHARE ROW EXCLUSIVE MODE"),
                what);
            !ok) {
            return std::unexpected(ok.error());
        }
    }
    // A deactivated therapist's login ends here, not at the next trial: a running session's
    // trials are always kept.
    if (auto ok = detail::checkActor(m_connection, actor, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto serverNow = detail::serverNow(m_connection);
    if (!serverNow) {
        return std::unexpected(serverNow.error());
    }
    auto live =
        run(m_connection,
            QStringLiteral("SELECT id, station, lease_holder, lease_renewed_at FROM "
                           "sessions WHERE status = ? AND lease_renewed_at >= ? "
                           "ORDER BY lease_renewed_at DESC, id DESC"),
            {toDbString(SessionStatus::Running), detail::timeToDb(leaseCutoff(*serverNow))}, what);
    if (!live) {
        return std::unexpected(live.error());
    }
    if (live->next()) {
        return fail(ErrorCode::Database,
                    QStringLiteral("%1: %2: another session is live on these records: session "
                                   "%3 on %4; one session at a time: end it there, or wait %5 s "
                                   "after that program stopped")
                        .arg(m_connection.location(), what,
                             QString::number(live->value(0).toLongLong()),
                             describeLease(live->value(1).toString(), live->value(2).toString(),
                                           detail::timeFromDb(live->value(3)), *serverNow),
                             QString::number(kLeaseStaleAfter.count()))
                        .toStdString());
    }
    // No lease is live: a session still "running" was left by a program that stopped (it
    // crashed, or was killed and restarted within the lease's life, after its own start-up
    // recovery). It is recovered here, so that two sessions never show as running.
    if (auto marked = markStale(actor, *serverNow, what); !marked) {
        return std::unexpected(marked.error());
    } else if (*marked > 0) {
        qCWarning(lcDb) << m_connection.location() << m_station << "marked" << *marked
                        << "session(s) with a stale lease as interrupted before a new one";
    }
    auto patient = run(m_connection, QStringLiteral("SELECT id FROM patients WHERE id = ?"),
                       {idValue(start.patientId)}, what);
    if (!patient) {
        return std::unexpected(patient.error());
    }
    if (!patient->next()) {
        return std::unexpected(
            invalid(what, QStringLiteral("no patient with id %1").arg(start.patientId)));
    }
    Session session;
    session.start = start;
    if (!session.start.startedAt.isValid()) {
        session.start.startedAt = detail::nowUtc();
    }
    session.station = m_station;
    session.status = SessionStatus::Running;
    if (session.start.exoDevice.isEmpty()) {
        session.start.exoDevice = QStringLiteral("none");
    }
    if (session.start.leaseHolder.isEmpty()) {
        session.start.leaseHolder = makeLeaseHolder(m_station);
    }
    session.leaseRenewedAt = *serverNow;
    return insertAudited(
        m_connection, *transaction, actor, QStringLiteral("sessions"),
        QStringLiteral("INSERT INTO sessions (patient_id, therapist_id, mode, eeg_device, "
                       "exo_device, model_bundle_hash, station, started_at, status, notes, "
                       "lease_holder, lease_renewed_at, mode_chosen) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {idValue(start.patientId), detail::optionalId(start.therapistId),
         modeColumnValue(start.mode), start.eegDevice, session.start.exoDevice,
         start.modelBundleHash, m_station, detail::timeToDb(session.start.startedAt),
         toDbString(SessionStatus::Running), start.notes, session.start.leaseHolder,
         detail::timeToDb(session.leaseRenewedAt), toDbString(start.mode)},
        session, what);
}

Result<TrialRecord> SessionRepository::addTrial(const Actor& actor, const TrialRecord& trial) {
    // Counted from 1, as the session and the screens count trials (the index is from 0).
    const QString what =
        QStringLiteral("store trial %1 of session %2").arg(trial.index + 1).arg(trial.sessionId);
    if (auto ok = validateTrial(trial, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    auto status = run(m_connection, QStringLiteral("SELECT status FROM sessions WHERE id = ?"),
                      {idValue(trial.sessionId)}, what);
    if (!status) {
        return std::unexpected(status.error());
    }
    if (!status->next()) {
        return std::unexpected(invalid(what, QStringLiteral("no such session")));
    }
    if (status->value(0).toString() != toDbString(SessionStatus::Running)) {
        return std::unexpected(invalid(
            what,
            QStringLiteral("the session is %1, not running").arg(status->value(0).toString())));
    }
    auto duplicate =
        run(m_connection,
            QStringLiteral("SELECT id FROM trials WHERE session_id = ? AND trial_index = ?"),
            {idValue(trial.sessionId), trial.index}, what);
    if (!duplicate) {
        return std::unexpected(duplicate.error());
    }
    if (duplicate->next()) {
        return std::unexpected(invalid(
            what, QStringLiteral("field 'index': trial %1 already stored").arg(trial.index)));
    }
    TrialRecord stored = trial;
    if (!stored.onsetAt.isValid()) {
        stored.onsetAt = detail::nowUtc();
    }
    return insertAudited(
        m_connection, *transaction, actor, QStringLiteral("trials"),
        QStringLiteral("INSERT INTO trials (session_id, trial_index, cue, onset_at, onset_sec, "
                       "decoded, probability_mean, probability_min, probability_max, windows, "
                       "latency_ms, correct, gate_reasons, hand_closed_by) VALUES (?, ?, ?, ?, "
                       "?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {idValue(trial.sessionId), trial.index, toDbString(trial.cue),
         detail::timeToDb(stored.onsetAt), trial.onsetSec, toDbString(trial.decoded),
         trial.probabilityMean, trial.probabilityMin, trial.probabilityMax, trial.windows,
         trial.latencyMs,
         trial.correct ? QVariant(*trial.correct ? 1 : 0) : QVariant(QMetaType::fromType<int>()),
         trial.gateReasons.join(QLatin1Char(',')),
         trial.handClosedBy ? QVariant(toDbString(*trial.handClosedBy))
                            : QVariant(QMetaType::fromType<QString>())},
        stored, what);
}

Result<CalibrationRecord> SessionRepository::addCalibration(const Actor& actor,
                                                            const CalibrationRecord& calibration) {
    const QString what =
        QStringLiteral("store calibration of session %1").arg(calibration.sessionId);
    if (calibration.trials < 0 || !isProbability(calibration.accuracy) ||
        !isProbability(calibration.accuracyCiLow) || !isProbability(calibration.accuracyCiHigh) ||
        calibration.accuracyCiLow > calibration.accuracy ||
        calibration.accuracy > calibration.accuracyCiHigh ||
        !isProbability(calibration.baseAccuracy) || !isProbability(calibration.baseAccuracyCiLow) ||
        !isProbability(calibration.baseAccuracyCiHigh)) {
        return std::unexpected(invalid(
            what, QStringLiteral("fields 'accuracy*' must lie in 0..1 with low <= accuracy <= "
                                 "high, 'trials' >= 0")));
    }
    if (calibration.decoder.size() > 64) {
        return std::unexpected(
            invalid(what, QStringLiteral("field 'decoder' must be at most 64 characters")));
    }
    static const QRegularExpression kSha256(QStringLiteral("^[0-9a-f]{64}$"));
    if (!calibration.bundleHash.isEmpty() && !kSha256.match(calibration.bundleHash).hasMatch()) {
        return std::unexpected(invalid(
            what, QStringLiteral("field 'bundle_hash' must be empty or 64 lower-case hex digits")));
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    CalibrationRecord stored = calibration;
    if (!stored.createdAt.isValid()) {
        stored.createdAt = detail::nowUtc();
    }
    QStringList removed;
    for (int component : calibration.icaComponentsRemoved) {
        removed << QString::number(component);
    }
    return insertAudited(
        m_connection, *transaction, actor, QStringLiteral("calibrations"),
        QStringLiteral("INSERT INTO calibrations (session_id, created_at, trials, accuracy, "
                       "accuracy_ci_low, accuracy_ci_high, ica_components_removed, accepted, "
                       "bundle_path, base_accuracy, base_accuracy_ci_low, base_accuracy_ci_high, "
                       "decoder, bundle_hash) "
                       "VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)"),
        {idValue(calibration.sessionId), detail::timeToDb(stored.createdAt), calibration.trials,
         calibration.accuracy, calibration.accuracyCiLow, calibration.accuracyCiHigh,
         removed.join(QLatin1Char(',')), calibration.accepted ? 1 : 0, calibration.bundlePath,
         calibration.baseAccuracy, calibration.baseAccuracyCiLow, calibration.baseAccuracyCiHigh,
         calibration.decoder, calibration.bundleHash},
        stored, what);
}

Result<ExoEvent> SessionRepository::addExoEvent(const Actor& actor, const ExoEvent& event) {
    const QString what =
        QStringLiteral("store exoskeleton event of session %1").arg(event.sessionId);
    if (event.kind.isEmpty() || event.kind.size() > 32) {
        return std::unexpected(
            invalid(what, QStringLiteral("field 'kind' must be 1..32 characters")));
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    ExoEvent stored = event;
    if (!stored.at.isValid()) {
        stored.at = detail::nowUtc();
    }
    return insertAudited(
        m_connection, *transaction, actor, QStringLiteral("exo_events"),
        QStringLiteral("INSERT INTO exo_events (session_id, trial_id, at, kind, detail) VALUES "
                       "(?, ?, ?, ?, ?)"),
        {idValue(event.sessionId), detail::optionalId(event.trialId), detail::timeToDb(stored.at),
         event.kind, event.detail},
        stored, what);
}

Result<Session> SessionRepository::finish(const Actor& actor, RowId sessionId, SessionStatus status,
                                          QDateTime endedAt, SessionEndCause cause) {
    const QString what = QStringLiteral("finish session %1").arg(sessionId);
    if (status == SessionStatus::Running) {
        return std::unexpected(invalid(what, QStringLiteral("a session cannot finish as running")));
    }
    if (status == SessionStatus::Completed && cause != SessionEndCause::Unknown) {
        return std::unexpected(
            invalid(what, QStringLiteral("a completed session has no cause of interruption (%1)")
                              .arg(toDbString(cause))));
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    auto before = find(sessionId);
    if (!before) {
        return std::unexpected(before.error());
    }
    if (!*before) {
        return std::unexpected(invalid(what, QStringLiteral("no such session")));
    }
    if ((*before)->status != SessionStatus::Running) {
        return std::unexpected(invalid(
            what, QStringLiteral("the session is already %1").arg(toDbString((*before)->status))));
    }
    Session after = **before;
    after.status = status;
    after.endCause = cause;
    after.endedAt = endedAt.isValid() ? endedAt.toUTC() : detail::nowUtc();
    const QVariant causeValue = cause == SessionEndCause::Unknown
                                    ? QVariant(QMetaType::fromType<QString>())
                                    : QVariant(toDbString(cause));
    auto q = run(
        m_connection,
        QStringLiteral("UPDATE sessions SET status = ?, ended_at = ?, end_cause = ? WHERE id = ?"),
        {toDbString(status), detail::timeToDb(after.endedAt), causeValue, idValue(sessionId)},
        what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (auto ok = detail::writeAudit(m_connection, actor, QStringLiteral("update"),
                                     QStringLiteral("sessions"), sessionId, toJson(**before),
                                     toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return after;
}

Result<void> SessionRepository::renewLease(RowId sessionId, const QString& holder) {
    const QString what = QStringLiteral("renew the lease of session %1").arg(sessionId);
    // The renewal every kLeaseRenewInterval also notices a records file that was moved or
    // replaced while no trial was being written.
    if (auto inPlace = detail::checkFileInPlace(m_connection, what); !inPlace) {
        return inPlace;
    }
    auto serverNow = detail::serverNow(m_connection);
    if (!serverNow) {
        return std::unexpected(serverNow.error());
    }
    // One statement, atomic on its own: it renews only while the session is running under
    // `holder`, so a renewal racing with a recovery either comes first (and the recovery then
    // sees a live lease) or finds the session interrupted. A stale lease is renewed only while
    // no other session has begun meanwhile (one live session per database).
    const QVariant cutoff = detail::timeToDb(leaseCutoff(*serverNow));
    const QString running = toDbString(SessionStatus::Running);
    auto renewed =
        run(m_connection,
            QStringLiteral("UPDATE sessions SET lease_renewed_at = ? WHERE id = ? AND status = ? "
                           "AND lease_holder = ? AND (lease_renewed_at >= ? OR NOT EXISTS "
                           "(SELECT 1 FROM sessions AS other WHERE other.id <> ? AND "
                           "other.status = ? AND other.lease_renewed_at >= ?))"),
            {detail::timeToDb(*serverNow), idValue(sessionId), running, holder, cutoff,
             idValue(sessionId), running, cutoff},
            what);
    if (!renewed) {
        return std::unexpected(renewed.error());
    }
    if (renewed->numRowsAffected() == 1) {
        return {};
    }
    auto session = find(sessionId);
    if (!session) {
        return std::unexpected(session.error());
    }
    if (!*session) {
        return std::unexpected(invalid(what, QStringLiteral("no such session")));
    }
    const Session& s = **session;
    const auto lost = [&](const QString& why) {
        // Safety, not Database: the records work, but writing on would be writing into a
        // session that another program now answers for.
        return fail(ErrorCode::Safety, QStringLiteral("%1: %2: the session's lease was %3")
                                           .arg(m_connection.location(), what, why)
                                           .toStdString());
    };
    if (s.status == SessionStatus::Running && s.start.leaseHolder == holder) {
        // Stale, and another session began meanwhile: that one holds the database now.
        auto live = liveSession();
        if (!live) {
            return std::unexpected(live.error());
        }
        return lost(QStringLiteral("taken over by %1 (station %2, session %3) while it was stale")
                        .arg(*live ? (*live)->holder : QStringLiteral("another program"),
                             *live ? (*live)->station : QStringLiteral("?"),
                             *live ? QString::number((*live)->sessionId) : QStringLiteral("?")));
    }
    if (s.start.leaseHolder != holder) {
        return lost(
            QStringLiteral("taken over by %1 (station %2)")
                .arg(s.start.leaseHolder.isEmpty() ? QStringLiteral("nobody") : s.start.leaseHolder,
                     s.station));
    }
    // Ended: say by whom, from the audit entry of the last change to the session.
    QString by = QStringLiteral("another program");
    auto audit = run(m_connection,
                     QStringLiteral("SELECT actor, after_json FROM audit_log WHERE entity = ? AND "
                                    "entity_id = ? AND action IN ('interrupted', 'update') "
                                    "ORDER BY id DESC"),
                     {QStringLiteral("sessions"), idValue(sessionId)}, what);
    if (!audit) {
        return std::unexpected(audit.error());
    }
    if (audit->next()) {
        by = audit->value(0).toString();
        const QString station = QJsonDocument::fromJson(audit->value(1).toString().toUtf8())
                                    .object()
                                    .value(QStringLiteral("recovered_by_station"))
                                    .toString();
        if (!station.isEmpty()) {
            by += QStringLiteral(" on station %1").arg(station);
        }
    }
    return lost(QStringLiteral("ended by %1 (the session is %2)").arg(by, toDbString(s.status)));
}

Result<std::optional<LiveSessionInfo>> SessionRepository::liveSession() const {
    const QString what = QStringLiteral("read the live session");
    auto serverNow = detail::serverNow(m_connection);
    if (!serverNow) {
        return std::unexpected(serverNow.error());
    }
    auto q =
        run(m_connection,
            QStringLiteral("SELECT id, patient_id, station, lease_holder, started_at, "
                           "lease_renewed_at FROM sessions WHERE status = ? AND "
                           "lease_renewed_at >= ? ORDER BY lease_renewed_at DESC, id DESC"),
            {toDbString(SessionStatus::Running), detail::timeToDb(leaseCutoff(*serverNow))}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next()) {
        return std::optional<LiveSessionInfo>();
    }
    LiveSessionInfo info;
    info.sessionId = q->value(0).toLongLong();
    info.patientId = q->value(1).toLongLong();
    info.station = q->value(2).toString();
    info.holder = q->value(3).toString();
    info.startedAt = detail::timeFromDb(q->value(4));
    info.leaseRenewedAt = detail::timeFromDb(q->value(5));
    return std::optional<LiveSessionInfo>(std::move(info));
}

Result<int> SessionRepository::markInterrupted(const Actor& actor) {
    const QString what = QStringLiteral("recover interrupted sessions (station %1)").arg(m_station);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    auto serverNow = detail::serverNow(m_connection);
    if (!serverNow) {
        return std::unexpected(serverNow.error());
    }
    auto marked = markStale(actor, *serverNow, what);
    if (!marked) {
        return std::unexpected(marked.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    if (*marked > 0) {
        qCWarning(lcDb) << m_connection.location() << m_station << "marked" << *marked
                        << "session(s) with a stale or no lease as interrupted";
    }
    return *marked;
}

Result<int> SessionRepository::markStale(const Actor& actor, const QDateTime& serverNow,
                                         const QString& what) {
    const QVariant cutoff = detail::timeToDb(leaseCutoff(serverNow));
    const QString running = toDbString(SessionStatus::Running);
    auto stale = run(m_connection,
                     QStringLiteral("SELECT %1 FROM sessions WHERE status = ? AND "
                                    "((lease_renewed_at IS NULL AND station = ?) OR "
                                    "lease_renewed_at < ?)")
                         .arg(kSessionColumns),
                     {running, m_station, cutoff}, what);
    if (!stale) {
        return std::unexpected(stale.error());
    }
    std::vector<Session> sessions;
    while (stale->next()) {
        sessions.push_back(sessionFrom(*stale));
    }
    int marked = 0;
    for (const auto& before : sessions) {
        auto last = run(m_connection,
                        QStringLiteral("SELECT max(onset_at) FROM trials WHERE session_id = ?"),
                        {idValue(before.id)}, what);
        if (!last) {
            return std::unexpected(last.error());
        }
        Session after = before;
        after.status = SessionStatus::Interrupted;
        after.endedAt = before.start.startedAt;
        if (last->next() && !last->value(0).isNull()) {
            after.endedAt = detail::timeFromDb(last->value(0));
        }
        // The last time the session was known to run: its last trial or its last renewal.
        if (before.leaseRenewedAt.isValid() && before.leaseRenewedAt > after.endedAt) {
            after.endedAt = before.leaseRenewedAt;
        }
        // Re-checks staleness in the UPDATE itself: on PostgreSQL (READ COMMITTED) a renewal
        // committed after the SELECT above is seen here, and the live session is left alone.
        auto q = run(m_connection,
                     QStringLiteral("UPDATE sessions SET status = ?, ended_at = ? WHERE id = ? AND "
                                    "status = ? AND (lease_renewed_at IS NULL OR "
                                    "lease_renewed_at < ?)"),
                     {toDbString(SessionStatus::Interrupted), detail::timeToDb(after.endedAt),
                      idValue(before.id), running, cutoff},
                     what);
        if (!q) {
            return std::unexpected(q.error());
        }
        if (q->numRowsAffected() != 1) {
            continue;
        }
        QJsonObject afterJson = toJson(after);
        afterJson.insert(QStringLiteral("recovered_by_station"), m_station);
        afterJson.insert(QStringLiteral("lease_renewed_at"),
                         detail::timeToDb(before.leaseRenewedAt).toString());
        if (auto ok = detail::writeAudit(m_connection, actor, QStringLiteral("interrupted"),
                                         QStringLiteral("sessions"), before.id, toJson(before),
                                         afterJson);
            !ok) {
            return std::unexpected(ok.error());
        }
        ++marked;
    }
    return marked;
}

Result<std::optional<Session>> SessionRepository::find(RowId sessionId) const {
    return detail::selectFirst(
        m_connection, QStringLiteral("SELECT %1 FROM sessions WHERE id = ?").arg(kSessionColumns),
        {idValue(sessionId)}, QStringLiteral("read session %1").arg(sessionId), sessionFrom);
}

Result<std::vector<Session>> SessionRepository::sessionsOf(RowId patientId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT %1 FROM sessions WHERE patient_id = ? ORDER BY started_at, id")
            .arg(kSessionColumns),
        {idValue(patientId)}, QStringLiteral("read sessions of patient %1").arg(patientId),
        sessionFrom);
}

Result<std::vector<TrialRecord>> SessionRepository::trialsOf(RowId sessionId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT id, session_id, trial_index, cue, onset_at, onset_sec, "
                       "decoded, probability_mean, probability_min, probability_max, "
                       "windows, latency_ms, correct, gate_reasons, hand_closed_by "
                       "FROM trials WHERE "
                       "session_id = ? ORDER BY trial_index"),
        {idValue(sessionId)}, QStringLiteral("read trials of session %1").arg(sessionId),
        [](const QSqlQuery& row) {
            TrialRecord t;
            t.id = row.value(0).toLongLong();
            t.sessionId = row.value(1).toLongLong();
            t.index = row.value(2).toInt();
            t.cue = intentFromDb(row.value(3).toString()).value_or(Intent::None);
            t.onsetAt = detail::timeFromDb(row.value(4));
            t.onsetSec = row.value(5).toDouble();
            t.decoded = intentFromDb(row.value(6).toString()).value_or(Intent::None);
            t.probabilityMean = row.value(7).toDouble();
            t.probabilityMin = row.value(8).toDouble();
            t.probabilityMax = row.value(9).toDouble();
            t.windows = row.value(10).toInt();
            t.latencyMs = row.value(11).toDouble();
            if (!row.value(12).isNull()) {
                t.correct = row.value(12).toInt() != 0;
            }
            const QString reasons = row.value(13).toString();
            if (!reasons.isEmpty()) {
                t.gateReasons = reasons.split(QLatin1Char(','));
            }
            t.handClosedBy = handCloserFromDb(row.value(14).toString());
            return t;
        });
}

namespace {

constexpr const char* kCalibrationColumns =
    "c.id, c.session_id, c.created_at, c.trials, c.accuracy, c.accuracy_ci_low, "
    "c.accuracy_ci_high, c.ica_components_removed, c.accepted, c.bundle_path, c.base_accuracy, "
    "c.base_accuracy_ci_low, c.base_accuracy_ci_high, c.decoder, c.bundle_hash";

std::vector<CalibrationRecord> readCalibrations(QSqlQuery& q) {
    std::vector<CalibrationRecord> calibrations;
    while (q.next()) {
        CalibrationRecord c;
        c.id = q.value(0).toLongLong();
        c.sessionId = q.value(1).toLongLong();
        c.createdAt = detail::timeFromDb(q.value(2));
        c.trials = q.value(3).toInt();
        c.accuracy = q.value(4).toDouble();
        c.accuracyCiLow = q.value(5).toDouble();
        c.accuracyCiHigh = q.value(6).toDouble();
        const QString removed = q.value(7).toString();
        if (!removed.isEmpty()) {
            for (const auto& part : removed.split(QLatin1Char(','))) {
                c.icaComponentsRemoved.push_back(part.toInt());
            }
        }
        c.accepted = q.value(8).toInt() != 0;
        c.bundlePath = q.value(9).toString();
        c.baseAccuracy = q.value(10).toDouble();
        c.baseAccuracyCiLow = q.value(11).toDouble();
        c.baseAccuracyCiHigh = q.value(12).toDouble();
        c.decoder = q.value(13).toString();
        c.bundleHash = q.value(14).toString();
        calibrations.push_back(std::move(c));
    }
    return calibrations;
}

} // namespace

Result<std::vector<CalibrationRecord>> SessionRepository::calibrationsOf(RowId sessionId) const {
    auto q =
        run(m_connection,
            QStringLiteral("SELECT %1 FROM calibrations c WHERE c.session_id = ? ORDER BY c.id")
                .arg(QLatin1String(kCalibrationColumns)),
            {idValue(sessionId)}, QStringLiteral("read calibrations of session %1").arg(sessionId));
    if (!q) {
        return std::unexpected(q.error());
    }
    return readCalibrations(*q);
}

Result<std::vector<CalibrationRecord>>
SessionRepository::acceptedCalibrationsOf(RowId patientId) const {
    auto q = run(m_connection,
                 QStringLiteral("SELECT %1 FROM calibrations c JOIN sessions s ON s.id = "
                                "c.session_id WHERE s.patient_id = ? AND c.accepted = 1 "
                                "ORDER BY c.created_at DESC, c.id DESC")
                     .arg(QLatin1String(kCalibrationColumns)),
                 {idValue(patientId)},
                 QStringLiteral("read accepted calibrations of patient %1").arg(patientId));
    if (!q) {
        return std::unexpected(q.error());
    }
    return readCalibrations(*q);
}

Result<void> SessionRepository::logSessionEvent(const Actor& actor, RowId sessionId,
                                                const QString& action, const QJsonObject& detail) {
    const QString what = QStringLiteral("log '%1' for session %2").arg(action).arg(sessionId);
    if (action.isEmpty() || action.size() > 64) {
        return std::unexpected(invalid(what, QStringLiteral("field 'action' must be 1..64 "
                                                            "characters")));
    }
    return detail::writeAuditEntry(m_connection, actor, action, QStringLiteral("sessions"),
                                   sessionId, detail, what);
}

Result<std::vector<ExoEvent>> SessionRepository::exoEventsOf(RowId sessionId) const {
    return detail::selectAll(
        m_connection,
        QStringLiteral("SELECT id, session_id, trial_id, at, kind, detail FROM exo_events "
                       "WHERE session_id = ? ORDER BY at, id"),
        {idValue(sessionId)},
        QStringLiteral("read exoskeleton events of session %1").arg(sessionId),
        [](const QSqlQuery& row) {
            ExoEvent e;
            e.id = row.value(0).toLongLong();
            e.sessionId = row.value(1).toLongLong();
            e.trialId = detail::optionalIdFromDb(row.value(2));
            e.at = detail::timeFromDb(row.value(3));
            e.kind = row.value(4).toString();
            e.detail = row.value(5).toString();
            return e;
        });
}

} // namespace neurohand::db
