// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/engine/calibration/erd.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/head_map_widget.h>

#include <QEvent>
#include <QFrame>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QLocale>
#include <QPainter>
#include <QPixmap>
#include <QPushButton>
#include <QVBoxLayout>

#include <algorithm>

namespace neurohand::ui {

using engine::ContactQuality;

namespace {

constexpr int kSwatchPx = 22;

// A small disc as drawn on the head map: filled with the quality colour, with the thick ring of a
// model electrode or the thin dashed ring of an unused one.
QPixmap swatch(const QColor& fill, bool modelRing, const QColor& outline) {
    QPixmap pixmap(kSwatchPx, kSwatchPx);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    if (modelRing) {
        p.setPen(QPen(outline, 3));
    } else {
        p.setPen(QPen(outline.lighter(180), 1, Qt::DashLine));
    }
    p.setBrush(fill);
    p.drawEllipse(QRectF(2, 2, kSwatchPx - 4, kSwatchPx - 4));
    return pixmap;
}

void setPointSize(QWidget* widget, double points, bool bold = false) {
    QFont font = widget->font();
    font.setPointSizeF(points);
    font.setBold(bold);
    widget->setFont(font);
}

QLabel* legendIcon(QWidget* parent, const QPixmap& pixmap) {
    auto* icon = new QLabel(parent);
    icon->setPixmap(pixmap);
    icon->setFixedSize(kSwatchPx, kSwatchPx);
    return icon;
}

QLabel* legendText(QWidget* parent, const QString& objectName) {
    auto* label = new QLabel(parent);
    label->setObjectName(objectName);
    setPointSize(label, 11);
    return label;
}

} // namespace

ElectrodeCheckPage::ElectrodeCheckPage(QWidget* parent)
    : QWidget(parent) {
    setObjectName(QStringLiteral("electrodeCheckPage"));
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(12, 12, 12, 12);
    layout->setSpacing(16);

    m_headMap = new HeadMapWidget(this);
    m_headMap->setMinimumSize(300, 320);
    layout->addWidget(m_headMap, 5);

    auto* side = new QVBoxLayout;
    side->setSpacing(8);
    m_heading = new QLabel(this);
    m_heading->setObjectName(QStringLiteral("electrodes.heading"));
    setPointSize(m_heading, 18, true);
    side->addWidget(m_heading);

    // Legend: the four colours in words, and what the rings mean.
    m_legendBox = new QWidget(this);
    m_legendBox->setObjectName(QStringLiteral("electrodes.legend"));
    auto* legend = new QGridLayout(m_legendBox);
    legend->setContentsMargins(0, 0, 0, 0);
    legend->setHorizontalSpacing(8);
    legend->setVerticalSpacing(4);
    const QColor outline = palette().windowText().color();
    struct Entry {
        ContactQuality quality;
        const char* name;
    };
    const Entry entries[] = {
        {ContactQuality::Good, "electrodes.legend.good"},
        {ContactQuality::Fair, "electrodes.legend.fair"},
        {ContactQuality::Bad, "electrodes.legend.bad"},
        {ContactQuality::None, "electrodes.legend.none"},
    };
    int row = 0;
    for (const auto& e : entries) {
        legend->addWidget(
            legendIcon(this, swatch(HeadMapWidget::colourFor(e.quality), true, outline)), row / 2,
            (row % 2) * 2);
        m_legend[static_cast<std::size_t>(row)] = legendText(this, QLatin1String(e.name));
        legend->addWidget(m_legend[static_cast<std::size_t>(row)], row / 2, (row % 2) * 2 + 1);
        ++row;
    }
    legend->addWidget(legendIcon(this, swatch(palette().base().color(), true, outline)), 2, 0);
    m_legendModel = legendText(this, QStringLiteral("electrodes.legend.model"));
    legend->addWidget(m_legendModel, 2, 1, 1, 3);
    legend->addWidget(legendIcon(this, swatch(palette().base().color(), false, outline)), 3, 0);
    m_legendUnused = legendText(this, QStringLiteral("electrodes.legend.unused"));
    legend->addWidget(m_legendUnused, 3, 1, 1, 3);
    // Each text column only as wide as its words, so that icon and word stay together in both
    // directions; the spare width goes to the empty last column.
    legend->setColumnStretch(4, 1);
    side->addWidget(m_legendBox);

    m_reference = new QLabel(this);
    m_reference->setObjectName(QStringLiteral("electrodes.reference"));
    m_reference->setWordWrap(true);
    setPointSize(m_reference, 12, true);
    side->addWidget(m_reference);

    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("electrodes.summary"));
    m_summary->setWordWrap(true);
    setPointSize(m_summary, 13, true);
    side->addWidget(m_summary);

