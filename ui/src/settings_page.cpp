// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/db/connection.h>
#include <neurohand/ui/settings_page.h>

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDir>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPointer>
#include <QPushButton>
#include <QRegularExpression>
#include <QScroller>
#include <QSettings>
#include <QSlider>
#include <QStackedWidget>
#include <QTabWidget>
#include <QUrl>
#include <QVBoxLayout>

#include <algorithm>

namespace neurohand::ui {

namespace {

const QString kDatabaseKey = QStringLiteral("database/location");
const QString kLanguageKey = QStringLiteral("ui/language");
const QString kVolumeKey = QStringLiteral("audio/volume");
const QString kMutedKey = QStringLiteral("audio/muted");
const QString kSpokenKey = QStringLiteral("audio/spoken");
const QString kMessageSaved = QStringLiteral("saved");
const QString kMessageInvalid = QStringLiteral("invalid");
const QString kMessagePending = QStringLiteral("pending");
const QString kMessageRefused = QStringLiteral("refused");

QString appProperty(const char* name) {
    return QCoreApplication::instance()->property(name).toString();
}

QLabel* makeValueLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    label->setWordWrap(true);
    return label;
}

QLabel* makeTitleLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    QFont font = label->font();
    font.setBold(true);
    label->setFont(font);
    return label;
}

QLabel* makeEmptyLabel(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setWordWrap(true);
    label->setAlignment(Qt::AlignCenter);
    label->setStyleSheet(QStringLiteral("color: #555; border: 1px dashed #aaa; padding: 12px;"));
    return label;
}

QListWidget* makeList(QWidget* parent, const QString& objectName) {
    auto* list = new QListWidget(parent);
    list->setObjectName(objectName);
    list->setSelectionMode(QAbstractItemView::NoSelection);
    list->setSpacing(2);
    list->setUniformItemSizes(true);
    QScroller::grabGesture(list->viewport(), QScroller::TouchGesture);
    return list;
}

QWidget* pageWithLayout(QWidget* parent, QVBoxLayout*& layout) {
    auto* page = new QWidget(parent);
    layout = new QVBoxLayout(page);
    layout->setContentsMargins(12, 12, 12, 12);
    layout->setSpacing(8);
    return page;
}

} // namespace

