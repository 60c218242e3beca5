// SPDX-License-Identifier: GPL-3.0-or-later
#include "page_test_support.h"

#include <neurohand/engine/version.h>
#include <neurohand/ui/about_dialog.h>
#include <neurohand/ui/main_window.h>

#include <QAbstractButton>
#include <QApplication>
#include <QDialog>
#include <QFile>
#include <QFileInfo>
#include <QFontMetricsF>
#include <QLabel>
#include <QRegularExpression>
#include <QScopeGuard>
#include <QScrollBar>
#include <QSignalSpy>
#include <QStackedWidget>
#include <QTest>
#include <QTextBlock>
#include <QTextBrowser>
#include <QTextDocument>
#include <QTimer>
#include <QToolButton>
#include <QTranslator>

using neurohand::ui::MainWindow;

class MainWindowTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void opensOnThePatientsPage();
    void clickingEachNavigationEntryShowsItsPage();
    void navigationTargetsAreTouchSized();
    void aSessionHidesTheLockedTitleButtonsAndShowsStop();
    void aboutNamesVersionLicenceAndDataSets();
    void inArabicTheAboutCitationsReadLeftToRight();
    void theGermanTitleBarOfADemoStationFitsTheScreenAndCutsNoButton();
    void inArabicTheSignedOutTitleStandsAtTheRight();
    void helpShowsTheGuideInTheStationsLanguage();
    void everyTranslatedGuideHasTheEnglishSectionsPicturesAndCommands();
    void theGuidesSpeakToTheClinicNotToDevelopers();
};

void MainWindowTest::opensOnThePatientsPage() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QCOMPARE(window.currentPage(), MainWindow::Page::Patients);
    auto* pages = window.findChild<QStackedWidget*>(QStringLiteral("pages"));
    QVERIFY(pages);
    QCOMPARE(pages->currentWidget()->objectName(), QStringLiteral("page.patients"));
}

void MainWindowTest::clickingEachNavigationEntryShowsItsPage() {
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* pages = window.findChild<QStackedWidget*>(QStringLiteral("pages"));
    QVERIFY(pages);
    QSignalSpy changed(&window, &MainWindow::pageChanged);
    const QStringList order = {QStringLiteral("session"),  QStringLiteral("records"),
                               QStringLiteral("clinical"), QStringLiteral("reports"),
                               QStringLiteral("settings"), QStringLiteral("patients")};
    const QList<MainWindow::Page> expected = {
        MainWindow::Page::Session, MainWindow::Page::Records,  MainWindow::Page::Clinical,
        MainWindow::Page::Reports, MainWindow::Page::Settings, MainWindow::Page::Patients};
    for (int i = 0; i < order.size(); ++i) {
        auto* button = window.findChild<QAbstractButton*>(QStringLiteral("nav.") + order[i]);
        QVERIFY2(button, qPrintable(order[i]));
        QTest::mouseClick(button, Qt::LeftButton);
        QTRY_COMPARE(pages->currentWidget()->objectName(), QStringLiteral("page.") + order[i]);
        QCOMPARE(window.currentPage(), expected[i]);
        QVERIFY(button->isChecked());
        QCOMPARE(changed.count(), i + 1);
        QCOMPARE(changed.last().at(0).value<MainWindow::Page>(), expected[i]);
    }
}

void MainWindowTest::navigationTargetsAreTouchSized() {
    MainWindow window;
    window.resize(1024, 600);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const auto buttons = window.findChildren<QAbstractButton*>();
    QVERIFY(buttons.size() >= MainWindow::kPageCount + 1);
    for (auto* button : buttons) {
        if (!button->isVisible()) {
            continue;
        }
        QVERIFY2(button->width() >= 44 && button->height() >= 44,
                 qPrintable(QStringLiteral("%1 is %2x%3")
                                .arg(button->objectName())
                                .arg(button->width())
                                .arg(button->height())));
    }
}

