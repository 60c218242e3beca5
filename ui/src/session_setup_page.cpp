// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/patients_page.h>
#include <neurohand/ui/session_setup_page.h>

#include <QAbstractButton>
#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

#include <algorithm>
#include <array>

namespace neurohand::ui {

namespace {

constexpr int kDefaultTrials = 20;
constexpr int kMaxTrials = 200;
constexpr int kMinCalibrationTrials = 5;
constexpr int kMaxCalibrationTrials = 60;
constexpr std::array kModes = {TherapyMode::Active, TherapyMode::Passive,
                               TherapyMode::AssistAsNeeded};

const QString kKeySource = QStringLiteral("session/source");
const QString kKeyExo = QStringLiteral("session/exoPort");
const QString kKeyBundle = QStringLiteral("session/bundle");
const QString kKeyMode = QStringLiteral("session/mode");
const QString kKeyTrials = QStringLiteral("session/trials");
const QString kKeyCalibrate = QStringLiteral("session/calibrate");
const QString kKeyCalibrationTrials = QStringLiteral("session/calibrationTrialsPerClass");

QString modeKey(TherapyMode mode) {
    switch (mode) {
    case TherapyMode::Active:
        return QStringLiteral("active");
    case TherapyMode::Passive:
        return QStringLiteral("passive");
    case TherapyMode::AssistAsNeeded:
        return QStringLiteral("assist");
    }
    return {};
}

} // namespace

SessionSetupPage::SessionSetupPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("sessionSetupPage"));
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 12, 16, 12);
    layout->setSpacing(6);

    m_heading = makeHeading(this, QStringLiteral("setup.heading"));
    layout->addWidget(m_heading);
    m_patientLine = new QLabel(this);
    m_patientLine->setObjectName(QStringLiteral("setup.patient"));
    m_patientLine->setFont(withPointSize(m_patientLine->font(), 14));
    m_patientLine->setWordWrap(true);
    layout->addWidget(m_patientLine);
    layout->addSpacing(4);

    auto* grid = new QGridLayout;
    grid->setHorizontalSpacing(12);
    grid->setVerticalSpacing(8);
    grid->setColumnStretch(1, 1);
    const QFont labelFont = withPointSize(font(), 13);
    auto rowLabel = [&](int row) {
        auto* label = new QLabel(this);
        label->setFont(labelFont);
        grid->addWidget(label, row, 0, Qt::AlignVCenter);
        return label;
    };

    // Headset.
    m_sourceLabel = rowLabel(0);
    m_source = makeTouchCombo(this, QStringLiteral("setup.source"));
    grid->addWidget(m_source, 0, 1);

    // Exoskeleton + refresh.
    m_exoLabel = rowLabel(1);
    m_exo = makeTouchCombo(this, QStringLiteral("setup.exo"));
    m_exo->addItem(QString(), QString::fromLatin1(kSimulatedExo));
    grid->addWidget(m_exo, 1, 1);
    m_refresh = new QPushButton(this);
    m_refresh->setObjectName(QStringLiteral("setup.refreshDevices"));
    makeTouchFriendly(m_refresh);
    m_refresh->setMinimumWidth(180);
    grid->addWidget(m_refresh, 1, 2);

    // Model bundle.
    m_bundleLabel = rowLabel(2);
    m_bundleText = new QLabel(this);
    m_bundleText->setObjectName(QStringLiteral("setup.bundle"));
    m_bundleText->setWordWrap(true);
    m_bundleText->setMinimumHeight(kMinTouchPx);
    m_bundleText->setFont(withPointSize(m_bundleText->font(), 13));
    // The model's file names, classifier and folder are for whoever looks after the station:
    // behind Details, not on the therapist's page.
    m_bundleDetails = new QPushButton(this);
    m_bundleDetails->setObjectName(QStringLiteral("setup.bundleDetails"));
    makeTouchFriendly(m_bundleDetails);
    auto* bundleRow = new QHBoxLayout;
    bundleRow->setSpacing(8);
    bundleRow->addWidget(m_bundleText, 1);
    bundleRow->addWidget(m_bundleDetails);
    grid->addLayout(bundleRow, 2, 1);
    m_chooseBundle = new QPushButton(this);
    m_chooseBundle->setObjectName(QStringLiteral("setup.chooseBundle"));
    makeTouchFriendly(m_chooseBundle);
    m_chooseBundle->setMinimumWidth(180);
    grid->addWidget(m_chooseBundle, 2, 2);

    // Mode: three large toggles.
    m_modeLabel = rowLabel(3);
    auto* modeRow = new QHBoxLayout;
    modeRow->setSpacing(8);
    m_modes = new QButtonGroup(this);
    m_modes->setExclusive(true);
    for (std::size_t i = 0; i < kModes.size(); ++i) {
        auto* button = new QPushButton(this);
        button->setObjectName(QStringLiteral("setup.mode.%1").arg(modeKey(kModes[i])));
        button->setCheckable(true);
        makeTouchFriendly(button);
        button->setMinimumHeight(52); // 60 left no room for the hand prompt with every row shown
        button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        button->setFont(withPointSize(button->font(), 14, true));
        button->setStyleSheet(QStringLiteral(
            "QPushButton { border: 2px solid #1f4e79; border-radius: 8px; background: white; "
            "color: #1f4e79; padding: 4px 8px; }"
            "QPushButton:checked { background: #1f4e79; color: white; }"
            // Locked while a session runs: they must not look as if a tap would change it.
            "QPushButton:disabled { border-color: #9aa5b1; color: #7b8794; background: #eef1f4; }"
            "QPushButton:checked:disabled { background: #9aa5b1; color: white; }"));
        m_modes->addButton(button, static_cast<int>(i));
        modeRow->addWidget(button);
    }
    // The plan's run is minutes: a mode with longer cues has fewer trials in it. A count the
    // therapist typed is kept; the one proposed for the other mode follows the mode.
    connect(m_modes, &QButtonGroup::idToggled, this, [this](int id, bool checked) {
        if (!checked || !m_plan) {
            return;
        }
        const TherapyMode mode = kModes[static_cast<std::size_t>(id)];
        for (const TherapyMode other : kModes) {
            if (m_trials->value() == std::clamp(m_plan->trialsIn(other), 1, kMaxTrials)) {
                m_trials->setValue(std::clamp(m_plan->trialsIn(mode), 1, kMaxTrials));
                break;
            }
        }
        showPlan();
    });
    grid->addLayout(modeRow, 3, 1, 1, 2);

    // Therapy trials.
    m_trialsLabel = rowLabel(4);
    auto* trialsRow = new QHBoxLayout;
    trialsRow->setSpacing(8);
    trialsRow->addWidget(
        makeStepper(this, m_trials, QStringLiteral("setup.trials"), 1, kMaxTrials, 5, 60));
    trialsRow->addStretch(1);
    // How the patient feels before the session (0..10; "—": not asked), stored with its notes.
    // Each caption stands above its stepper: beside them, the German words made the row wider
    // than the page (the window grew to 1098 px).
    const auto rating = [this, trialsRow](QLabel*& label, QSpinBox*& spin, const QString& name) {
        auto* cell = new QVBoxLayout;
        cell->setSpacing(2);
        label = new QLabel(this);
        label->setFont(withPointSize(font(), 11));
        cell->addWidget(label);
        cell->addWidget(makeRatingStepper(this, spin, name));
        trialsRow->addLayout(cell);
    };
    rating(m_fatigueLabel, m_fatigueBefore, QStringLiteral("setup.fatigueBefore"));
    rating(m_painLabel, m_painBefore, QStringLiteral("setup.painBefore"));
    grid->addLayout(trialsRow, 4, 1, 1, 2);

    // Calibration.
    auto* calibrationRow = new QHBoxLayout;
    calibrationRow->setSpacing(12);
    m_calibrate = new QCheckBox(this);
    m_calibrate->setObjectName(QStringLiteral("setup.calibrate"));
    m_calibrate->setMinimumHeight(kMinTouchPx);
    m_calibrate->setFont(labelFont);
    m_calibrate->setStyleSheet(
        QStringLiteral("QCheckBox::indicator { width: 28px; height: 28px; }"));
    grid->addWidget(m_calibrate, 5, 0);
    m_calibrationTrialsLabel = new QLabel(this);
    m_calibrationTrialsLabel->setFont(labelFont);
    calibrationRow->addWidget(m_calibrationTrialsLabel);
    calibrationRow->addWidget(makeStepper(this, m_calibrationTrials,
                                          QStringLiteral("setup.calibrationTrials"),
                                          kMinCalibrationTrials, kMaxCalibrationTrials, 5));
    calibrationRow->addStretch(1);
    m_planHint = new QLabel(this);
    m_planHint->setObjectName(QStringLiteral("setup.plan"));
    m_planHint->setWordWrap(true);
    m_planHint->setFont(withPointSize(m_planHint->font(), 11));
    m_planHint->setMaximumWidth(360);
    m_planHint->hide();
    calibrationRow->addWidget(m_planHint);
    grid->addLayout(calibrationRow, 5, 1, 1, 2);
    layout->addLayout(grid);
    layout->addStretch(1);

    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(12);
    m_back = new QPushButton(this);
    m_back->setObjectName(QStringLiteral("setup.back"));
    m_continue = new QPushButton(this);
    m_continue->setObjectName(QStringLiteral("setup.continue"));
    makeTouchFriendly(m_back);
    m_back->setMinimumHeight(kPrimaryActionPx);
    makePrimaryAction(m_continue);
    for (QPushButton* button : {m_back, m_continue}) {
        button->setMinimumWidth(160);
    }
    m_continue->setDefault(true);
    buttons->addWidget(m_back);
    buttons->addStretch(1);
    buttons->addWidget(m_continue);
    layout->addLayout(buttons);

    m_trials->setValue(kDefaultTrials);
    m_calibrationTrials->setValue(kDefaultTrials);
    m_calibrate->setChecked(true);
    m_modes->button(0)->setChecked(true);

    connect(m_calibrate, &QCheckBox::toggled, this, [this](bool on) {
        // Hidden rather than greyed: without calibration the count has no use.
        m_calibrationTrials->parentWidget()->setVisible(on);
        m_calibrationTrialsLabel->setVisible(on);
    });
    connect(m_refresh, &QPushButton::clicked, this, &SessionSetupPage::refreshDevicesRequested);
    connect(m_chooseBundle, &QPushButton::clicked, this, &SessionSetupPage::chooseBundle);
    connect(m_bundleDetails, &QPushButton::clicked, this, &SessionSetupPage::showBundleDetails);
    connect(m_back, &QPushButton::clicked, this, &SessionSetupPage::backRequested);
    connect(m_source, &QComboBox::currentIndexChanged, this, &SessionSetupPage::updateContinue);
    connect(m_continue, &QPushButton::clicked, this, [this] {
        if (!m_continue->isEnabled()) {
            return;
        }
        const SessionSetup setup = currentSetup();
        saveSettings(setup);
        Q_EMIT setupConfirmed(setup);
    });

    restoreSettings();
    retranslate();
    updateContinue();
}

