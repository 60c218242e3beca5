// SPDX-License-Identifier: GPL-3.0-or-later
#include "fitting_label.h"
#include "touch_style.h"

#include <neurohand/ui/about_dialog.h>
#include <neurohand/ui/main_window.h>
#include <neurohand/ui/settings_page.h>

#include <QApplication>
#include <QButtonGroup>
#include <QCloseEvent>
#include <QCoreApplication>
#include <QDialog>
#include <QDir>
#include <QEvent>
#include <QFile>
#include <QFileInfo>
#include <QFontMetrics>
#include <QHBoxLayout>
#include <QImage>
#include <QLabel>
#include <QLocale>
#include <QPixmap>
#include <QPushButton>
#include <QStackedWidget>
#include <QTextBlock>
#include <QTextBlockFormat>
#include <QTextBrowser>
#include <QTextCursor>
#include <QTextDocument>
#include <QTextFragment>
#include <QTextImageFormat>
#include <QToolButton>
#include <QUrl>
#include <QVBoxLayout>
#include <QVariant>

namespace neurohand::ui {

void useTouchFont() {
    QFont font = QApplication::font();
    font.setPointSizeF(qMax(font.pointSizeF(), 12.0));
    QApplication::setFont(font);
}

namespace {

/// The title bar's smallest font before its text is cut short.
constexpr double kMinTitlePointSize = 12.0;

constexpr std::array<const char*, MainWindow::kPageCount> kPageKeys = {
    "patients", "session", "records", "clinical", "reports", "settings"};

QString pageTitle(MainWindow::Page page) {
    switch (page) {
    case MainWindow::Page::Patients:
        return MainWindow::tr("Patients");
    case MainWindow::Page::Session:
        return MainWindow::tr("Session");
    case MainWindow::Page::Records:
        return MainWindow::tr("Records");
    case MainWindow::Page::Clinical:
        return MainWindow::tr("Clinical");
    case MainWindow::Page::Reports:
        return MainWindow::tr("Reports");
    case MainWindow::Page::Settings:
        return MainWindow::tr("Settings");
    }
    return {};
}

QString pageHint(MainWindow::Page page) {
    switch (page) {
    case MainWindow::Page::Patients:
        return MainWindow::tr("Choose a patient, or create one, to start working.");
    case MainWindow::Page::Session:
        return MainWindow::tr("Electrode check, calibration and therapy for the chosen patient.");
    case MainWindow::Page::Records:
        return MainWindow::tr("Every session and trial stored for the chosen patient.");
    case MainWindow::Page::Clinical:
        return MainWindow::tr("Outcome measures, the therapy plan and adverse events of the "
                              "chosen patient.");
    case MainWindow::Page::Reports:
        return MainWindow::tr("The course of the therapy over time, as plots and PDF.");
    case MainWindow::Page::Settings:
        return {};
    }
    return {};
}

} // namespace

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent) {
    setObjectName(QStringLiteral("mainWindow"));
    resize(1024, 600);

    auto* central = new QWidget(this);
    auto* outer = new QVBoxLayout(central);
    outer->setContentsMargins(0, 0, 0, 0);
    outer->setSpacing(0);

    // Title bar: product name, current page, About.
    auto* titleBar = new QWidget(central);
    titleBar->setObjectName(QStringLiteral("titleBar"));
    titleBar->setStyleSheet(
        QStringLiteral("#titleBar { background: #1f4e79; } #titleBar QLabel { color: white; }"));
    auto* titleLayout = new QHBoxLayout(titleBar);
    titleLayout->setContentsMargins(12, 4, 8, 4);
    // The title gives way to the badge, the name and the buttons (German words are the
    // longest): smaller, then cut short, never wider than the screen.
    m_title = new FittingLabel(titleBar, kMinTitlePointSize);
    m_title->setObjectName(QStringLiteral("title"));
    const QFont titleFont = withPointSize(m_title->font(), 16, true);
    m_title->setFittingFont(titleFont);
    m_title->setMinimumWidth(QFontMetrics(withPointSize(titleFont, kMinTitlePointSize, true))
                                 .horizontalAdvance(QStringLiteral("NeuroHand")));
    titleLayout->addWidget(m_title, 1);
    m_demoBadge = new QLabel(titleBar);
    m_demoBadge->setObjectName(QStringLiteral("demoBadge"));
    m_demoBadge->setStyleSheet(QStringLiteral(
        "background: #f0b429; color: #1b1b1b; border-radius: 6px; padding: 4px 10px;"));
    m_demoBadge->setVisible(QCoreApplication::instance()->property("neurohandDemo").toBool());
    titleLayout->addWidget(m_demoBadge);
    m_user = new QLabel(titleBar);
    m_user->setObjectName(QStringLiteral("userName"));
    m_user->setVisible(false);
    titleLayout->addWidget(m_user);
    m_stop = new QPushButton(titleBar);
    m_stop->setObjectName(QStringLiteral("main.stop"));
    m_stop->setMinimumSize(140, 64);
    m_stop->setStyleSheet(QStringLiteral(
        "QPushButton { background: #c62828; color: white; font-weight: bold; font-size: 20pt; "
        "border-radius: 8px; } QPushButton:pressed { background: #8e0000; }"));
    m_stop->setVisible(false);
    connect(m_stop, &QPushButton::clicked, this, &MainWindow::stopRequested);
    titleLayout->addWidget(m_stop);
    m_logout = new QToolButton(titleBar);
    m_logout->setObjectName(QStringLiteral("logoutButton"));
    makeTouchFriendly(m_logout);
    m_logout->setVisible(false);
    connect(m_logout, &QToolButton::clicked, this, &MainWindow::logoutRequested);
    titleLayout->addWidget(m_logout);
    m_exit = new QToolButton(titleBar);
    m_exit->setObjectName(QStringLiteral("exitButton"));
    makeTouchFriendly(m_exit);
    m_exit->setVisible(false);
    connect(m_exit, &QToolButton::clicked, this, &QWidget::close);
    titleLayout->addWidget(m_exit);
    m_help = new QToolButton(titleBar);
    m_help->setObjectName(QStringLiteral("helpButton"));
    makeTouchFriendly(m_help);
    connect(m_help, &QToolButton::clicked, this, &MainWindow::showHelp);
    titleLayout->addWidget(m_help);
    m_about = new QToolButton(titleBar);
    m_about->setObjectName(QStringLiteral("aboutButton"));
    m_about->setText(QStringLiteral("?"));
    makeTouchFriendly(m_about);
    connect(m_about, &QToolButton::clicked, this, &MainWindow::showAbout);
    titleLayout->addWidget(m_about);
    outer->addWidget(titleBar);

    m_shell = new QStackedWidget(central);
    m_shell->setObjectName(QStringLiteral("shell"));
    m_loginHolder = new QWidget(m_shell);
    m_loginHolder->setObjectName(QStringLiteral("loginHolder"));
    auto* loginLayout = new QVBoxLayout(m_loginHolder);
    loginLayout->setContentsMargins(0, 0, 0, 0);
    auto* bodyWidget = new QWidget(m_shell);
    bodyWidget->setObjectName(QStringLiteral("body"));
    m_shell->addWidget(m_loginHolder);
    m_shell->addWidget(bodyWidget);
    m_shell->setCurrentIndex(1);
    outer->addWidget(m_shell, 1);
    auto* body = new QHBoxLayout(bodyWidget);
    body->setContentsMargins(0, 0, 0, 0);
    body->setSpacing(0);

    // Navigation rail: one large checkable button per page.
    auto* rail = new QWidget(bodyWidget);
    rail->setObjectName(QStringLiteral("navigationRail"));
    rail->setStyleSheet(QStringLiteral(
        "#navigationRail { background: #e8eef4; }"
        "#navigationRail QToolButton { border: none; padding: 6px 12px; text-align: left; }"
        "#navigationRail QToolButton:checked { background: #1f4e79; color: white; }"));
    rail->setFixedWidth(170);
    auto* railLayout = new QVBoxLayout(rail);
    railLayout->setContentsMargins(0, 8, 0, 8);
    railLayout->setSpacing(4);
    m_navigation = new QButtonGroup(this);
    m_navigation->setExclusive(true);

    m_pages = new QStackedWidget(bodyWidget);
    m_pages->setObjectName(QStringLiteral("pages"));

    for (int i = 0; i < kPageCount; ++i) {
        const auto page = static_cast<Page>(i);
        auto* button = new QToolButton(rail);
        button->setObjectName(QStringLiteral("nav.%1").arg(QLatin1String(kPageKeys[i])));
        button->setCheckable(true);
        button->setToolButtonStyle(Qt::ToolButtonTextOnly);
        button->setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
        makeTouchFriendly(button);
        button->setMinimumHeight(64);
        QFont navFont = button->font();
        navFont.setPointSizeF(14);
        button->setFont(navFont);
        m_navigation->addButton(button, i);
        railLayout->addWidget(button);

        QWidget* content = nullptr;
        if (page == Page::Settings) {
            content = new SettingsPage(m_pages);
            content->setObjectName(QStringLiteral("page.settings"));
        } else {
            content =
                makePlaceholderPage(QStringLiteral("page.%1").arg(QLatin1String(kPageKeys[i])));
            m_pageHints[static_cast<std::size_t>(i)] =
                content->findChild<QLabel*>(QStringLiteral("hint"));
        }
        m_pages->addWidget(content);
    }
    railLayout->addStretch(1);
    connect(m_navigation, &QButtonGroup::idClicked, this,
            [this](int id) { showPage(static_cast<Page>(id)); });

    body->addWidget(rail);
    body->addWidget(m_pages, 1);
    setCentralWidget(central);

    retranslate();
    showPage(Page::Patients);
}

