// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/error.h>
#include <neurohand/ui/session_types.h>

#include <QStringList>
#include <QWidget>

#include <functional>
#include <optional>

class QCheckBox;
class QComboBox;
class QLabel;
class QLayout;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;
class QStackedWidget;
class QTabWidget;

namespace neurohand::ui {

/// One measurement of the station self-test, as the Settings page shows it.
struct SelfTestLine {
    enum class Kind { Preprocessing, Decision, DatabaseWrite, HandRoundTrip, LinkTimer, Screen };
    enum class Status { Pass, Fail, Skipped, NotMeasured };
    Kind kind = Kind::Preprocessing;
    Status status = Status::NotMeasured;
    double value = 0.0;  ///< preprocessing: ms per s of EEG; screen: % of one core; else P95 ms
    double p50 = 0.0;    ///< the median (ms) where there is one
    double budget = 0.0; ///< in the unit of value
};

/// The cue sounds' volume as stored (QSettings "audio/volume", "audio/muted").
struct SoundSettings {
    int volumePercent = 70; ///< 0-100
    bool muted = false;     ///< "Sound off"
    bool spoken = false;    ///< say the cue's words too (QSettings "audio/spoken")
};

/// Settings, in tabs: the devices found (headsets, serial ports), the model bundle, where the
/// records are kept (SQLite file or PostgreSQL URL, QSettings "database/location", used from the
/// next start), the language (QSettings "ui/language"), and the folders in force this run.
/// A view: the composition root supplies what was detected and acts on the signals (it installs
/// the translator and sets the layout direction on languageChanged).
class SettingsPage : public QWidget {
    Q_OBJECT
public:
    /// Reads the folders and the records in use (the application's properties) and the
    /// stored settings again; the station calls it once it knows which records it opened.
    void load();
    explicit SettingsPage(QWidget* parent = nullptr);

    /// The headsets found (SourceChoice::label shown); empty shows how to get one.
    void setDetectedHeadsets(const QList<SourceChoice>& headsets);
    /// Serial ports found (system locations, e.g. "/dev/ttyACM0").
    void setSerialPorts(const QStringList& ports);
    /// The model bundle in use (folder path).
    void setBundlePath(const QString& path);
    /// What the composition root found in the bundle (version, metrics) or why it is unusable.
    void setBundleInfo(const QString& info);

    /// Decides a database location change before it is stored: called with the location in
    /// force (stored, or the one in use) and the new one; calls `reply` once, on the GUI
    /// thread, with success to store it, or the error that refused it (Safety: "only an
    /// administrator"; anything else: it could not be recorded).
    using DatabaseLocationApprover = std::function<void(const QString& from, const QString& to,
                                                        std::function<void(Result<void>)> reply)>;
    /// Installs the approver (the composition root: administrator check and audit entry in
    /// the records). Without one, a valid location is stored at once.
    void setDatabaseLocationApprover(DatabaseLocationApprover approver);

    /// Checks a database location: non-empty; a URL must be postgresql:// or postgres:// with
    /// a host and a database name; a file path must be absolute. Empty when acceptable,
    /// otherwise the translated reason.
    [[nodiscard]] static QString validateDatabaseLocation(const QString& location);

    /// The self-test is under way: the button is disabled and a line says what happens.
    void showSelfTestRunning();
    /// The self-test's results in plain words, one line each, and whether the station meets
    /// every budget; the button is enabled again. `note` (e.g. "not in the audit log: …") is
    /// shown below when not empty.
    void showSelfTestResult(const QList<SelfTestLine>& lines, bool passed,
                            const QString& note = {});
    /// The text the result shows (tests).
    [[nodiscard]] QString selfTestText() const;

    /// The cue sound settings stored (defaults when none).
    [[nodiscard]] static SoundSettings storedSound();

Q_SIGNALS:
    /// The therapist asked to look for headsets and serial ports again.
    void refreshDevicesRequested();
    /// The therapist chose another model bundle folder.
    void bundleChosen(const QString& path);
    /// The database location was stored (effective at the next start).
    void databaseLocationChanged(const QString& location);
    /// The therapist chose a language ("en", "ar", "de"); it is stored already.
    void languageChanged(const QString& code);
    /// The therapist asked for the station self-test (Settings > Self-test).
    void selfTestRequested();
    /// The volume or "Sound off" changed; it is stored already.
    void soundChanged(const neurohand::ui::SoundSettings& sound);
    /// The therapist wants to hear a cue sound at the volume set.
    void soundTestRequested();

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void applyDatabaseLocation();
    void storeDatabaseLocation(const QString& location);
    void showDatabaseRefusal(const Error& error);
    void chooseBundle();
    void showHeadsets();
    void showSelfTestText();
    QLayout* makeSoundRow(QWidget* page);
    void storeSound();
    void retranslateSound();
    void styleVolume();

    QTabWidget* m_tabs = nullptr;
    QLabel* m_heading = nullptr;
    // Devices
    QLabel* m_headsetsTitle = nullptr;
    QStackedWidget* m_headsetStack = nullptr;
    QListWidget* m_headsets = nullptr;
    QLabel* m_noHeadset = nullptr;
    QLabel* m_portsTitle = nullptr;
    QStackedWidget* m_portStack = nullptr;
    QListWidget* m_ports = nullptr;
    QLabel* m_noPort = nullptr;
    QPushButton* m_refresh = nullptr;
    QList<SourceChoice> m_headsetChoices;
    // Model bundle
    QLabel* m_bundleTitle = nullptr;
    QLabel* m_bundlePath = nullptr;
    QLabel* m_bundleInfo = nullptr;
    QPushButton* m_chooseBundle = nullptr;
    // Database
    QLabel* m_databaseInUseTitle = nullptr;
    QLabel* m_database = nullptr;
    QLabel* m_databaseLocationTitle = nullptr;
    QLineEdit* m_databaseLocation = nullptr;
    QPushButton* m_applyDatabase = nullptr;
    QLabel* m_databaseNote = nullptr;
    QLabel* m_databaseMessage = nullptr;
    QString m_databaseMessageSource; ///< untranslated key of the message shown ("saved", ...)
    DatabaseLocationApprover m_databaseApprover;
    std::optional<Error> m_databaseRefusal; ///< why the last change was refused
    // Language and folders
    QLabel* m_languageTitle = nullptr;
    QComboBox* m_language = nullptr;
    QLabel* m_dataDirTitle = nullptr;
    QLabel* m_dataDir = nullptr;
    QLabel* m_logFileTitle = nullptr;
    QLabel* m_logFile = nullptr;
    // Cue sounds
    QLabel* m_soundTitle = nullptr;
    QSlider* m_volume = nullptr;
    QLabel* m_volumeValue = nullptr;
    QCheckBox* m_soundOff = nullptr;
    QPushButton* m_testSound = nullptr;
    QCheckBox* m_spokenCues = nullptr;
    // Station self-test
    QLabel* m_selfTestIntro = nullptr;
    QPushButton* m_selfTest = nullptr;
    QLabel* m_selfTestResult = nullptr;
    bool m_selfTestRunning = false;
    std::optional<QList<SelfTestLine>> m_selfTestLines; ///< the last result shown
    bool m_selfTestPassed = false;
    QString m_selfTestNote;
};

} // namespace neurohand::ui