SettingsPage::SettingsPage(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(16, 12, 16, 12);
    layout->setSpacing(8);
    m_heading = makeHeading(this, QStringLiteral("heading"));
    layout->addWidget(m_heading);

    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("settings.tabs"));
    m_tabs->setStyleSheet(
        QStringLiteral("QTabBar::tab { min-height: %1px; padding: 0 16px; }").arg(kMinTouchPx));
    layout->addWidget(m_tabs, 1);

    // Devices: headsets on one side, serial ports on the other, Refresh below.
    {
        QVBoxLayout* vbox = nullptr;
        QWidget* page = pageWithLayout(m_tabs, vbox);
        auto* columns = new QGridLayout;
        columns->setHorizontalSpacing(16);
        m_headsetsTitle = makeTitleLabel(page);
        m_portsTitle = makeTitleLabel(page);
        m_headsetStack = new QStackedWidget(page);
        m_headsets = makeList(m_headsetStack, QStringLiteral("settings.headsets"));
        m_noHeadset = makeEmptyLabel(m_headsetStack, QStringLiteral("settings.noHeadset"));
        m_headsetStack->addWidget(m_noHeadset);
        m_headsetStack->addWidget(m_headsets);
        m_portStack = new QStackedWidget(page);
        m_ports = makeList(m_portStack, QStringLiteral("settings.serialPorts"));
        m_noPort = makeEmptyLabel(m_portStack, QStringLiteral("settings.noSerialPort"));
        m_portStack->addWidget(m_noPort);
        m_portStack->addWidget(m_ports);
        columns->addWidget(m_headsetsTitle, 0, 0);
        columns->addWidget(m_portsTitle, 0, 1);
        columns->addWidget(m_headsetStack, 1, 0);
        columns->addWidget(m_portStack, 1, 1);
        columns->setColumnStretch(0, 3);
        columns->setColumnStretch(1, 2);
        columns->setRowStretch(1, 1);
        vbox->addLayout(columns, 1);
        auto* buttons = new QHBoxLayout;
        m_refresh = new QPushButton(page);
        m_refresh->setObjectName(QStringLiteral("settings.refreshDevices"));
        makeTouchFriendly(m_refresh);
        m_refresh->setMinimumWidth(160);
        buttons->addWidget(m_refresh);
        buttons->addStretch(1);
        vbox->addLayout(buttons);
        m_tabs->addTab(page, QString());
        connect(m_refresh, &QPushButton::clicked, this, &SettingsPage::refreshDevicesRequested);
    }

    // Model bundle.
    {
        QVBoxLayout* vbox = nullptr;
        QWidget* page = pageWithLayout(m_tabs, vbox);
        m_bundleTitle = makeTitleLabel(page);
        vbox->addWidget(m_bundleTitle);
        auto* row = new QHBoxLayout;
        m_bundlePath = makeValueLabel(page, QStringLiteral("settings.bundlePath"));
        row->addWidget(m_bundlePath, 1);
        m_chooseBundle = new QPushButton(page);
        m_chooseBundle->setObjectName(QStringLiteral("settings.chooseBundle"));
        makeTouchFriendly(m_chooseBundle);
        m_chooseBundle->setMinimumWidth(140);
        row->addWidget(m_chooseBundle);
        vbox->addLayout(row);
        m_bundleInfo = makeValueLabel(page, QStringLiteral("settings.bundleInfo"));
        m_bundleInfo->setAlignment(Qt::AlignTop | Qt::AlignLeading);
        vbox->addWidget(m_bundleInfo, 1);
        m_tabs->addTab(page, QString());
        connect(m_chooseBundle, &QPushButton::clicked, this, &SettingsPage::chooseBundle);
    }

    // Database location.
    {
        QVBoxLayout* vbox = nullptr;
        QWidget* page = pageWithLayout(m_tabs, vbox);
        m_databaseInUseTitle = makeTitleLabel(page);
        vbox->addWidget(m_databaseInUseTitle);
        m_database = makeValueLabel(page, QStringLiteral("settings.database"));
        vbox->addWidget(m_database);
        vbox->addSpacing(8);
        m_databaseLocationTitle = makeTitleLabel(page);
        vbox->addWidget(m_databaseLocationTitle);
        auto* row = new QHBoxLayout;
        m_databaseLocation = new QLineEdit(page);
        m_databaseLocation->setObjectName(QStringLiteral("settings.databaseLocation"));
        m_databaseLocation->setMinimumHeight(kMinTouchPx);
        m_databaseLocation->setClearButtonEnabled(true);
        row->addWidget(m_databaseLocation, 1);
        m_applyDatabase = new QPushButton(page);
        m_applyDatabase->setObjectName(QStringLiteral("settings.databaseApply"));
        makeTouchFriendly(m_applyDatabase);
        m_applyDatabase->setMinimumWidth(120);
        row->addWidget(m_applyDatabase);
        vbox->addLayout(row);
        m_databaseNote = makeValueLabel(page, QStringLiteral("settings.databaseNote"));
        m_databaseNote->setStyleSheet(QStringLiteral("color: #555;"));
        vbox->addWidget(m_databaseNote);
        m_databaseMessage = makeValueLabel(page, QStringLiteral("settings.databaseMessage"));
        vbox->addWidget(m_databaseMessage);
        vbox->addStretch(1);
        m_tabs->addTab(page, QString());
        connect(m_applyDatabase, &QPushButton::clicked, this, &SettingsPage::applyDatabaseLocation);
        connect(m_databaseLocation, &QLineEdit::returnPressed, this,
                &SettingsPage::applyDatabaseLocation);
    }

    // Language and the folders in force this run.
    {
        QVBoxLayout* vbox = nullptr;
        QWidget* page = pageWithLayout(m_tabs, vbox);
        auto* grid = new QGridLayout;
        grid->setVerticalSpacing(14);
        grid->setHorizontalSpacing(16);
        m_languageTitle = makeTitleLabel(page);
        m_language = new QComboBox(page);
        m_language->setObjectName(QStringLiteral("settings.language"));
        m_language->setMinimumHeight(kMinTouchPx);
        m_language->setMinimumWidth(220);
        // Each language in its own name, so that anyone can find theirs.
        m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
        m_language->addItem(QStringLiteral("العربية"), QStringLiteral("ar"));
        m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
        m_dataDirTitle = makeTitleLabel(page);
        m_dataDir = makeValueLabel(page, QStringLiteral("settings.dataDir"));
        m_logFileTitle = makeTitleLabel(page);
        m_logFile = makeValueLabel(page, QStringLiteral("settings.logFile"));
        grid->addWidget(m_languageTitle, 0, 0);
        grid->addWidget(m_language, 0, 1, Qt::AlignLeading);
        grid->addWidget(m_dataDirTitle, 1, 0);
        grid->addWidget(m_dataDir, 1, 1);
        grid->addWidget(m_logFileTitle, 2, 0);
        grid->addWidget(m_logFile, 2, 1);
        m_soundTitle = makeTitleLabel(page);
        grid->addWidget(m_soundTitle, 3, 0);
        grid->addLayout(makeSoundRow(page), 3, 1);
        grid->addWidget(m_spokenCues, 4, 1);
        grid->setColumnStretch(1, 1);
        vbox->addLayout(grid);
        vbox->addStretch(1);
        m_tabs->addTab(page, QString());
    }

    // The station self-test: the budgets measured on this machine.
    {
        QVBoxLayout* vbox = nullptr;
        QWidget* page = pageWithLayout(m_tabs, vbox);
        m_selfTestIntro = new QLabel(page);
        m_selfTestIntro->setObjectName(QStringLiteral("settings.selfTestIntro"));
        m_selfTestIntro->setWordWrap(true);
        vbox->addWidget(m_selfTestIntro);
        auto* row = new QHBoxLayout;
        m_selfTest = new QPushButton(page);
        m_selfTest->setObjectName(QStringLiteral("settings.selfTest"));
        makeTouchFriendly(m_selfTest);
        row->addWidget(m_selfTest);
        row->addStretch(1);
        vbox->addLayout(row);
        m_selfTestResult = makeValueLabel(page, QStringLiteral("settings.selfTestResult"));
        m_selfTestResult->setAlignment(Qt::AlignLeading | Qt::AlignTop);
        vbox->addWidget(m_selfTestResult, 1);
        m_tabs->addTab(page, QString());
        connect(m_selfTest, &QPushButton::clicked, this, &SettingsPage::selfTestRequested);
    }

    load();
    retranslate();
    connect(m_language, &QComboBox::currentIndexChanged, this, [this](int index) {
        const QString code = m_language->itemData(index).toString();
        QSettings settings;
        settings.setValue(kLanguageKey, code);
        Q_EMIT languageChanged(code);
    });
}

