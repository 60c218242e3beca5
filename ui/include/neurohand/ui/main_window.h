// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QMainWindow>

#include <array>
#include <optional>

class QButtonGroup;
class QLabel;
class QStackedWidget;

namespace neurohand::ui {

class SettingsPage;

/// The application shell for the 1024×600 touchscreen: a navigation rail on the leading edge
/// (Patients, Session, Records, Reports, Settings), the page area, and a title bar with the
/// About button. Holds no business logic.
class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    enum class Page { Patients = 0, Session, Records, Reports, Settings };
    static constexpr int kPageCount = 5;

    explicit MainWindow(QWidget* parent = nullptr);

    /// The page whose key ("patients", "session", "records", "reports", "settings") is `key`.
    [[nodiscard]] static std::optional<Page> pageFromKey(const QString& key);

    /// The page now shown.
    [[nodiscard]] Page currentPage() const;

    /// Replaces the content of `page` with `content` (the window takes ownership); the
    /// composition root uses it to put the live session view in place.
    void setPageContent(Page page, QWidget* content);

public Q_SLOTS:
    void showPage(neurohand::ui::MainWindow::Page page);
    void showAbout();

Q_SIGNALS:
    void pageChanged(neurohand::ui::MainWindow::Page page);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    QWidget* makePlaceholderPage(const QString& objectName);

    QStackedWidget* m_pages = nullptr;
    QButtonGroup* m_navigation = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_demoBadge = nullptr;
    std::array<QLabel*, kPageCount> m_pageHints{};
};

} // namespace neurohand::ui
