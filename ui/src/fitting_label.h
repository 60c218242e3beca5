// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QLabel>
#include <QString>

namespace neurohand::ui {

/// A one-line label that never makes its layout wider than the screen: it gives way to its
/// neighbours (its width policy is Ignored), shows its whole text where it fits, in a smaller
/// font down to `minimumPointSize` where it does not, and elides the end below that. text()
/// is what is shown; fullText() what was set. It stands at the leading edge of its layout
/// direction whatever its text: a QLabel aligns by its text's direction, so a Latin-only
/// title ("NeuroHand") stood at the left of a right-to-left title bar.
class FittingLabel final : public QLabel {
public:
    explicit FittingLabel(QWidget* parent, double minimumPointSize);

    void setFullText(const QString& text);
    [[nodiscard]] const QString& fullText() const noexcept { return m_fullText; }
    /// The font to show the whole text in (its point size is the largest one used).
    void setFittingFont(const QFont& font);

protected:
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void fit();
    void alignToLayoutDirection();

    QString m_fullText;
    QFont m_font;
    double m_minimumPointSize;
};

} // namespace neurohand::ui
