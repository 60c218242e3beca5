// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QDialog>

namespace neurohand::ui {

/// Version, licences (GPL-3.0-or-later; QCustomPlot is GPL) and the data-set citations.
class AboutDialog : public QDialog {
    Q_OBJECT
public:
    explicit AboutDialog(QWidget* parent = nullptr);

    /// The text shown, as rich text (also used by tests and the CLI's --version --verbose).
    [[nodiscard]] static QString aboutHtml();
};

} // namespace neurohand::ui
