// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/ui/hand_widget.h>

#include <QEvent>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace neurohand::ui {

namespace {

constexpr int kFrameMs = 33;
constexpr double kTimeConstantSec = 0.09; // ~0.3 s to settle

struct FingerGeometry {
    double baseX;    // knuckle position across the palm, fraction of palm width
    double baseY;    // knuckle height, fraction of palm height from its top
    double angleDeg; // direction the finger points when open (0 = straight up)
    double length;   // total length, fraction of palm height
    double width;    // fraction of palm width
    int segments;
};

// Dorsal view of a right hand: the thumb on the left.
constexpr FingerGeometry kGeometry[HandWidget::kFingers] = {
    {0.02, 0.62, -48.0, 0.70, 0.24, 2}, // thumb
    {0.16, 0.02, -8.0, 0.95, 0.21, 3},  // index
    {0.40, -0.02, -1.0, 1.05, 0.22, 3}, // middle
    {0.63, 0.02, 5.0, 0.97, 0.21, 3},   // ring
    {0.85, 0.10, 12.0, 0.76, 0.19, 3},  // little
};

} // namespace

HandWidget::HandWidget(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("handWidget"));
    setMinimumSize(200, 220);
    m_animation.setInterval(kFrameMs);
    connect(&m_animation, &QTimer::timeout, this, &HandWidget::step);
}

void HandWidget::setFingerAngles(const std::array<double, kFingers>& degrees) {
    bool changed = false;
    for (int i = 0; i < kFingers; ++i) {
        const double v = degrees[static_cast<std::size_t>(i)];
        const double target = std::isfinite(v) ? std::clamp(v, 0.0, m_maxAngleDeg) : 0.0;
        changed = changed || target != m_target[static_cast<std::size_t>(i)];
        m_target[static_cast<std::size_t>(i)] = target;
    }
    // The same angles again (the hand's status arrives many times a second): nothing to draw.
    if (changed && !m_animation.isActive()) {
        m_frameClock.start();
        m_animation.start();
    }
}

void HandWidget::setMaxAngle(double degrees) {
    const double maxAngle = std::max(1.0, degrees);
    if (maxAngle != m_maxAngleDeg) {
        m_maxAngleDeg = maxAngle;
        update();
    }
}

void HandWidget::setOverlayText(const QString& text) {
    if (text != m_overlay) {
        m_overlay = text;
        update();
    }
}

double HandWidget::displayedClosure() const {
    double sum = 0.0;
    for (double a : m_shown) {
        sum += a / m_maxAngleDeg;
    }
    return sum / kFingers;
}

void HandWidget::step() {
    // Exponential easing over the time that really passed, so a late frame (busy GUI thread)
    // catches up instead of slowing the hand down; capped so a long stall does not jump.
    const double dtSec = std::clamp(static_cast<double>(m_frameClock.restart()) / 1000.0, 0.001,
                                    4.0 * kFrameMs / 1000.0);
    const double alpha = 1.0 - std::exp(-dtSec / kTimeConstantSec);
    bool settled = true;
    for (std::size_t i = 0; i < m_shown.size(); ++i) {
        const double diff = m_target[i] - m_shown[i];
        if (std::abs(diff) < 0.2) {
            m_shown[i] = m_target[i];
        } else {
            m_shown[i] += diff * alpha;
            settled = false;
        }
    }
    if (settled) {
        m_animation.stop();
    }
    update();
}

void HandWidget::setSide(Side side) {
    if (side != m_side) {
        m_side = side;
        m_under = QPixmap();
        update();
    }
}

void HandWidget::resizeEvent(QResizeEvent* event) {
    m_under = QPixmap();
    QWidget::resizeEvent(event);
}

void HandWidget::changeEvent(QEvent* event) {
    if (event->type() == QEvent::PaletteChange || event->type() == QEvent::StyleChange) {
        m_under = QPixmap();
    }
    QWidget::changeEvent(event);
}

namespace {

struct HandGeometry {
    double side;
    double palmW;
    double palmH;
    QPointF palmTopLeft;
};

HandGeometry handGeometry(const QSize& size) {
    HandGeometry g{};
    g.side = std::min(size.width() / 1.45, size.height() / 2.05);
    g.palmW = g.side * 0.80;
    g.palmH = g.side * 0.78;
    g.palmTopLeft = QPointF(size.width() / 2.0 - g.palmW / 2.0 + g.side * 0.08,
                            size.height() - g.palmH - g.side * 0.36);
    return g;
}

const QColor kSkin(0xf1, 0xc2, 0x9b);
const QColor kSkinEdge(0xb5, 0x83, 0x5a);
const QColor kExo(0x5b, 0x6b, 0x7a);

/// The geometry below is a right hand; the left hand is its mirror image.
void mirrorForSide(QPainter& p, HandWidget::Side side, int width) {
    if (side == HandWidget::Side::Left) {
        p.translate(width, 0);
        p.scale(-1, 1);
    }
}

} // namespace