void MainWindowTest::aSessionHidesTheLockedTitleButtonsAndShowsStop() {
    MainWindow window;
    window.resize(1024, 600);
    window.setSignedIn(QStringLiteral("Tina Therapist"));
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const auto button = [&window](const char* name) {
        return window.findChild<QAbstractButton*>(QLatin1String(name));
    };
    QVERIFY(button("logoutButton") && button("helpButton") && button("aboutButton") &&
            button("main.stop"));
    QVERIFY(button("logoutButton")->isVisible());
    QVERIFY(button("helpButton")->isVisible());
    QVERIFY(button("aboutButton")->isVisible());
    QVERIFY(!button("main.stop")->isVisible());
    // While the hand may move: no greyed Log out or Help, no modal About over STOP.
    window.setSessionArmed(true);
    QVERIFY(!button("logoutButton")->isVisible());
    QVERIFY(!button("helpButton")->isVisible());
    QVERIFY(!button("aboutButton")->isVisible());
    QVERIFY(button("main.stop")->isVisible());
    QVERIFY(button("main.stop")->height() >= 64);
    window.setSessionArmed(false);
    QVERIFY(button("logoutButton")->isVisible());
    QVERIFY(button("helpButton")->isVisible());
    QVERIFY(button("aboutButton")->isVisible());
    QVERIFY(!button("main.stop")->isVisible());
    // Signed out, Log out stays hidden when the session ends.
    window.setSessionArmed(true);
    window.setSignedOut();
    window.setSessionArmed(false);
    QVERIFY(!button("logoutButton")->isVisible());
}

void MainWindowTest::aboutNamesVersionLicenceAndDataSets() {
    const QString html = neurohand::ui::AboutDialog::aboutHtml();
    QVERIFY(html.contains(QString::fromLatin1(neurohand::versionString().data())));
    QVERIFY(html.contains(QStringLiteral("GPL-3.0-or-later")));
    QVERIFY(html.contains(QStringLiteral("QCustomPlot")));
    QVERIFY(html.contains(QStringLiteral("Schalk")));
    QVERIFY(html.contains(QStringLiteral("PhysioNet")));
}

