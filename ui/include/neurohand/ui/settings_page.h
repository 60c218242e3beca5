// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <QWidget>

class QLabel;
class QComboBox;

namespace neurohand::ui {

/// Where NeuroHand keeps its data and which language it speaks. Values come from and go to
/// QSettings; the data directory and database path shown are the ones in force this run.
class SettingsPage : public QWidget {
    Q_OBJECT
public:
    explicit SettingsPage(QWidget* parent = nullptr);

private:
    void load();
    QLabel* m_dataDir = nullptr;
    QLabel* m_database = nullptr;
    QLabel* m_logFile = nullptr;
    QComboBox* m_language = nullptr;
};

} // namespace neurohand::ui