    m_problems = new QListWidget(this);
    m_problems->setObjectName(QStringLiteral("electrodes.problems"));
    m_problems->setSelectionMode(QAbstractItemView::NoSelection);
    m_problems->setFocusPolicy(Qt::NoFocus);
    m_problems->setWordWrap(true);
    setPointSize(m_problems, 12);
    QSizePolicy keepPlace = m_problems->sizePolicy();
    keepPlace.setRetainSizeWhenHidden(true); // the page keeps its shape when all is well
    m_problems->setSizePolicy(keepPlace);
    side->addWidget(m_problems, 1);

    // The override panel: a required reason, then Confirm or Cancel.
    m_overridePanel = new QFrame(this);
    m_overridePanel->setObjectName(QStringLiteral("electrodes.overridePanel"));
    m_overridePanel->setFrameShape(QFrame::StyledPanel);
    m_overridePanel->setStyleSheet(QStringLiteral(
        "#electrodes\\.overridePanel { background: #fff4e0; border: 2px solid #f0b429;"
        " border-radius: 6px; }"));
    auto* panel = new QVBoxLayout(m_overridePanel);
    panel->setContentsMargins(8, 8, 8, 8);
    panel->setSpacing(6);
    m_prompt = new QLabel(m_overridePanel);
    m_prompt->setObjectName(QStringLiteral("electrodes.overridePrompt"));
    m_prompt->setWordWrap(true);
    panel->addWidget(m_prompt);
    m_reason = new QLineEdit(m_overridePanel);
    m_reason->setObjectName(QStringLiteral("electrodes.reason"));
    m_reason->setMinimumHeight(kMinTouchPx);
    setPointSize(m_reason, 12);
    panel->addWidget(m_reason);
    m_reasonError = new QLabel(m_overridePanel);
    m_reasonError->setObjectName(QStringLiteral("electrodes.reasonError"));
    m_reasonError->setStyleSheet(QStringLiteral("color: #b3261e;"));
    m_reasonError->setWordWrap(true);
    m_reasonError->hide();
    panel->addWidget(m_reasonError);
    auto* panelButtons = new QHBoxLayout;
    m_cancel = new QPushButton(m_overridePanel);
    m_cancel->setObjectName(QStringLiteral("electrodes.overrideCancel"));
    makeTouchFriendly(m_cancel);
    // Cancel only as wide as its word: the longer "Confirm and start" (in German too) keeps
    // the rest of the row at 854 px.
    panelButtons->addWidget(m_cancel, 0);
    m_confirm = new QPushButton(m_overridePanel);
    m_confirm->setObjectName(QStringLiteral("electrodes.overrideConfirm"));
    makeTouchFriendly(m_confirm);
    panelButtons->addWidget(m_confirm, 1);
    panel->addLayout(panelButtons);
    m_overridePanel->hide();
    side->addWidget(m_overridePanel);

    auto* buttons = new QHBoxLayout;
    m_back = new QPushButton(this);
    m_back->setObjectName(QStringLiteral("electrodes.back"));
    makeTouchFriendly(m_back);
    m_back->setMinimumHeight(kPrimaryActionPx); // level with the way forward
    // Back only as wide as its word: the two ways forward share the rest (their German words
    // are the longest).
    buttons->addWidget(m_back, 0);
    m_override = new QPushButton(this);
    m_override->setObjectName(QStringLiteral("electrodes.override"));
    makePrimaryAction(m_override);
    buttons->addWidget(m_override, 1);
    m_continue = new QPushButton(this);
    m_continue->setObjectName(QStringLiteral("electrodes.continue"));
    makePrimaryAction(m_continue);
    m_continue->setStyleSheet(
        QStringLiteral("QPushButton:enabled { background: #2e7d32; color: white; "
                       "border-radius: 6px; padding: 4px 12px; }"));
    buttons->addWidget(m_continue, 1);
    side->addLayout(buttons);
    layout->addLayout(side, 4);

    connect(m_back, &QPushButton::clicked, this, &ElectrodeCheckPage::backRequested);
    connect(m_continue, &QPushButton::clicked, this, [this] {
        if (badModelElectrodes().isEmpty()) {
            Q_EMIT proceed();
        }
    });
    connect(m_override, &QPushButton::clicked, this, &ElectrodeCheckPage::openOverride);
    connect(m_cancel, &QPushButton::clicked, this, &ElectrodeCheckPage::closeOverride);
    connect(m_confirm, &QPushButton::clicked, this, &ElectrodeCheckPage::confirmOverride);
    connect(m_reason, &QLineEdit::returnPressed, this, &ElectrodeCheckPage::confirmOverride);
    connect(m_reason, &QLineEdit::textChanged, this, [this](const QString& text) {
        m_confirm->setEnabled(!text.trimmed().isEmpty());
        if (!text.trimmed().isEmpty()) {
            m_reasonError->hide();
        }
    });

