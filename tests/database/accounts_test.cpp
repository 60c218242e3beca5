// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/accounts.h>
#include <neurohand/db/repositories.h>

#include <algorithm>
#include <atomic>
#include <functional>
#include <latch>
#include <thread>
#include <vector>

namespace neurohand::db::test {
namespace {

class Accounts : public RecordsTest {
protected:
    AccountPolicy policy() const {
        AccountPolicy p;
        p.maxFailedLogins = 3;
        p.lockout = std::chrono::minutes(10);
        p.hashing = PasswordHashing::minimal(); // fast; production uses interactive()
        return p;
    }
    AccountService service() {
        return AccountService(m_connection, policy(), [this] { return clock; });
    }
    Therapist firstAdmin(AccountService& accounts) {
        auto admin = accounts.createFirstAdministrator(QStringLiteral("admin"),
                                                       QStringLiteral("Head Therapist"),
                                                       QStringLiteral("correct horse battery"));
        EXPECT_TRUE(admin.has_value()) << admin.error().message();
        return admin.value_or(Therapist{});
    }
    /// Therapist "tina" ("Tina T.", password "tina's password"), made by `admin`.
    static Result<Therapist> createTina(AccountService& accounts, const Therapist& admin) {
        return accounts.createAccount(Actor::fromTherapist(admin), QStringLiteral("tina"),
                                      QStringLiteral("Tina T."), Role::Therapist,
                                      QStringLiteral("tina's password"));
    }
    QDateTime clock = QDateTime(QDate(2026, 12, 1), QTime(8, 0, 0), QTimeZone::utc());
};

TEST_P(Accounts, FirstRunCreatesOneAdministratorWithAnArgon2idHash) {
    auto accounts = service();
    EXPECT_TRUE(accounts.needsFirstAdministrator().value_or(false));
    const auto admin = firstAdmin(accounts);
    EXPECT_EQ(admin.role, Role::Administrator);
    EXPECT_FALSE(accounts.needsFirstAdministrator().value_or(true));
    auto second = accounts.createFirstAdministrator(QStringLiteral("mallory"), QStringLiteral("M"),
                                                    QStringLiteral("another password"));
    ASSERT_FALSE(second.has_value());
    EXPECT_EQ(second.error().code, ErrorCode::Safety);
    QSqlQuery q(m_connection.sql());
    ASSERT_TRUE(q.exec(QStringLiteral("SELECT password_hash FROM therapists")) && q.next());
    EXPECT_TRUE(q.value(0).toString().startsWith(QStringLiteral("$argon2id$v=19$")))
        << q.value(0).toString().toStdString();
    EXPECT_FALSE(q.value(0).toString().contains(QStringLiteral("correct horse")));
    EXPECT_FALSE(q.next());
}

TEST_P(Accounts, LoginsAndFailuresGoIntoTheAuditLog) {
    auto accounts = service();
    firstAdmin(accounts);
    auto ok = accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"));
    ASSERT_TRUE(ok.has_value()) << ok.error().message();
    auto wrong = accounts.login(QStringLiteral("admin"), QStringLiteral("wrong password!"));
    ASSERT_FALSE(wrong.has_value());
    EXPECT_EQ(wrong.error().code, ErrorCode::InvalidInput);
    auto unknown = accounts.login(QStringLiteral("nobody"), QStringLiteral("whatever12345"));
    ASSERT_FALSE(unknown.has_value());
    // Same words for an unknown user and a wrong password: no hint which accounts exist.
    EXPECT_NE(unknown.error().detail.find("wrong username or password"), std::string::npos);
    EXPECT_NE(wrong.error().detail.find("wrong username or password"), std::string::npos);
    auto audit = AuditLogRepository(m_connection).recent(10, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    ASSERT_EQ(audit->size(), 4u);
    EXPECT_EQ((*audit)[0].action, QStringLiteral("login-failed"));
    EXPECT_EQ((*audit)[0].actor, QStringLiteral("nobody"));
    EXPECT_EQ((*audit)[1].action, QStringLiteral("login-failed"));
    EXPECT_EQ((*audit)[1].actor, QStringLiteral("admin"));
    EXPECT_EQ((*audit)[2].action, QStringLiteral("login"));
    EXPECT_EQ((*audit)[3].action, QStringLiteral("create"));
    EXPECT_EQ((*audit)[3].actor, QStringLiteral("system:first-run"));
}

TEST_P(Accounts, RepeatedFailuresLockTheAccountUntilTheLockoutPasses) {
    auto accounts = service();
    firstAdmin(accounts);
    for (int i = 0; i < 2; ++i) {
        EXPECT_EQ(
            accounts.login(QStringLiteral("admin"), QStringLiteral("bad password 1")).error().code,
            ErrorCode::InvalidInput);
    }
    auto third = accounts.login(QStringLiteral("admin"), QStringLiteral("bad password 1"));
    ASSERT_FALSE(third.has_value());
    EXPECT_EQ(third.error().code, ErrorCode::Safety);
    EXPECT_NE(third.error().detail.find("locked until 2026-12-01 08:10:00"), std::string::npos)
        << third.error().detail;
    // Even the right password is refused while locked.
    clock = clock.addSecs(9 * 60);
    auto refused = accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"));
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::Safety);
    EXPECT_EQ(accounts.find(QStringLiteral("admin")).value()->failedLogins, 3);
    clock = clock.addSecs(2 * 60);
    auto back = accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"));
    ASSERT_TRUE(back.has_value()) << back.error().message();
    EXPECT_EQ(back->failedLogins, 0);
    EXPECT_FALSE(back->lockedUntil.isValid());
    auto audit = AuditLogRepository(m_connection).recent(20, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    int locks = 0;
    for (const auto& e : *audit) {
        locks += e.action == QStringLiteral("lock") ? 1 : 0;
    }
    EXPECT_EQ(locks, 1);
}

TEST_P(Accounts, AdministratorUnlocksALockedAccount) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    auto tina = createTina(accounts, admin);
    ASSERT_TRUE(tina.has_value()) << tina.error().message();
    for (int i = 0; i < 3; ++i) {
        (void)accounts.login(QStringLiteral("tina"), QStringLiteral("not her password"));
    }
    EXPECT_EQ(
        accounts.login(QStringLiteral("tina"), QStringLiteral("tina's password")).error().code,
        ErrorCode::Safety);
    ASSERT_TRUE(accounts.unlock(Actor::fromTherapist(admin), tina->id).has_value());
    EXPECT_TRUE(
        accounts.login(QStringLiteral("tina"), QStringLiteral("tina's password")).has_value());
}

TEST_P(Accounts, AnAdministratorRenamesAnAccountAndTheNameIsAudited) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    auto tina = createTina(accounts, admin);
    ASSERT_TRUE(tina.has_value()) << tina.error().message();
    EXPECT_EQ(accounts.setDisplayName(Actor::fromTherapist(*tina), admin.id, QStringLiteral("X"))
                  .error()
                  .code,
              ErrorCode::Safety);
    EXPECT_EQ(accounts.setDisplayName(Actor::fromTherapist(admin), tina->id, QStringLiteral("  "))
                  .error()
                  .code,
              ErrorCode::InvalidInput);
    auto renamed = accounts.setDisplayName(Actor::fromTherapist(admin), tina->id,
                                           QStringLiteral("Tina Therapeutin"));
    ASSERT_TRUE(renamed.has_value()) << renamed.error().message();
    EXPECT_EQ(renamed->displayName, QStringLiteral("Tina Therapeutin"));
    // Stored, and nothing else of the account changed.
    auto stored = accounts.find(QStringLiteral("tina"));
    ASSERT_TRUE(stored.has_value() && stored->has_value());
    EXPECT_EQ((*stored)->displayName, QStringLiteral("Tina Therapeutin"));
    EXPECT_EQ((*stored)->role, Role::Therapist);
    EXPECT_TRUE(accounts.login(QStringLiteral("tina"), QStringLiteral("tina's password")));
    auto audit = AuditLogRepository(m_connection).recent(10, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    const auto rename = std::find_if(audit->begin(), audit->end(), [](const AuditEntry& e) {
        return e.action == QLatin1String("rename");
    });
    ASSERT_NE(rename, audit->end());
    EXPECT_EQ(rename->actor, QStringLiteral("admin"));
    EXPECT_TRUE(rename->beforeJson.contains(QStringLiteral("Tina T.")));
    EXPECT_TRUE(rename->afterJson.contains(QStringLiteral("Tina Therapeutin")));
}

TEST_P(Accounts, PasswordChangeNeedsTheCurrentPassword) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    const Actor self = Actor::fromTherapist(admin);
    auto wrong = accounts.changePassword(self, QStringLiteral("not it at all"),
                                         QStringLiteral("a new long password"));
    ASSERT_FALSE(wrong.has_value());
    EXPECT_EQ(wrong.error().code, ErrorCode::InvalidInput);
    auto tooShort = accounts.changePassword(self, QStringLiteral("correct horse battery"),
                                            QStringLiteral("short"));
    ASSERT_FALSE(tooShort.has_value());
    EXPECT_NE(tooShort.error().detail.find("'password'"), std::string::npos);
    ASSERT_TRUE(accounts
                    .changePassword(self, QStringLiteral("correct horse battery"),
                                    QStringLiteral("a new long password"))
                    .has_value());
    EXPECT_FALSE(accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"))
                     .has_value());
    EXPECT_TRUE(
        accounts.login(QStringLiteral("admin"), QStringLiteral("a new long password")).has_value());
    auto audit = AuditLogRepository(m_connection).recent(20, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    bool changed = false;
    for (const auto& e : *audit) {
        changed = changed || e.action == QStringLiteral("password");
        EXPECT_FALSE(e.afterJson.contains(QStringLiteral("argon2"))) << "hash leaked into the log";
    }
    EXPECT_TRUE(changed);
}

TEST_P(Accounts, OnlyAdministratorsManageAccountsAndTheLastOneStays) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    const Actor adminActor = Actor::fromTherapist(admin);
    auto tina = accounts.createAccount(adminActor, QStringLiteral("tina"), QStringLiteral("Tina"),
                                       Role::Therapist, QStringLiteral("tina's password"));
    ASSERT_TRUE(tina.has_value());
    const Actor tinaActor = Actor::fromTherapist(*tina);
    auto denied = accounts.createAccount(tinaActor, QStringLiteral("tom"), QStringLiteral("Tom"),
                                         Role::Administrator, QStringLiteral("tom's password"));
    ASSERT_FALSE(denied.has_value());
    EXPECT_EQ(denied.error().code, ErrorCode::Safety);
    EXPECT_EQ(accounts.setRole(tinaActor, tina->id, Role::Administrator).error().code,
              ErrorCode::Safety);
    EXPECT_EQ(accounts.setActive(tinaActor, admin.id, false).error().code, ErrorCode::Safety);
    EXPECT_EQ(
        accounts.resetPassword(tinaActor, admin.id, QStringLiteral("hijacked pass")).error().code,
        ErrorCode::Safety);
    auto last = accounts.setRole(adminActor, admin.id, Role::Therapist);
    ASSERT_FALSE(last.has_value());
    EXPECT_NE(last.error().detail.find("last active administrator"), std::string::npos);
    EXPECT_EQ(accounts.setActive(adminActor, admin.id, false).error().code, ErrorCode::Safety);
    // Promote tina; now the first admin may step down.
    auto promoted = accounts.setRole(adminActor, tina->id, Role::Administrator);
    ASSERT_TRUE(promoted.has_value()) << promoted.error().message();
    const Actor tinaAdmin = Actor::fromTherapist(*promoted);
    ASSERT_TRUE(accounts.setRole(adminActor, admin.id, Role::Therapist).has_value());
    EXPECT_EQ(accounts.list().value().size(), 2u);
    // A deactivated account cannot log in.
    auto deactivated = accounts.setActive(tinaAdmin, admin.id, false);
    ASSERT_TRUE(deactivated.has_value()) << deactivated.error().message();
    auto gone = accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"));
    ASSERT_FALSE(gone.has_value());
    EXPECT_NE(gone.error().detail.find("deactivated"), std::string::npos);
    auto dup = accounts.createAccount(tinaAdmin, QStringLiteral("tina"), QStringLiteral("Tina 2"),
                                      Role::Therapist, QStringLiteral("tina's password"));
    ASSERT_FALSE(dup.has_value());
    EXPECT_NE(dup.error().detail.find("already exists"), std::string::npos);
}

/// Runs `work(connection, i)` on `threads` threads at once, each on a connection of its own
/// (another station or process), and waits for all of them.
void onParallelConnections(const QString& location, const QString& prefix, int threads,
                           const std::function<void(const Connection&, int)>& work) {
    std::latch ready(threads);
    std::vector<std::thread> workers;
    std::atomic<int> opened{0};
    for (int i = 0; i < threads; ++i) {
        workers.emplace_back([&, i] {
            const QString name = prefix + QString::number(i);
            {
                auto c = openRecords(location, name);
                if (c) {
                    ++opened;
                }
                ready.arrive_and_wait();
                if (c) {
                    work(*c, i);
                }
            }
            closeConnection(name);
        });
    }
    for (auto& w : workers) {
        w.join();
    }
    ASSERT_EQ(opened.load(), threads);
}

TEST_P(Accounts, ParallelWrongLoginsFromFourConnectionsEachCountAndLock) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    ASSERT_TRUE(accounts
                    .createAccount(Actor::fromTherapist(admin), QStringLiteral("tina"),
                                   QStringLiteral("Tina"), Role::Therapist,
                                   QStringLiteral("tina's password"))
                    .has_value());
    AccountPolicy five = policy();
    five.maxFailedLogins = 5;
    std::atomic<int> refused{0};
    onParallelConnections(
        m_location, m_connectionName + QStringLiteral(":login"), 4, [&](const Connection& c, int) {
            AccountService station(c, five);
            for (int k = 0; k < 5; ++k) {
                auto r = station.login(QStringLiteral("tina"), QStringLiteral("guess number one"));
                refused += r.has_value() ? 0 : 1;
            }
        });
    EXPECT_EQ(refused.load(), 20);
    const auto tina = accounts.find(QStringLiteral("tina")).value().value();
    EXPECT_EQ(tina.failedLogins, 20);
    EXPECT_TRUE(tina.lockedUntil.isValid());
    int failures = 0;
    int locks = 0;
    auto audit = AuditLogRepository(m_connection).recent(100, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    for (const auto& e : *audit) {
        if (e.entityId == tina.id) {
            failures += e.action == QStringLiteral("login-failed") ? 1 : 0;
            locks += e.action == QStringLiteral("lock") ? 1 : 0;
        }
    }
    EXPECT_EQ(failures, 20);
    EXPECT_EQ(locks, 1);
    // The newest failure says 20: no two attempts read the same count.
    for (const auto& e : *audit) {
        if (e.action == QStringLiteral("login-failed")) {
            EXPECT_TRUE(e.afterJson.contains(QStringLiteral("\"failed_logins\":20")))
                << e.afterJson.toStdString();
            break;
        }
    }
    // Locked: the right password is refused too.
    EXPECT_EQ(AccountService(m_connection, five)
                  .login(QStringLiteral("tina"), QStringLiteral("tina's password"))
                  .error()
                  .code,
              ErrorCode::Safety);
}

TEST_P(Accounts, UnknownUsernameIsRefusedLikeAWrongPassword) {
    auto accounts = service();
    firstAdmin(accounts);
    auto unknown = accounts.login(QStringLiteral("nobody"), QStringLiteral("whatever12345"));
    auto wrong = accounts.login(QStringLiteral("admin"), QStringLiteral("whatever12345"));
    ASSERT_FALSE(unknown.has_value());
    ASSERT_FALSE(wrong.has_value());
    EXPECT_EQ(unknown.error().code, wrong.error().code);
    // Same words apart from the name typed.
    auto text = [](const Error& e, const char* name) {
        return QString::fromStdString(e.detail).replace(QString::fromLatin1(name), QString());
    };
    EXPECT_EQ(text(unknown.error(), "nobody"), text(wrong.error(), "admin"));
}

TEST_P(Accounts, DemotedAdministratorsNextAdministrativeWriteIsRefused) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    const Actor adminActor = Actor::fromTherapist(admin); // cached at login as administrator
    auto boss = accounts.createAccount(adminActor, QStringLiteral("boss"), QStringLiteral("Boss"),
                                       Role::Administrator, QStringLiteral("boss's password"));
    ASSERT_TRUE(boss.has_value()) << boss.error().message();
    auto patient =
        PatientRepository(m_connection).create(adminActor, samplePatient(QStringLiteral("P-D")));
    ASSERT_TRUE(patient.has_value());
    ASSERT_TRUE(
        accounts.setRole(Actor::fromTherapist(*boss), admin.id, Role::Therapist).has_value());