void SettingsPage::load() {
    m_dataDir->setText(appProperty("neurohandDataDir"));
    m_database->setText(appProperty("neurohandDatabase"));
    m_logFile->setText(appProperty("neurohandLogFile"));
    const QSettings settings;
    const QString stored = settings.value(kDatabaseKey).toString();
    m_databaseLocation->setText(stored.isEmpty() ? appProperty("neurohandDatabase") : stored);
    const QString language = settings.value(kLanguageKey, QStringLiteral("en")).toString();
    const int index = m_language->findData(language);
    const QSignalBlocker blocker(m_language);
    m_language->setCurrentIndex(index < 0 ? 0 : index);
}

void SettingsPage::setDetectedHeadsets(const QList<SourceChoice>& headsets) {
    m_headsetChoices = headsets;
    showHeadsets();
}

void SettingsPage::showHeadsets() {
    m_headsets->clear();
    for (const SourceChoice& choice : m_headsetChoices) {
        auto* item = new QListWidgetItem(choice.label, m_headsets);
        item->setData(Qt::UserRole, choice.key);
        item->setToolTip(choice.key);
        item->setSizeHint(QSize(0, kMinTouchPx));
    }
    m_headsetStack->setCurrentWidget(m_headsetChoices.isEmpty() ? static_cast<QWidget*>(m_noHeadset)
                                                                : m_headsets);
}

