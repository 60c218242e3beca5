// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/accounts.h>

#include <QJsonObject>
#include <QRegularExpression>

#include <sodium.h>

#include <array>
#include <map>
#include <mutex>
#include <utility>

namespace neurohand::db {

namespace {

using detail::run;

constexpr int kMaxPasswordLength = 1024;

QVariant idValue(RowId id) {
    return QVariant::fromValue(static_cast<qlonglong>(id));
}

QJsonObject toJson(const Therapist& t) {
    return QJsonObject{
        {QStringLiteral("id"), static_cast<qint64>(t.id)},
        {QStringLiteral("username"), t.username},
        {QStringLiteral("display_name"), t.displayName},
        {QStringLiteral("role"), toDbString(t.role)},
        {QStringLiteral("active"), t.active},
        {QStringLiteral("failed_logins"), t.failedLogins},
        {QStringLiteral("locked_until"), detail::timeToDb(t.lockedUntil).toString()}};
}

const QString kColumns = QStringLiteral(
    "id, username, display_name, role, active, failed_logins, locked_until, created_at, "
    "password_changed_at, password_hash");

Therapist therapistFrom(const QSqlQuery& q) {
    Therapist t;
    t.id = q.value(0).toLongLong();
    t.username = q.value(1).toString();
    t.displayName = q.value(2).toString();
    t.role = roleFromDb(q.value(3).toString()).value_or(Role::Therapist);
    t.active = q.value(4).toInt() != 0;
    t.failedLogins = q.value(5).toInt();
    t.lockedUntil = detail::timeFromDb(q.value(6));
    t.createdAt = detail::timeFromDb(q.value(7));
    t.passwordChangedAt = detail::timeFromDb(q.value(8));
    return t;
}

struct StoredAccount {
    Therapist therapist;
    QByteArray passwordHash;
};

/// Reads one account. `forUpdate`: inside a write transaction, the row stays locked until it
/// ends (PostgreSQL FOR UPDATE; SQLite's BEGIN IMMEDIATE holds the whole database already), so
/// what is written next is computed from the row as it is, not as another station saw it.
Result<std::optional<StoredAccount>> load(const Connection& connection, const QString& where,
                                          const QVariant& key, bool forUpdate = false) {
    const QString lock = forUpdate && connection.backend() == Backend::Postgres
                             ? QStringLiteral(" FOR UPDATE")
                             : QString();
    auto q =
        run(connection,
            QStringLiteral("SELECT %1 FROM therapists WHERE %2 = ?%3").arg(kColumns, where, lock),
            {key}, QStringLiteral("read account"));
    if (!q) {
        return std::unexpected(q.error());
    }
    if (!q->next()) {
        return std::optional<StoredAccount>();
    }
    return std::optional<StoredAccount>(
        StoredAccount{therapistFrom(*q), q->value(9).toString().toLatin1()});
}

Result<void> validatePassword(const QString& password, const QString& username, int minLength) {
    if (password.size() < minLength || password.size() > kMaxPasswordLength) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("field 'password': must be %1..%2 characters")
                        .arg(minLength)
                        .arg(kMaxPasswordLength)
                        .toStdString());
    }
    if (password.compare(username, Qt::CaseInsensitive) == 0) {
        return fail(ErrorCode::InvalidInput, "field 'password': must differ from the username");
    }
    return {};
}

bool verifyPassword(const QByteArray& hash, const QString& password) {
    const QByteArray utf8 = password.toUtf8();
    // crypto_pwhash_str_verify needs a NUL-terminated string; QByteArray guarantees one.
    return crypto_pwhash_str_verify(hash.constData(), utf8.constData(),
                                    static_cast<unsigned long long>(utf8.size())) == 0;
}