    const auto accountsBefore = count(QStringLiteral("therapists"));
    auto create = accounts.createAccount(adminActor, QStringLiteral("eve"), QStringLiteral("Eve"),
                                         Role::Administrator, QStringLiteral("eve's password"));
    ASSERT_FALSE(create.has_value());
    EXPECT_EQ(create.error().code, ErrorCode::Safety);
    EXPECT_NE(create.error().detail.find("permission denied"), std::string::npos)
        << create.error().detail;
    EXPECT_EQ(accounts.setRole(adminActor, boss->id, Role::Therapist).error().code,
              ErrorCode::Safety);
    EXPECT_EQ(accounts.unlock(adminActor, boss->id).error().code, ErrorCode::Safety);
    auto remove = PatientRepository(m_connection).remove(adminActor, patient->id);
    ASSERT_FALSE(remove.has_value());
    EXPECT_EQ(remove.error().code, ErrorCode::Safety);
    EXPECT_EQ(count(QStringLiteral("therapists")), accountsBefore);
    EXPECT_EQ(count(QStringLiteral("patients")), 1);
    EXPECT_EQ(accounts.findById(boss->id).value()->role, Role::Administrator);
    // A therapist may still do what a therapist may.
    EXPECT_TRUE(PatientRepository(m_connection)
                    .create(adminActor, samplePatient(QStringLiteral("P-E")))
                    .has_value());
}