void HandWidget::prepareArtwork() {
    const qreal dpr = devicePixelRatioF();
    const QSize pixels(qMax(1, qRound(width() * dpr)), qMax(1, qRound(height() * dpr)));
    const HandGeometry g = handGeometry(size());
    m_under = QPixmap(pixels);
    m_under.setDevicePixelRatio(dpr);
    m_under.fill(palette().window().color());
    {
        QPainter p(&m_under);
        p.setRenderHint(QPainter::Antialiasing);
        mirrorForSide(p, m_side, width());
        // Forearm and palm.
        p.setPen(QPen(kSkinEdge, 2));
        p.setBrush(kSkin);
        p.drawRoundedRect(QRectF(g.palmTopLeft.x() + g.palmW * 0.15,
                                 g.palmTopLeft.y() + g.palmH * 0.8, g.palmW * 0.7, g.side * 0.5),
                          10, 10);
        p.drawRoundedRect(QRectF(g.palmTopLeft, QSizeF(g.palmW, g.palmH)), g.palmW * 0.18,
                          g.palmW * 0.18);
    }
    m_over = QPixmap(pixels);
    m_over.setDevicePixelRatio(dpr);
    m_over.fill(Qt::transparent);
    {
        QPainter p(&m_over);
        p.setRenderHint(QPainter::Antialiasing);
        mirrorForSide(p, m_side, width());
        // Actuator housing on the back of the hand.
        p.setPen(Qt::NoPen);
        p.setBrush(kExo);
        p.drawRoundedRect(QRectF(g.palmTopLeft.x() + g.palmW * 0.18,
                                 g.palmTopLeft.y() + g.palmH * 0.30, g.palmW * 0.64,
                                 g.palmH * 0.34),
                          8, 8);
    }
}

void HandWidget::paintEvent(QPaintEvent* /*event*/) {
    if (m_under.isNull() || !qFuzzyCompare(m_under.devicePixelRatio(), devicePixelRatioF())) {
        prepareArtwork();
    }
    QPainter p(this);
    p.drawPixmap(0, 0, m_under);
    p.setRenderHint(QPainter::Antialiasing);
    mirrorForSide(p, m_side, width());

    const HandGeometry geometry = handGeometry(size());
    const double side = geometry.side;
    const double palmW = geometry.palmW;
    const double palmH = geometry.palmH;
    const QPointF palmTopLeft = geometry.palmTopLeft;
    const QColor& skin = kSkin;
    const QColor& skinEdge = kSkinEdge;
    const QColor& exo = kExo;

    // Fingers: each joint flexes by an equal share of the finger angle; seen from the back of the
    // hand, a flexed phalanx is foreshortened by the cosine of its accumulated flexion.
    for (int f = 0; f < kFingers; ++f) {
        const auto& g = kGeometry[f];
        const double closure = m_shown[static_cast<std::size_t>(f)] / m_maxAngleDeg;
        const double jointFlex = closure * (g.segments == 2 ? 80.0 : 95.0);
        const double direction = g.angleDeg * std::numbers::pi / 180.0;
        QPointF joint(palmTopLeft.x() + g.baseX * palmW + g.width * palmW / 2.0,
                      palmTopLeft.y() + g.baseY * palmH + palmW * 0.06);
        const double segmentLength = g.length * palmH / g.segments;
        const double fingerWidth = g.width * palmW;
        double accumulated = 0.0;
        for (int s = 0; s < g.segments; ++s) {
            accumulated += jointFlex * std::numbers::pi / 180.0;
            const double projected = segmentLength * std::cos(std::min(accumulated, 3.0));
            const QPointF end(joint.x() + std::sin(direction) * projected,
                              joint.y() - std::cos(direction) * projected);
            QPainterPath bone;
            bone.moveTo(joint);
            bone.lineTo(end);
            const double shade = 1.0 - 0.25 * std::min(1.0, accumulated / 2.5);
            p.setPen(QPen(skinEdge, fingerWidth + 3, Qt::SolidLine, Qt::RoundCap));
            p.drawPath(bone);
            p.setPen(QPen(skin.darker(static_cast<int>(100 / shade)), fingerWidth, Qt::SolidLine,
                          Qt::RoundCap));
            p.drawPath(bone);
            joint = end;
        }
        // The exoskeleton's cable guide along the finger's back.
        p.setPen(QPen(exo, std::max(2.0, fingerWidth * 0.18), Qt::SolidLine, Qt::RoundCap));
        const QPointF knuckle(palmTopLeft.x() + g.baseX * palmW + g.width * palmW / 2.0,
                              palmTopLeft.y() + g.baseY * palmH + palmW * 0.06);
        p.drawLine(knuckle, joint);
    }

    p.resetTransform(); // the housing is drawn mirrored already
    p.drawPixmap(0, 0, m_over);

    if (!m_overlay.isEmpty()) {
        // The word reads the same over either hand (the transform is reset above).
        QFont font = p.font();
        font.setPointSizeF(std::max(14.0, side * 0.12));
        font.setBold(true);
        // A longer word ("Last known position", in any language) is made smaller to fit the
        // widget's width, and wraps only when it would have to become too small to read.
        font.setPointSizeF(fittedPointSize(font, m_overlay, width() * 0.94, 10.0));
        p.setFont(font);
        p.setPen(QColor(0xc6, 0x28, 0x28));
        p.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_overlay);
    }
}

} // namespace neurohand::ui