void SettingsPage::setSerialPorts(const QStringList& ports) {
    m_ports->clear();
    for (const QString& port : ports) {
        // A path reads left to right in an Arabic list too ("dev/ttyS0/" otherwise).
        auto* item = new QListWidgetItem(leftToRight(port), m_ports);
        item->setData(Qt::UserRole, port);
        item->setSizeHint(QSize(0, kMinTouchPx));
    }
    m_portStack->setCurrentWidget(ports.isEmpty() ? static_cast<QWidget*>(m_noPort) : m_ports);
}

void SettingsPage::setBundlePath(const QString& path) {
    m_bundlePath->setText(QDir::toNativeSeparators(path));
}

void SettingsPage::setBundleInfo(const QString& info) {
    m_bundleInfo->setText(info);
}

void SettingsPage::chooseBundle() {
    openFolderPicker(this, tr("Choose the model bundle folder"), m_bundlePath->text(),
                     [this](const QString& folder) {
                         setBundlePath(folder);
                         Q_EMIT bundleChosen(folder);
                     });
}

QString SettingsPage::validateDatabaseLocation(const QString& location) {
    const QString text = location.trimmed();
    if (text.isEmpty()) {
        return tr("Enter the path of a SQLite file or a PostgreSQL URL.");
    }
    static const QRegularExpression urlScheme(QStringLiteral("^[A-Za-z][A-Za-z0-9+.-]*://"));
    if (urlScheme.match(text).hasMatch()) {
        if (!db::isPostgresUrl(text)) {
            return tr("A database URL must start with postgresql:// or postgres://.");
        }
        const QUrl url(text, QUrl::StrictMode);
        if (!url.isValid() || url.host().isEmpty()) {
            return tr("The PostgreSQL URL has no valid server name.");
        }
        if (url.path().size() <= 1) {
            return tr("The PostgreSQL URL names no database (…/database at the end).");
        }
        return {};
    }
    if (!QDir::isAbsolutePath(text)) {
        return tr("Give the full path of the SQLite file (starting with /).");
    }
    return {};
}

void SettingsPage::applyDatabaseLocation() {
    const QString location = m_databaseLocation->text().trimmed();
    const QString problem = validateDatabaseLocation(location);
    if (!problem.isEmpty()) {
        m_databaseMessageSource = kMessageInvalid;
        m_databaseMessage->setStyleSheet(QStringLiteral("color: #a4262c;"));
        m_databaseMessage->setText(problem);
        return;
    }
    if (!m_databaseApprover) {
        storeDatabaseLocation(location);
        return;
    }
    QString from = QSettings().value(kDatabaseKey).toString();
    if (from.isEmpty()) {
        from = appProperty("neurohandDatabase");
    }
    m_applyDatabase->setEnabled(false);
    m_databaseMessageSource = kMessagePending;
    m_databaseMessage->setStyleSheet(QStringLiteral("color: #555;"));
    m_databaseMessage->setText(tr("Checking…"));
    m_databaseApprover(from, location,
                       [page = QPointer<SettingsPage>(this), location](Result<void> approved) {
                           if (!page) {
                               return;
                           }
                           page->m_applyDatabase->setEnabled(true);
                           if (approved) {
                               page->storeDatabaseLocation(location);
                           } else {
                               page->showDatabaseRefusal(approved.error());
                           }
                       });
}

void SettingsPage::setDatabaseLocationApprover(DatabaseLocationApprover approver) {
    m_databaseApprover = std::move(approver);
}

void SettingsPage::storeDatabaseLocation(const QString& location) {
    QSettings settings;
    settings.setValue(kDatabaseKey, location);
    m_databaseMessageSource = kMessageSaved;
    m_databaseMessage->setStyleSheet(QStringLiteral("color: #107c10;"));
    m_databaseMessage->setText(tr("Saved. NeuroHand uses it from the next start."));
    Q_EMIT databaseLocationChanged(location);
}

