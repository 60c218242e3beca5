// SPDX-License-Identifier: GPL-3.0-or-later
#include "clinical_format.h"

#include <QCoreApplication>
#include <QLocale>

namespace neurohand::ui {

// The translation context "neurohand::ui::ClinicalFormat", the same for lupdate and at run time.
struct ClinicalFormat {
    Q_DECLARE_TR_FUNCTIONS(neurohand::ui::ClinicalFormat)
};

QString outcomeScaleText(db::OutcomeScale scale) {
    switch (scale) {
    case db::OutcomeScale::FuglMeyerUpperExtremity:
        return ClinicalFormat::tr("Fugl-Meyer UE (FMA-UE)");
    case db::OutcomeScale::ActionResearchArmTest:
        return ClinicalFormat::tr("Action Research Arm Test");
    case db::OutcomeScale::BoxAndBlock:
        return ClinicalFormat::tr("Box and Block Test");
    }
    return {};
}

QString outcomeScaleShortText(db::OutcomeScale scale) {
    switch (scale) {
    case db::OutcomeScale::FuglMeyerUpperExtremity:
        return ClinicalFormat::tr("FMA-UE");
    case db::OutcomeScale::ActionResearchArmTest:
        return ClinicalFormat::tr("ARAT");
    case db::OutcomeScale::BoxAndBlock:
        return ClinicalFormat::tr("BBT");
    }
    return {};
}

QString outcomeItemText(db::OutcomeScale scale, const QString& key) {
    switch (scale) {
    case db::OutcomeScale::FuglMeyerUpperExtremity:
        if (key == QLatin1String("A")) {
            return ClinicalFormat::tr("A. Shoulder, elbow, forearm");
        }
        if (key == QLatin1String("B")) {
            return ClinicalFormat::tr("B. Wrist");
        }
        if (key == QLatin1String("C")) {
            return ClinicalFormat::tr("C. Hand");
        }
        if (key == QLatin1String("D")) {
            return ClinicalFormat::tr("D. Coordination and speed");
        }
        break;
    case db::OutcomeScale::ActionResearchArmTest:
        if (key == QLatin1String("grasp")) {
            return ClinicalFormat::tr("Grasp");
        }
        if (key == QLatin1String("grip")) {
            return ClinicalFormat::tr("Grip");
        }
        if (key == QLatin1String("pinch")) {
            return ClinicalFormat::tr("Pinch");
        }
        if (key == QLatin1String("gross")) {
            return ClinicalFormat::tr("Gross movement");
        }
        break;
    case db::OutcomeScale::BoxAndBlock:
        if (key == QLatin1String("affected")) {
            return ClinicalFormat::tr("Affected hand (blocks in 60 s)");
        }
        if (key == QLatin1String("unaffected")) {
            return ClinicalFormat::tr("Unaffected hand (blocks in 60 s)");
        }
        break;
    }
    return key;
}

QString outcomeTotalText(const db::OutcomeMeasure& measure) {
    if (measure.scale == db::OutcomeScale::BoxAndBlock) {
        return ClinicalFormat::tr("%1 blocks/min").arg(QLocale().toString(measure.total));
    }
    //: An outcome score out of its maximum, e.g. "48 / 66".
    // One unit that never wraps: German "Summe: 0 / 66" broke at the slash.
    return ClinicalFormat::tr("%1 / %2")
        .arg(QLocale().toString(measure.total),
             QLocale().toString(db::outcomeMaximum(measure.scale)))
        .replace(QLatin1Char(' '), QChar::Nbsp);
}

QString adverseEventTypeText(db::AdverseEventType type) {
    switch (type) {
    case db::AdverseEventType::SkinRedness:
        return ClinicalFormat::tr("Skin redness");
    case db::AdverseEventType::SkinAbrasion:
        return ClinicalFormat::tr("Skin abrasion");
    case db::AdverseEventType::Pain:
        return ClinicalFormat::tr("Pain");
    case db::AdverseEventType::Fatigue:
        return ClinicalFormat::tr("Fatigue");
    case db::AdverseEventType::Discomfort:
        return ClinicalFormat::tr("Discomfort");
    case db::AdverseEventType::Headache:
        return ClinicalFormat::tr("Headache");
    case db::AdverseEventType::Dizziness:
        return ClinicalFormat::tr("Dizziness");
    case db::AdverseEventType::MuscleSpasm:
        return ClinicalFormat::tr("Muscle spasm");
    case db::AdverseEventType::DeviceMalfunction:
        return ClinicalFormat::tr("Device malfunction");
    case db::AdverseEventType::Other:
        return ClinicalFormat::tr("Other");
    }
    return {};
}

QString adverseSeverityText(db::AdverseSeverity severity) {
    switch (severity) {
    case db::AdverseSeverity::Mild:
        return ClinicalFormat::tr("Mild");
    case db::AdverseSeverity::Moderate:
        return ClinicalFormat::tr("Moderate");
    case db::AdverseSeverity::Severe:
        return ClinicalFormat::tr("Severe");
    }
    return {};
}

QString ratingText(const std::optional<int>& rating) {
    return rating ? QLocale().toString(*rating) : QStringLiteral("—");
}

} // namespace neurohand::ui
