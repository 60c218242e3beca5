// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QFont>
#include <QObject>
#include <QString>
#include <QStringList>

#include <functional>
#include <optional>

class QAbstractButton;
class QPushButton;
class QTimer;
class QLocale;
class QComboBox;
class QLabel;
class QSpinBox;
class QTableView;
class QWidget;

namespace neurohand::ui {

/// Smallest edge of anything a finger must hit on the 1024×600 touchscreen, in pixels.
inline constexpr int kMinTouchPx = 48;

/// Height of a page's primary action (Log in, Start session, Save, Continue, Accept, STOP…) in
/// pixels: about 9.5 mm on the 7" 1024×600 panel, where kMinTouchPx is about 7 mm.
inline constexpr int kPrimaryActionPx = 64;

/// Smallest height of a table row a finger picks, in pixels.
inline constexpr int kTableRowPx = 48;

/// Gives a button at least the touch size and a readable font.
void makeTouchFriendly(QAbstractButton* button);

/// makeTouchFriendly(), at least kPrimaryActionPx high and in a 14 pt bold font: the action a
/// page is there for.
void makePrimaryAction(QAbstractButton* button);

/// Rows of `table` at least kTableRowPx high (default and smallest section size).
void makeTouchRows(QTableView* table);

/// `font` at `points` (and bold when asked).
[[nodiscard]] QFont withPointSize(QFont font, double points, bool bold = false);

/// Keeps `button` at least as wide as the widest of `words` (its own text when `words` is
/// empty) in its font, plus `padding` pixels: a translation longer than the English never cuts
/// the word. Call it again after the text or the language changes.
void keepWordWidth(QAbstractButton* button, int padding, const QStringList& words = {});

/// The point size at which `text` in `font` fits `room` pixels on one line: the font's own
/// size where it fits, smaller where it does not, never below `minimum` (below that, the
/// caller wraps the text instead).
[[nodiscard]] double fittedPointSize(const QFont& font, const QString& text, double room,
                                     double minimum);

/// A page heading: 18 pt bold, called `objectName`.
[[nodiscard]] QLabel* makeHeading(QWidget* parent, const QString& objectName);

/// A combo box a finger can open (at least kMinTouchPx high, 13 pt, room for 24 characters).
[[nodiscard]] QComboBox* makeTouchCombo(QWidget* parent, const QString& objectName);

/// An action that cannot be undone (End session) asks for a second tap: the first tap shows
/// `confirmText()` on red for four seconds, and a second tap within them calls `confirmed`;
/// otherwise the button shows `normalText()` again. showText() after a language change. A
/// child of the button (made with new; the button deletes it).
class TapAgain final : public QObject {
public:
    TapAgain(QPushButton* button, std::function<QString()> normalText,
             std::function<QString()> confirmText, std::function<void()> confirmed);
    /// The button's text for its state (the words of the current language).
    void showText();
    [[nodiscard]] bool waitingForTheSecondTap() const;

private:
    QPushButton* m_button;
    QTimer* m_window; ///< runs while the second tap is awaited
    std::function<QString()> m_normalText;
    std::function<QString()> m_confirmText;
};

/// A spin box without its small arrows, between "−" and "+" buttons a finger can hit
/// (kMinTouchPx square, repeating while held). `spin` is set to the box, called `objectName`,
/// `spinWidth` px wide; the buttons are `objectName` + ".minus" / ".plus". Returns the row that
/// holds the three (what a layout adds).
[[nodiscard]] QWidget* makeStepper(QWidget* parent, QSpinBox*& spin, const QString& objectName,
                                   int minimum, int maximum, int step = 1, int spinWidth = 72);

/// A 0–10 rating (fatigue, pain) as a stepper: "—" below 0 means not asked; the box is 36 px,
/// which holds "10" and "—" (four of these and their captions share the summary's row).
[[nodiscard]] QWidget* makeRatingStepper(QWidget* parent, QSpinBox*& spin,
                                         const QString& objectName);
/// The rating a makeRatingStepper box holds; nothing for "—".
[[nodiscard]] std::optional<int> ratingOf(const QSpinBox* spin);

/// `text` (a name, a code: what a user typed) wrapped in a first-strong isolate, so that it
/// reads in its own direction inside a sentence of either direction and takes no neighbour's
/// punctuation: in Arabic "Demo patient (simulated)" lost its closing parenthesis to the
/// sentence around it.
[[nodiscard]] QString isolated(const QString& text);

/// `text` wrapped in a left-to-right embedding, so that paths and port names stay readable
/// inside right-to-left layouts.
[[nodiscard]] QString leftToRight(const QString& text);

/// The default locale (the program's language) for plot tick labels, without group separators:
/// QCustomPlot keeps the locale it was created with unless told (Arabic-Indic digits in Arabic).
[[nodiscard]] QLocale plotLocale();

/// Opens Qt's own folder dialog (object name "folderPicker") over `parent`, sized for the
/// touchscreen and window-modal, and returns at once: the caller's event loop keeps running
/// (no nested exec(), so a kiosk's timers and the engine's queued signals are not held up).
/// `chosen` is called with the absolute folder path when the therapist confirms one; nothing
/// is called on Cancel. The dialog deletes itself when it closes.
void openFolderPicker(QWidget* parent, const QString& title, const QString& startFolder,
                      std::function<void(const QString&)> chosen);

} // namespace neurohand::ui