/// An Argon2id hash of a random secret at the cost `hashing`, made once per process and cost.
/// A login with an unknown username verifies against it, so that it takes as long as one with
/// a known username (hashes made with the same policy) and the time does not tell which
/// usernames exist. Empty only when hashing ran out of memory.
QByteArray dummyHash(const PasswordHashing& hashing) {
    static std::mutex mutex;
    static std::map<std::pair<unsigned long long, std::size_t>, QByteArray> cache;
    const std::lock_guard lock(mutex);
    QByteArray& hash = cache[{hashing.opsLimit, hashing.memLimitBytes}];
    if (hash.isEmpty()) {
        std::array<char, 32> secret{};
        randombytes_buf(secret.data(), secret.size());
        std::array<char, crypto_pwhash_STRBYTES> out{};
        if (crypto_pwhash_str_alg(out.data(), secret.data(), secret.size(), hashing.opsLimit,
                                  hashing.memLimitBytes, crypto_pwhash_ALG_ARGON2ID13) == 0) {
            hash = QByteArray(out.data());
        }
    }
    return hash;
}

QString utcText(const QDateTime& time) {
    return time.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss"));
}

} // namespace

PasswordHashing PasswordHashing::interactive() {
    return {crypto_pwhash_OPSLIMIT_INTERACTIVE, crypto_pwhash_MEMLIMIT_INTERACTIVE};
}

PasswordHashing PasswordHashing::minimal() {
    return {crypto_pwhash_OPSLIMIT_MIN, crypto_pwhash_MEMLIMIT_MIN};
}

AccountService::AccountService(Connection connection, AccountPolicy policy,
                               std::function<QDateTime()> clock)
    : m_connection(std::move(connection))
    , m_policy(policy)
    , m_clock(std::move(clock)) {
    if (sodium_init() < 0) {
        throw std::runtime_error("libsodium could not be initialised");
    }
}

QDateTime AccountService::now() const {
    return m_clock ? m_clock().toUTC() : detail::nowUtc();
}

Result<QString> AccountService::hash(const QString& password) const {
    const QByteArray utf8 = password.toUtf8();
    std::array<char, crypto_pwhash_STRBYTES> out{};
    if (crypto_pwhash_str_alg(out.data(), utf8.constData(),
                              static_cast<unsigned long long>(utf8.size()),
                              m_policy.hashing.opsLimit, m_policy.hashing.memLimitBytes,
                              crypto_pwhash_ALG_ARGON2ID13) != 0) {
        return fail(ErrorCode::Database, "password hashing ran out of memory (Argon2id)");
    }
    return QString::fromLatin1(out.data());
}

Result<bool> AccountService::needsFirstAdministrator() const {
    auto q = run(m_connection, QStringLiteral("SELECT count(*) FROM therapists"), {},
                 QStringLiteral("count accounts"));
    if (!q) {
        return std::unexpected(q.error());
    }
    return q->next() && q->value(0).toLongLong() == 0;
}