void SessionSetupPage::clearRatings() {
    m_fatigueBefore->setValue(-1);
    m_painBefore->setValue(-1);
}

QWidget* SessionSetupPage::patientLine() const {
    return m_patientLine;
}

QWidget* SessionSetupPage::exoRow() const {
    return m_exo;
}

void SessionSetupPage::setPatient(const db::Patient& patient) {
    if (!m_hasPatient || m_patient.id != patient.id) {
        // Another patient: the ratings are asked again, and the plan is read anew.
        clearRatings();
        m_plan.reset();
    }
    m_patient = patient;
    m_hasPatient = true;
    retranslate();
}

void SessionSetupPage::setSources(const QList<SourceChoice>& sources) {
    const QString current = m_source->currentData().toString();
    const QString wanted = current.isEmpty() ? m_wantedSource : current;
    const QSignalBlocker block(m_source);
    m_source->clear();
    for (const SourceChoice& source : sources) {
        m_source->addItem(source.label, source.key);
    }
    const int index = m_source->findData(wanted);
    m_source->setCurrentIndex(index >= 0 ? index : 0);
    updateContinue();
}

void SessionSetupPage::setExoPorts(const QStringList& ports) {
    const QString current = m_exo->currentData().toString();
    // Before the first listing the remembered port is what the therapist wants back.
    const QString wanted =
        (current.isEmpty() || current == QLatin1String(kSimulatedExo)) && !m_wantedExoPort.isEmpty()
            ? m_wantedExoPort
            : current;
    const QSignalBlocker block(m_exo);
    while (m_exo->count() > 1) {
        m_exo->removeItem(1);
    }
    for (const QString& port : ports) {
        m_exo->addItem(leftToRight(port), port);
    }
    const int index = m_exo->findData(wanted);
    m_exo->setCurrentIndex(index >= 0 ? index : 0);
    if (index >= 0) {
        m_wantedExoPort.clear();
    }
}