TEST_P(Accounts, DeactivatedAccountsOpenLoginEndsAtItsNextWrite) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    auto tina = accounts.createAccount(Actor::fromTherapist(admin), QStringLiteral("tina"),
                                       QStringLiteral("Tina"), Role::Therapist,
                                       QStringLiteral("tina's password"));
    ASSERT_TRUE(tina.has_value());
    auto session = accounts.login(QStringLiteral("tina"), QStringLiteral("tina's password"));
    ASSERT_TRUE(session.has_value());
    const Actor tinaActor = Actor::fromTherapist(*session);
    ASSERT_TRUE(accounts.setActive(Actor::fromTherapist(admin), tina->id, false).has_value());

    auto create =
        PatientRepository(m_connection).create(tinaActor, samplePatient(QStringLiteral("P-X")));
    ASSERT_FALSE(create.has_value());
    EXPECT_EQ(create.error().code, ErrorCode::Safety);
    EXPECT_NE(create.error().detail.find("the account tina is deactivated; its login has ended"),
              std::string::npos)
        << create.error().detail;
    EXPECT_EQ(count(QStringLiteral("patients")), 0);
    auto change = accounts.changePassword(tinaActor, QStringLiteral("tina's password"),
                                          QStringLiteral("a brand new password"));
    ASSERT_FALSE(change.has_value());
    EXPECT_EQ(change.error().code, ErrorCode::Safety);
}

