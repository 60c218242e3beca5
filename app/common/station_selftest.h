// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/connection.h>
#include <neurohand/db/records.h>

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace neurohand::app {

/// What the therapy screen cost while it was measured (the GUI measures it; headless runs
/// cannot). `cpuPercent` is the GUI thread's CPU time over the wall time, in % of one core.
struct ScreenMeasurement {
    double cpuPercent = 0.0;
    double frameP50Ms = 0.0;
    double frameP95Ms = 0.0;
    int frames = 0;
    double seconds = 0.0;
    QString how; ///< how it was measured, in plain words (English, for the log)
};

/// One measurement of the station self-test against its budget.
struct SelfTestItem {
    enum class Status { Pass, Fail, Skipped, NotMeasured };
    QString key;         ///< "preprocessing", "decision", "database-write", "hand-round-trip",
                         ///< "link-timer", "gui"
    QString unit;        ///< of value and budget: "ms", "ms/s", "%"
    double value = 0.0;  ///< the figure compared with the budget (a P95 where there is one)
    double p50 = 0.0;    ///< median, where a distribution was measured (else = value)
    double budget = 0.0; ///< value must be ≤ budget
    int samples = 0;     ///< how many measurements value and p50 come from
    Status status = Status::NotMeasured;
    QString detail; ///< what was measured, or why not (English, for the log and the JSON)
};

/// The result of one self-test run.
struct SelfTestReport {
    QString startedUtc; ///< ISO 8601
    QString host;
    QString version;
    QString bundle;
    std::vector<SelfTestItem> items;

    /// False when any measured item is over its budget (skipped ones do not count).
    [[nodiscard]] bool passed() const;
    [[nodiscard]] const SelfTestItem* item(const QString& key) const;
    /// {"started_utc", "host", "version", "bundle", "passed", "items": [{"key", "unit",
    /// "value", "p50", "budget", "samples", "status": "pass"|"fail"|"skipped"|"not-measured",
    /// "pass": true|false|null, "detail"}]}
    [[nodiscard]] QJsonObject toJson() const;
    /// One English line per item, "decision latency P95 1.2 ms (budget ≤ 5 ms): pass — …".
    [[nodiscard]] QStringList lines() const;
};

struct SelfTestOptions {
    QString bundlePath;   ///< the configured model bundle
    QString exoPort;      ///< serial port of the hand ("simulated" for the simulator); empty: skip
    double eegSec = 60.0; ///< simulated EEG pushed through preprocessing and the decoder
    int writes = 40;      ///< trials written to a temporary SQLite file
    int roundTrips = 20;  ///< SET_MODE idle → ACK round trips to the hand
    /// How long a thread set up like the hand's link thread (its real-time priority asked for
    /// as a session asks) measures how late its 10-ms timer wakes it.
    double linkTimerSec = 2.0;
    int exoTimeoutMs = 3000;
    /// The GUI's own measurement of the therapy screen; none: "not measured" with `screenNote`.
    std::optional<ScreenMeasurement> screen;
    QString screenNote =
        QStringLiteral("not measured headless: run the self-test from Settings in the GUI, or "
                       "packaging/measure-gui-cpu.sh on the station");
};

/// Budgets the station must meet (docs/deployment.md, "CPU budget and self-test").
inline constexpr double kPreprocessBudgetMsPerSec = 10.0; ///< CPU ms per second of EEG
inline constexpr double kDecisionP95BudgetMs = 5.0;
inline constexpr double kWriteP95BudgetMs = 50.0;
inline constexpr double kHandRoundTripP95BudgetMs = 50.0;
inline constexpr double kGuiCpuBudgetPercent = 25.0; ///< of one core
/// Worst lateness of the link thread's timer: a heartbeat (every 50 ms) that late leaves the
/// device 100 ms of its 250-ms watchdog.
inline constexpr double kLinkTimerWorstBudgetMs = 100.0;

/// Runs every measurement on the calling thread (it spins local event loops for the hand, so
/// the thread needs no running loop of its own) and returns the report. Blocks for a few
/// seconds; never throws. Does not log or write the audit log: see recordSelfTest().
[[nodiscard]] SelfTestReport runStationSelfTest(const SelfTestOptions& options);

/// Writes the report to the log: one info line per item, a warning when a budget is not met.
void logSelfTest(const SelfTestReport& report);

/// One audit row on `connection`: action "station-selftest", entity "station", the JSON, by
/// `actor`. Database error when it could not be written.
[[nodiscard]] Result<void> auditSelfTest(const db::Connection& connection,
                                         const SelfTestReport& report, const db::Actor& actor);

/// logSelfTest(), then auditSelfTest() on its own connection to `database` (opened and removed
/// again here, so any thread). Returns an English error text when the audit row could not be
/// written.
[[nodiscard]] std::optional<QString>
recordSelfTest(const SelfTestReport& report, const QString& database, const db::Actor& actor);

} // namespace neurohand::app