void SettingsPage::showDatabaseRefusal(const Error& error) {
    m_databaseRefusal = error;
    m_databaseMessageSource = kMessageRefused;
    m_databaseMessage->setStyleSheet(QStringLiteral("color: #a4262c;"));
    retranslate();
}

void SettingsPage::showSelfTestRunning() {
    m_selfTestRunning = true;
    m_selfTest->setEnabled(false);
    showSelfTestText();
}

void SettingsPage::showSelfTestResult(const QList<SelfTestLine>& lines, bool passed,
                                      const QString& note) {
    m_selfTestRunning = false;
    m_selfTestLines = lines;
    m_selfTestPassed = passed;
    m_selfTestNote = note;
    m_selfTest->setEnabled(true);
    showSelfTestText();
}

QString SettingsPage::selfTestText() const {
    return m_selfTestResult->text();
}

void SettingsPage::showSelfTestText() {
    if (m_selfTestRunning) {
        m_selfTestResult->setText(tr("Measuring… the therapy screen appears for a few seconds "
                                     "with simulated signals; the hand does not move."));
        return;
    }
    if (!m_selfTestLines) {
        m_selfTestResult->setText(QString());
        return;
    }
    const QLocale locale;
    const auto ms = [&](double v) { return locale.toString(v, 'f', v < 10.0 ? 1 : 0); };
    QStringList out;
    for (const SelfTestLine& line : *m_selfTestLines) {
        const QString verdict =
            line.status == SelfTestLine::Status::Pass ? tr("OK") : tr("too slow");
        const bool measured =
            line.status == SelfTestLine::Status::Pass || line.status == SelfTestLine::Status::Fail;
        switch (line.kind) {
        case SelfTestLine::Kind::Preprocessing:
            out << (measured ? tr("Signal processing: %1 ms of computing per second of EEG "
                                  "(limit %2 ms): %3")
                                   .arg(ms(line.value), ms(line.budget), verdict)
                             : tr("Signal processing: could not be measured."));
            break;
        case SelfTestLine::Kind::Decision:
            out << (measured ? tr("Decision time: %1 ms typically, %2 ms or less for 95 % of "
                                  "decisions (limit %3 ms): %4")
                                   .arg(ms(line.p50), ms(line.value), ms(line.budget), verdict)
                             : tr("Decision time: could not be measured."));
            break;
        case SelfTestLine::Kind::DatabaseWrite:
            out << (measured ? tr("Saving a trial: %1 ms typically, %2 ms or less for 95 % of "
                                  "trials (limit %3 ms): %4")
                                   .arg(ms(line.p50), ms(line.value), ms(line.budget), verdict)
                             : tr("Saving a trial: could not be measured."));
            break;
        case SelfTestLine::Kind::HandRoundTrip:
            if (measured) {
                out << tr("The hand's reply: %1 ms typically, %2 ms or less for 95 % of "
                          "commands (limit %3 ms): %4")
                           .arg(ms(line.p50), ms(line.value), ms(line.budget), verdict);
            } else {
                out << tr("The hand's reply: not tested, no hand is connected to this station.");
            }
            break;
        case SelfTestLine::Kind::LinkTimer:
            out << (measured ? tr("The hand's safety signal: %1 ms late typically, %2 ms at "
                                  "worst (limit %3 ms; the hand relaxes after 250 ms without "
                                  "it): %4")
                                   .arg(ms(line.p50), ms(line.value), ms(line.budget), verdict)
                             : tr("The hand's safety signal: could not be measured."));
            break;
        case SelfTestLine::Kind::Screen:
            out << (measured ? tr("Therapy screen: %1 % of one processor core, %2 ms per picture "
                                  "(limit %3 %): %4")
                                   .arg(locale.toString(line.value, 'f', 0), ms(line.p50),
                                        locale.toString(line.budget, 'f', 0), verdict)
                             : tr("Therapy screen: not measured."));
            break;
        }
    }
    out << (m_selfTestPassed ? tr("This station meets every limit.")
                             : tr("This station does not meet every limit: therapy may stutter "
                                  "or react late. Close other programs or use a faster "
                                  "station."));
    if (!m_selfTestNote.isEmpty()) {
        out << m_selfTestNote;
    }
    m_selfTestResult->setText(out.join(QLatin1Char('\n')));
}

void SettingsPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    } else if (event->type() == QEvent::LayoutDirectionChange) {
        styleVolume();
    }
    QWidget::changeEvent(event);
}

void SettingsPage::styleVolume() {
    // A handle a finger can hold, and the loud part filled. Style sheets name the sub-page by
    // its place (left), so right to left (minimum on the right) fills the add-page instead.
    const bool rtl = layoutDirection() == Qt::RightToLeft;
    m_volume->setStyleSheet(
        QStringLiteral(
            "QSlider::groove:horizontal { height: 10px; background: #c9d3dc; border-radius: 5px; }"
            "QSlider::%1:horizontal { background: #1f4e79; border-radius: 5px; }"
            "QSlider::handle:horizontal { width: 36px; margin: -14px 0; background: #1f4e79;"
            " border-radius: 18px; }")
            .arg(rtl ? QStringLiteral("add-page") : QStringLiteral("sub-page")));
}

void SettingsPage::retranslate() {
    m_heading->setText(tr("Settings"));
    m_tabs->setTabText(0, tr("Devices"));
    m_tabs->setTabText(1, tr("Model bundle"));
    m_tabs->setTabText(2, tr("Database"));
    m_tabs->setTabText(3, tr("Language and folders"));
    m_tabs->setTabText(4, tr("Self-test"));
    m_selfTestIntro->setText(
        tr("Checks that this station is fast enough for therapy: signal processing, decision "
           "time, saving a trial, the hand's reply (when one is connected), the hand's safety "
           "signal and the therapy screen, which is shown with simulated signals for a few "
           "seconds. The result is kept in the log and the audit log."));
    m_selfTest->setText(tr("Run the self-test"));
    showSelfTestText();
    m_headsetsTitle->setText(tr("Headsets found"));
    m_portsTitle->setText(tr("Serial ports (exoskeleton)"));
    m_noHeadset->setText(
        tr("No headset found: plug in the EPOC+ dongle or use the simulated headset"));
    m_noPort->setText(tr("No serial port found: connect the exoskeleton by USB, or use the "
                         "simulated hand."));
    m_refresh->setText(tr("Refresh"));
    m_bundleTitle->setText(tr("Model bundle in use"));
    m_chooseBundle->setText(tr("Choose…"));
    m_databaseInUseTitle->setText(tr("Database in use"));
    m_databaseLocationTitle->setText(tr("Database location (SQLite file or PostgreSQL URL)"));
    m_databaseLocation->setPlaceholderText(
        tr("/home/therapist/neurohand.sqlite or postgresql://user@server/neurohand"));
    m_applyDatabase->setText(tr("Apply"));
    m_databaseNote->setText(tr("A new location takes effect at the next start."));
    if (m_databaseMessageSource == kMessageSaved) {
        m_databaseMessage->setText(tr("Saved. NeuroHand uses it from the next start."));
    } else if (m_databaseMessageSource == kMessageInvalid) {
        m_databaseMessage->setText(validateDatabaseLocation(m_databaseLocation->text()));
    } else if (m_databaseMessageSource == kMessagePending) {
        m_databaseMessage->setText(tr("Checking…"));
    } else if (m_databaseMessageSource == kMessageRefused && m_databaseRefusal) {
        m_databaseMessage->setText(
            m_databaseRefusal->code == ErrorCode::Safety
                ? tr("Not saved: only an administrator can change where the records are kept.")
                : tr("Not saved: the change could not be recorded in the records (%1).")
                      .arg(QString::fromStdString(m_databaseRefusal->detail)));
    }
    m_languageTitle->setText(tr("Language"));
    m_dataDirTitle->setText(tr("Data folder"));
    m_logFileTitle->setText(tr("Log file"));
    retranslateSound();
}