void SessionSetupPage::setBundle(const QString& path, const QString& summary) {
    m_bundlePath = path;
    m_bundleSummary = summary;
    m_bundleError.clear();
    retranslate();
    updateContinue();
}

void SessionSetupPage::setBundleError(const QString& message) {
    m_bundleError = message;
    retranslate();
    updateContinue();
}

void SessionSetupPage::setPlanProposal(const std::optional<PlanProposal>& proposal) {
    m_plan = proposal;
    if (proposal && proposal->trialsIn(currentSetup().mode) > 0) {
        m_trials->setValue(std::clamp(proposal->trialsIn(currentSetup().mode), 1, kMaxTrials));
    }
    showPlan();
}

void SessionSetupPage::showPlan() {
    if (!m_plan) {
        m_planHint->hide();
        return;
    }
    const QLocale locale;
    m_planHint->setText(
        m_plan->runToday > m_plan->runsPerSession
            ? tr("Plan: %1 runs of %2 min a session; today's are done (this is run %3).")
                  .arg(locale.toString(m_plan->runsPerSession),
                       locale.toString(m_plan->minutesPerRun), locale.toString(m_plan->runToday))
            : tr("Plan: run %1 of %2 today, %3 min (%4 trials).")
                  .arg(locale.toString(m_plan->runToday), locale.toString(m_plan->runsPerSession),
                       locale.toString(m_plan->minutesPerRun),
                       locale.toString(m_plan->trialsIn(currentSetup().mode))));
    m_planHint->show();
}