Result<Therapist> AccountService::insert(const Actor& actor, const QString& username,
                                         const QString& displayName, Role role,
                                         const QString& password, bool firstRun) {
    const QString what = QStringLiteral("create account %1").arg(username);
    static const QRegularExpression kUsername(QStringLiteral("^[A-Za-z0-9._-]{1,64}$"));
    if (!kUsername.match(username).hasMatch()) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: field 'username' must be 1..64 letters, digits, '.', '-' "
                                   "or '_'")
                        .arg(what)
                        .toStdString());
    }
    if (displayName.trimmed().isEmpty() || displayName.size() > 200) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: field 'display_name' must be 1..200 characters")
                        .arg(what)
                        .toStdString());
    }
    if (auto ok = validatePassword(password, username, m_policy.minPasswordLength); !ok) {
        return std::unexpected(ok.error());
    }
    auto hashed = hash(password);
    if (!hashed) {
        return std::unexpected(hashed.error());
    }
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (!firstRun) {
        if (auto ok = detail::checkActor(m_connection, actor, true, what); !ok) {
            return std::unexpected(ok.error());
        }
    }
    if (firstRun) {
        auto needed = needsFirstAdministrator();
        if (!needed) {
            return std::unexpected(needed.error());
        }
        if (!*needed) {
            return fail(ErrorCode::Safety,
                        QStringLiteral("%1: accounts exist already; an administrator must create "
                                       "new ones")
                            .arg(what)
                            .toStdString());
        }
    }
    auto existing = load(m_connection, QStringLiteral("username"), username);
    if (!existing) {
        return std::unexpected(existing.error());
    }
    if (*existing) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: field 'username': '%2' already exists")
                        .arg(what, username)
                        .toStdString());
    }
    Therapist t;
    t.username = username;
    t.displayName = displayName;
    t.role = role;
    t.createdAt = t.passwordChangedAt = now();
    auto id = detail::insertReturningId(
        m_connection,
        QStringLiteral("INSERT INTO therapists (username, display_name, role, password_hash, "
                       "active, failed_logins, created_at, password_changed_at) VALUES (?, ?, ?, "
                       "?, 1, 0, ?, ?)"),
        {username, displayName, toDbString(role), *hashed, detail::timeToDb(t.createdAt),
         detail::timeToDb(t.passwordChangedAt)},
        what);
    if (!id) {
        return std::unexpected(id.error());
    }
    t.id = *id;
    const Actor who = firstRun ? Actor::system(QStringLiteral("first-run")) : actor;
    if (auto ok = detail::writeAudit(m_connection, who, QStringLiteral("create"),
                                     QStringLiteral("therapists"), t.id, std::nullopt, toJson(t));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return t;
}

Result<Therapist> AccountService::createFirstAdministrator(const QString& username,
                                                           const QString& displayName,
                                                           const QString& password) {
    return insert(Actor::system(QStringLiteral("first-run")), username, displayName,
                  Role::Administrator, password, true);
}

Result<Therapist> AccountService::createAccount(const Actor& admin, const QString& username,
                                                const QString& displayName, Role role,
                                                const QString& password) {
    // The administrator's role is checked in insert()'s transaction, as it is now.
    return insert(admin, username, displayName, role, password, false);
}

Result<Therapist> AccountService::countFailure(const Therapist& before, const QDateTime& at,
                                               const QString& what) {
    // Atomic in the database: +1 on the stored count (1 when an old lock has expired), inside
    // the transaction that locked the row, so parallel wrong passwords from several stations
    // each count.
    auto counted = run(
        m_connection,
        QStringLiteral("UPDATE therapists SET failed_logins = CASE WHEN locked_until IS NOT NULL "
                       "AND locked_until <= ? THEN 1 ELSE failed_logins + 1 END, locked_until = "
                       "CASE WHEN locked_until IS NOT NULL AND locked_until <= ? THEN NULL ELSE "
                       "locked_until END WHERE id = ? RETURNING failed_logins, locked_until"),
        {detail::timeToDb(at), detail::timeToDb(at), idValue(before.id)}, what);
    if (!counted) {
        return std::unexpected(counted.error());
    }
    if (!counted->next()) {
        return fail(ErrorCode::Database, QStringLiteral("%1: %2: the account vanished")
                                             .arg(m_connection.location(), what)
                                             .toStdString());
    }
    Therapist after = before;
    after.failedLogins = counted->value(0).toInt();
    after.lockedUntil = detail::timeFromDb(counted->value(1));
    counted->finish();
    if (after.failedLogins >= m_policy.maxFailedLogins && !after.lockedUntil.isValid()) {
        after.lockedUntil = at.addSecs(m_policy.lockout.count());
        auto lock =
            run(m_connection, QStringLiteral("UPDATE therapists SET locked_until = ? WHERE id = ?"),
                {detail::timeToDb(after.lockedUntil), idValue(before.id)}, what);
        if (!lock) {
            return std::unexpected(lock.error());
        }
    }
    return after;
}

