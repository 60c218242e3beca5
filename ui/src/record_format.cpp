// SPDX-License-Identifier: GPL-3.0-or-later
#include "record_format.h"

#include <QCoreApplication>
#include <QLocale>

#include <cmath>

namespace neurohand::ui {

// The translation context "neurohand::ui::RecordFormat", the same for lupdate and at run time.
struct RecordFormat {
    Q_DECLARE_TR_FUNCTIONS(neurohand::ui::RecordFormat)
};

namespace {

QString wholePercent(double fraction) {
    return QLocale().toString(std::round(fraction * 100.0), 'f', 0);
}

} // namespace

namespace {

/// A classifier's key ("logreg", "lda-shrinkage") in words; other keys as they are.
QString classifierText(const QString& key) {
    if (key == QLatin1String("logreg")) {
        return RecordFormat::tr("logistic regression");
    }
    if (key == QLatin1String("lda-shrinkage")) {
        return RecordFormat::tr("shrinkage LDA");
    }
    return key;
}

} // namespace

QString decoderText(const QString& key) {
    if (key.isEmpty()) {
        return QStringLiteral("—");
    }
    if (key == QLatin1String("base")) {
        return RecordFormat::tr("the station's model, re-fitted to this patient");
    }
    if (key == QLatin1String("base-no-ica")) {
        return RecordFormat::tr(
            "the station's model, re-fitted without the eye-blink and muscle cleaning");
    }
    if (key.startsWith(QLatin1String("fbcsp+"))) {
        return RecordFormat::tr("filter-bank CSP + %1").arg(classifierText(key.mid(6)));
    }
    if (key.startsWith(QLatin1String("fbts+"))) {
        return RecordFormat::tr("filter-bank Riemannian tangent space + %1")
            .arg(classifierText(key.mid(5)));
    }
    if (key == QLatin1String("mdm")) {
        return RecordFormat::tr("Riemannian minimum distance to mean (MDM)");
    }
    if (key.startsWith(QLatin1String("ts+"))) {
        return RecordFormat::tr("Riemannian tangent space + %1").arg(classifierText(key.mid(3)));
    }
    if (key.startsWith(QLatin1String("csp+"))) {
        return RecordFormat::tr("CSP + %1").arg(classifierText(key.mid(4)));
    }
    return key;
}

QString sessionModeText(db::SessionMode mode) {
    switch (mode) {
    case db::SessionMode::Active:
        return RecordFormat::tr("Active BCI");
    case db::SessionMode::Passive:
        return RecordFormat::tr("Passive assist");
    case db::SessionMode::Calibration:
        return RecordFormat::tr("Calibration");
    case db::SessionMode::AssistAsNeeded:
        return RecordFormat::tr("Assist as needed");
    }
    return {};
}

QString sessionStatusText(db::SessionStatus status) {
    switch (status) {
    case db::SessionStatus::Running:
        return RecordFormat::tr("Running");
    case db::SessionStatus::Completed:
        return RecordFormat::tr("Completed");
    case db::SessionStatus::Interrupted:
        return RecordFormat::tr("Interrupted");
    }
    return {};
}

QString sessionStatusText(db::SessionStatus status, db::SessionEndCause cause) {
    if (db::endedEarly(status, cause)) {
        return RecordFormat::tr("Ended early");
    }
    return sessionStatusText(status);
}

QString sessionEndCauseText(db::SessionEndCause cause) {
    switch (cause) {
    case db::SessionEndCause::Unknown:
        return {};
    case db::SessionEndCause::Therapist:
        return RecordFormat::tr("The therapist ended the session early.");
    case db::SessionEndCause::Stop:
        return RecordFormat::tr("STOP was pressed.");
    case db::SessionEndCause::Fault:
        return RecordFormat::tr("A device, the decoder or the records failed.");
    case db::SessionEndCause::ProgramClosed:
        return RecordFormat::tr("The program was closed during the session.");
    }
    return {};
}

QString intentText(db::Intent intent) {
    switch (intent) {
    case db::Intent::Rest:
        return RecordFormat::tr("Rest");
    case db::Intent::Move:
        return RecordFormat::tr("Move");
    case db::Intent::None:
        return RecordFormat::tr("No decision");
    }
    return {};
}

QString gateReasonText(const QString& key) {
    struct Known {
        const char* key;
        const char* text;
    };
    static constexpr Known kKnown[] = {
        {"artifact", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "artifact")},
        {"flat", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "flat channel")},
        {"non-finite", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "invalid samples")},
        {"contact", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "poor contact")},
        {"dropped-packets", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "dropped packets")},
        {"warm-up", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "warm-up")},
        {"source-stalled", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "headset stalled")},
        {"disconnected", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "disconnected")},
        {"classifier-error", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "model error")},
        {"confidence", QT_TRANSLATE_NOOP("neurohand::ui::RecordFormat", "low confidence")},
    };
    for (const auto& known : kKnown) {
        if (key == QLatin1String(known.key)) {
            return RecordFormat::tr(known.text);
        }
    }
    return key;
}

QString percentText(double fraction) {
    //: A percentage; %1 is the number.
    return RecordFormat::tr("%1 %").arg(wholePercent(fraction));
}

QString proportionText(const db::Proportion& proportion) {
    if (proportion.n == 0) {
        return QStringLiteral("—");
    }
    //: Rate with its 95 % confidence interval, e.g. "72 % (95 % CI 61–81 %)".
    return RecordFormat::tr("%1 % (95 % CI %2–%3 %)")
        .arg(wholePercent(proportion.value), wholePercent(proportion.low),
             wholePercent(proportion.high));
}

QString estimateText(const db::Estimate& estimate) {
    if (!estimate.valid) {
        return QStringLiteral("—");
    }
    return RecordFormat::tr("%1 % (95 % CI %2–%3 %)")
        .arg(wholePercent(estimate.value), wholePercent(estimate.low), wholePercent(estimate.high));
}

QString durationText(double minutes) {
    // Whole seconds elapsed, as the session's clock and summary count them (a rounded 1 min 58 s
    // stood beside the summary's 01:57); the 1e-6 keeps 12.5 min from becoming 749 s.
    const auto totalSec = static_cast<long long>(std::floor(std::max(0.0, minutes) * 60.0 + 1e-6));
    const long long wholeMinutes = totalSec / 60;
    const long long seconds = totalSec % 60;
    if (wholeMinutes == 0) {
        return RecordFormat::tr("%1 s").arg(QLocale().toString(seconds));
    }
    return RecordFormat::tr("%1 min %2 s")
        .arg(QLocale().toString(wholeMinutes), QLocale().toString(seconds));
}

QString localDateTimeText(const QDateTime& utc) {
    if (!utc.isValid()) {
        return QStringLiteral("—");
    }
    return QLocale().toString(utc.toLocalTime(), QLocale::ShortFormat);
}

QString errorText(const Error& error) {
    const QString detail = QString::fromStdString(error.detail);
    switch (error.code) {
    case ErrorCode::Database:
        return RecordFormat::tr("The database could not be read: %1").arg(detail);
    case ErrorCode::Io:
        return RecordFormat::tr("The file could not be written: %1").arg(detail);
    case ErrorCode::InvalidInput:
        return RecordFormat::tr("Invalid input: %1").arg(detail);
    default:
        return RecordFormat::tr("Failed: %1").arg(detail);
    }
}

} // namespace neurohand::ui