void MainWindowTest::inArabicTheAboutCitationsReadLeftToRight() {
    // An outside audit read the Arabic licence and citations in mixed order: English names,
    // parentheses and years inside right-to-left paragraphs. They are blocks of their own,
    // left to right, between the Arabic sentences.
    QTranslator arabic;
    QVERIFY(arabic.load(QStringLiteral("neurohand_ar"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&arabic);
    const auto back = qScopeGuard([&arabic] { QCoreApplication::removeTranslator(&arabic); });
    const QString html = neurohand::ui::AboutDialog::aboutHtml();
    QTextDocument document;
    document.setHtml(html);
    QStringList found;
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        const QString text = block.text();
        for (const QString& english :
             {QStringLiteral("GPL-3.0-or-later"), QStringLiteral("QCustomPlot"),
              QStringLiteral("Schalk"), QStringLiteral("Luciw")}) {
            if (text.contains(english)) {
                QVERIFY2(block.blockFormat().layoutDirection() == Qt::LeftToRight,
                         qPrintable(text));
                // An English block holds no Arabic sentence.
                QVERIFY2(
                    !text.contains(QRegularExpression(QStringLiteral("[\\x{0600}-\\x{06FF}]"))),
                    qPrintable(text));
                found << english;
            }
        }
    }
    QCOMPARE(found.size(), 4);
    // An Arabic sentence that begins with the program's name still reads right to left.
    for (QTextBlock block = document.begin(); block.isValid(); block = block.next()) {
        if (block.text().contains(QStringLiteral("برنامج حر"))) {
            QCOMPARE(block.blockFormat().layoutDirection(), Qt::RightToLeft);
        }
    }
    QVERIFY(html.contains(QString::fromLatin1(neurohand::versionString().data())));
    QVERIFY(html.contains(QStringLiteral("مجموعات البيانات")));
}

void MainWindowTest::inArabicTheSignedOutTitleStandsAtTheRight() {
    // Signed out the title is "NeuroHand" alone: a label aligns by its text's direction, so in
    // the mirrored title bar it stood at the left, beside Help and "?" (the first run).
    QGuiApplication::setLayoutDirection(Qt::RightToLeft);
    const auto back = qScopeGuard([] { QGuiApplication::setLayoutDirection(Qt::LeftToRight); });
    MainWindow window;
    window.resize(1024, 600);
    window.setSignedOut();
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    auto* title = window.findChild<QLabel*>(QStringLiteral("title"));
    QVERIFY(title != nullptr);
    QCOMPARE(title->text(), QStringLiteral("NeuroHand"));
    // Where its white letters are drawn on the blue bar: within the right end of the label.
    const QRect at(title->mapTo(&window, QPoint(0, 0)), title->size());
    const QImage image = window.grab(at).toImage();
    int left = image.width();
    int right = -1;
    for (int y = 0; y < image.height(); ++y) {
        for (int x = 0; x < image.width(); ++x) {
            if (qGray(image.pixel(x, y)) > 200) {
                left = std::min(left, x);
                right = std::max(right, x);
            }
        }
    }
    QVERIFY2(right >= 0, "no text drawn");
    const int textWidth = title->fontMetrics().horizontalAdvance(title->text());
    QVERIFY2(right >= image.width() - 24 && left > image.width() / 2,
             qPrintable(QStringLiteral("text drawn at %1..%2 of %3 px (%4 px wide)")
                            .arg(left)
                            .arg(right)
                            .arg(image.width())
                            .arg(textWidth)));
}

void MainWindowTest::theGermanTitleBarOfADemoStationFitsTheScreenAndCutsNoButton() {
    // An outside audit measured the German demo window 1026 px wide on Records and Settings,
    // with "Abmelden" cut: the title, the demo badge, the name and the buttons on one line.
    QTranslator german;
    QVERIFY(german.load(QStringLiteral("neurohand_de"), QStringLiteral(":/i18n")));
    QCoreApplication::installTranslator(&german);
    QCoreApplication::instance()->setProperty("neurohandDemo", true);
    // The demo's own name, and a long one that leaves the title less room.
    for (const QString& name :
         {QStringLiteral("Demo therapist"), QStringLiteral("Dr. Maximiliane Musterfrau-Schmidt")}) {
        MainWindow window;
        window.resize(1024, 600);
        window.setSignedIn(name);
        window.showPage(MainWindow::Page::Records);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QCOMPARE(window.width(), 1024);
        QVERIFY2(window.minimumSizeHint().width() <= 1024,
                 qPrintable(QString::number(window.minimumSizeHint().width())));
        auto* badge = window.findChild<QLabel*>(QStringLiteral("demoBadge"));
        QVERIFY(badge && badge->isVisible());
        QVERIFY(badge->text().startsWith(QStringLiteral("DEMO: simuliertes")));
        for (const char* button : {"logoutButton", "helpButton", "aboutButton"}) {
            auto* b = window.findChild<QToolButton*>(QLatin1String(button));
            QVERIFY2(b && b->isVisible(), button);
            const double word = QFontMetricsF(b->font()).horizontalAdvance(b->text());
            QVERIFY2(b->width() >= word + 8, qPrintable(QStringLiteral("%1 '%2' is %3 px for a "
                                                                       "%4-px word")
                                                            .arg(QLatin1String(button), b->text())
                                                            .arg(b->width())
                                                            .arg(word)));
            QVERIFY2(b->mapTo(&window, QPoint(b->width(), 0)).x() <= 1024, button);
        }
        // The title gives way: smaller first, cut short only at its smallest font, never
        // over the badge.
        auto* title = window.findChild<QLabel*>(QStringLiteral("title"));
        QVERIFY(title);
        QVERIFY(title->geometry().right() < badge->geometry().left());
        const QString whole = QStringLiteral("NeuroHand — Aufzeichnungen");
        const double points = title->font().pointSizeF();
        QVERIFY2(points >= 12.0 && points <= 16.0, qPrintable(QString::number(points)));
        QVERIFY(QFontMetricsF(title->font()).horizontalAdvance(title->text()) <=
                title->contentsRect().width());
        if (title->text() != whole) {
            QVERIFY2(title->text().startsWith(QStringLiteral("NeuroHand")) &&
                         title->text().endsWith(QChar(0x2026)),
                     qPrintable(title->text()));
            QCOMPARE(points, 12.0);
        } else if (points < 16.0) {
            // Shrunk no further than it had to be.
            QFont larger = title->font();
            larger.setPointSizeF(points + 0.5);
            QVERIFY(QFontMetricsF(larger).horizontalAdvance(whole) > title->contentsRect().width());
        }
        if (name.startsWith(QStringLiteral("Dr."))) {
            QVERIFY2(points < 16.0, "the long name leaves the whole title no room at 16 pt");
            // In English the shorter title shows in a larger font.
            QCoreApplication::removeTranslator(&german);
            QTRY_VERIFY(title->text().startsWith(QStringLiteral("NeuroHand — Rec")));
            QVERIFY(title->font().pointSizeF() > points);
        }
    }
    QCoreApplication::instance()->setProperty("neurohandDemo", false);
}

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QApplication app(argc, argv);
    neurohand::ui::useTouchFont(); // the program's font: the pages measured as they are seen
    MainWindowTest test;
    return QTest::qExec(&test, argc, argv);
}

