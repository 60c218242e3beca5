// SPDX-License-Identifier: GPL-3.0-or-later
#include "touch_style.h"

#include <neurohand/engine/version.h>
#include <neurohand/ui/about_dialog.h>

#include <QDialogButtonBox>
#include <QPushButton>
#include <QTextBrowser>
#include <QVBoxLayout>

namespace neurohand::ui {

QString AboutDialog::aboutHtml() {
    const QString version =
        QString::fromUtf8(versionString().data(), static_cast<qsizetype>(versionString().size()));
    return tr("<h2>NeuroHand %1</h2>"
              "<p>Brain-computer interface for stroke hand rehabilitation: decodes the intention "
              "to close the hand from EEG and drives a hand exoskeleton.</p>"
              "<p><b>Not a certified medical device.</b> Use under the supervision of a "
              "therapist.</p>"
              "<h3>Licence</h3>"
              "<p>NeuroHand is free software: GNU General Public License, version 3 or any later "
              "version (GPL-3.0-or-later). It comes with ABSOLUTELY NO WARRANTY.</p>"
              "<p>It uses Qt (LGPL-3.0), QCustomPlot by Emanuel Eichhammer (GPL-3.0), OpenCV "
              "(Apache-2.0), Eigen (MPL-2.0), BioSig (GPL-3.0), SQLite (public domain) and "
              "libsodium (ISC).</p>"
              "<h3>Data sets</h3>"
              "<p>Default model trained on the PhysioNet EEG Motor Movement/Imagery Dataset "
              "(ODC-By 1.0): G. Schalk, D. J. McFarland, T. Hinterberger, N. Birbaumer, "
              "J. R. Wolpaw, &ldquo;BCI2000: A General-Purpose Brain-Computer Interface (BCI) "
              "System&rdquo;, IEEE Trans. Biomed. Eng. 51(6):1034&ndash;1043, 2004; and "
              "A. L. Goldberger et al., &ldquo;PhysioBank, PhysioToolkit, and PhysioNet&rdquo;, "
              "Circulation 101(23):e215&ndash;e220, 2000.</p>"
              "<p>Method and WAY-EEG-GAL support: M. D. Luciw, E. Jarocka, B. B. Edin, "
              "&ldquo;Multi-channel EEG recordings during 3,936 grasp and lift trials with "
              "varying weight and friction&rdquo;, Scientific Data 1:140047, 2014; F. M. Omar "
              "et al., &ldquo;A Real-Time BCI for Stroke Hand Rehabilitation Using Latent EEG "
              "Features from Healthy Subjects&rdquo;.</p>")
        .arg(version);
}

AboutDialog::AboutDialog(QWidget* parent)
    : QDialog(parent) {
    setObjectName(QStringLiteral("aboutDialog"));
    setWindowTitle(tr("About NeuroHand"));
    resize(720, 520);
    auto* layout = new QVBoxLayout(this);
    auto* text = new QTextBrowser(this);
    text->setObjectName(QStringLiteral("aboutText"));
    text->setOpenExternalLinks(false);
    text->setHtml(aboutHtml());
    layout->addWidget(text, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    for (auto* button : buttons->buttons()) {
        makeTouchFriendly(button);
        button->setMinimumWidth(120);
    }
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
}

} // namespace neurohand::ui