TEST_P(Accounts, TwoConcurrentDemotionsLeaveOneAdministrator) {
    auto accounts = service();
    const auto first = firstAdmin(accounts);
    auto second = accounts.createAccount(Actor::fromTherapist(first), QStringLiteral("boss"),
                                         QStringLiteral("Boss"), Role::Administrator,
                                         QStringLiteral("boss's password"));
    ASSERT_TRUE(second.has_value());
    const std::array<RowId, 2> admins = {first.id, second->id};
    for (int round = 0; round < 5; ++round) {
        std::array<std::optional<Result<Therapist>>, 2> results;
        // Two stations, each demoting one of the two administrators at the same moment.
        onParallelConnections(
            m_location, m_connectionName + QStringLiteral(":demote%1:").arg(round), 2,
            [&](const Connection& c, int i) {
                results[static_cast<std::size_t>(i)] =
                    AccountService(c, policy())
                        .setRole(Actor::system(QStringLiteral("station")),
                                 admins[static_cast<std::size_t>(i)], Role::Therapist);
            });
        ASSERT_TRUE(results[0] && results[1]);
        const int succeeded = (results[0]->has_value() ? 1 : 0) + (results[1]->has_value() ? 1 : 0);
        EXPECT_EQ(succeeded, 1) << "round " << round;
        for (const auto& r : results) {
            if (!r->has_value()) {
                EXPECT_EQ(r->error().code, ErrorCode::Safety);
                EXPECT_NE(r->error().detail.find("last active administrator"), std::string::npos)
                    << r->error().detail;
            }
        }
        QSqlQuery q(m_connection.sql());
        ASSERT_TRUE(q.exec(QStringLiteral(
                        "SELECT count(*) FROM therapists WHERE role = 'admin' AND active = 1")) &&
                    q.next());
        EXPECT_EQ(q.value(0).toInt(), 1) << "round " << round;
        // Both administrators again for the next round.
        for (RowId id : admins) {
            ASSERT_TRUE(
                accounts.setRole(Actor::system(QStringLiteral("test")), id, Role::Administrator)
                    .has_value());
        }
    }
}

