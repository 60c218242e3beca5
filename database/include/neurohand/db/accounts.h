// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

namespace neurohand::db {

/// Argon2id cost (libsodium crypto_pwhash). Production uses the "interactive" limits
/// (2 passes, 64 MiB, ~0.1-0.5 s); tests use the minimum so that they stay fast.
struct PasswordHashing {
    unsigned long long opsLimit = 0;
    std::size_t memLimitBytes = 0;

    /// crypto_pwhash_OPSLIMIT_INTERACTIVE / MEMLIMIT_INTERACTIVE.
    [[nodiscard]] static PasswordHashing interactive();
    /// crypto_pwhash_OPSLIMIT_MIN / MEMLIMIT_MIN: for tests only.
    [[nodiscard]] static PasswordHashing minimal();
};

/// Rules for logins and passwords.
struct AccountPolicy {
    int maxFailedLogins = 5;               ///< consecutive failures before lock-out
    std::chrono::seconds lockout{15 * 60}; ///< how long a locked account stays locked
    int minPasswordLength = 10;            ///< characters
    PasswordHashing hashing = PasswordHashing::interactive();
};

/// Table `therapists`: accounts, logins, lock-out, roles. Passwords are stored only as
/// libsodium Argon2id strings ("$argon2id$v=19$m=...,t=...,p=1$salt$hash"). Every login (success
/// or failure), lock, and account change is written to audit_log. Threading: the thread of the
/// connection; hashing takes ~0.1-0.5 s with production limits, so the GUI calls it through
/// DatabaseWorker. Errors: InvalidInput (bad field, wrong username or password: the same text
/// for both), Safety (locked, deactivated, permission denied, last administrator), Database.
///
/// Several stations on one PostgreSQL server: the failure count is incremented in the database
/// on the locked row (SELECT ... FOR UPDATE; SQLite: BEGIN IMMEDIATE), so every wrong password
/// counts wherever it comes from. Roles are not taken from the Actor cached at login: every
/// change that needs one re-reads the actor's role and active flag in its own transaction
/// (detail::checkActor); a deactivated account's next write fails with Safety ("... is
/// deactivated; its login has ended").
class AccountService {
public:
    /// `clock` returns the current UTC time (tests pass a fake one); default the system clock.
    explicit AccountService(Connection connection, AccountPolicy policy = {},
                            std::function<QDateTime()> clock = {});

    /// True while no account exists: the GUI then asks for the first administrator.
    [[nodiscard]] Result<bool> needsFirstAdministrator() const;
    /// First run: creates the administrator account. Safety once any account exists.
    [[nodiscard]] Result<Therapist> createFirstAdministrator(const QString& username,
                                                             const QString& displayName,
                                                             const QString& password);
    /// Checks the password. After `maxFailedLogins` consecutive failures the account is locked
    /// for `lockout`; while locked, even the right password is refused (Safety, with the time).
    /// Every wrong password counts (also while locked; audit action "login-failed" with the
    /// count before and after). An unknown username costs one Argon2id verification too
    /// (against a dummy hash of the policy's cost, made once per process), so that its answer
    /// takes as long as a known one's.
    [[nodiscard]] Result<Therapist> login(const QString& username, const QString& password);
    /// The logged-in user changes their own password (needs the current one). A wrong current
    /// password counts as a failed login ("password-change-failed") and locks the account at
    /// the limit; a locked or deactivated account is refused (Safety).
    [[nodiscard]] Result<void> changePassword(const Actor& self, const QString& currentPassword,
                                              const QString& newPassword);

    // Administrators only (Safety otherwise), checked against the database, not the Actor:
    [[nodiscard]] Result<Therapist> createAccount(const Actor& admin, const QString& username,
                                                  const QString& displayName, Role role,
                                                  const QString& password);
    [[nodiscard]] Result<void> resetPassword(const Actor& admin, RowId therapistId,
                                             const QString& newPassword);
    /// Refuses to demote or deactivate the last active administrator, also when two stations
    /// demote two administrators at once (one of them then gets Safety).
    [[nodiscard]] Result<Therapist> setRole(const Actor& admin, RowId therapistId, Role role);
    [[nodiscard]] Result<Therapist> setActive(const Actor& admin, RowId therapistId, bool active);
    [[nodiscard]] Result<Therapist> unlock(const Actor& admin, RowId therapistId);
    /// The name shown in the GUI and in reports (1..200 characters); audited like every change.
    [[nodiscard]] Result<Therapist> setDisplayName(const Actor& admin, RowId therapistId,
                                                   const QString& displayName);

    [[nodiscard]] Result<std::vector<Therapist>> list() const;
    [[nodiscard]] Result<std::optional<Therapist>> find(const QString& username) const;
    [[nodiscard]] Result<std::optional<Therapist>> findById(RowId therapistId) const;

private:
    [[nodiscard]] QDateTime now() const;
    [[nodiscard]] Result<QString> hash(const QString& password) const;
    [[nodiscard]] Result<Therapist> insert(const Actor& actor, const QString& username,
                                           const QString& displayName, Role role,
                                           const QString& password, bool firstRun);
    [[nodiscard]] Result<Therapist>
    modify(const Actor& admin, RowId therapistId, const QString& action,
           const std::function<void(Therapist&)>& change,
           const std::function<Result<void>()>& alsoInTransaction = {},
           bool needsAdministrator = true);
    /// Counts one failed password check of `before` (locked in the caller's transaction);
    /// locks the account at the limit. Returns the row after.
    [[nodiscard]] Result<Therapist> countFailure(const Therapist& before, const QDateTime& at,
                                                 const QString& what);

    Connection m_connection;
    AccountPolicy m_policy;
    std::function<QDateTime()> m_clock;
};

} // namespace neurohand::db
