// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <QElapsedTimer>
#include <QMetaType>
#include <QObject>
#include <QSize>
#include <QTimer>

#include <memory>
#include <vector>

namespace neurohand::ui {

class LiveSessionPage;

/// What the therapy screen cost on the GUI thread while the probe ran.
struct ScreenProbeResult {
    double cpuPercent = 0.0; ///< GUI thread CPU time / wall time, % of one core
    double frameP50Ms = 0.0; ///< GUI thread CPU time per trace frame, median
    double frameP95Ms = 0.0;
    int frames = 0;
    double seconds = 0.0;
};

/// Shows the live therapy screen (a LiveSessionPage in its own window, `size`) for `seconds`
/// and feeds it like a session does: synthetic EEG (rhythms in noise) of 12 channels at 256 Hz in
/// blocks of 16 samples, the cue and the trial counter 20 times a second, a decision and its status
/// line 4 times a second, the hand's angles 25 times a second (closing and opening every 2 s), the
/// contact of every electrode with each block. Measures the GUI thread's CPU time over the
/// whole run and per trace frame. Touches no device and no record. GUI thread.
class TherapyScreenProbe : public QObject {
    Q_OBJECT
public:
    explicit TherapyScreenProbe(QObject* parent = nullptr);
    ~TherapyScreenProbe() override;

    /// Starts (a running probe is restarted); finished() follows after `seconds`.
    void start(double seconds, const QSize& size);
    [[nodiscard]] bool running() const noexcept { return m_page != nullptr; }
    /// The page being measured (null when not running).
    [[nodiscard]] LiveSessionPage* page() const noexcept { return m_page.get(); }

Q_SIGNALS:
    void finished(const neurohand::ui::ScreenProbeResult& result);

private:
    void feed();
    void finish();

    std::unique_ptr<LiveSessionPage> m_page;
    engine::SampleMatrix m_eeg;
    Eigen::Index m_next = 0;
    QTimer m_feed;
    QElapsedTimer m_clock;
    double m_seconds = 0.0;
    double m_cpuStartMs = 0.0;
    double m_lastFrameCpuMs = 0.0;
    int m_ticks = 0;
    std::vector<double> m_frameCpuMs;
};

} // namespace neurohand::ui

Q_DECLARE_METATYPE(neurohand::ui::ScreenProbeResult)
