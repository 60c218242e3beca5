// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/first_run_page.h>
#include <neurohand/ui/hand_safety_bar.h>

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QVBoxLayout>

namespace neurohand::ui {

FirstRunPage::FirstRunPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("firstRunPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(24, 16, 24, 16);
    layout->setSpacing(8);

    m_heading = makeHeading(this, QStringLiteral("firstRunDevices.heading"));
    layout->addWidget(m_heading);
    m_intro = new QLabel(this);
    m_intro->setObjectName(QStringLiteral("firstRunDevices.intro"));
    m_intro->setWordWrap(true);
    m_intro->setFont(withPointSize(m_intro->font(), 13));
    layout->addWidget(m_intro);
    layout->addSpacing(8);

    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(12);
    grid->setVerticalSpacing(10);
    grid->setColumnStretch(1, 1);
    const QFont labelFont = withPointSize(font(), 13);
    m_sourceLabel = new QLabel(this);
    m_sourceLabel->setFont(labelFont);
    grid->addWidget(m_sourceLabel, 0, 0);
    m_source = makeTouchCombo(this, QStringLiteral("firstRunDevices.source"));
    grid->addWidget(m_source, 0, 1);

    m_exoLabel = new QLabel(this);
    m_exoLabel->setFont(labelFont);
    grid->addWidget(m_exoLabel, 1, 0);
    m_exo = makeTouchCombo(this, QStringLiteral("firstRunDevices.exo"));
    m_exo->addItem(QString(), QString::fromLatin1(kSimulatedExo));
    grid->addWidget(m_exo, 1, 1);
    m_refresh = new QPushButton(this);
    m_refresh->setObjectName(QStringLiteral("firstRunDevices.refresh"));
    makeTouchFriendly(m_refresh);
    m_refresh->setMinimumWidth(180);
    grid->addWidget(m_refresh, 1, 2);

    auto* testRow = new QHBoxLayout;
    testRow->setSpacing(12);
    m_test = new QPushButton(this);
    m_test->setObjectName(QStringLiteral("firstRunDevices.testHand"));
    makeTouchFriendly(m_test);
    m_test->setMinimumHeight(56);
    m_test->setMinimumWidth(200);
    testRow->addWidget(m_test);
    m_testResult = new QLabel(this);
    m_testResult->setObjectName(QStringLiteral("firstRunDevices.testResult"));
    m_testResult->setWordWrap(true);
    m_testResult->setFont(withPointSize(m_testResult->font(), 13));
    testRow->addWidget(m_testResult, 1);
    grid->addLayout(testRow, 2, 1, 1, 2);
    layout->addLayout(grid);
    m_handBar = new HandSafetyBar(QStringLiteral("firstRunDevices.hand"), this);
    layout->addWidget(m_handBar);
    connect(m_handBar, &HandSafetyBar::confirmed, this, [this] {
        m_handBar->clear();
        if (m_testState == TestState::AwaitingSwitchOn) {
            m_testState = TestState::Running; // the motors go on now, and the hand moves
            retranslate();
        }
        Q_EMIT handOpenConfirmed();
    });

    m_hint = new QLabel(this);
    m_hint->setObjectName(QStringLiteral("firstRunDevices.hint"));
    m_hint->setWordWrap(true);
    m_hint->setFont(withPointSize(m_hint->font(), 12));
    layout->addWidget(m_hint);
    layout->addStretch(1);

    auto* buttons = new QHBoxLayout;
    buttons->addStretch(1);
    m_finish = new QPushButton(this);
    m_finish->setObjectName(QStringLiteral("firstRunDevices.finish"));
    makePrimaryAction(m_finish);
    m_finish->setMinimumWidth(180);
    m_finish->setDefault(true);
    buttons->addWidget(m_finish);
    layout->addLayout(buttons);

    connect(m_refresh, &QPushButton::clicked, this, &FirstRunPage::refreshDevicesRequested);
    connect(m_test, &QPushButton::clicked, this, [this] {
        if (m_testing) {
            // While the hand moves this button is its STOP.
            Q_EMIT stopHandTestRequested();
            return;
        }
        m_testing = true;
        m_testState = TestState::Running;
        m_testedPort = exoPort();
        retranslate();
        updateButtons();
        Q_EMIT testHandRequested(m_testedPort);
    });
    connect(m_exo, &QComboBox::currentIndexChanged, this, [this] {
        // A result belongs to the port it was measured on.
        if (!m_testing && exoPort() != m_testedPort) {
            m_testState = TestState::NotRun;
            m_testText.clear();
            retranslate();
        }
    });
    connect(m_source, &QComboBox::currentIndexChanged, this, &FirstRunPage::updateButtons);
    connect(m_finish, &QPushButton::clicked, this, [this] {
        if (m_finish->isEnabled()) {
            Q_EMIT finished(sourceKey(), exoPort());
        }
    });

    retranslate();
    updateButtons();
}

void FirstRunPage::setAdministrator(const db::Therapist& administrator) {
    m_administrator =
        administrator.displayName.isEmpty() ? administrator.username : administrator.displayName;
    retranslate();
}

void FirstRunPage::setSources(const QList<SourceChoice>& sources) {
    const QString current = m_source->currentData().toString();
    const QSignalBlocker block(m_source);
    m_source->clear();
    for (const SourceChoice& source : sources) {
        m_source->addItem(source.label, source.key);
    }
    const int index = m_source->findData(current);
    m_source->setCurrentIndex(index >= 0 ? index : 0);
    updateButtons();
}

void FirstRunPage::setExoPorts(const QStringList& ports) {
    const QString current = exoPort();
    const QSignalBlocker block(m_exo);
    while (m_exo->count() > 1) {
        m_exo->removeItem(1);
    }
    for (const QString& port : ports) {
        m_exo->addItem(leftToRight(port), port);
    }
    const int index = m_exo->findData(current);
    m_exo->setCurrentIndex(index >= 0 ? index : 0);
    if (exoPort() != m_testedPort && !m_testing) {
        m_testState = TestState::NotRun;
        m_testText.clear();
        retranslate();
    }
}

void FirstRunPage::setTestResult(bool ok, const QString& text) {
    m_handBar->clear();
    m_testing = false;
    m_testState = ok ? TestState::Passed : TestState::Failed;
    m_testText = text;
    retranslate();
    updateButtons();
}

QString FirstRunPage::sourceKey() const {
    return m_source->currentData().toString();
}

QString FirstRunPage::exoPort() const {
    return m_exo->currentData().toString();
}

void FirstRunPage::updateButtons() {
    m_test->setEnabled(true); // Test the hand, or its STOP while the test runs
    m_test->setStyleSheet(m_testing
                              ? QStringLiteral("QPushButton { background: #c62828; color: white; "
                                               "font-weight: bold; border-radius: 6px; }")
                              : QString());
    m_exo->setEnabled(!m_testing);
    m_refresh->setEnabled(!m_testing);
    m_finish->setEnabled(!m_testing && m_source->count() > 0);
}

void FirstRunPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void FirstRunPage::retranslate() {
    m_heading->setText(tr("Set up this station"));
    m_intro->setText(m_administrator.isEmpty()
                         ? tr("Choose the headset and the exoskeleton this station uses. You can "
                              "change them later for each session.")
                         : tr("Welcome, %1. Choose the headset and the exoskeleton this station "
                              "uses. You can change them later for each session.")
                               .arg(m_administrator));
    m_sourceLabel->setText(tr("Headset"));
    m_exoLabel->setText(tr("Exoskeleton"));
    m_exo->setItemText(0, tr("Simulated hand"));
    m_refresh->setText(tr("Refresh devices"));
    m_test->setText(m_testing ? tr("STOP") : tr("Test the hand"));
    switch (m_testState) {
    case TestState::NotRun:
        m_testResult->setStyleSheet({});
        m_testResult->setText(tr("Not tested yet"));
        break;
    case TestState::AwaitingSwitchOn:
        m_testResult->setStyleSheet({});
        m_testResult->setText(tr("The motors are off: the hand moves once they are switched on."));
        break;
    case TestState::Running:
        m_testResult->setStyleSheet({});
        m_testResult->setText(tr("The hand closes and opens slowly once…"));
        break;
    case TestState::Passed:
        m_testResult->setStyleSheet(QStringLiteral("color: #1b5e20; font-weight: bold;"));
        m_testResult->setText(m_testText.isEmpty() ? tr("The hand moved.") : m_testText);
        break;
    case TestState::Failed:
        m_testResult->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
        m_testResult->setText(m_testText.isEmpty() ? tr("The hand did not move.") : m_testText);
        break;
    }
    m_hint->setText(tr("Before the test, place the exoskeleton on a table or on a relaxed hand. "
                       "The movement is slow and ends by itself."));
    m_finish->setText(tr("Finish"));
}

void FirstRunPage::askHandOpen() {
    // Not "the hand closes": nothing moves until the therapist has switched the motors on.
    m_testState = TestState::AwaitingSwitchOn;
    retranslate();
    m_handBar->showPrompt(
        tr("The hand's motors are off. Check that the hand (or the patient's hand "
           "in it) is open and relaxed before they are switched on."),
        tr("Hand is open: switch on"), false);
}

} // namespace neurohand::ui
