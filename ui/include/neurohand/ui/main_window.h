// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>

#include <array>
#include <optional>

class QButtonGroup;
class QLabel;
class QPushButton;
class QStackedWidget;
class QToolButton;

namespace neurohand::ui {

class FittingLabel;
class SettingsPage;

/// The program's base font: the platform's, at least 12 pt (readable at arm's length on the
/// 7–10" touchscreen). The program sets it before any widget is made; layout tests set it too,
/// so that they measure the pages the therapist sees.
void useTouchFont();

/// The application shell for the 1024×600 touchscreen: a navigation rail on the leading edge
/// (Patients, Session, Records, Clinical, Reports, Settings), the page area, and a title bar with
/// the About button. Holds no business logic.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    enum class Page { Patients = 0, Session, Records, Clinical, Reports, Settings };
    static constexpr int kPageCount = 6;

    explicit MainWindow(QWidget* parent = nullptr);

    /// The page whose key ("patients", "session", "records", "clinical", "reports",
    /// "settings") is `key`.
    [[nodiscard]] static std::optional<Page> pageFromKey(const QString& key);

    /// The page now shown.
    [[nodiscard]] Page currentPage() const;

    /// Replaces the content of `page` with `content` (the window takes ownership); the
    /// composition root uses it to put the live session view in place.
    void setPageContent(Page page, QWidget* content);

    /// The login screen shown instead of the navigation and pages while nobody is logged in
    /// (the window takes ownership). Without one, the pages are shown directly.
    void setLoginContent(QWidget* login);
    /// Shows the pages with `userName` and a "Log out" button in the title bar.
    void setSignedIn(const QString& userName);
    /// Back to the login screen.
    void setSignedOut();
    [[nodiscard]] bool signedIn() const noexcept { return m_signedIn; }

    /// Kiosk mode: full screen without decorations; the window cannot be closed unless
    /// setExitAllowed(true) (an administrator is logged in), which also shows an Exit button.
    void setKiosk(bool kiosk);
    void setExitAllowed(bool allowed);
    /// While a session's hand is armed: only the Session page, no Log out or Help, and a STOP
    /// button (stopRequested) in the title bar on every page.
    void setSessionArmed(bool armed);
    [[nodiscard]] bool sessionArmed() const noexcept { return m_armed; }
    [[nodiscard]] bool kiosk() const noexcept { return m_kiosk; }

    /// The therapist's guide (Markdown, English) that the Help button shows; in German or
    /// Arabic the translation beside it (guideIn) when there is one.
    void setHelpFile(const QString& path);
    /// The guide in `language` ("de", "ar"): user-guide.de.md beside user-guide.md when that
    /// file exists, else `englishGuide` itself.
    [[nodiscard]] static QString guideIn(const QString& englishGuide, const QString& language);

public Q_SLOTS:
    void showPage(neurohand::ui::MainWindow::Page page);
    void showAbout();
    void showHelp();

Q_SIGNALS:
    void pageChanged(neurohand::ui::MainWindow::Page page);
    void logoutRequested();
    /// The title bar's STOP (shown while a session's hand is armed).
    void stopRequested();

protected:
    void changeEvent(QEvent* event) override;
    void closeEvent(QCloseEvent* event) override;

private:
    void retranslate();
    QWidget* makePlaceholderPage(const QString& objectName);

    QStackedWidget* m_shell = nullptr; ///< 0: login, 1: navigation + pages
    QWidget* m_loginHolder = nullptr;
    QStackedWidget* m_pages = nullptr;
    QLabel* m_user = nullptr;
    QToolButton* m_logout = nullptr;
    QPushButton* m_stop = nullptr;
    bool m_armed = false;
    QToolButton* m_exit = nullptr;
    QToolButton* m_help = nullptr;
    QToolButton* m_about = nullptr;
    QString m_helpFile;
    bool m_signedIn = false;
    bool m_kiosk = false;
    bool m_exitAllowed = false;
    QButtonGroup* m_navigation = nullptr;
    FittingLabel* m_title = nullptr; ///< gives way first: the page heading says it again
    QLabel* m_demoBadge = nullptr;
    std::array<QLabel*, kPageCount> m_pageHints{};
};

} // namespace neurohand::ui