namespace {

const QString kEnglishGuide = QStringLiteral(NEUROHAND_SOURCE_DIR "/docs/user-guide.md");

struct GuideShown {
    QString file;
    QString text;
    int sideways = -1; ///< how far the guide scrolls sideways (px)
    Qt::LayoutDirection title = Qt::LayoutDirectionAuto; ///< of its first paragraph
};

/// The guide that the Help dialog shows, read while it is open.
GuideShown guideShownBy(MainWindow& window, const QString& screenshot) {
    GuideShown shown;
    QTimer::singleShot(0, &window, [&] {
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("helpDialog"));
        if (dialog == nullptr) {
            return;
        }
        if (auto* guide = dialog->findChild<QTextBrowser*>(QStringLiteral("guide"))) {
            shown = {guide->property("guideFile").toString(), guide->toPlainText(),
                     guide->horizontalScrollBar()->maximum(),
                     guide->document()->firstBlock().blockFormat().layoutDirection()};
            // Half-way down, where the pictures are.
            guide->verticalScrollBar()->setValue(guide->verticalScrollBar()->maximum() / 4);
        }
        neurohand::test::keepScreenshot(dialog->grab().toImage(), screenshot);
        dialog->accept();
    });
    window.showHelp();
    return shown;
}

QString readAll(const QString& path) {
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? QString::fromUtf8(file.readAll()) : QString();
}

} // namespace

void MainWindowTest::helpShowsTheGuideInTheStationsLanguage() {
    const QLocale before;
    const auto restore = qScopeGuard([&] { QLocale::setDefault(before); });
    const auto direction =
        qScopeGuard([] { QGuiApplication::setLayoutDirection(Qt::LeftToRight); });
    MainWindow window;
    window.resize(1024, 600);
    window.setHelpFile(kEnglishGuide);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    const struct {
        QLocale locale;
        QString file;
        QString title;
    } cases[] = {
        {QLocale(QLocale::German, QLocale::Germany), QStringLiteral("user-guide.de.md"),
         QStringLiteral("NeuroHand: Handbuch für Therapeuten")},
        {QLocale(QLocale::Arabic, QLocale::Egypt), QStringLiteral("user-guide.ar.md"),
         QStringLiteral("NeuroHand: دليل المعالج")},
        {QLocale(QLocale::English, QLocale::UnitedKingdom), QStringLiteral("user-guide.md"),
         QStringLiteral("NeuroHand: the therapist's guide")},
    };
    for (const auto& c : cases) {
        QLocale::setDefault(c.locale);
        QGuiApplication::setLayoutDirection(c.locale.textDirection());
        const auto [file, text, sideways, title] =
            guideShownBy(window, QStringLiteral("help_") + c.locale.name());
        // In Arabic the title reads right to left though it begins with "NeuroHand".
        if (c.locale.textDirection() == Qt::RightToLeft) {
            QCOMPARE(title, Qt::RightToLeft);
        }
        QVERIFY2(file.endsWith(QLatin1Char('/') + c.file), qPrintable(file));
        QVERIFY2(text.startsWith(c.title), qPrintable(text.left(80)));
        // The screenshots in it are scaled to the page: nothing needs sideways scrolling.
        QCOMPARE(sideways, 0);
    }
    // A language without a translated guide shows the English one, not an error.
    QCOMPARE(MainWindow::guideIn(kEnglishGuide, QStringLiteral("fr")), kEnglishGuide);
    QCOMPARE(MainWindow::guideIn(QString(), QStringLiteral("de")), QString());
}