    retranslate();
    setModelChannels({"F7", "F3", "FC5", "T7", "P7", "O1", "O2", "P8", "T8", "FC6", "F4", "F8"});
}

void ElectrodeCheckPage::setModelChannels(const std::vector<std::string>& labels) {
    m_modelChannels = labels;
    m_headMap->setModelChannels(labels);
    refresh();
}

void ElectrodeCheckPage::setContactQuality(const std::vector<std::string>& labels,
                                           const std::vector<ContactQuality>& quality) {
    for (std::size_t i = 0; i < labels.size() && i < quality.size(); ++i) {
        auto it = std::find_if(m_quality.begin(), m_quality.end(),
                               [&](const auto& entry) { return entry.first == labels[i]; });
        if (it == m_quality.end()) {
            m_quality.emplace_back(labels[i], quality[i]);
        } else {
            it->second = quality[i];
        }
    }
    m_headMap->setContactQuality(labels, quality);
    refresh();
}

QStringList ElectrodeCheckPage::badModelElectrodes() const {
    QStringList bad;
    for (const auto& label : m_modelChannels) {
        auto it = std::find_if(m_quality.begin(), m_quality.end(),
                               [&](const auto& entry) { return entry.first == label; });
        const ContactQuality q = it == m_quality.end() ? ContactQuality::None : it->second;
        if (q == ContactQuality::Bad || q == ContactQuality::None) {
            bad << QString::fromStdString(label);
        }
    }
    return bad;
}

QStringList ElectrodeCheckPage::badReferenceSensors() const {
    QStringList bad;
    for (const auto& label : engine::calibration::kReferenceSensors) {
        auto it = std::find_if(m_quality.begin(), m_quality.end(),
                               [&](const auto& entry) { return entry.first == label; });
        if (it != m_quality.end() &&
            (it->second == ContactQuality::Bad || it->second == ContactQuality::None)) {
            bad << QString::fromStdString(label);
        }
    }
    return bad;
}

void ElectrodeCheckPage::changeEvent(QEvent* event) {
    if (event->type() == QEvent::LanguageChange) {
        retranslate();
    }
    QWidget::changeEvent(event);
}

void ElectrodeCheckPage::retranslate() {
    m_heading->setText(tr("Electrode check"));
    m_legend[0]->setText(tr("Good contact"));
    m_legend[1]->setText(tr("Fair contact"));
    m_legend[2]->setText(tr("Bad contact"));
    m_legend[3]->setText(tr("No contact"));
    m_legendModel->setText(tr("Thick ring: used by the model"));
    m_legendUnused->setText(tr("Dashed ring: not used"));
    m_reason->setPlaceholderText(tr("Reason (required)"));
    m_reasonError->setText(tr("Enter a reason to start anyway."));
    m_cancel->setText(tr("Cancel"));
    m_confirm->setText(tr("Confirm and start"));
    m_back->setText(tr("Back"));
    m_override->setText(tr("Start anyway…"));
    // The narrow buttons keep a margin around their word.
    for (QPushButton* narrow : {m_cancel, m_back}) {
        keepWordWidth(narrow, 32);
    }
    m_continue->setText(tr("Continue"));
    showProblems();
}