QWidget* MainWindow::makePlaceholderPage(const QString& objectName) {
    auto* page = new QWidget(m_pages);
    page->setObjectName(objectName);
    auto* layout = new QVBoxLayout(page);
    layout->setContentsMargins(24, 24, 24, 24);
    auto* heading = new QLabel(page);
    heading->setObjectName(QStringLiteral("heading"));
    QFont font = heading->font();
    font.setPointSizeF(18);
    font.setBold(true);
    heading->setFont(font);
    layout->addWidget(heading);
    auto* hint = new QLabel(page);
    hint->setObjectName(QStringLiteral("hint"));
    hint->setWordWrap(true);
    QFont hintFont = hint->font();
    hintFont.setPointSizeF(13);
    hint->setFont(hintFont);
    layout->addWidget(hint);
    layout->addStretch(1);
    return page;
}

std::optional<MainWindow::Page> MainWindow::pageFromKey(const QString& key) {
    for (int i = 0; i < kPageCount; ++i) {
        if (key == QLatin1String(kPageKeys[static_cast<std::size_t>(i)])) {
            return static_cast<Page>(i);
        }
    }
    return std::nullopt;
}

void MainWindow::setPageContent(Page page, QWidget* content) {
    const int index = static_cast<int>(page);
    if (index < 0 || index >= kPageCount || content == nullptr) {
        return;
    }
    const int shown = m_pages->currentIndex();
    QWidget* old = m_pages->widget(index);
    content->setObjectName(old->objectName());
    m_pages->insertWidget(index, content);
    m_pages->removeWidget(old);
    old->deleteLater();
    m_pageHints[static_cast<std::size_t>(index)] = nullptr;
    m_pages->setCurrentIndex(shown);
}

