// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/db/worker.h>
#include <neurohand/ui/login_page.h>

#include <QDateTime>
#include <QEvent>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpression>
#include <QStackedWidget>
#include <QVBoxLayout>

namespace neurohand::ui {

namespace {

constexpr int kFieldWidthPx = 360;

QLineEdit* makeField(QWidget* parent, const QString& objectName, bool secret) {
    auto* edit = new QLineEdit(parent);
    edit->setObjectName(objectName);
    edit->setMinimumHeight(kMinTouchPx);
    edit->setMinimumWidth(kFieldWidthPx);
    QFont font = edit->font();
    font.setPointSizeF(qMax(font.pointSizeF(), 13.0));
    edit->setFont(font);
    if (secret) {
        edit->setEchoMode(QLineEdit::Password);
        edit->setInputMethodHints(Qt::ImhHiddenText | Qt::ImhNoPredictiveText |
                                  Qt::ImhSensitiveData | Qt::ImhNoAutoUppercase);
    } else {
        edit->setInputMethodHints(Qt::ImhNoPredictiveText | Qt::ImhNoAutoUppercase);
    }
    return edit;
}

QLabel* makeLabel(QWidget* parent) {
    auto* label = new QLabel(parent);
    QFont font = label->font();
    font.setPointSizeF(13);
    label->setFont(font);
    return label;
}

QFormLayout* makeForm() {
    auto* form = new QFormLayout;
    form->setVerticalSpacing(10);
    form->setHorizontalSpacing(16);
    form->setFieldGrowthPolicy(QFormLayout::FieldsStayAtSizeHint);
    form->setLabelAlignment(Qt::AlignTrailing | Qt::AlignVCenter);
    return form;
}

/// "2026-12-14 21:03:00 UTC" in an AccountService message, shown in local time.
QString lockTime(const QString& detail) {
    static const QRegularExpression kTime(
        QStringLiteral("(\\d{4}-\\d{2}-\\d{2} \\d{2}:\\d{2}:\\d{2}) UTC"));
    const auto match = kTime.match(detail);
    if (!match.hasMatch()) {
        return {};
    }
    QDateTime utc = QDateTime::fromString(match.captured(1), QStringLiteral("yyyy-MM-dd HH:mm:ss"));
    utc.setTimeSpec(Qt::UTC);
    return QLocale().toString(utc.toLocalTime(), QLocale::ShortFormat);
}

} // namespace

LoginPage::LoginPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("loginPage"));
    m_policy.hashing = db::PasswordHashing::interactive();

    auto* outer = new QVBoxLayout(this);
    outer->setContentsMargins(24, 16, 24, 16);
    outer->setSpacing(8);
    outer->addStretch(1);

    m_title = new QLabel(this);
    m_title->setObjectName(QStringLiteral("login.title"));
    m_title->setAlignment(Qt::AlignCenter);
    QFont titleFont = m_title->font();
    titleFont.setPointSizeF(22);
    titleFont.setBold(true);
    m_title->setFont(titleFont);
    outer->addWidget(m_title);
    m_subtitle = new QLabel(this);
    m_subtitle->setObjectName(QStringLiteral("login.subtitle"));
    m_subtitle->setAlignment(Qt::AlignCenter);
    m_subtitle->setWordWrap(true);
    QFont subtitleFont = m_subtitle->font();
    subtitleFont.setPointSizeF(14);
    m_subtitle->setFont(subtitleFont);
    outer->addWidget(m_subtitle);
    // First run only: what the administrator is for (outside the stack so that it wraps).
    m_adminIntro = new QLabel(this);
    m_adminIntro->setObjectName(QStringLiteral("login.firstRunIntro"));
    m_adminIntro->setWordWrap(true);
    m_adminIntro->setAlignment(Qt::AlignCenter);
    QFont introFont = m_adminIntro->font();
    introFont.setPointSizeF(12);
    m_adminIntro->setFont(introFont);
    outer->addWidget(m_adminIntro);
    outer->addSpacing(8);

    m_forms = new QStackedWidget(this);
    m_forms->setObjectName(QStringLiteral("login.forms"));

    // Waiting: only the busy line (and "Try again" when the database could not be asked).
    auto* waiting = new QWidget(m_forms);
    waiting->setObjectName(QStringLiteral("login.waitingForm"));
    auto* waitingLayout = new QVBoxLayout(waiting);
    waitingLayout->setContentsMargins(0, 0, 0, 0);
    m_retry = new QPushButton(waiting);
    m_retry->setObjectName(QStringLiteral("login.retry"));
    makeTouchFriendly(m_retry);
    m_retry->setVisible(false);
    waitingLayout->addWidget(m_retry, 0, Qt::AlignHCenter);
    waitingLayout->addStretch(1);
    m_forms->addWidget(waiting);

    // Login form.
    auto* loginForm = new QWidget(m_forms);
    loginForm->setObjectName(QStringLiteral("login.loginForm"));
    auto* loginLayout = new QVBoxLayout(loginForm);
    loginLayout->setContentsMargins(0, 0, 0, 0);
    auto* loginFields = makeForm();
    m_username = makeField(loginForm, QStringLiteral("login.username"), false);
    m_password = makeField(loginForm, QStringLiteral("login.password"), true);
    m_usernameLabel = makeLabel(loginForm);
    m_passwordLabel = makeLabel(loginForm);
    loginFields->addRow(m_usernameLabel, m_username);
    loginFields->addRow(m_passwordLabel, m_password);
    auto* loginCentre = new QHBoxLayout;
    loginCentre->addStretch(1);
    loginCentre->addLayout(loginFields);
    loginCentre->addStretch(1);
    loginLayout->addLayout(loginCentre);
    m_login = new QPushButton(loginForm);
    m_login->setObjectName(QStringLiteral("login.submit"));
    makePrimaryAction(m_login);
    m_login->setMinimumWidth(220);
    m_login->setDefault(true);
    loginLayout->addSpacing(8);
    loginLayout->addWidget(m_login, 0, Qt::AlignHCenter);
    m_forms->addWidget(loginForm);

    // First run: the administrator account.
    auto* adminForm = new QWidget(m_forms);
    adminForm->setObjectName(QStringLiteral("login.firstRunForm"));
    auto* adminLayout = new QVBoxLayout(adminForm);
    adminLayout->setContentsMargins(0, 0, 0, 0);
    auto* adminFields = makeForm();
    adminFields->setVerticalSpacing(6);
    m_adminUsername = makeField(adminForm, QStringLiteral("firstRun.username"), false);
    m_adminDisplayName = makeField(adminForm, QStringLiteral("firstRun.displayName"), false);
    m_adminPassword = makeField(adminForm, QStringLiteral("firstRun.password"), true);
    m_adminRepeat = makeField(adminForm, QStringLiteral("firstRun.repeatPassword"), true);
    m_adminUsernameLabel = makeLabel(adminForm);
    m_adminDisplayNameLabel = makeLabel(adminForm);
    m_adminPasswordLabel = makeLabel(adminForm);
    m_adminRepeatLabel = makeLabel(adminForm);
    adminFields->addRow(m_adminUsernameLabel, m_adminUsername);
    adminFields->addRow(m_adminDisplayNameLabel, m_adminDisplayName);
    adminFields->addRow(m_adminPasswordLabel, m_adminPassword);
    adminFields->addRow(m_adminRepeatLabel, m_adminRepeat);
    auto* adminCentre = new QHBoxLayout;
    adminCentre->addStretch(1);
    adminCentre->addLayout(adminFields);
    adminCentre->addStretch(1);
    adminLayout->addLayout(adminCentre);
    m_create = new QPushButton(adminForm);
    m_create->setObjectName(QStringLiteral("firstRun.create"));
    makePrimaryAction(m_create);
    m_create->setMinimumWidth(220);
    adminLayout->addSpacing(4);
    adminLayout->addWidget(m_create, 0, Qt::AlignHCenter);
    m_forms->addWidget(adminForm);

    outer->addWidget(m_forms);

    m_error = new QLabel(this);
    m_error->setObjectName(QStringLiteral("login.error"));
    m_error->setAlignment(Qt::AlignCenter);
    m_error->setWordWrap(true);
    m_error->setStyleSheet(QStringLiteral("color: #b00020; font-weight: bold;"));
    QFont errorFont = m_error->font();
    errorFont.setPointSizeF(13);
    m_error->setFont(errorFont);
    outer->addWidget(m_error);

    auto* busyRow = new QHBoxLayout;
    busyRow->addStretch(1);
    m_busyBar = new QProgressBar(this);
    m_busyBar->setObjectName(QStringLiteral("login.busy"));
    m_busyBar->setRange(0, 0);
    m_busyBar->setTextVisible(false);
    m_busyBar->setFixedWidth(160);
    busyRow->addWidget(m_busyBar);
    m_busyText = new QLabel(this);
    m_busyText->setObjectName(QStringLiteral("login.busyText"));
    QFont busyFont = m_busyText->font();
    busyFont.setPointSizeF(12);
    m_busyText->setFont(busyFont);
    busyRow->addWidget(m_busyText);
    busyRow->addStretch(1);
    outer->addLayout(busyRow);
    outer->addStretch(2);

    connect(m_username, &QLineEdit::returnPressed, this, [this] {
        if (m_password->text().isEmpty()) {
            m_password->setFocus();
        } else {
            logIn();
        }
    });
    connect(m_password, &QLineEdit::returnPressed, this, &LoginPage::logIn);
    connect(m_login, &QPushButton::clicked, this, &LoginPage::logIn);
    connect(m_adminUsername, &QLineEdit::returnPressed, m_adminDisplayName,
            [this] { m_adminDisplayName->setFocus(); });
    connect(m_adminDisplayName, &QLineEdit::returnPressed, m_adminPassword,
            [this] { m_adminPassword->setFocus(); });
    connect(m_adminPassword, &QLineEdit::returnPressed, m_adminRepeat,
            [this] { m_adminRepeat->setFocus(); });
    connect(m_adminRepeat, &QLineEdit::returnPressed, this, &LoginPage::createAdministrator);
    connect(m_create, &QPushButton::clicked, this, &LoginPage::createAdministrator);
    connect(m_retry, &QPushButton::clicked, this, &LoginPage::refresh);

    retranslate();
    setMode(Mode::Waiting);
    setBusy(false);
}