int ElectrodeCheckPage::showProblems() {
    m_problems->clear();
    QStringList poor; // every sensor listed, for the override's question
    // The reference first: with CMS or DRL off the skin, no electrode can read well.
    bool referenceReported = false;
    ContactQuality worstReference = ContactQuality::Good;
    for (const auto& label : engine::calibration::kReferenceSensors) {
        auto it = std::find_if(m_quality.begin(), m_quality.end(),
                               [&](const auto& entry) { return entry.first == label; });
        if (it == m_quality.end()) {
            continue;
        }
        referenceReported = true;
        worstReference = std::min(worstReference, it->second);
        const QString name = QString::fromStdString(label);
        QString text;
        if (it->second == ContactQuality::Bad) {
            text = tr("%1 (reference): bad contact — add saline behind the ear").arg(name);
        } else if (it->second == ContactQuality::None) {
            text =
                tr("%1 (reference): no contact — press it onto the skin behind the ear").arg(name);
        } else {
            continue;
        }
        auto* item = new QListWidgetItem(text, m_problems);
        item->setForeground(HeadMapWidget::colourFor(it->second).darker(130));
        poor << name;
    }
    if (!referenceReported) {
        m_reference->setText(tr("Reference (CMS/DRL): not reported by this headset. Check that "
                                "both touch the skin behind the ears."));
        m_reference->setStyleSheet(QStringLiteral("color: #5f6368;"));
    } else if (worstReference == ContactQuality::Bad || worstReference == ContactQuality::None) {
        m_reference->setText(tr("Reference (CMS/DRL): poor contact. Fix the reference first: "
                                "no electrode can read well without it."));
        m_reference->setStyleSheet(QStringLiteral("color: #b3261e;"));
    } else if (worstReference == ContactQuality::Fair) {
        m_reference->setText(tr("Reference (CMS/DRL): fair contact."));
        m_reference->setStyleSheet(QStringLiteral("color: #8a5a00;"));
    } else {
        m_reference->setText(tr("Reference (CMS/DRL): good contact."));
        m_reference->setStyleSheet(QStringLiteral("color: #1e6b34;"));
    }
    const int badReference = m_problems->count();
    for (const auto& label : m_modelChannels) {
        auto it = std::find_if(m_quality.begin(), m_quality.end(),
                               [&](const auto& entry) { return entry.first == label; });
        const ContactQuality q = it == m_quality.end() ? ContactQuality::None : it->second;
        const QString name = QString::fromStdString(label);
        QString text;
        if (q == ContactQuality::Bad) {
            text = tr("%1: bad contact — add saline").arg(name);
        } else if (q == ContactQuality::None) {
            text = tr("%1: no contact — press the electrode onto the scalp").arg(name);
        } else {
            continue;
        }
        auto* item = new QListWidgetItem(text, m_problems);
        item->setForeground(HeadMapWidget::colourFor(q).darker(130));
        poor << name;
    }
    // The question names what the therapist accepts: with the panel open the list above it has
    // little room (in German it showed one and a half of three electrodes).
    m_prompt->setText(tr("Start with poor contact on %1? The reason is stored with the session.")
                          .arg(QLocale().createSeparatedList(poor)));
    const int bad = m_problems->count();
    const int badModel = bad - badReference;
    if (bad == 0) {
        m_summary->setText(tr("All model electrodes have contact. You can continue."));
        m_summary->setStyleSheet(QStringLiteral("color: #1e6b34;"));
    } else if (badModel == 0) {
        m_summary->setText(tr("Only the reference needs attention:"));
        m_summary->setStyleSheet(QStringLiteral("color: #b3261e;"));
    } else {
        m_summary->setText(
            tr("%1 of %2 model electrodes need attention:")
                .arg(QLocale().toString(badModel),
                     QLocale().toString(static_cast<qlonglong>(m_modelChannels.size()))));
        m_summary->setStyleSheet(QStringLiteral("color: #b3261e;"));
    }
    return bad;
}

void ElectrodeCheckPage::refresh() {
    const int bad = showProblems();
    m_problems->setVisible(bad > 0);
    // Only the way forward that can act is shown: Continue, or "Start anyway…" with a reason.
    m_continue->setEnabled(bad == 0);
    m_continue->setVisible(bad == 0);
    m_override->setEnabled(bad > 0);
    m_override->setVisible(bad > 0);
    if (bad == 0) {
        closeOverride();
    }
}

void ElectrodeCheckPage::openOverride() {
    if (badModelElectrodes().isEmpty() && badReferenceSensors().isEmpty()) {
        return;
    }
    // The panel takes the legend's place: the page stays within the touchscreen.
    m_legendBox->hide();
    m_reason->clear();
    m_confirm->setEnabled(false);
    m_reasonError->hide();
    m_overridePanel->show();
    m_override->setEnabled(false);
    m_override->setVisible(false); // the panel's own buttons act now
    m_reason->setFocus();
}

void ElectrodeCheckPage::closeOverride() {
    m_overridePanel->hide();
    m_legendBox->show();
    m_reasonError->hide();
    m_override->setEnabled(!badModelElectrodes().isEmpty() || !badReferenceSensors().isEmpty());
    m_override->setVisible(m_override->isEnabled());
}

void ElectrodeCheckPage::confirmOverride() {
    if (m_overridePanel->isHidden()) {
        return;
    }
    const QString reason = m_reason->text().trimmed();
    if (reason.isEmpty()) {
        m_reasonError->show();
        return;
    }
    const QStringList bad = badReferenceSensors() + badModelElectrodes();
    closeOverride();
    Q_EMIT overridden(reason, bad);
}

} // namespace neurohand::ui