MainWindow::Page MainWindow::currentPage() const {
    return static_cast<Page>(m_pages->currentIndex());
}

void MainWindow::showPage(Page page) {
    const int index = static_cast<int>(page);
    if (index < 0 || index >= kPageCount) {
        return;
    }
    if (auto* button = m_navigation->button(index); button && !button->isChecked()) {
        button->setChecked(true);
    }
    const bool changed = m_pages->currentIndex() != index;
    m_pages->setCurrentIndex(index);
    m_title->setFullText(tr("NeuroHand — %1").arg(pageTitle(page)));
    if (changed) {
        Q_EMIT pageChanged(page);
    }
}

void MainWindow::setLoginContent(QWidget* login) {
    if (login == nullptr) {
        return;
    }
    login->setParent(m_loginHolder);
    m_loginHolder->layout()->addWidget(login);
    setSignedOut();
}

void MainWindow::setSignedIn(const QString& userName) {
    m_signedIn = true;
    m_user->setText(userName);
    m_user->setVisible(true);
    m_logout->setVisible(!m_armed);
    m_shell->setCurrentIndex(1);
}

void MainWindow::setSignedOut() {
    m_signedIn = false;
    m_user->clear();
    m_user->setVisible(false);
    m_logout->setVisible(false);
    setExitAllowed(false);
    m_shell->setCurrentIndex(0);
    m_title->setFullText(tr("NeuroHand"));
}

