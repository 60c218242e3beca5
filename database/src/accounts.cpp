// SPDX-License-Identifier: GPL-3.0-or-later
#include "sql_util.h"

#include <neurohand/db/accounts.h>

#include <QJsonObject>
#include <QRegularExpression>

#include <sodium.h>

#include <array>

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

Result<std::optional<StoredAccount>> load(const Connection& connection, const QString& where,
                                          const QVariant& key) {
    auto q = run(connection,
                 QStringLiteral("SELECT %1 FROM therapists WHERE %2 = ?").arg(kColumns, where),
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

Error denied(const QString& what, const Actor& actor) {
    return Error{ErrorCode::Safety,
                 QStringLiteral("%1: permission denied: only administrators manage accounts (%2 "
                                "is a therapist)")
                     .arg(what, actor.name)
                     .toStdString()};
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
    if (!admin.isAdministrator()) {
        return std::unexpected(denied(QStringLiteral("create account %1").arg(username), admin));
    }
    return insert(admin, username, displayName, role, password, false);
}

Result<Therapist> AccountService::login(const QString& username, const QString& password) {
    const QString what = QStringLiteral("login of %1").arg(username);
    const Error wrong{ErrorCode::InvalidInput,
                      QStringLiteral("%1: wrong username or password").arg(what).toStdString()};
    auto stored = load(m_connection, QStringLiteral("username"), username);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    const QDateTime at = now();
    const bool locked = *stored && (*stored)->therapist.lockedUntil.isValid() &&
                        (*stored)->therapist.lockedUntil > at;
    // Verify outside the transaction: Argon2id takes a while and must not hold the write lock.
    const bool verified = *stored && !locked && (*stored)->therapist.active &&
                          verifyPassword((*stored)->passwordHash, password);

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
    if (!*stored) {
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
    Therapist before = (*stored)->therapist;
    const Actor self = Actor::fromTherapist(before);
    if (!before.active || locked) {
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
        return fail(ErrorCode::Safety,
                    QStringLiteral("%1: the account is locked after %2 failed logins until %3 UTC")
                        .arg(what)
                        .arg(m_policy.maxFailedLogins)
                        .arg(before.lockedUntil.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")))
                        .toStdString());
    }
    Therapist after = before;
    if (before.lockedUntil.isValid()) {
        // The lock expired: start counting afresh.
        after.failedLogins = 0;
        after.lockedUntil = QDateTime();
    }
    if (verified) {
        after.failedLogins = 0;
        after.lockedUntil = QDateTime();
    } else {
        after.failedLogins += 1;
        if (after.failedLogins >= m_policy.maxFailedLogins) {
            after.lockedUntil = at.addSecs(m_policy.lockout.count());
        }
    }
    auto q = run(
        m_connection,
        QStringLiteral("UPDATE therapists SET failed_logins = ?, locked_until = ? WHERE id = ?"),
        {after.failedLogins, detail::timeToDb(after.lockedUntil), idValue(before.id)}, what);
    if (!q) {
        return std::unexpected(q.error());
    }
    if (verified && crypto_pwhash_str_needs_rehash((*stored)->passwordHash.constData(),
                                                   m_policy.hashing.opsLimit,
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
    if (auto ok = audit(self, verified ? QStringLiteral("login") : QStringLiteral("login-failed"),
                        before.id, toJson(before), toJson(after));
        !ok) {
        return std::unexpected(ok.error());
    }
    const bool lockedNow = !verified && after.lockedUntil.isValid();
    if (lockedNow) {
        if (auto ok = audit(Actor::system(QStringLiteral("lock-out")), QStringLiteral("lock"),
                            before.id, toJson(before), toJson(after));
            !ok) {
            return std::unexpected(ok.error());
        }
    }
    if (auto ok = transaction->commit(); !ok) {
        return std::unexpected(ok.error());
    }
    if (!verified) {
        if (lockedNow) {
            return fail(
                ErrorCode::Safety,
                QStringLiteral("%1: wrong username or password; the account is now locked "
                               "until %2 UTC")
                    .arg(what, after.lockedUntil.toString(QStringLiteral("yyyy-MM-dd HH:mm:ss")))
                    .toStdString());
        }
        return std::unexpected(wrong);
    }
    return after;
}

Result<void> AccountService::changePassword(const Actor& self, const QString& currentPassword,
                                            const QString& newPassword) {
    if (!self.therapistId) {
        return fail(ErrorCode::InvalidInput, "change password: no account is logged in");
    }
    auto stored = load(m_connection, QStringLiteral("id"), idValue(*self.therapistId));
    if (!stored) {
        return std::unexpected(stored.error());
    }
    if (!*stored) {
        return fail(ErrorCode::InvalidInput, "change password: the account no longer exists");
    }
    const QString what = QStringLiteral("change password of %1").arg((*stored)->therapist.username);
    if (!verifyPassword((*stored)->passwordHash, currentPassword)) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: the current password is wrong").arg(what).toStdString());
    }
    if (auto ok = validatePassword(newPassword, (*stored)->therapist.username,
                                   m_policy.minPasswordLength);
        !ok) {
        return ok;
    }
    if (newPassword == currentPassword) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: field 'password': the new password equals the current one")
                        .arg(what)
                        .toStdString());
    }
    auto hashed = hash(newPassword);
    if (!hashed) {
        return std::unexpected(hashed.error());
    }
    const RowId id = *self.therapistId;
    auto modified = modify(
        self, id, QStringLiteral("password"), [](Therapist&) {},
        [&]() -> Result<void> {
            auto q = run(
                m_connection,
                QStringLiteral("UPDATE therapists SET password_hash = ?, password_changed_at = ? "
                               "WHERE id = ?"),
                {*hashed, detail::timeToDb(now()), idValue(id)}, what);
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

Result<void> AccountService::resetPassword(const Actor& admin, RowId therapistId,
                                           const QString& newPassword) {
    const QString what = QStringLiteral("reset password of account %1").arg(therapistId);
    if (!admin.isAdministrator()) {
        return std::unexpected(denied(what, admin));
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
                                         const std::function<Result<void>()>& alsoInTransaction) {
    const QString what = QStringLiteral("%1 of account %2").arg(action).arg(therapistId);
    auto transaction = detail::Transaction::begin(m_connection, what);
    if (!transaction) {
        return std::unexpected(transaction.error());
    }
    auto stored = findById(therapistId);
    if (!stored) {
        return std::unexpected(stored.error());
    }
    if (!*stored) {
        return fail(ErrorCode::InvalidInput,
                    QStringLiteral("%1: no such account").arg(what).toStdString());
    }
    const Therapist before = **stored;
    Therapist after = before;
    change(after);
    const bool losesAdmin = before.role == Role::Administrator && before.active &&
                            (after.role != Role::Administrator || !after.active);
    if (losesAdmin) {
        auto admins = run(m_connection,
                          QStringLiteral("SELECT count(*) FROM therapists WHERE role = 'admin' AND "
                                         "active = 1"),
                          {}, what);
        if (!admins) {
            return std::unexpected(admins.error());
        }
        if (!admins->next() || admins->value(0).toLongLong() <= 1) {
            return fail(ErrorCode::Safety, QStringLiteral("%1: %2 is the last active administrator")
                                               .arg(what, before.username)
                                               .toStdString());
        }
    }
    auto q = run(m_connection,
                 QStringLiteral("UPDATE therapists SET role = ?, active = ?, failed_logins = ?, "
                                "locked_until = ? WHERE id = ?"),
                 {toDbString(after.role), after.active ? 1 : 0, after.failedLogins,
                  detail::timeToDb(after.lockedUntil), idValue(therapistId)},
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

Result<Therapist> AccountService::setRole(const Actor& admin, RowId therapistId, Role role) {
    if (!admin.isAdministrator()) {
        return std::unexpected(
            denied(QStringLiteral("set role of account %1").arg(therapistId), admin));
    }
    return modify(admin, therapistId, QStringLiteral("role"),
                  [role](Therapist& t) { t.role = role; });
}

Result<Therapist> AccountService::setActive(const Actor& admin, RowId therapistId, bool active) {
    if (!admin.isAdministrator()) {
        return std::unexpected(
            denied(QStringLiteral("(de)activate account %1").arg(therapistId), admin));
    }
    return modify(admin, therapistId,
                  active ? QStringLiteral("activate") : QStringLiteral("deactivate"),
                  [active](Therapist& t) { t.active = active; });
}

Result<Therapist> AccountService::unlock(const Actor& admin, RowId therapistId) {
    if (!admin.isAdministrator()) {
        return std::unexpected(denied(QStringLiteral("unlock account %1").arg(therapistId), admin));
    }
    return modify(admin, therapistId, QStringLiteral("unlock"), [](Therapist& t) {
        t.failedLogins = 0;
        t.lockedUntil = QDateTime();
    });
}

Result<std::vector<Therapist>> AccountService::list() const {
    auto q = run(m_connection,
                 QStringLiteral("SELECT %1 FROM therapists ORDER BY username").arg(kColumns), {},
                 QStringLiteral("list accounts"));
    if (!q) {
        return std::unexpected(q.error());
    }
    std::vector<Therapist> accounts;
    while (q->next()) {
        accounts.push_back(therapistFrom(*q));
    }
    return accounts;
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