void MainWindowTest::everyTranslatedGuideHasTheEnglishSectionsPicturesAndCommands() {
    // A translation that lost a section, a picture or a command line would send a German or
    // Arabic therapist to a place that is not there.
    const auto shapeOf = [](const QString& text) {
        QStringList headings;
        static const QRegularExpression heading(QStringLiteral("^(#+)\\s+(\\d*)"),
                                                QRegularExpression::MultilineOption);
        for (auto it = heading.globalMatch(text); it.hasNext();) {
            const auto m = it.next();
            headings << m.captured(1) + m.captured(2);
        }
        // The same picture in the guide's language counts as the same picture (images/ar_10_…
        // for images/en_10_…); every one must exist.
        QStringList pictures;
        static const QRegularExpression picture(
            QStringLiteral("\\]\\(images/(?:[a-z]{2}_)?([^)]+)\\)"));
        for (auto it = picture.globalMatch(text); it.hasNext();) {
            const auto m = it.next();
            pictures << m.captured(1);
            const QString file = QStringLiteral(NEUROHAND_SOURCE_DIR "/docs/") +
                                 m.captured(0).mid(2, m.captured(0).size() - 3);
            if (!QFileInfo::exists(file)) {
                pictures << QStringLiteral("missing: ") + file;
            }
        }
        QStringList code;
        static const QRegularExpression span(QStringLiteral("`([^`]+)`"));
        for (auto it = span.globalMatch(text); it.hasNext();) {
            code << it.next().captured(1);
        }
        return std::tuple{headings, pictures, code};
    };
    const auto [headings, pictures, code] = shapeOf(readAll(kEnglishGuide));
    QVERIFY(headings.size() > 10);
    QVERIFY(pictures.size() > 5);
    for (const QString& language : {QStringLiteral("de"), QStringLiteral("ar")}) {
        const QString path = MainWindow::guideIn(kEnglishGuide, language);
        QVERIFY2(path.endsWith(QStringLiteral(".%1.md").arg(language)), qPrintable(path));
        const QString text = readAll(path);
        const auto [theirHeadings, theirPictures, theirCode] = shapeOf(text);
        QCOMPARE(theirHeadings, headings);
        QCOMPARE(theirPictures, pictures);
        for (const QString& c : code) {
            QVERIFY2(theirCode.contains(c), qPrintable(language + QStringLiteral(": `") + c +
                                                       QStringLiteral("` is missing")));
        }
        // It says which text is authoritative.
        QVERIFY2(text.contains(QStringLiteral("docs/user-guide.md")), qPrintable(language));
    }
}

void MainWindowTest::theGuidesSpeakToTheClinicNotToDevelopers() {
    // Help shows these to therapists: a source file, a build folder or a test's environment
    // variable means nothing to them (how the pictures are taken is in README.md).
    static const QRegularExpression developerText(
        QStringLiteral("[A-Za-z_/]+\\.(?:cpp|h|hpp)\\b|\\bbuild/|NEUROHAND_[A-Z_]+"));
    for (const QString& language : {QString(), QStringLiteral("de"), QStringLiteral("ar")}) {
        const QString path =
            language.isEmpty() ? kEnglishGuide : MainWindow::guideIn(kEnglishGuide, language);
        const auto found = developerText.match(readAll(path));
        QVERIFY2(!found.hasMatch(), qPrintable(path + QStringLiteral(": ") + found.captured(0)));
    }
}

#include "main_window_test.moc"
