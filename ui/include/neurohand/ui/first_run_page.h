// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/records.h>
#include <neurohand/ui/session_types.h>

#include <QWidget>

class QComboBox;
class QLabel;
class QPushButton;

namespace neurohand::ui {

class HandSafetyBar;

/// First run, after the administrator account: the station's headset source and exoskeleton
/// port, with a "Test the hand" button (the composition root runs one slow passive movement and
/// reports back with setTestResult()). A view only: "Finish" hands the choices to the
/// composition root, which stores them.
class FirstRunPage : public QWidget {
    Q_OBJECT
public:
    /// The exoPort value of the simulated hand (as SessionSetupPage::kSimulatedExo).
    static constexpr const char* kSimulatedExo = "simulated";

    explicit FirstRunPage(QWidget* parent = nullptr);

    /// The administrator who was just created (greeted by name).
    void setAdministrator(const db::Therapist& administrator);
    /// The EEG sources to choose from (the first is preselected).
    void setSources(const QList<SourceChoice>& sources);
    /// Serial ports for the exoskeleton; "Simulated hand" is always offered first. Keeps the
    /// chosen port when it is still listed.
    void setExoPorts(const QStringList& ports);
    /// The result of the movement asked for by testHandRequested(); ends the busy state.
    void setTestResult(bool ok, const QString& text);
    /// The hand test needs the therapist's word that the hand is open and relaxed before it
    /// powers the motors: shows the question with its confirming button (handOpenConfirmed()).
    void askHandOpen();

    [[nodiscard]] QString sourceKey() const;
    [[nodiscard]] QString exoPort() const;
    /// True between testHandRequested() and setTestResult().
    [[nodiscard]] bool isTesting() const noexcept { return m_testing; }

Q_SIGNALS:
    void refreshDevicesRequested();
    /// Run one slow passive movement on `port` ("simulated" or a serial port).
    void testHandRequested(const QString& port);
    /// STOP during the hand test (the test button is STOP while the hand moves).
    void stopHandTestRequested();
    /// The therapist confirmed, after askHandOpen(), that the hand is open and relaxed.
    void handOpenConfirmed();
    void finished(const QString& sourceKey, const QString& exoPort);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void updateButtons();

    QString m_administrator;
    bool m_testing = false;
    /// AwaitingSwitchOn: the test waits for the therapist to confirm the hand is open; the
    /// motors are off and nothing moves yet.
    enum class TestState { NotRun, AwaitingSwitchOn, Running, Passed, Failed };
    TestState m_testState = TestState::NotRun;
    QString m_testText;
    QString m_testedPort;

    QLabel* m_heading = nullptr;
    QLabel* m_intro = nullptr;
    QLabel* m_sourceLabel = nullptr;
    QComboBox* m_source = nullptr;
    QLabel* m_exoLabel = nullptr;
    QComboBox* m_exo = nullptr;
    QPushButton* m_refresh = nullptr;
    QPushButton* m_test = nullptr;
    HandSafetyBar* m_handBar = nullptr;
    QLabel* m_testResult = nullptr;
    QLabel* m_hint = nullptr;
    QPushButton* m_finish = nullptr;
};

} // namespace neurohand::ui