void MainWindow::setSessionArmed(bool armed) {
    m_armed = armed;
    // While the hand may move, the therapist stays with the session: the other pages, Log out
    // and Help (a dialog over the screen) are locked, and STOP is in the title bar on every page.
    for (int i = 0; i < kPageCount; ++i) {
        if (auto* button = m_navigation->button(i)) {
            button->setEnabled(!armed || static_cast<Page>(i) == Page::Session);
        }
    }
    // Locked buttons are hidden rather than greyed: they leave the title bar to STOP.
    m_logout->setEnabled(!armed);
    m_logout->setVisible(m_signedIn && !armed);
    m_help->setEnabled(!armed);
    m_help->setVisible(!armed);
    // The About box is modal: over a running session it would hold STOP under it.
    m_about->setVisible(!armed);
    m_stop->setVisible(armed);
    if (armed) {
        showPage(Page::Session);
    }
}

void MainWindow::setKiosk(bool kiosk) {
    m_kiosk = kiosk;
    if (kiosk) {
        setWindowFlag(Qt::FramelessWindowHint, true);
        setWindowState(windowState() | Qt::WindowFullScreen);
    }
    m_exit->setVisible(kiosk && m_exitAllowed);
}

void MainWindow::setExitAllowed(bool allowed) {
    m_exitAllowed = allowed;
    m_exit->setVisible(m_kiosk && allowed);
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (m_kiosk && !m_exitAllowed) {
        // A kiosk station is left only by an administrator.
        event->ignore();
        return;
    }
    QMainWindow::closeEvent(event);
}

void MainWindow::setHelpFile(const QString& path) {
    m_helpFile = path;
}

namespace {

/// Every picture of `browser`'s document at most `width` px wide, in proportion.
void fitPictures(QTextBrowser& browser, int width) {
    QTextDocument* document = browser.document();
    for (QTextBlock block = document->begin(); block.isValid(); block = block.next()) {
        for (auto it = block.begin(); !it.atEnd(); ++it) {
            const QTextFragment fragment = it.fragment();
            if (!fragment.charFormat().isImageFormat()) {
                continue;
            }
            QTextImageFormat picture = fragment.charFormat().toImageFormat();
            // QTextBrowser hands a file's bytes; a document resource may also be an image.
            const QVariant resource =
                document->resource(QTextDocument::ImageResource, QUrl(picture.name()));
            const QSize natural = resource.userType() == QMetaType::QImage
                                      ? resource.value<QImage>().size()
                                  : resource.userType() == QMetaType::QPixmap
                                      ? resource.value<QPixmap>().size()
                                      : QImage::fromData(resource.toByteArray()).size();
            if (natural.isEmpty() || natural.width() <= width) {
                continue;
            }
            picture.setWidth(width);
            picture.setHeight(double(natural.height()) * width / natural.width());
            QTextCursor cursor(document);
            cursor.setPosition(fragment.position());
            cursor.setPosition(fragment.position() + fragment.length(), QTextCursor::KeepAnchor);
            cursor.setCharFormat(picture);
        }
    }
}

/// In a right-to-left layout every paragraph of the guide reads right to left, also one that
/// begins with a Latin word (the title "NeuroHand: …" and the disclaimer stood at the left);
/// code blocks stay left to right.
void readRightToLeft(QTextDocument& document) {
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        QTextBlockFormat format = block.blockFormat();
        const bool code =
            format.nonBreakableLines() || format.hasProperty(QTextFormat::BlockCodeFence);
        format.setLayoutDirection(code ? Qt::LeftToRight : Qt::RightToLeft);
        QTextCursor(block).setBlockFormat(format);
    }
}

} // namespace