SessionSetup SessionSetupPage::currentSetup() const {
    SessionSetup setup;
    setup.sourceKey = m_source->currentData().toString();
    setup.exoPort = m_exo->currentData().toString();
    setup.bundlePath = m_bundlePath;
    const int mode = m_modes->checkedId();
    setup.mode = kModes[static_cast<std::size_t>(mode < 0 ? 0 : mode)];
    setup.trials = m_trials->value();
    setup.calibrate = m_calibrate->isChecked();
    setup.calibrationTrialsPerClass = m_calibrationTrials->value();
    setup.fatigueBefore = ratingOf(m_fatigueBefore);
    setup.painBefore = ratingOf(m_painBefore);
    return setup;
}

QString SessionSetupPage::rememberedBundlePath() {
    return QSettings().value(kKeyBundle).toString();
}

void SessionSetupPage::restoreSettings() {
    const QSettings settings;
    m_wantedSource = settings.value(kKeySource).toString();
    m_wantedExoPort = settings.value(kKeyExo).toString();
    const QString mode = settings.value(kKeyMode).toString();
    for (std::size_t i = 0; i < kModes.size(); ++i) {
        if (modeKey(kModes[i]) == mode) {
            m_modes->button(static_cast<int>(i))->setChecked(true);
        }
    }
    m_trials->setValue(settings.value(kKeyTrials, kDefaultTrials).toInt());
    m_calibrate->setChecked(settings.value(kKeyCalibrate, true).toBool());
    m_calibrationTrials->setValue(settings.value(kKeyCalibrationTrials, kDefaultTrials).toInt());
    const int exo = m_exo->findData(m_wantedExoPort);
    if (exo >= 0) {
        m_exo->setCurrentIndex(exo);
    }
}