void LoginPage::setDatabase(db::DatabaseWorker* worker) {
    m_worker = worker;
}

void LoginPage::setPasswordHashing(const db::PasswordHashing& hashing) {
    m_policy.hashing = hashing;
}

void LoginPage::setAccountPolicy(const db::AccountPolicy& policy) {
    const db::PasswordHashing hashing = m_policy.hashing;
    m_policy = policy;
    m_policy.hashing = hashing;
    retranslate(); // the minimum password length is part of a text
}

QString LoginPage::messageFor(const Error& error) {
    const QString detail = QString::fromStdString(error.detail);
    switch (error.code) {
    case ErrorCode::Safety:
        if (detail.contains(QLatin1String("deactivated"))) {
            return tr("This account is deactivated. Ask an administrator.");
        }
        if (detail.contains(QLatin1String("now locked"))) {
            return tr("Wrong username or password. After too many failed attempts the account "
                      "is locked until %1.")
                .arg(lockTime(detail));
        }
        if (detail.contains(QLatin1String("locked"))) {
            return tr("The account is locked after too many failed logins until %1.")
                .arg(lockTime(detail));
        }
        break;
    case ErrorCode::InvalidInput:
        if (detail.contains(QLatin1String("wrong username or password"))) {
            return tr("Wrong username or password.");
        }
        if (detail.contains(QLatin1String("field 'username'"))) {
            if (detail.contains(QLatin1String("already exists"))) {
                return tr("This username exists already.");
            }
            return tr("The username may hold only letters, digits, '.', '-' and '_' (at most 64).");
        }
        if (detail.contains(QLatin1String("field 'display_name'"))) {
            return tr("Enter the name to show (at most 200 characters).");
        }
        if (detail.contains(QLatin1String("must differ from the username"))) {
            return tr("The password must differ from the username.");
        }
        if (detail.contains(QLatin1String("field 'password'"))) {
            static const QRegularExpression kRange(QStringLiteral("(\\d+)\\.\\.(\\d+) characters"));
            const auto range = kRange.match(detail);
            if (range.hasMatch()) {
                return tr("The password must have %1 to %2 characters.")
                    .arg(QLocale().toString(range.captured(1).toInt()),
                         QLocale().toString(range.captured(2).toInt()));
            }
        }
        break;
    case ErrorCode::Database:
        return tr("The records database cannot be used: %1").arg(detail);
    default:
        break;
    }
    return detail;
}

