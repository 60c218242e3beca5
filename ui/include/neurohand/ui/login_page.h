// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/db/accounts.h>
#include <neurohand/db/records.h>
#include <neurohand/engine/error.h>

#include <QWidget>

class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QStackedWidget;

namespace neurohand::db {
class DatabaseWorker;
}

namespace neurohand::ui {

/// The first screen: a therapist logs in with username and password. On the very first run
/// (no account in the database yet) it asks for the administrator account instead, creates it
/// and logs it in. Every check (hashing takes ~0.3 s) runs on the DatabaseWorker; the page
/// shows a busy state meanwhile and never blocks the GUI thread.
class LoginPage : public QWidget {
    Q_OBJECT
public:
    /// Which form the page shows.
    enum class Mode { Waiting, Login, FirstRun };

    explicit LoginPage(QWidget* parent = nullptr);

    /// The worker that runs AccountService; not owned, must outlive the page's requests.
    void setDatabase(db::DatabaseWorker* worker);
    /// Argon2id cost used for the administrator account and logins (tests pass minimal()).
    void setPasswordHashing(const db::PasswordHashing& hashing);
    /// Lock-out and password rules; the hashing part is kept from setPasswordHashing().
    void setAccountPolicy(const db::AccountPolicy& policy);

    [[nodiscard]] Mode mode() const noexcept { return m_mode; }
    /// True while a request runs on the worker.
    [[nodiscard]] bool isBusy() const noexcept { return m_busy; }

    /// Translated text for an AccountService error (wrong password, locked until, ...).
    [[nodiscard]] static QString messageFor(const Error& error);

public Q_SLOTS:
    /// Asks the worker whether the first administrator must be created, then shows that form
    /// or the login form. Clears the password fields.
    void refresh();
    /// Shows `text` where login errors go (e.g. why the last user was logged out).
    void showNotice(const QString& text);

Q_SIGNALS:
    /// First run only: the administrator account was created (emitted just before loggedIn),
    /// so that the composition root can continue with the station setup (FirstRunPage).
    void firstAdministratorCreated(const neurohand::db::Therapist& administrator);
    /// A login (or the first administrator's creation and login) succeeded.
    void loggedIn(const neurohand::db::Therapist& therapist);

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslate();
    void setMode(Mode mode);
    void setBusy(bool busy, const QString& text = {});
    void showError(const QString& text);
    void logIn();
    void createAdministrator();
    void recheckFirstRun();

    db::DatabaseWorker* m_worker = nullptr;
    db::AccountPolicy m_policy;
    Mode m_mode = Mode::Waiting;
    bool m_busy = false;

    QLabel* m_title = nullptr;
    QLabel* m_subtitle = nullptr;
    QStackedWidget* m_forms = nullptr;
    // Login form.
    QLabel* m_usernameLabel = nullptr;
    QLabel* m_passwordLabel = nullptr;
    QLineEdit* m_username = nullptr;
    QLineEdit* m_password = nullptr;
    QPushButton* m_login = nullptr;
    // First-run form.
    QLabel* m_adminIntro = nullptr;
    QLabel* m_adminUsernameLabel = nullptr;
    QLabel* m_adminDisplayNameLabel = nullptr;
    QLabel* m_adminPasswordLabel = nullptr;
    QLabel* m_adminRepeatLabel = nullptr;
    QLineEdit* m_adminUsername = nullptr;
    QLineEdit* m_adminDisplayName = nullptr;
    QLineEdit* m_adminPassword = nullptr;
    QLineEdit* m_adminRepeat = nullptr;
    QPushButton* m_create = nullptr;
    // Both.
    QLabel* m_error = nullptr;
    QLabel* m_busyText = nullptr;
    QProgressBar* m_busyBar = nullptr;
    QPushButton* m_retry = nullptr;
};

} // namespace neurohand::ui