void SessionSetupPage::saveSettings(const SessionSetup& setup) const {
    QSettings settings;
    settings.setValue(kKeySource, setup.sourceKey);
    settings.setValue(kKeyExo, setup.exoPort);
    settings.setValue(kKeyBundle, setup.bundlePath);
    settings.setValue(kKeyMode, modeKey(setup.mode));
    settings.setValue(kKeyTrials, setup.trials);
    settings.setValue(kKeyCalibrate, setup.calibrate);
    settings.setValue(kKeyCalibrationTrials, setup.calibrationTrialsPerClass);
}

void SessionSetupPage::updateContinue() {
    m_continue->setEnabled(m_bundleError.isEmpty() && !m_bundlePath.isEmpty() &&
                           m_source->count() > 0);
}

void SessionSetupPage::chooseBundle() {
    const QString start = m_bundlePath.isEmpty() ? QDir::homePath() : m_bundlePath;
    openFolderPicker(this, tr("Choose the model bundle folder"), start,
                     [this](const QString& folder) { Q_EMIT bundleChosen(folder); });
}

QString SessionSetupPage::bundleDetailsText() const {
    QStringList lines;
    if (!m_bundleError.isEmpty()) {
        lines << tr("Why it cannot be used: %1").arg(m_bundleError);
    }
    if (!m_bundleSummary.isEmpty()) {
        lines << m_bundleSummary;
    }
    if (!m_bundlePath.isEmpty()) {
        lines << tr("Folder: %1").arg(leftToRight(QDir::toNativeSeparators(m_bundlePath)));
    }
    return lines.join(QLatin1Char('\n'));
}

void SessionSetupPage::showBundleDetails() {
    auto* box = new QMessageBox(QMessageBox::Information, tr("Model details"), bundleDetailsText(),
                                QMessageBox::Close, this);
    box->setObjectName(QStringLiteral("setup.bundleDetailsDialog"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setTextInteractionFlags(Qt::TextSelectableByMouse);
    box->setFont(withPointSize(box->font(), 13));
    if (QAbstractButton* close = box->button(QMessageBox::Close)) {
        makeTouchFriendly(close);
        close->setText(tr("Close"));
    }
    box->open(); // window-modal, returns at once: the station's timers keep running
}

void SessionSetupPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void SessionSetupPage::retranslate() {
    m_heading->setText(tr("Session setup"));
    m_patientLine->setText(
        m_hasPatient ? tr("Patient %1: %2, born %3, affected hand: %4")
                           .arg(isolated(m_patient.fields.code), isolated(m_patient.fields.name))
                           .arg(plotLocale().toString(m_patient.fields.birthYear))
                           .arg(affectedHandName(m_patient.fields.affectedHand))
                     : tr("No patient chosen"));
    m_sourceLabel->setText(tr("Headset"));
    m_exoLabel->setText(tr("Exoskeleton"));
    m_exo->setItemText(0, tr("Simulated hand"));
    m_refresh->setText(tr("Refresh devices"));
    m_bundleLabel->setText(tr("Model"));
    if (!m_bundleError.isEmpty()) {
        m_bundleText->setStyleSheet(QStringLiteral("color: #b00020;"));
        m_bundleText->setText(tr("This model cannot be used: choose another one."));
    } else if (m_bundlePath.isEmpty()) {
        m_bundleText->setStyleSheet({});
        m_bundleText->setText(tr("No model chosen"));
    } else {
        m_bundleText->setStyleSheet({});
        m_bundleText->setText(tr("Ready"));
    }
    m_bundleDetails->setText(tr("Details"));
    m_bundleDetails->setVisible(!m_bundleError.isEmpty() || !m_bundlePath.isEmpty());
    m_chooseBundle->setText(tr("Choose…"));
    m_modeLabel->setText(tr("Mode"));
    for (std::size_t i = 0; i < kModes.size(); ++i) {
        m_modes->button(static_cast<int>(i))->setText(modeName(kModes[i]));
    }
    m_trialsLabel->setText(tr("Therapy trials"));
    m_fatigueLabel->setText(tr("Fatigue now"));
    m_painLabel->setText(tr("Pain now"));
    showPlan();
    m_calibrate->setText(tr("Calibrate first"));
    m_calibrationTrialsLabel->setText(tr("Trials per class"));
    m_back->setText(tr("Back"));
    m_continue->setText(tr("Continue"));
}

} // namespace neurohand::ui
