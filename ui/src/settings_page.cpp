// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/ui/settings_page.h>

#include <QComboBox>
#include <QCoreApplication>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QVBoxLayout>

namespace neurohand::ui {

namespace {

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

} // namespace

SettingsPage::SettingsPage(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(24, 24, 24, 24);
    auto* heading = new QLabel(tr("Settings"), this);
    heading->setObjectName(QStringLiteral("heading"));
    QFont font = heading->font();
    font.setPointSizeF(18);
    font.setBold(true);
    heading->setFont(font);
    layout->addWidget(heading);

    auto* form = new QFormLayout;
    form->setVerticalSpacing(14);
    m_dataDir = makeValueLabel(this, QStringLiteral("settings.dataDir"));
    m_database = makeValueLabel(this, QStringLiteral("settings.database"));
    m_logFile = makeValueLabel(this, QStringLiteral("settings.logFile"));
    m_language = new QComboBox(this);
    m_language->setObjectName(QStringLiteral("settings.language"));
    m_language->setMinimumHeight(48);
    m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
    m_language->addItem(QStringLiteral("العربية"), QStringLiteral("ar"));
    m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
    form->addRow(tr("Data folder"), m_dataDir);
    form->addRow(tr("Database"), m_database);
    form->addRow(tr("Log file"), m_logFile);
    form->addRow(tr("Language"), m_language);
    layout->addLayout(form);
    layout->addStretch(1);

    load();
    connect(m_language, &QComboBox::currentIndexChanged, this, [this](int index) {
        QSettings settings;
        settings.setValue(QStringLiteral("ui/language"), m_language->itemData(index));
    });
}

void SettingsPage::load() {
    m_dataDir->setText(appProperty("neurohandDataDir"));
    m_database->setText(appProperty("neurohandDatabase"));
    m_logFile->setText(appProperty("neurohandLogFile"));
    const QSettings settings;
    const QString language =
        settings.value(QStringLiteral("ui/language"), QStringLiteral("en")).toString();
    const int index = m_language->findData(language);
    m_language->setCurrentIndex(index < 0 ? 0 : index);
}

} // namespace neurohand::ui