SoundSettings SettingsPage::storedSound() {
    const QSettings settings;
    SoundSettings sound;
    sound.volumePercent =
        std::clamp(settings.value(kVolumeKey, sound.volumePercent).toInt(), 0, 100);
    sound.muted = settings.value(kMutedKey, false).toBool();
    sound.spoken = settings.value(kSpokenKey, false).toBool();
    return sound;
}

QLayout* SettingsPage::makeSoundRow(QWidget* page) {
    auto* row = new QHBoxLayout;
    row->setSpacing(12);
    m_volume = new QSlider(Qt::Horizontal, page);
    m_volume->setObjectName(QStringLiteral("settings.volume"));
    m_volume->setRange(0, 100);
    m_volume->setSingleStep(5);
    m_volume->setPageStep(10);
    m_volume->setMinimumSize(220, kMinTouchPx);
    styleVolume();
    row->addWidget(m_volume, 1);
    m_volumeValue = new QLabel(page);
    m_volumeValue->setObjectName(QStringLiteral("settings.volumeValue"));
    m_volumeValue->setMinimumWidth(m_volumeValue->fontMetrics().horizontalAdvance(
                                       QLocale().toString(100) + QStringLiteral(" %")) +
                                   8);
    row->addWidget(m_volumeValue);
    m_soundOff = new QCheckBox(page);
    m_soundOff->setObjectName(QStringLiteral("settings.soundOff"));
    m_soundOff->setMinimumHeight(kMinTouchPx);
    m_soundOff->setStyleSheet(
        QStringLiteral("QCheckBox::indicator { width: 28px; height: 28px; }"));
    row->addWidget(m_soundOff);
    m_testSound = new QPushButton(page);
    m_testSound->setObjectName(QStringLiteral("settings.testSound"));
    makeTouchFriendly(m_testSound);
    row->addWidget(m_testSound);

    m_spokenCues = new QCheckBox(page);
    m_spokenCues->setObjectName(QStringLiteral("settings.spokenCues"));
    m_spokenCues->setMinimumHeight(kMinTouchPx);
    m_spokenCues->setStyleSheet(
        QStringLiteral("QCheckBox::indicator { width: 28px; height: 28px; }"));

    const SoundSettings stored = storedSound();
    m_spokenCues->setChecked(stored.spoken);
    m_spokenCues->setEnabled(!stored.muted);
    m_volume->setValue(stored.volumePercent);
    m_soundOff->setChecked(stored.muted);
    m_volume->setEnabled(!stored.muted);
    m_testSound->setEnabled(!stored.muted && stored.volumePercent > 0);
    connect(m_volume, &QSlider::valueChanged, this, [this] {
        retranslateSound();
        storeSound();
    });
    connect(m_soundOff, &QCheckBox::toggled, this, [this](bool off) {
        m_volume->setEnabled(!off);
        m_spokenCues->setEnabled(!off);
        storeSound();
    });
    connect(m_spokenCues, &QCheckBox::toggled, this, [this] { storeSound(); });
    connect(m_testSound, &QPushButton::clicked, this, &SettingsPage::soundTestRequested);
    return row;
}

void SettingsPage::storeSound() {
    SoundSettings sound;
    sound.volumePercent = m_volume->value();
    sound.muted = m_soundOff->isChecked();
    sound.spoken = m_spokenCues->isChecked();
    QSettings settings;
    settings.setValue(kVolumeKey, sound.volumePercent);
    settings.setValue(kMutedKey, sound.muted);
    settings.setValue(kSpokenKey, sound.spoken);
    m_testSound->setEnabled(!sound.muted && sound.volumePercent > 0);
    Q_EMIT soundChanged(sound);
}

void SettingsPage::retranslateSound() {
    m_soundTitle->setText(tr("Cue sounds"));
    m_volumeValue->setText(tr("%1 %").arg(QLocale().toString(m_volume->value())));
    m_volume->setAccessibleName(tr("Volume of the cue sounds"));
    m_soundOff->setText(tr("Sound off"));
    m_testSound->setText(tr("Test sound"));
    m_spokenCues->setText(tr("Also say the cue's words (when a voice is installed)"));
}

} // namespace neurohand::ui
