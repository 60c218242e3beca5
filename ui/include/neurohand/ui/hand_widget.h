// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QElapsedTimer>
#include <QPixmap>
#include <QTimer>
#include <QWidget>

#include <array>

namespace neurohand::ui {

/// The virtual hand: a dorsal view of the hand that wears the exoskeleton (right by default,
/// mirrored for a left hand) whose five fingers flex from the exoskeleton's finger angles (0° =
/// open, `maxAngleDeg` = closed), animated smoothly towards the latest angles. Drawn with QPainter;
/// purely a view.
class HandWidget : public QWidget {
    Q_OBJECT
public:
    static constexpr int kFingers = 5; ///< thumb, index, middle, ring, little

    /// Which hand is drawn: the patient's treated hand.
    enum class Side { Right, Left };

    explicit HandWidget(QWidget* parent = nullptr);

    /// New target angles in degrees (thumb first); values are clamped to [0, maxAngleDeg].
    void setFingerAngles(const std::array<double, kFingers>& degrees);
    /// Angle that draws as a fully closed finger (the exoskeleton's range; default 120°).
    void setMaxAngle(double degrees);
    /// Draws a right or a left hand (the left is the right one mirrored: thumb on the right
    /// when seen from the back). Independent of the layout direction.
    void setSide(Side side);
    [[nodiscard]] Side side() const { return m_side; }
    /// Shows an overlay word (e.g. "STOP", "Relaxed") across the hand; empty hides it.
    void setOverlayText(const QString& text);
    [[nodiscard]] const QString& overlayText() const { return m_overlay; }

    /// The angles currently drawn (they approach the targets over ~0.3 s).
    [[nodiscard]] std::array<double, kFingers> displayedAngles() const { return m_shown; }
    /// Mean closure 0..1 of what is drawn.
    [[nodiscard]] double displayedClosure() const;

    [[nodiscard]] QSize sizeHint() const override { return {320, 360}; }

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void changeEvent(QEvent* event) override;

private:
    void step();
    /// The parts that never move (background, forearm, palm; the actuator housing over the
    /// fingers' bases) drawn once per size, side and palette into m_under / m_over.
    void prepareArtwork();

    std::array<double, kFingers> m_target{};
    std::array<double, kFingers> m_shown{};
    double m_maxAngleDeg = 120.0;
    Side m_side = Side::Right;
    QString m_overlay;
    QTimer m_animation;
    QElapsedTimer m_frameClock; // time since the last frame: the easing follows real time
    QPixmap m_under;            ///< background, forearm and palm; null = to be drawn again
    QPixmap m_over;             ///< the actuator housing (transparent around it)
};

} // namespace neurohand::ui
