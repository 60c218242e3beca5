// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/ui/session_types.h>

#include <QWidget>

#include <optional>

class QButtonGroup;
class QCheckBox;
class QComboBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace neurohand::ui {

/// Before a session: the headset source, the exoskeleton (simulated or a serial port), the
/// model bundle, the mode, the number of therapy trials, and whether to calibrate first. A view
/// only: the composition root lists the devices, verifies the bundle and acts on the signals.
/// The last choices are kept in QSettings under "session/" and restored on the next run.
class SessionSetupPage : public QWidget {
    Q_OBJECT
public:
    /// SessionSetup::exoPort of the simulated hand.
    static constexpr const char* kSimulatedExo = "simulated";

    /// The page's heading and patient line end at this widget's bottom edge (the hand's
    /// switch-on prompt lies below it: the therapist sees whose session starts).
    [[nodiscard]] QWidget* patientLine() const;
    /// The exoskeleton's row ends at this widget's bottom edge: the switch-on prompt lies below
    /// it too, so that the therapist sees which hand and headset are being switched on.
    [[nodiscard]] QWidget* exoRow() const;

    explicit SessionSetupPage(QWidget* parent = nullptr);

    /// The patient the session is for (shown at the top).
    void setPatient(const db::Patient& patient);
    /// Fatigue and pain are asked again ("—"): for the next session, whose patient may feel
    /// otherwise than before the last one.
    void clearRatings();
    /// The EEG sources to choose from; the last used one is selected again when listed.
    void setSources(const QList<SourceChoice>& sources);
    /// Serial ports for the exoskeleton; "Simulated hand" is always offered first.
    void setExoPorts(const QStringList& ports);
    /// A verified model bundle: its folder and a one-line description (model, accuracy).
    void setBundle(const QString& path, const QString& summary);
    /// The bundle at the chosen folder cannot be used; Continue stays disabled meanwhile.
    void setBundleError(const QString& message);

    /// The next run the patient's therapy plan proposes: which run of today's session, its
    /// length, and the trials that fill it (set in the trial count). Empty: no plan.
    struct PlanProposal {
        int runToday = 1;       ///< 1-based, counting today's runs already stored
        int runsPerSession = 1; ///< the plan's runs per session
        int minutesPerRun = 10;
        int trials = 0; ///< trials of one run (minutes / trial length)
        /// The same run in assist as needed, whose move cues are longer (the patient's attempt,
        /// the assisted close and its hold); 0 = as `trials`.
        int assistTrials = 0;
        /// The trials of one run in `mode`.
        [[nodiscard]] int trialsIn(TherapyMode mode) const noexcept {
            return mode == TherapyMode::AssistAsNeeded && assistTrials > 0 ? assistTrials : trials;
        }
    };
    void setPlanProposal(const std::optional<PlanProposal>& proposal);

    /// What the page shows now (what Continue would emit).
    [[nodiscard]] SessionSetup currentSetup() const;
    /// The bundle folder used last time (from QSettings), for the composition root to verify
    /// and pass back with setBundle(); empty when none.
    [[nodiscard]] static QString rememberedBundlePath();

Q_SIGNALS:
    void refreshDevicesRequested();
    /// The therapist picked a bundle folder: verify it, then call setBundle or setBundleError.
    void bundleChosen(const QString& path);
    void setupConfirmed(const neurohand::ui::SessionSetup& setup);
    void backRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void restoreSettings();
    void showPlan();
    void saveSettings(const SessionSetup& setup) const;
    void updateContinue();
    void chooseBundle();
    /// What the model is (classifier, training files, folder; why it cannot be used), for the
    /// Details dialog.
    [[nodiscard]] QString bundleDetailsText() const;
    void showBundleDetails();

    QString m_bundlePath;
    QString m_bundleSummary;
    QString m_bundleError;
    QString m_wantedSource;  ///< from QSettings until setSources() lists it
    QString m_wantedExoPort; ///< from QSettings until setExoPorts() lists it
    db::Patient m_patient;
    bool m_hasPatient = false;

    QLabel* m_heading = nullptr;
    QLabel* m_patientLine = nullptr;
    QLabel* m_sourceLabel = nullptr;
    QComboBox* m_source = nullptr;
    QLabel* m_exoLabel = nullptr;
    QComboBox* m_exo = nullptr;
    QPushButton* m_refresh = nullptr;
    QLabel* m_bundleLabel = nullptr;
    QLabel* m_bundleText = nullptr;
    QPushButton* m_bundleDetails = nullptr;
    QPushButton* m_chooseBundle = nullptr;
    QLabel* m_modeLabel = nullptr;
    QButtonGroup* m_modes = nullptr;
    QLabel* m_trialsLabel = nullptr;
    QSpinBox* m_trials = nullptr;
    QLabel* m_fatigueLabel = nullptr;
    QSpinBox* m_fatigueBefore = nullptr;
    QLabel* m_painLabel = nullptr;
    QSpinBox* m_painBefore = nullptr;
    QLabel* m_planHint = nullptr;
    std::optional<PlanProposal> m_plan;
    QCheckBox* m_calibrate = nullptr;
    QLabel* m_calibrationTrialsLabel = nullptr;
    QSpinBox* m_calibrationTrials = nullptr;
    QPushButton* m_back = nullptr;
    QPushButton* m_continue = nullptr;
};

} // namespace neurohand::ui