void LoginPage::refresh() {
    m_password->clear();
    m_adminPassword->clear();
    m_adminRepeat->clear();
    m_error->clear();
    m_retry->setVisible(false);
    if (m_worker == nullptr) {
        setMode(Mode::Waiting);
        showError(tr("No records database is open."));
        return;
    }
    setMode(Mode::Waiting);
    setBusy(true, tr("Opening the records…"));
    const db::AccountPolicy policy = m_policy;
    m_worker->submit<bool>(
        [policy](const db::Connection& connection) {
            return db::AccountService(connection, policy).needsFirstAdministrator();
        },
        this,
        [this](Result<bool> needed) {
            setBusy(false);
            if (!needed) {
                showError(messageFor(needed.error()));
                m_retry->setVisible(true);
                return;
            }
            setMode(*needed ? Mode::FirstRun : Mode::Login);
        });
}

void LoginPage::logIn() {
    if (m_busy || m_mode != Mode::Login || m_worker == nullptr) {
        return;
    }
    const QString username = m_username->text().trimmed();
    const QString password = m_password->text();
    if (username.isEmpty() || password.isEmpty()) {
        showError(tr("Enter your username and password."));
        (username.isEmpty() ? m_username : m_password)->setFocus();
        return;
    }
    m_error->clear();
    setBusy(true, tr("Checking the password…"));
    const db::AccountPolicy policy = m_policy;
    m_worker->submit<db::Therapist>(
        [policy, username, password](const db::Connection& connection) {
            return db::AccountService(connection, policy).login(username, password);
        },
        this,
        [this](Result<db::Therapist> therapist) {
            setBusy(false);
            m_password->clear();
            if (!therapist) {
                showError(messageFor(therapist.error()));
                m_password->setFocus();
                return;
            }
            m_error->clear();
            Q_EMIT loggedIn(*therapist);
        });
}