TEST_P(Accounts, WrongCurrentPasswordsCountAndLockLikeLogins) {
    auto accounts = service(); // 3 failures lock
    const auto admin = firstAdmin(accounts);
    const Actor self = Actor::fromTherapist(admin);
    for (int i = 0; i < 2; ++i) {
        auto wrong = accounts.changePassword(self, QStringLiteral("a guess at it"),
                                             QStringLiteral("a new long password"));
        ASSERT_FALSE(wrong.has_value());
        EXPECT_EQ(wrong.error().code, ErrorCode::InvalidInput);
    }
    EXPECT_EQ(accounts.findById(admin.id).value()->failedLogins, 2);
    auto third = accounts.changePassword(self, QStringLiteral("a guess at it"),
                                         QStringLiteral("a new long password"));
    ASSERT_FALSE(third.has_value());
    EXPECT_EQ(third.error().code, ErrorCode::Safety);
    EXPECT_NE(third.error().detail.find("locked"), std::string::npos) << third.error().detail;
    // Locked: the right current password no longer helps, and the login is locked too.
    EXPECT_EQ(accounts
                  .changePassword(self, QStringLiteral("correct horse battery"),
                                  QStringLiteral("a new long password"))
                  .error()
                  .code,
              ErrorCode::Safety);
    EXPECT_EQ(accounts.login(QStringLiteral("admin"), QStringLiteral("correct horse battery"))
                  .error()
                  .code,
              ErrorCode::Safety);
    EXPECT_EQ(accounts.findById(admin.id).value()->failedLogins, 3);
    auto audit = AuditLogRepository(m_connection).recent(50, QStringLiteral("therapists"));
    ASSERT_TRUE(audit.has_value());
    int changeFailures = 0;
    for (const auto& e : *audit) {
        changeFailures += e.action == QStringLiteral("password-change-failed") ? 1 : 0;
    }
    EXPECT_EQ(changeFailures, 3);
}