QString MainWindow::guideIn(const QString& englishGuide, const QString& language) {
    if (englishGuide.isEmpty() || language.isEmpty() || language == QLatin1String("en")) {
        return englishGuide;
    }
    const QFileInfo english(englishGuide);
    const QString translated = english.dir().filePath(
        QStringLiteral("%1.%2.%3").arg(english.completeBaseName(), language, english.suffix()));
    return QFileInfo::exists(translated) ? translated : englishGuide;
}

void MainWindow::showHelp() {
    QDialog dialog(this);
    dialog.setObjectName(QStringLiteral("helpDialog"));
    dialog.setWindowTitle(tr("Therapist's guide"));
    dialog.resize(size() * 0.95);
    auto* layout = new QVBoxLayout(&dialog);
    auto* text = new QTextBrowser(&dialog);
    text->setObjectName(QStringLiteral("guide"));
    // The station's language (Workstation::setLanguage sets the default locale with it).
    const QString path = guideIn(m_helpFile, QLocale().name().section(QLatin1Char('_'), 0, 0));
    text->setProperty("guideFile", path);
    QFile file(path);
    if (!path.isEmpty() && file.open(QIODevice::ReadOnly)) {
        text->setSearchPaths({QFileInfo(path).absolutePath()});
        text->setMarkdown(QString::fromUtf8(file.readAll()));
        // The pictures are screenshots of the whole 1024-px screen: scaled to the page, or the
        // text beside them would need sideways scrolling.
        fitPictures(*text, dialog.width() - 96);
        if (dialog.layoutDirection() == Qt::RightToLeft) {
            readRightToLeft(*text->document());
        }
    } else {
        text->setPlainText(tr("The therapist's guide was not found (%1).").arg(path));
    }
    layout->addWidget(text, 1);
    auto* close = new QPushButton(tr("Close"), &dialog);
    makeTouchFriendly(close);
    connect(close, &QPushButton::clicked, &dialog, &QDialog::accept);
    layout->addWidget(close);
    dialog.exec();
}

void MainWindow::showAbout() {
    AboutDialog dialog(this);
    dialog.exec();
}

void MainWindow::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslate() {
    setWindowTitle(tr("NeuroHand"));
    m_demoBadge->setText(tr("DEMO: simulated headset and hand"));
    m_logout->setText(tr("Log out"));
    m_stop->setText(tr("STOP"));
    m_exit->setText(tr("Exit"));
    m_help->setText(tr("Help"));
    for (QToolButton* button : {m_logout, m_exit, m_help}) {
        keepWordWidth(button, 16);
    }
    for (int i = 0; i < kPageCount; ++i) {
        const auto page = static_cast<Page>(i);
        m_navigation->button(i)->setText(pageTitle(page));
        if (auto* heading = m_pages->widget(i)->findChild<QLabel*>(QStringLiteral("heading"))) {
            heading->setText(pageTitle(page));
        }
        if (auto* hint = m_pageHints[static_cast<std::size_t>(i)]) {
            hint->setText(pageHint(page));
        }
    }
    m_title->setFullText(m_signedIn || m_shell->currentIndex() == 1
                             ? tr("NeuroHand — %1").arg(pageTitle(currentPage()))
                             : tr("NeuroHand"));
}

} // namespace neurohand::ui