void LoginPage::createAdministrator() {
    if (m_busy || m_mode != Mode::FirstRun || m_worker == nullptr) {
        return;
    }
    const QString username = m_adminUsername->text().trimmed();
    const QString displayName = m_adminDisplayName->text().trimmed();
    const QString password = m_adminPassword->text();
    if (username.isEmpty() || displayName.isEmpty()) {
        showError(tr("Enter a username and the name to show."));
        (username.isEmpty() ? m_adminUsername : m_adminDisplayName)->setFocus();
        return;
    }
    if (password.size() < m_policy.minPasswordLength) {
        showError(tr("The password must have at least %1 characters.")
                      .arg(QLocale().toString(m_policy.minPasswordLength)));
        m_adminPassword->setFocus();
        return;
    }
    if (password != m_adminRepeat->text()) {
        showError(tr("The two passwords differ. Type the same password twice."));
        m_adminRepeat->clear();
        m_adminRepeat->setFocus();
        return;
    }
    m_error->clear();
    setBusy(true, tr("Creating the administrator account…"));
    const db::AccountPolicy policy = m_policy;
    m_worker->submit<db::Therapist>(
        [policy, username, displayName, password](const db::Connection& connection) {
            db::AccountService accounts(connection, policy);
            auto created = accounts.createFirstAdministrator(username, displayName, password);
            if (!created) {
                return created;
            }
            // Log in through the service as well, so the audit log shows the first login.
            return accounts.login(username, password);
        },
        this,
        [this](Result<db::Therapist> therapist) {
            setBusy(false);
            if (!therapist) {
                showError(messageFor(therapist.error()));
                recheckFirstRun();
                return;
            }
            m_adminPassword->clear();
            m_adminRepeat->clear();
            m_error->clear();
            setMode(Mode::Login);
            m_username->setText(therapist->username);
            Q_EMIT firstAdministratorCreated(*therapist);
            Q_EMIT loggedIn(*therapist);
        });
}