TEST_P(Accounts, OnlyAnAdministratorChangesTheDatabaseLocationAndItIsAuditedWithoutPasswords) {
    auto accounts = service();
    const auto admin = firstAdmin(accounts);
    auto tina = accounts.createAccount(Actor::fromTherapist(admin), QStringLiteral("tina"),
                                       QStringLiteral("Tina"), Role::Therapist,
                                       QStringLiteral("tina's password"));
    ASSERT_TRUE(tina.has_value());
    AuditLogRepository audit(m_connection);
    const QString from = QStringLiteral("/var/lib/neurohand/neurohand.sqlite");
    const QString to = QStringLiteral("postgresql://clinic:s3cr3t-pw@db.ward4:5432/records");
    const auto rowsBefore = count(QStringLiteral("audit_log"));
    auto refused = audit.recordDatabaseLocationChange(Actor::fromTherapist(*tina), from, to);
    ASSERT_FALSE(refused.has_value());
    EXPECT_EQ(refused.error().code, ErrorCode::Safety);
    EXPECT_EQ(count(QStringLiteral("audit_log")), rowsBefore);
    // An administrator demoted meanwhile is refused too (the role is read now).
    auto boss = accounts.createAccount(Actor::fromTherapist(admin), QStringLiteral("boss"),
                                       QStringLiteral("Boss"), Role::Administrator,
                                       QStringLiteral("boss's password"));
    ASSERT_TRUE(boss.has_value());
    ASSERT_TRUE(
        accounts.setRole(Actor::fromTherapist(admin), boss->id, Role::Therapist).has_value());
    EXPECT_EQ(
        audit.recordDatabaseLocationChange(Actor::fromTherapist(*boss), from, to).error().code,
        ErrorCode::Safety);

    ASSERT_TRUE(
        audit.recordDatabaseLocationChange(Actor::fromTherapist(admin), from, to).has_value());
    auto rows = audit.recent(1, QStringLiteral("settings"));
    ASSERT_TRUE(rows.has_value() && !rows->empty());
    const auto& row = rows->front();
    EXPECT_EQ(row.action, QStringLiteral("database-location"));
    EXPECT_EQ(row.actor, QStringLiteral("admin"));
    EXPECT_TRUE(row.beforeJson.contains(from)) << row.beforeJson.toStdString();
    EXPECT_TRUE(row.afterJson.contains(QStringLiteral("postgresql://clinic@db.ward4:5432/records")))
        << row.afterJson.toStdString();
    EXPECT_FALSE(row.afterJson.contains(QStringLiteral("s3cr3t"))) << row.afterJson.toStdString();
    EXPECT_EQ(locationWithoutPassword(QStringLiteral("postgres://u:pw@/broken")),
              QStringLiteral("postgres://u@/broken"));
}

INSTANTIATE_TEST_SUITE_P(Backends, Accounts,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
