// SPDX-License-Identifier: GPL-3.0-or-later
#include "records_fixture.h"

#include <neurohand/db/repositories.h>

#include <QJsonDocument>
#include <QJsonObject>

namespace neurohand::db::test {
namespace {

class Patients : public RecordsTest {
protected:
    Actor admin = Actor::system(QStringLiteral("test"));
    Actor therapist{std::nullopt, QStringLiteral("tina"), Role::Therapist};
};

TEST_P(Patients, CreateReadUpdateDeleteAreAudited) {
    PatientRepository repo(m_connection);
    auto created = repo.create(admin, samplePatient(QStringLiteral("P-001")));
    ASSERT_TRUE(created.has_value()) << created.error().message();
    EXPECT_GT(created->id, 0);

    auto read = repo.findByCode(QStringLiteral("P-001"));
    ASSERT_TRUE(read.has_value() && read->has_value());
    EXPECT_EQ((*read)->id, created->id);
    EXPECT_EQ((*read)->fields.name, QStringLiteral("Alex Example"));
    EXPECT_EQ((*read)->fields.birthYear, 1958);
    EXPECT_EQ((*read)->fields.affectedHand, AffectedHand::Left);
    EXPECT_EQ((*read)->fields.strokeDate, QDate(2026, 3, 14));
    EXPECT_EQ((*read)->fields.notes, QStringLiteral("left MCA stroke; ward 4"));
    EXPECT_TRUE((*read)->createdAt.isValid());

    PatientInput changed = samplePatient(QStringLiteral("P-001"));
    changed.notes = QStringLiteral("improving");
    auto updated = repo.update(admin, created->id, changed);
    ASSERT_TRUE(updated.has_value()) << updated.error().message();
    EXPECT_EQ(repo.findById(created->id).value()->fields.notes, QStringLiteral("improving"));

    ASSERT_TRUE(repo.remove(admin, created->id).has_value());
    EXPECT_FALSE(repo.findById(created->id).value().has_value());

    auto audit = AuditLogRepository(m_connection).recent(10, QStringLiteral("patients"));
    ASSERT_TRUE(audit.has_value());
    ASSERT_EQ(audit->size(), 3u);
    EXPECT_EQ((*audit)[0].action, QStringLiteral("delete"));
    EXPECT_EQ((*audit)[1].action, QStringLiteral("update"));
    EXPECT_EQ((*audit)[2].action, QStringLiteral("create"));
    EXPECT_EQ((*audit)[2].actor, QStringLiteral("system:test"));
    EXPECT_TRUE((*audit)[2].beforeJson.isEmpty());
    const auto before = QJsonDocument::fromJson((*audit)[1].beforeJson.toUtf8()).object();
    const auto after = QJsonDocument::fromJson((*audit)[1].afterJson.toUtf8()).object();
    EXPECT_EQ(before.value(QStringLiteral("notes")).toString(),
              QStringLiteral("left MCA stroke; ward 4"));
    EXPECT_EQ(after.value(QStringLiteral("notes")).toString(), QStringLiteral("improving"));
    EXPECT_EQ(QJsonDocument::fromJson((*audit)[0].beforeJson.toUtf8())
                  .object()
                  .value(QStringLiteral("code"))
                  .toString(),
              QStringLiteral("P-001"));
    EXPECT_TRUE((*audit)[0].afterJson.isEmpty());
    for (const auto& entry : *audit) {
        EXPECT_EQ(entry.entityId, created->id);
        EXPECT_TRUE(entry.at.isValid());
    }
}

TEST_P(Patients, DuplicateCodeIsRefusedAndTheFirstIsKept) {
    PatientRepository repo(m_connection);
    ASSERT_TRUE(repo.create(admin, samplePatient(QStringLiteral("P-002"))).has_value());
    PatientInput other = samplePatient(QStringLiteral("P-002"));
    other.name = QStringLiteral("Someone Else");
    auto duplicate = repo.create(admin, other);
    ASSERT_FALSE(duplicate.has_value());
    EXPECT_EQ(duplicate.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(duplicate.error().detail.find("'code'"), std::string::npos)
        << duplicate.error().detail;
    EXPECT_NE(duplicate.error().detail.find("already exists"), std::string::npos);
    EXPECT_EQ(count(QStringLiteral("patients")), 1);
    EXPECT_EQ(repo.findByCode(QStringLiteral("P-002")).value()->fields.name,
              QStringLiteral("Alex Example"));
    // Renaming another patient to the taken code is refused too.
    auto second = repo.create(admin, samplePatient(QStringLiteral("P-003")));
    ASSERT_TRUE(second.has_value());
    auto renamed = repo.update(admin, second->id, samplePatient(QStringLiteral("P-002")));
    ASSERT_FALSE(renamed.has_value());
    EXPECT_EQ(renamed.error().code, ErrorCode::InvalidInput);
    EXPECT_EQ(repo.findById(second->id).value()->fields.code, QStringLiteral("P-003"));
}

TEST_P(Patients, InvalidFieldsAreRefusedNamingTheField) {
    PatientRepository repo(m_connection);
    struct Case {
        const char* field;
        std::function<void(PatientInput&)> spoil;
    };
    const std::vector<Case> cases = {
        {"code", [](PatientInput& p) { p.code.clear(); }},
        {"code", [](PatientInput& p) { p.code = QStringLiteral("has space"); }},
        {"code", [](PatientInput& p) { p.code = QString(33, QLatin1Char('x')); }},
        {"name", [](PatientInput& p) { p.name = QStringLiteral("   "); }},
        {"birth_year", [](PatientInput& p) { p.birthYear = 1850; }},
        {"birth_year", [](PatientInput& p) { p.birthYear = QDate::currentDate().year() + 1; }},
        {"stroke_date", [](PatientInput& p) { p.strokeDate = QDate::currentDate().addDays(2); }},
        {"stroke_date", [](PatientInput& p) { p.strokeDate = QDate(1950, 1, 1); }},
    };
    for (const auto& c : cases) {
        PatientInput input = samplePatient(QStringLiteral("P-BAD"));
        c.spoil(input);
        auto result = repo.create(admin, input);
        ASSERT_FALSE(result.has_value()) << c.field;
        EXPECT_EQ(result.error().code, ErrorCode::InvalidInput);
        EXPECT_NE(result.error().detail.find(std::string("'") + c.field + "'"), std::string::npos)
            << result.error().detail;
    }
    EXPECT_EQ(count(QStringLiteral("patients")), 0);
    EXPECT_EQ(count(QStringLiteral("audit_log")), 0);
}

TEST_P(Patients, OnlyAdministratorsDeletePatients) {
    PatientRepository repo(m_connection);
    auto created = repo.create(therapist, samplePatient(QStringLiteral("P-004")));
    ASSERT_TRUE(created.has_value());
    auto denied = repo.remove(therapist, created->id);
    ASSERT_FALSE(denied.has_value());
    EXPECT_EQ(denied.error().code, ErrorCode::Safety);
    EXPECT_NE(denied.error().detail.find("only administrators"), std::string::npos);
    EXPECT_TRUE(repo.findById(created->id).value().has_value());
}

TEST_P(Patients, DeletingAPatientDeletesItsSessionsAndTrials) {
    PatientRepository repo(m_connection);
    auto patient = repo.create(admin, samplePatient(QStringLiteral("P-005")));
    ASSERT_TRUE(patient.has_value());
    SessionRepository sessions(m_connection, QStringLiteral("station-a"));
    SessionStart start;
    start.patientId = patient->id;
    start.eegDevice = QStringLiteral("simulated");
    auto session = sessions.begin(admin, start);
    ASSERT_TRUE(session.has_value()) << session.error().message();
    TrialRecord trial;
    trial.sessionId = session->id;
    trial.cue = Intent::Move;
    ASSERT_TRUE(sessions.addTrial(admin, trial).has_value());
    EXPECT_EQ(count(QStringLiteral("trials")), 1);
    ASSERT_TRUE(repo.remove(admin, patient->id).has_value());
    EXPECT_EQ(count(QStringLiteral("sessions")), 0);
    EXPECT_EQ(count(QStringLiteral("trials")), 0);
}

TEST_P(Patients, ListIsOrderedByCode) {
    PatientRepository repo(m_connection);
    for (const auto* code : {"P-30", "P-10", "P-20"}) {
        ASSERT_TRUE(repo.create(admin, samplePatient(QString::fromLatin1(code))).has_value());
    }
    auto all = repo.list();
    ASSERT_TRUE(all.has_value());
    ASSERT_EQ(all->size(), 3u);
    EXPECT_EQ((*all)[0].fields.code, QStringLiteral("P-10"));
    EXPECT_EQ((*all)[2].fields.code, QStringLiteral("P-30"));
}

INSTANTIATE_TEST_SUITE_P(Backends, Patients,
                         ::testing::Values(TestBackend::Sqlite, TestBackend::Postgres),
                         backendName);

} // namespace
} // namespace neurohand::db::test
