// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/db/records.h>

#include <array>
#include <utility>

namespace neurohand::db {

namespace {

template <class Enum, std::size_t N>
QString nameOf(const std::array<std::pair<Enum, const char*>, N>& table, Enum value) {
    for (const auto& [e, name] : table) {
        if (e == value) {
            return QString::fromLatin1(name);
        }
    }
    return {};
}

template <class Enum, std::size_t N>
std::optional<Enum> valueOf(const std::array<std::pair<Enum, const char*>, N>& table,
                            const QString& text) {
    for (const auto& [e, name] : table) {
        if (text == QLatin1String(name)) {
            return e;
        }
    }
    return std::nullopt;
}

constexpr std::array kRoles = {std::pair{Role::Therapist, "therapist"},
                               std::pair{Role::Administrator, "admin"}};
constexpr std::array kHands = {std::pair{AffectedHand::Left, "left"},
                               std::pair{AffectedHand::Right, "right"},
                               std::pair{AffectedHand::Both, "both"}};
constexpr std::array kModes = {std::pair{SessionMode::Active, "active"},
                               std::pair{SessionMode::Passive, "passive"},
                               std::pair{SessionMode::Calibration, "calibration"},
                               std::pair{SessionMode::AssistAsNeeded, "assist-as-needed"}};
constexpr std::array kClosers = {
    std::pair{HandCloser::None, "none"}, std::pair{HandCloser::Patient, "patient"},
    std::pair{HandCloser::Assist, "assist"}, std::pair{HandCloser::Device, "device"}};
constexpr std::array kStatuses = {std::pair{SessionStatus::Running, "running"},
                                  std::pair{SessionStatus::Completed, "completed"},
                                  std::pair{SessionStatus::Interrupted, "interrupted"}};
constexpr std::array kEndCauses = {std::pair{SessionEndCause::Therapist, "therapist"},
                                   std::pair{SessionEndCause::Stop, "stop"},
                                   std::pair{SessionEndCause::Fault, "fault"},
                                   std::pair{SessionEndCause::ProgramClosed, "program-closed"}};
constexpr std::array kIntents = {std::pair{Intent::Rest, "rest"}, std::pair{Intent::Move, "move"},
                                 std::pair{Intent::None, "none"}};

} // namespace

QString toDbString(Role value) {
    return nameOf(kRoles, value);
}
QString toDbString(AffectedHand value) {
    return nameOf(kHands, value);
}
QString toDbString(SessionMode value) {
    return nameOf(kModes, value);
}
QString toDbString(HandCloser value) {
    return nameOf(kClosers, value);
}
QString modeColumnValue(SessionMode value) {
    return toDbString(value == SessionMode::AssistAsNeeded ? SessionMode::Active : value);
}
std::optional<HandCloser> handCloserFromDb(const QString& text) {
    return valueOf(kClosers, text);
}
QString toDbString(SessionStatus value) {
    return nameOf(kStatuses, value);
}
QString toDbString(SessionEndCause value) {
    return value == SessionEndCause::Unknown ? QString() : nameOf(kEndCauses, value);
}
SessionEndCause sessionEndCauseFromDb(const QString& text) {
    return valueOf(kEndCauses, text).value_or(SessionEndCause::Unknown);
}
QString toDbString(Intent value) {
    return nameOf(kIntents, value);
}
std::optional<Role> roleFromDb(const QString& text) {
    return valueOf(kRoles, text);
}
std::optional<AffectedHand> affectedHandFromDb(const QString& text) {
    return valueOf(kHands, text);
}
std::optional<SessionMode> sessionModeFromDb(const QString& text) {
    return valueOf(kModes, text);
}
std::optional<SessionStatus> sessionStatusFromDb(const QString& text) {
    return valueOf(kStatuses, text);
}
std::optional<Intent> intentFromDb(const QString& text) {
    return valueOf(kIntents, text);
}

Actor Actor::fromTherapist(const Therapist& therapist) {
    return Actor{therapist.id, therapist.username, therapist.role};
}

Actor Actor::system(const QString& tool) {
    return Actor{std::nullopt, QStringLiteral("system:") + tool, Role::Administrator};
}

} // namespace neurohand::db