Result<Therapist> AccountService::login(const QString& username, const QString& password) {
    const QString what = QStringLiteral("login of %1").arg(username);
    const Error wrong{ErrorCode::InvalidInput,
                      QStringLiteral("%1: wrong username or password").arg(what).toStdString()};
    auto stored = load(m_connection, QStringLiteral("username"), username);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    // Verify outside the transaction (Argon2id takes a while and must not hold the write lock),
    // and always once: against a dummy hash of the same cost for an unknown username.
    const QByteArray checkedHash = *stored ? (*stored)->passwordHash : dummyHash(m_policy.hashing);
    bool verified = verifyPassword(checkedHash, password) && stored->has_value();

    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    const auto audit = [&](const Actor& who, const QString& action, std::optional<RowId> id,
                           const std::optional<QJsonObject>& before,
                           const std::optional<QJsonObject>& after) {
        return detail::writeAudit(m_connection, who, action, QStringLiteral("therapists"), id,
                                  before, after);
    };
    // The row as it is now, locked until commit: every decision below is made on it.
    std::optional<StoredAccount> fresh;
    if (*stored) {
        auto reread =
            load(m_connection, QStringLiteral("id"), idValue((*stored)->therapist.id), true);
        if (!reread) {
            return std::unexpected(reread.error());
        }
        fresh = std::move(*reread);
    }
    if (!fresh) {
        const Actor unknown{std::nullopt, username, Role::Therapist};
        if (auto ok = audit(unknown, QStringLiteral("login-failed"), std::nullopt, std::nullopt,
                            std::nullopt);
            !ok) {
            return std::unexpected(ok.error());
        }
        if (auto ok = transaction->commit(); !ok) {
            return std::unexpected(ok.error());
        }
        return std::unexpected(wrong);
    }
    if (fresh->passwordHash != checkedHash) {
        // The password changed between the first read and the lock (rare): check the new one.
        verified = verifyPassword(fresh->passwordHash, password);
    }
    const Therapist before = fresh->therapist;
    const Actor self = Actor::fromTherapist(before);
    const QDateTime at = now();
    const bool locked = before.lockedUntil.isValid() && before.lockedUntil > at;
    const auto lockedError = [&](const Therapist& t) {
        return fail(ErrorCode::Safety,
                    QStringLiteral("%1: the account is locked after %2 failed logins until %3 UTC")
                        .arg(what)
                        .arg(m_policy.maxFailedLogins)
                        .arg(utcText(t.lockedUntil))
                        .toStdString());
    };
    if (!before.active || (locked && verified)) {
        // Refused whatever the password; a right password is not a failure to count.
        if (auto ok =
                audit(self, QStringLiteral("login-refused"), before.id, std::nullopt, std::nullopt);
            !ok) {
            return std::unexpected(ok.error());
        }
        if (auto ok = transaction->commit(); !ok) {
            return std::unexpected(ok.error());
        }
        if (!before.active) {
            return fail(ErrorCode::Safety,
                        QStringLiteral("%1: the account is deactivated").arg(what).toStdString());
        }
        return lockedError(before);
    }
    if (!verified) {
        // Every wrong password counts, also while the account is locked.
        auto after = countFailure(before, at, what);
        if (!after) {
            return std::unexpected(after.error());
        }
        if (auto ok = audit(self, QStringLiteral("login-failed"), before.id, toJson(before),
                            toJson(*after));
            !ok) {
            return std::unexpected(ok.error());
        }
        const bool lockedNow = !locked && after->lockedUntil.isValid();
        if (lockedNow) {
            if (auto ok = audit(Actor::system(QStringLiteral("lock-out")), QStringLiteral("lock"),
                                before.id, toJson(before), toJson(*after));
                !ok) {
                return std::unexpected(ok.error());
            }
        }
        if (auto ok = transaction->commit(); !ok) {
            return std::unexpected(ok.error());
        }
        if (locked) {
            return lockedError(*after);
        }
        if (lockedNow) {
            return fail(ErrorCode::Safety,
                        QStringLiteral("%1: wrong username or password; the account is now locked "
                                       "until %2 UTC")
                            .arg(what, utcText(after->lockedUntil))
                            .toStdString());
        }
        return std::unexpected(wrong);
    }
    Therapist after = before;
    after.failedLogins = 0;
    after.lockedUntil = QDateTime();
    auto q = run(m_connection,
                 QStringLiteral("UPDATE therapists SET failed_logins = 0, locked_until = NULL "
                                "WHERE id = ?"),
                 {idValue(before.id)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (crypto_pwhash_str_needs_rehash(fresh->passwordHash.constData(), m_policy.hashing.opsLimit,
                                       m_policy.hashing.memLimitBytes) != 0) {
        // Stronger limits than when the password was set: upgrade the hash now we know it.
        if (auto rehashed = hash(password); rehashed) {
            auto up = run(m_connection,
                          QStringLiteral("UPDATE therapists SET password_hash = ? WHERE id = ?"),
                          {*rehashed, idValue(before.id)}, what);
            if (!up) {
                return std::unexpected(up.error());
            }
        }
    }
    if (auto ok = audit(self, QStringLiteral("login"), before.id, toJson(before), toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return after;
}

Result<void> AccountService::changePassword(const Actor& self, const QString& currentPassword,
                                            const QString& newPassword) {
    if (!self.therapistId) {
        return fail(ErrorCode::InvalidInput, "change password: no account is logged in");
    }
    const RowId id = *self.therapistId;
    auto stored = load(m_connection, QStringLiteral("id"), idValue(id));
    if (!stored) {
        return std::unexpected(stored.error());
    }
    if (!*stored) {
        return fail(ErrorCode::Safety,
                    QStringLiteral("change password of %1: the account no longer exists; its "
                                   "login has ended")
                        .arg(self.name)
                        .toStdString());
    }
    const QString what = QStringLiteral("change password of %1").arg((*stored)->therapist.username);
    // As in login(): the Argon2id work outside the transaction.
    bool verified = verifyPassword((*stored)->passwordHash, currentPassword);
    if (auto ok = validatePassword(newPassword, (*stored)->therapist.username,
                                   m_policy.minPasswordLength);
        verified && !ok) {
        return ok;
    }
    std::optional<QString> hashed;
    if (verified && newPassword != currentPassword) {
        auto h = hash(newPassword);
        if (!h) {
            return std::unexpected(h.error());
        }
        hashed = *h;
    }

    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    if (auto ok = detail::checkActor(m_connection, self, false, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto fresh = load(m_connection, QStringLiteral("id"), idValue(id), true);
    if (!fresh) {
        return std::unexpected(fresh.error());
    }
    if (!*fresh) {
        return fail(ErrorCode::Safety,
                    QStringLiteral("%1: the account no longer exists").arg(what).toStdString());
    }
    if ((*fresh)->passwordHash != (*stored)->passwordHash) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the password was changed meanwhile (another station); "
                                   "nothing was changed, try again")
                        .arg(what)
                        .toStdString());
    }
    const Therapist before = (*fresh)->therapist;
    const QDateTime at = now();
    const bool locked = before.lockedUntil.isValid() && before.lockedUntil > at;
    if (!verified || locked) {
        // Like a wrong login password: counted (locking the account at the limit) and audited,
        // so that the current password cannot be guessed from an open session.
        Therapist after = before;
        if (!verified) {
            auto counted = countFailure(before, at, what);
            if (!counted) {
                return std::unexpected(counted.error());
            }
            after = *counted;
        }
        if (auto ok = detail::writeAudit(m_connection, self,
                                         verified ? QStringLiteral("password-change-refused")
                                                  : QStringLiteral("password-change-failed"),
                                         QStringLiteral("therapists"), before.id, toJson(before),
                                         toJson(after));
            !ok) {
            return std::unexpected(ok.error());
        }
        const bool lockedNow = !locked && after.lockedUntil.isValid();
        if (lockedNow) {
            if (auto ok = detail::writeAudit(
                    m_connection, Actor::system(QStringLiteral("lock-out")), QStringLiteral("lock"),
                    QStringLiteral("therapists"), before.id, toJson(before), toJson(after));
                !ok) {
                return std::unexpected(ok.error());
            }
        }
        if (auto ok = transaction->commit(); !ok) {
            return std::unexpected(ok.error());
        }
        if (locked || lockedNow) {
            return fail(ErrorCode::Safety,
                        QStringLiteral("%1: %2the account is locked after %3 failed attempts "
                                       "until %4 UTC")
                            .arg(what, verified ? QString()
                                                : QStringLiteral("the current password is wrong; "))
                            .arg(m_policy.maxFailedLogins)
                            .arg(utcText(after.lockedUntil))
                            .toStdString());
        }
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the current password is wrong").arg(what).toStdString());
    }
    if (!hashed) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: field 'password': the new password equals the current one")
                        .arg(what)
                        .toStdString());
    }
    Therapist after = before;
    after.failedLogins = 0;
    after.lockedUntil = QDateTime();
    auto q = run(m_connection,
                 QStringLiteral("UPDATE therapists SET password_hash = ?, password_changed_at = ?, "
                                "failed_logins = 0, locked_until = NULL WHERE id = ?"),
                 {*hashed, detail::timeToDb(at), idValue(id)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (auto ok =
            detail::writeAudit(m_connection, self, QStringLiteral("password"),
                               QStringLiteral("therapists"), id, toJson(before), toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    return transaction->commit();
}

Result<void> AccountService::resetPassword(const Actor& admin, RowId therapistId,
                                           const QString& newPassword) {
    const QString what = QStringLiteral("reset password of account %1").arg(therapistId);
    // A cheap look first, so that a therapist's attempt costs no hashing; modify() checks again
    // in its transaction.
    if (auto ok = detail::checkActor(m_connection, admin, true, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto stored = findById(therapistId);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    if (!*stored) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no such account").arg(what).toStdString());
    }
    if (auto ok = validatePassword(newPassword, (*stored)->username, m_policy.minPasswordLength);
        !ok) {
        return ok;
    }
    auto hashed = hash(newPassword);
    if (!hashed) {
        return std::unexpected(hashed.error());
    }
    auto modified = modify(
        admin, therapistId, QStringLiteral("password-reset"),
        [](Therapist& t) {
            t.failedLogins = 0;
            t.lockedUntil = QDateTime();
        },
        [&]() -> Result<void> {
            auto q = run(m_connection,
                         QStringLiteral("UPDATE therapists SET password_hash = ?, "
                                        "password_changed_at = ? WHERE id = ?"),
                         {*hashed, detail::timeToDb(now()), idValue(therapistId)}, what);
            if (!q) {
                return std::unexpected(q.error());
            }
            return {};
        });
    if (!modified) {
        return std::unexpected(modified.error());
    }
    return {};
}

Result<Therapist> AccountService::modify(const Actor& actor, RowId therapistId,
                                         const QString& action,
                                         const std::function<void(Therapist&)>& change,
                                         const std::function<Result<void>()>& alsoInTransaction,
                                         bool needsAdministrator) {
    const QString what = QStringLiteral("%1 of account %2").arg(action).arg(therapistId);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    // The last-administrator rule under concurrency. SQLite: BEGIN IMMEDIATE serialises the
    // writers. PostgreSQL (READ COMMITTED): lock the active administrators' rows first, always
    // in id order (no deadlock between two of these), so that a second concurrent demotion
    // waits for the first and then counts without the row the first one demoted.
    auto admins =
        run(m_connection,
            QStringLiteral("SELECT id FROM therapists WHERE role = 'admin' AND "
                           "active = 1 ORDER BY id%1")
                .arg(m_connection.backend() == Backend::Postgres ? QStringLiteral(" FOR UPDATE")
                                                                 : QString()),
            {}, what);
    if (!admins) {
        return std::unexpected(admins.error());
    }
    long long activeAdmins = 0;
    while (admins->next()) {
        ++activeAdmins;
    }
    if (auto ok = detail::checkActor(m_connection, actor, needsAdministrator, what); !ok) {
        return std::unexpected(ok.error());
    }
    auto stored = load(m_connection, QStringLiteral("id"), idValue(therapistId), true);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    if (!*stored) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no such account").arg(what).toStdString());
    }
    const Therapist before = (*stored)->therapist;
    Therapist after = before;
    change(after);
    const bool losesAdmin = before.role == Role::Administrator && before.active &&
                            (after.role != Role::Administrator || !after.active);
    if (losesAdmin) {
        if (activeAdmins <= 1) {
            return fail(ErrorCode::Safety, QStringLiteral("%1: %2 is the last active administrator")
                                               .arg(what, before.username)
                                               .toStdString());
        }
    }
    auto q = run(m_connection,
                 QStringLiteral("UPDATE therapists SET display_name = ?, role = ?, active = ?, "
                                "failed_logins = ?, locked_until = ? WHERE id = ?"),
                 {after.displayName, toDbString(after.role), after.active ? 1 : 0,
                  after.failedLogins, detail::timeToDb(after.lockedUntil), idValue(therapistId)},
                 what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (alsoInTransaction) {
        if (auto ok = alsoInTransaction(); !ok) {
            return std::unexpected(ok.error());
        }
    }
    if (auto ok = detail::writeAudit(m_connection, actor, action, QStringLiteral("therapists"),
                                     therapistId, toJson(before), toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    return after;
}

// The administrator's current role is checked in modify()'s transaction (not the Actor's
// cached one): a demoted or deactivated administrator is refused at the next change.
Result<Therapist> AccountService::setRole(const Actor& admin, RowId therapistId, Role role) {
    return modify(admin, therapistId, QStringLiteral("role"),
                  [role](Therapist& t) { t.role = role; });
}

Result<Therapist> AccountService::setActive(const Actor& admin, RowId therapistId, bool active) {
    return modify(admin, therapistId,
                  active ? QStringLiteral("activate") : QStringLiteral("deactivate"),
                  [active](Therapist& t) { t.active = active; });
}

Result<Therapist> AccountService::unlock(const Actor& admin, RowId therapistId) {
    return modify(admin, therapistId, QStringLiteral("unlock"), [](Therapist& t) {
        t.failedLogins = 0;
        t.lockedUntil = QDateTime();
    });
}

Result<Therapist> AccountService::setDisplayName(const Actor& admin, RowId therapistId,
                                                 const QString& displayName) {
    if (displayName.trimmed().isEmpty() || displayName.size() > 200) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("rename of account %1: field 'display_name' must be 1..200 "
                                   "characters")
                        .arg(therapistId)
                        .toStdString());
    }
    return modify(admin, therapistId, QStringLiteral("rename"),
                  [&displayName](Therapist& t) { t.displayName = displayName; });
}

Result<std::vector<Therapist>> AccountService::list() const {
    return detail::selectAll(
        m_connection, QStringLiteral("SELECT %1 FROM therapists ORDER BY username").arg(kColumns),
        {}, QStringLiteral("list accounts"), therapistFrom);
}

Result<std::optional<Therapist>> AccountService::find(const QString& username) const {
    auto stored = load(m_connection, QStringLiteral("username"), username);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    return *stored ? std::optional<Therapist>((*stored)->therapist) : std::nullopt;
}

Result<std::optional<Therapist>> AccountService::findById(RowId therapistId) const {
    auto stored = load(m_connection, QStringLiteral("id"), idValue(therapistId));
    if (!stored) {
        return std::unexpected(stored.error());
    }
    return *stored ? std::optional<Therapist>((*stored)->therapist) : std::nullopt;
}

} // namespace neurohand::db
