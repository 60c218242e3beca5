// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <QAbstractButton>
#include <QChar>
#include <QComboBox>
#include <QFileDialog>
#include <QFontMetricsF>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLocale>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTimer>

#include <algorithm>
#include <cmath>

namespace neurohand::ui {

void makeTouchFriendly(QAbstractButton* button) {
    button->setMinimumSize(kMinTouchPx, kMinTouchPx);
    QFont font = button->font();
    font.setPointSizeF(qMax(font.pointSizeF(), 12.0));
    button->setFont(font);
}

void makePrimaryAction(QAbstractButton* button) {
    makeTouchFriendly(button);
    button->setMinimumHeight(kPrimaryActionPx);
    QFont font = button->font();
    font.setPointSizeF(qMax(font.pointSizeF(), 14.0));
    font.setBold(true);
    button->setFont(font);
}

void makeTouchRows(QTableView* table) {
    QHeaderView* rows = table->verticalHeader();
    rows->setMinimumSectionSize(kTableRowPx);
    rows->setDefaultSectionSize(std::max(kTableRowPx, rows->defaultSectionSize()));
}

QFont withPointSize(QFont font, double points, bool bold) {
    font.setPointSizeF(points);
    font.setBold(bold);
    return font;
}

QLabel* makeHeading(QWidget* parent, const QString& objectName) {
    auto* heading = new QLabel(parent);
    heading->setObjectName(objectName);
    heading->setFont(withPointSize(heading->font(), 18, true));
    return heading;
}

QComboBox* makeTouchCombo(QWidget* parent, const QString& objectName) {
    auto* combo = new QComboBox(parent);
    combo->setObjectName(objectName);
    combo->setMinimumHeight(kMinTouchPx);
    combo->setFont(withPointSize(combo->font(), 13));
    combo->setSizeAdjustPolicy(QComboBox::AdjustToMinimumContentsLengthWithIcon);
    combo->setMinimumContentsLength(24);
    return combo;
}

TapAgain::TapAgain(QPushButton* button, std::function<QString()> normalText,
                   std::function<QString()> confirmText, std::function<void()> confirmed)
    : QObject(button)
    , m_button(button)
    , m_window(new QTimer(this))
    , m_normalText(std::move(normalText))
    , m_confirmText(std::move(confirmText)) {
    m_window->setSingleShot(true);
    m_window->setInterval(4000);
    QObject::connect(m_window, &QTimer::timeout, this, [this] { showText(); });
    QObject::connect(button, &QPushButton::clicked, this, [this, confirmed = std::move(confirmed)] {
        if (m_window->isActive()) {
            m_window->stop();
            showText();
            confirmed();
            return;
        }
        m_window->start();
        showText();
    });
    showText();
}

void TapAgain::showText() {
    if (m_window->isActive()) {
        m_button->setText(m_confirmText());
        m_button->setStyleSheet(
            QStringLiteral("background: #b3261e; color: white; font-weight: bold;"));
    } else {
        m_button->setText(m_normalText());
        m_button->setStyleSheet({});
    }
}

bool TapAgain::waitingForTheSecondTap() const {
    return m_window->isActive();
}

QWidget* makeRatingStepper(QWidget* parent, QSpinBox*& spin, const QString& objectName) {
    QWidget* row = makeStepper(parent, spin, objectName, -1, 10, 1, 36);
    spin->setValue(-1);
    spin->setSpecialValueText(QStringLiteral("—"));
    return row;
}

std::optional<int> ratingOf(const QSpinBox* spin) {
    return spin->value() < 0 ? std::nullopt : std::optional<int>(spin->value());
}

QWidget* makeStepper(QWidget* parent, QSpinBox*& spin, const QString& objectName, int minimum,
                     int maximum, int step, int spinWidth) {
    auto* row = new QWidget(parent);
    auto* layout = new QHBoxLayout(row);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(4);
    auto* minus = new QPushButton(QStringLiteral("−"), row);
    minus->setObjectName(objectName + QStringLiteral(".minus"));
    auto* plus = new QPushButton(QStringLiteral("+"), row);
    plus->setObjectName(objectName + QStringLiteral(".plus"));
    spin = new QSpinBox(row);
    spin->setObjectName(objectName);
    spin->setRange(minimum, maximum);
    spin->setSingleStep(step);
    spin->setButtonSymbols(QAbstractSpinBox::NoButtons);
    spin->setAlignment(Qt::AlignCenter);
    spin->setMinimumHeight(kMinTouchPx);
    spin->setFixedWidth(spinWidth);
    spin->setFont(withPointSize(spin->font(), 14));
    for (QPushButton* button : {minus, plus}) {
        makeTouchFriendly(button);
        button->setFixedWidth(kMinTouchPx);
        button->setFont(withPointSize(button->font(), 16, true));
        button->setAutoRepeat(true);
    }
    // The buttons land on multiples of the step (a count of 1 goes up to 5, not 6), within
    // the range; a typed value in between steps to the next multiple.
    QSpinBox* target = spin;
    QObject::connect(minus, &QPushButton::clicked, target, [target] {
        const int by = std::max(1, target->singleStep());
        const int v = target->value();
        const int below = v % by == 0 ? v - by : v - ((v % by) + by) % by;
        target->setValue(std::max(target->minimum(), below));
    });
    QObject::connect(plus, &QPushButton::clicked, target, [target] {
        const int by = std::max(1, target->singleStep());
        const int v = target->value();
        const int above = v + by - ((v % by) + by) % by;
        target->setValue(std::min(target->maximum(), above));
    });
    layout->addWidget(minus);
    layout->addWidget(spin);
    layout->addWidget(plus);
    row->setSizePolicy(QSizePolicy::Fixed, QSizePolicy::Fixed); // extra room goes to captions
    return row;
}

void keepWordWidth(QAbstractButton* button, int padding, const QStringList& words) {
    const QFontMetricsF metrics(button->font());
    double widest = 0.0;
    for (const QString& word : words.isEmpty() ? QStringList{button->text()} : words) {
        widest = std::max(widest, metrics.horizontalAdvance(word));
    }
    button->setMinimumWidth(static_cast<int>(std::ceil(widest)) + padding);
}

double fittedPointSize(const QFont& font, const QString& text, double room, double minimum) {
    const double wide = QFontMetricsF(font).horizontalAdvance(text);
    const double size = font.pointSizeF();
    if (wide <= room || wide <= 0.0) {
        return size;
    }
    // Text does not scale exactly with the point size (hinting, rounding to pixels): the
    // proportional estimate is checked and stepped down until the text fits.
    QFont trial = font;
    double points = std::max(minimum, size * room / wide);
    for (;;) {
        trial.setPointSizeF(points);
        if (points <= minimum || QFontMetricsF(trial).horizontalAdvance(text) <= room) {
            return points;
        }
        points = std::max(minimum, points - 0.25);
    }
}

QString isolated(const QString& text) {
    return QChar(0x2068) + text + QChar(0x2069); // FSI … PDI
}

QString leftToRight(const QString& text) {
    return QChar(0x202A) + text + QChar(0x202C); // LRE … PDF
}

QLocale plotLocale() {
    QLocale locale;
    locale.setNumberOptions(QLocale::OmitGroupSeparator);
    return locale;
}

void openFolderPicker(QWidget* parent, const QString& title, const QString& startFolder,
                      std::function<void(const QString&)> chosen) {
    auto* dialog = new QFileDialog(parent, title, startFolder);
    dialog->setObjectName(QStringLiteral("folderPicker"));
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    // Qt's own dialog: the same on every station, and large enough to use with a finger.
    dialog->setOption(QFileDialog::DontUseNativeDialog);
    dialog->setOption(QFileDialog::ShowDirsOnly);
    dialog->setFileMode(QFileDialog::Directory);
    dialog->setFont(withPointSize(dialog->font(), 13));
    if (parent != nullptr) {
        dialog->resize(parent->window()->size() * 0.9);
    }
    QObject::connect(dialog, &QFileDialog::fileSelected, dialog,
                     [chosen = std::move(chosen)](const QString& folder) {
                         if (!folder.isEmpty()) {
                             chosen(folder);
                         }
                     });
    dialog->open();
}

} // namespace neurohand::ui
