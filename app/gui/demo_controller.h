// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once

#include <neurohand/engine/devices/exo_controller.h>
#include <neurohand/engine/devices/session_runner.h>
#include <neurohand/engine/exo/modes.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/realtime/simulated_headset.h>
#include <neurohand/engine/realtime/trial_tracker.h>

#include <QElapsedTimer>
#include <QObject>
#include <QThread>
#include <QTimer>

#include <memory>
#include <optional>

namespace neurohand::ui {
class LiveSessionPage;
}

namespace neurohand::app {

/// Stops a thread's event loop and waits for it (STYLE.md section 4).
struct GracefulDeleter {
    void operator()(QThread* thread) const {
        thread->quit();
        thread->wait();
        delete thread;
    }
};

/// Demo mode of the GUI: the simulated EPOC+ decoded by the bundled model on the engine
/// thread, the simulated exoskeleton in the active BCI mode on the GUI thread, alternating
/// rest / move cues that the simulated patient follows, all shown on the live session page.
class DemoController : public QObject {
    Q_OBJECT
public:
    DemoController(engine::model::ModelBundle bundle, ui::LiveSessionPage* page,
                   QObject* parent = nullptr);
    ~DemoController() override;

    /// Connects the exoskeleton; the headset starts when it answers.
    [[nodiscard]] Result<void> start();

private:
    void startHeadset();
    void onDecision(const engine::WindowDecision& decision);
    void nextCue();
    void emergencyStop();
    void restart();

    engine::model::ModelBundle m_bundle;
    ui::LiveSessionPage* m_page;
    std::unique_ptr<QThread, GracefulDeleter> m_engineThread;
    engine::SessionRunner* m_runner = nullptr; ///< lives on m_engineThread
    engine::SimulatedHeadset* m_headset = nullptr;
    std::unique_ptr<engine::ExoController> m_exo;
    std::optional<engine::exo::HandLimits> m_limits;
    std::optional<engine::exo::ActiveMode> m_active;
    engine::TrialTracker m_tracker;
    engine::Cue m_nextCue = engine::Cue::Rest;
    QElapsedTimer m_clock;
    QTimer m_cueTimer;
    QTimer m_statusTimer;
    bool m_stopped = false;
};

} // namespace neurohand::app