void LoginPage::recheckFirstRun() {
    // Had the account been created before the failure (e.g. the login after it failed), the
    // first-run form would only be refused from now on: show the login form, keep the message.
    const db::AccountPolicy policy = m_policy;
    m_worker->submit<bool>(
        [policy](const db::Connection& connection) {
            return db::AccountService(connection, policy).needsFirstAdministrator();
        },
        this,
        [this](Result<bool> needed) {
            if (needed && !*needed && m_mode == Mode::FirstRun) {
                m_username->setText(m_adminUsername->text().trimmed());
                setMode(Mode::Login);
            }
        });
}

void LoginPage::setMode(Mode mode) {
    m_mode = mode;
    m_forms->setCurrentIndex(static_cast<int>(mode));
    // The stack is as tall as the shown form only, so the error line stays near the fields.
    for (int i = 0; i < m_forms->count(); ++i) {
        const auto policy =
            i == m_forms->currentIndex() ? QSizePolicy::Preferred : QSizePolicy::Ignored;
        m_forms->widget(i)->setSizePolicy(policy, policy);
    }
    m_forms->adjustSize();
    m_adminIntro->setVisible(mode == Mode::FirstRun);
    if (mode == Mode::Login) {
        (m_username->text().isEmpty() ? m_username : m_password)->setFocus();
    } else if (mode == Mode::FirstRun) {
        m_adminUsername->setFocus();
    }
    retranslate();
}

void LoginPage::setBusy(bool busy, const QString& text) {
    m_busy = busy;
    m_busyBar->setVisible(busy);
    m_busyText->setVisible(busy);
    m_busyText->setText(text);
    m_forms->setEnabled(!busy);
}

void LoginPage::showError(const QString& text) {
    m_error->setText(text);
}

void LoginPage::showNotice(const QString& text) {
    showError(text);
}

void LoginPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void LoginPage::retranslate() {
    m_title->setText(tr("NeuroHand"));
    switch (m_mode) {
    case Mode::Waiting:
    case Mode::Login:
        m_subtitle->setText(tr("Log in to start working"));
        break;
    case Mode::FirstRun:
        m_subtitle->setText(tr("Create the administrator account"));
        break;
    }
    m_usernameLabel->setText(tr("Username"));
    m_passwordLabel->setText(tr("Password"));
    m_login->setText(tr("Log in"));
    m_retry->setText(tr("Try again"));
    m_adminIntro->setText(
        tr("This is the first start of NeuroHand on this station. The administrator manages the "
           "therapists' accounts. Choose a password of at least %1 characters.")
            .arg(QLocale().toString(m_policy.minPasswordLength)));
    m_adminUsernameLabel->setText(tr("Username"));
    m_adminDisplayNameLabel->setText(tr("Name to show"));
    m_adminPasswordLabel->setText(tr("Password"));
    m_adminRepeatLabel->setText(tr("Repeat the password"));
    m_adminUsername->setPlaceholderText(tr("e.g. admin"));
    m_adminDisplayName->setPlaceholderText(tr("e.g. Dr. Jane Doe"));
    m_create->setText(tr("Create and log in"));
}

} // namespace neurohand::ui
