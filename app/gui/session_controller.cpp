// SPDX-License-Identifier: GPL-3.0-or-later
#include "session_controller.h"

#include "source_registry.h"

#include <neurohand/db/progress.h>
#include <neurohand/db/recording_sink.h>
#include <neurohand/engine/devices/exo_link.h>
#include <neurohand/engine/realtime/decision_policy.h>
#include <neurohand/ui/calibration_page.h>
#include <neurohand/ui/electrode_check_page.h>
#include <neurohand/ui/hand_safety_bar.h>
#include <neurohand/ui/hand_widget.h>
#include <neurohand/ui/live_session_page.h>
#include <neurohand/ui/patient_view.h>
#include <neurohand/ui/session_summary_page.h>

#include <QLocale>
#include <QLoggingCategory>

#include <algorithm>
#include <cmath>
#include <limits>

Q_LOGGING_CATEGORY(lcController, "neurohand.controller")

namespace neurohand::app {

using namespace neurohand::engine;
namespace es = neurohand::engine::session;

namespace {

constexpr int kDisplayTickMs = 50;
/// A display tick later than this means the GUI thread did not run: the patient saw no cue.
constexpr qint64 kDisplayStallMs = 1000;
/// A notice that did not pause the session is shown this long.
constexpr int kNoticeShownMs = 6000;
/// The virtual hand is redrawn at most this often.
constexpr qint64 kHandFrameMs = 40;
/// A finger closed further than this before a controller restart: the prompt says so.
constexpr double kClosedAfterRestartDeg = 15.0;

QString cueText(bool move) {
    return move ? SessionController::tr("Imagine closing your hand")
                : SessionController::tr("Rest");
}

es::TherapyMode toMode(ui::TherapyMode mode) {
    switch (mode) {
    case ui::TherapyMode::Active:
        return es::TherapyMode::Active;
    case ui::TherapyMode::Passive:
        return es::TherapyMode::Passive;
    case ui::TherapyMode::AssistAsNeeded:
        return es::TherapyMode::AssistAsNeeded;
    }
    return es::TherapyMode::Active;
}

ui::PatientCue toPatientCue(const es::CueView& cue) {
    ui::PatientCue view;
    switch (cue.stage) {
    case es::CueView::Stage::GetReady:
        view.stage = ui::PatientCue::Stage::GetReady;
        break;
    case es::CueView::Stage::Cue:
        view.stage = ui::PatientCue::Stage::Cue;
        break;
    case es::CueView::Stage::Break:
        view.stage = ui::PatientCue::Stage::Break;
        break;
    case es::CueView::Stage::Paused:
        view.stage = ui::PatientCue::Stage::Paused;
        break;
    case es::CueView::Stage::Finished:
        view.stage = ui::PatientCue::Stage::Finished;
        break;
    }
    view.calibration = cue.calibration;
    view.move = cue.move;
    view.trial = cue.trial;
    view.total = cue.total;
    view.secondsLeft = cue.secondsLeft;
    return view;
}

/// The records' per-cue rule (db::cueResults) on a session's own results (who closed the hand).
db::CueResults cueResultsOf(const std::vector<TrialResult>& results, ui::TherapyMode mode) {
    std::vector<db::TrialRecord> trials;
    trials.reserve(results.size());
    for (const auto& r : results) {
        trials.push_back(db::toTrialRecord(engine::session::toTrialRecordData(r, QDateTime())));
    }
    return db::cueResults(db::toSessionMode(toMode(mode)), trials);
}

} // namespace

SessionController::SessionController(Views views, db::DatabaseWorker* records,
                                     const EegSourceRegistry* sources,
                                     SessionControllerOptions options, QObject* parent)
    : QObject(parent)
    , m_views(views)
    , m_records(records)
    , m_sources(sources)
    , m_options(std::move(options)) {
    es::registerSessionMetaTypes();
    m_displayWatch.setInterval(kDisplayTickMs);
    connect(&m_displayWatch, &QTimer::timeout, this, &SessionController::watchDisplay);

    if (auto* page = m_views.electrodes) {
        connect(page, &ui::ElectrodeCheckPage::proceed, this, [this] {
            if (auto* s = session()) {
                s->proceedFromElectrodes();
            }
        });
        connect(page, &ui::ElectrodeCheckPage::overridden, this,
                [this](const QString& reason, const QStringList& bad) {
                    qCWarning(lcController) << "contact check overridden by" << m_actor.name
                                            << "for" << bad << ":" << reason;
                    if (auto* s = session()) {
                        s->proceedFromElectrodes(reason, bad);
                    }
                });
        connect(page, &ui::ElectrodeCheckPage::backRequested, this,
                [this] { end(tr("cancelled at the electrode check")); });
    }
    if (auto* page = m_views.calibration) {
        const auto start = [this] {
            if (auto* s = session()) {
                s->startCalibration();
            }
        };
        connect(page, &ui::CalibrationPage::startRequested, this, start);
        connect(page, &ui::CalibrationPage::retryRequested, this, start);
        connect(page, &ui::CalibrationPage::cancelRequested, this, [this] {
            if (auto* s = session()) {
                s->cancelCalibration();
            }
            if (m_views.calibration != nullptr) {
                m_views.calibration->showCancelled(m_setup.calibrationTrialsPerClass);
            }
        });
        connect(page, &ui::CalibrationPage::skipRequested, this, [this] {
            if (auto* s = session()) {
                s->skipCalibration();
            }
        });
        connect(page, &ui::CalibrationPage::endRequested, this,
                [this] { end(tr("ended at the calibration")); });
        const auto finish = [this](es::CalibrationChoice choice) {
            if (auto* s = session()) {
                s->finishCalibration(choice);
            }
        };
        connect(page, &ui::CalibrationPage::acceptRequested, this,
                [finish] { finish(es::CalibrationChoice::Accept); });
        connect(page, &ui::CalibrationPage::rejectRequested, this,
                [finish] { finish(es::CalibrationChoice::Reject); });
        connect(page, &ui::CalibrationPage::rollbackRequested, this,
                [finish] { finish(es::CalibrationChoice::RollBack); });
    }
    if (auto* page = m_views.live) {
        connect(page, &ui::LiveSessionPage::stopRequested, this, &SessionController::emergencyStop);
        connect(page, &ui::LiveSessionPage::pauseRequested, this, [this] {
            if (auto* s = session()) {
                s->pause();
            }
        });
        connect(page, &ui::LiveSessionPage::resumeRequested, this, [this] {
            if (auto* s = session()) {
                s->resume();
            }
        });
        connect(page, &ui::LiveSessionPage::endRequested, this,
                [this] { end(tr("ended by the therapist")); });
        page->setThresholds(DecisionPolicyConfig{}.onThreshold,
                            DecisionPolicyConfig{}.offThreshold);
    }
    if (auto* view = m_views.patient) {
        // The patient view's STOP is the therapy screen's STOP.
        connect(view, &ui::PatientView::stopRequested, this, &SessionController::emergencyStop);
    }
    if (auto* bar = m_views.hand) {
        connect(bar, &ui::HandSafetyBar::confirmed, this, &SessionController::confirmHand);
        bar->clear();
    }
}

SessionController::~SessionController() {
    // Ends the session (hand idle, records closed) on its own thread before the pages go.
    m_thread.reset();
    if (m_views.hand != nullptr) {
        m_views.hand->clear();
    }
    setArmed(false);
}

es::TherapySession* SessionController::session() const noexcept {
    return m_thread && !m_ended ? m_thread->session() : nullptr;
}

void SessionController::setStep(Step step) {
    if (m_step == step) {
        return;
    }
    m_step = step;
    Q_EMIT stepChanged(step);
}

void SessionController::setArmed(bool armed) {
    if (m_armed == armed) {
        return;
    }
    m_armed = armed;
    Q_EMIT armedChanged(armed);
}

Result<void> SessionController::begin(const db::Patient& patient, const db::Actor& actor,
                                      const ui::SessionSetup& setup,
                                      const std::vector<db::CalibrationRecord>& accepted) {
    if (m_step != Step::Idle) {
        return fail(ErrorCode::InvalidInput, "a session is already running");
    }
    // Make a source now so that an unknown kind fails before anything moves.
    if (auto probe = createSource(*m_sources, setup.sourceKey, m_options.simulatedPaced); !probe) {
        return std::unexpected(probe.error());
    }
    m_patient = patient;
    m_actor = actor;
    m_setup = setup;
    m_therapySec.reset();
    m_activeBundle = setup.bundlePath;

    es::SessionPlan plan;
    plan.record.patientId = patient.id;
    plan.record.therapistId = actor.therapistId;
    plan.record.eegDevice = setup.sourceKey;
    const bool simulatedHand =
        setup.exoPort.isEmpty() || setup.exoPort == QLatin1String("simulated");
    plan.record.exoDevice = simulatedHand ? QStringLiteral("simulated")
                                          : QStringLiteral("serial:%1").arg(setup.exoPort);
    plan.record.notes = QStringLiteral("mode: %1; bundle: %2")
                            .arg(QLatin1String(es::modeKey(toMode(setup.mode))), setup.bundlePath);
    plan.patientCode = patient.fields.code;
    plan.mode = toMode(setup.mode);
    plan.trials = std::max(1, setup.trials);
    plan.calibrationTrialsPerClass = setup.calibrate ? setup.calibrationTrialsPerClass : 0;
    plan.baseBundle = setup.bundlePath.toStdString();
    for (const db::CalibrationRecord& c : accepted) {
        plan.calibrationsInForce.emplace_back(c.bundlePath.toStdString(), c.bundleHash);
    }
    plan.calibrationDir = m_options.modelsDir.toStdString();
    plan.getReadySec = m_options.getReadySec;
    plan.cueSec = m_options.cueSec;
    plan.calibrationCueSec = m_options.calibrationCueSec;
    plan.scoreDelaySec = m_options.scoreDelaySec;
    plan.seed = m_options.seed;
    plan.active = m_options.active;
    plan.assist = m_options.assist;
    plan.passiveGripPercent = m_options.passiveGripPercent;
    plan.passiveSpeedDps = m_options.passiveSpeedDps;
    plan.displayWatchdogSec = static_cast<double>(kDisplayStallMs) / 1000.0;

    es::SessionDevices devices;
    devices.simulatedPatient = setup.sourceKey.startsWith(QLatin1String("simulated"));
    devices.makeSource = [sources = m_sources, key = setup.sourceKey,
                          paced = m_options.simulatedPaced] {
        return createSource(*sources, key, paced);
    };
    devices.makeExoLink = [port = simulatedHand ? QStringLiteral("simulated") : setup.exoPort] {
        return makeExoLink(port);
    };
    std::shared_ptr<es::RecordingSink> sink;
    m_sink.reset();
    if (m_records != nullptr) {
        m_sink = std::make_shared<db::DatabaseRecordingSink>(*m_records, actor);
        sink = m_sink;
    }
    m_thread = std::make_unique<es::TherapySessionThread>(std::move(plan), std::move(devices),
                                                          std::move(sink));
    es::TherapySession* s = m_thread->session();
    connect(s, &es::TherapySession::phaseChanged, this, &SessionController::onPhase);
    connect(s, &es::TherapySession::handChanged, this, &SessionController::onHand);
    connect(s, &es::TherapySession::notice, this, &SessionController::onNotice);
    connect(s, &es::TherapySession::cueChanged, this, &SessionController::onCue);
    connect(s, &es::TherapySession::trialFinished, this, &SessionController::onTrial);
    connect(s, &es::TherapySession::decisionReady, this, &SessionController::onDecision);
    connect(s, &es::TherapySession::calibrationFitted, this,
            &SessionController::onCalibrationFitted);
    connect(s, &es::TherapySession::ended, this, &SessionController::onEnded);
    connect(s, &es::TherapySession::logLine, this,
            [](const QString& text) { qCInfo(lcController) << text; });
    connect(s, &es::TherapySession::decodingWith, this,
            [this](const QString& path, const QString& why) {
                m_activeBundle = path;
                qCInfo(lcController) << "therapy decodes with" << path << "(" << why << ")";
            });
    connect(s, &es::TherapySession::sourceStarted, this,
            [this](const std::vector<std::string>& sourceLabels, double,
                   const std::vector<std::string>& modelLabels, double modelRateHz, double on,
                   double off) {
                m_sourceLabels = sourceLabels;
                if (m_views.electrodes != nullptr) {
                    m_views.electrodes->setModelChannels(modelLabels);
                }
                if (m_views.live != nullptr) {
                    m_views.live->setChannels(modelLabels, modelRateHz);
                    m_views.live->setThresholds(on, off);
                }
            });
    connect(s, &es::TherapySession::tracesReady, this, [this](const SampleMatrix& samples, double) {
        if (m_views.live != nullptr && m_step == Step::Therapy) {
            m_views.live->appendTraces(samples);
        }
    });
    connect(s, &es::TherapySession::contactReady, this,
            [this](const std::vector<std::string>& sensors,
                   const std::vector<ContactQuality>& contact) {
                if (m_step == Step::ElectrodeCheck && m_views.electrodes != nullptr) {
                    m_views.electrodes->setContactQuality(sensors, contact);
                } else if (m_step == Step::Therapy && m_views.live != nullptr) {
                    m_views.live->setContactQuality(sensors, contact);
                }
            });
    connect(s, &es::TherapySession::calibrationSignalChecked, this,
            [this](const std::shared_ptr<const calibration::ErdReport>& report) {
                if (report && m_views.calibration != nullptr) {
                    m_views.calibration->showSignalCheck(*report);
                }
            });
    connect(s, &es::TherapySession::calibrationFitting, this, [this] {
        if (m_views.calibration != nullptr) {
            m_views.calibration->showFitting();
        }
        Q_EMIT message(tr("Fitting the calibration…"));
    });
    connect(s, &es::TherapySession::calibrationFailed, this, [this](const Error& error) {
        if (m_views.calibration != nullptr) {
            m_views.calibration->showError(QString::fromStdString(error.message()));
        }
    });
    connect(s, &es::TherapySession::pausedChanged, this, [this](bool paused) {
        if (!paused && m_views.hand != nullptr && !m_views.hand->prompting()) {
            m_views.hand->clear(); // what paused it is over
        }
        if (m_views.live != nullptr) {
            m_views.live->setPaused(paused);
            if (paused) {
                m_views.live->setCue(tr("Paused"), false);
            }
        }
    });
    if (auto* live = m_views.live) {
        live->setMode(setup.mode);
        // The exoskeleton is on the treated hand; "both" is treated on the right first.
        live->setLeftHand(patient.fields.affectedHand == db::AffectedHand::Left);
        live->setTrialProgress(0, plan.trials);
        live->setCueCounts(0, 0, 0, 0);
        live->setStopped(false);
        live->setPaused(false);
    }
    if (auto* view = m_views.patient) {
        view->setMode(setup.mode);
        view->setLeftHand(patient.fields.affectedHand == db::AffectedHand::Left);
        view->showWaiting();
    }
    m_ended = false;
    m_results.clear();
    setStep(Step::Connecting);
    setArmed(true);
    Q_EMIT message(tr("Connecting the exoskeleton…"));
    m_displayWatch.start();
    s->start();
    return {};
}

void SessionController::watchDisplay() {
    // Every tick of the GUI's event loop tells the session that the patient can see the cues;
    // when the screen freezes, the session holds the cues (TherapySession::displayAlive).
    if (auto* s = session()) {
        s->displayAlive();
    }
}

void SessionController::onPhase(es::SessionPhase phase) {
    switch (phase) {
    case es::SessionPhase::Idle:
    case es::SessionPhase::Connecting:
    case es::SessionPhase::HandCheck:
        setStep(Step::Connecting);
        break;
    case es::SessionPhase::ElectrodeCheck:
        setStep(Step::ElectrodeCheck);
        Q_EMIT message(tr("Check the electrode contact"));
        break;
    case es::SessionPhase::Calibration:
        if (m_views.calibration != nullptr) {
            m_views.calibration->showReady(m_setup.calibrationTrialsPerClass);
        }
        setStep(Step::Calibration);
        Q_EMIT message(tr("Calibration"));
        break;
    case es::SessionPhase::Therapy:
        m_therapyStartSec = std::numeric_limits<double>::quiet_NaN();
        setStep(Step::Therapy);
        Q_EMIT message(tr("Therapy: %1").arg(ui::modeName(m_setup.mode)));
        break;
    case es::SessionPhase::Ended:
        break;
    }
}

void SessionController::onHand(const es::HandState& hand) {
    const bool readinessChanged =
        hand.readiness != m_hand.readiness || hand.faults != m_hand.faults;
    m_hand = hand;
    if (readinessChanged) {
        m_clearRefusal.clear();
        showHandPrompt();
    }
    if (m_views.live != nullptr &&
        (!m_sinceHandShown.isValid() || m_sinceHandShown.elapsed() >= kHandFrameMs)) {
        m_sinceHandShown.start();
        m_views.live->hand()->setMaxAngle(hand.maxAngleDeg);
        m_views.live->setFingerAngles(hand.anglesDeg);
        m_views.live->setFingersLastKnown(hand.anglesLastKnown);
        if (m_views.patient != nullptr) {
            m_views.patient->setFingerAngles(hand.anglesDeg, hand.maxAngleDeg);
        }
    }
}

void SessionController::showHandPrompt() {
    auto* bar = m_views.hand;
    if (bar == nullptr || m_ended) {
        return;
    }
    switch (m_hand.readiness) {
    case es::HandReadiness::Unpowered:
        if (m_hand.angleBeforeRestartDeg > kClosedAfterRestartDeg) {
            // A device without position feedback reports its open angle after a boot; the
            // fingers may still be closed (the picture shows them where they were last known
            // to be), and a servo switched on drives them open at its full speed.
            bar->showPrompt(tr("The hand's controller restarted while the fingers were closed "
                               "to %1°. They may still be closed: open the patient's hand "
                               "fully, check that it is relaxed, then switch the motors on.")
                                .arg(qRound(m_hand.angleBeforeRestartDeg)),
                            tr("Hand is open: switch on"), false);
        } else {
            bar->showPrompt(tr("The hand's motors are off. Check that the patient's hand is open "
                               "and relaxed in the exoskeleton, then switch them on."),
                            tr("Hand is open: switch on"), false);
        }
        break;
    case es::HandReadiness::Latched:
        bar->showPrompt(
            !m_clearRefusal.isEmpty() ? m_clearRefusal
            : (m_hand.faults & exo::kFaultEStop) != 0
                ? tr("The hand was stopped (STOP). It stays stopped until you check that the "
                     "patient's hand is open and relaxed and release it.")
                : tr("The hand stopped because of a fault. Check that the patient's hand is open "
                     "and relaxed, then release it."),
            tr("Hand is open: release"), true);
        break;
    case es::HandReadiness::PoweringOn:
        bar->showMessage(tr("Switching the hand on…"), false);
        break;
    case es::HandReadiness::Disconnected:
        if (m_step != Step::Idle && m_step != Step::Summary) {
            bar->showMessage(tr("The exoskeleton is not connected. Check its cable and power."),
                             true);
        }
        break;
    case es::HandReadiness::Ready:
        bar->clear();
        break;
    }
}

void SessionController::confirmHand() {
    auto* s = session();
    if (s == nullptr) {
        return;
    }
    if (m_hand.readiness == es::HandReadiness::Unpowered) {
        qCInfo(lcController) << m_actor.name << "confirmed the hand is open: power-on";
        s->confirmHandOpen();
    } else if (m_hand.readiness == es::HandReadiness::Latched) {
        qCWarning(lcController) << m_actor.name << "confirmed the hand is open: clear"
                                << m_hand.faults;
        s->clearLatchedFaults(m_actor.name);
    }
}

QString SessionController::noticeText(const es::SessionNotice& n) const {
    switch (n.kind) {
    case es::NoticeKind::HandLatchedAtConnect:
        return tr("The hand reports an earlier stop or fault. It must be released before the "
                  "session can start.");
    case es::NoticeKind::HandFault:
        return (n.faults & exo::kFaultEStop) != 0
                   ? tr("The hand's stop button was pressed. The session is paused.")
                   : tr("The hand stopped because of a fault. The session is paused.");
    case es::NoticeKind::HandRestarted:
        return tr("The hand controller restarted. The session is paused.");
    case es::NoticeKind::HandCommandRefused:
        return tr("The hand refused a command. The session is paused.");
    case es::NoticeKind::HandLost:
        return tr("The exoskeleton was disconnected. The session is paused; the hand relaxes.");
    case es::NoticeKind::HandReconnected:
        return tr("The exoskeleton is connected again.");
    case es::NoticeKind::HandCleared:
        return tr("The hand was released.");
    case es::NoticeKind::HandClearRefused:
        return tr("The hand refused the release: what stopped it is still there (its stop "
                  "button still pressed, or its power supply still low). Remove the cause, check "
                  "the hand, then release it again.");
    case es::NoticeKind::HeadsetLost:
        return tr("The headset stopped. The session is paused; the hand relaxes.");
    case es::NoticeKind::RecordsFailed:
        return tr("The records could not be saved. The session is paused.");
    case es::NoticeKind::LeaseLost:
        return tr("Another program took over this session's records. The session has ended.");
    case es::NoticeKind::StaleDecisions:
        return tr("Some decisions came too late to move the hand.");
    case es::NoticeKind::DisplayStall:
        return tr("The screen froze; the cue is repeated.");
    case es::NoticeKind::PauseTimeout:
        return tr("The session was paused by a fault for too long and has ended.");
    case es::NoticeKind::StartFailed:
        return tr("The session could not start.");
    case es::NoticeKind::CalibrationPassedOver:
        return tr("The patient's newest calibration cannot be used: an earlier one decodes. "
                  "Calibrate again when there is time.");
    case es::NoticeKind::NoCalibrationUsable:
        return tr("None of the patient's calibrations can be used: the default model decodes. "
                  "Calibrate again when there is time.");
    }
    return {};
}

void SessionController::onNotice(const es::SessionNotice& n) {
    const QString text = noticeText(n);
    qCWarning(lcController) << "session notice:" << n.detail;
    Q_EMIT message(text);
    if (m_views.live != nullptr) {
        m_views.live->setStatus(text);
    }
    if (n.paused && m_views.patient != nullptr) {
        // What paused the session needs the therapist: the therapy screen comes back (a view on
        // a second display stays).
        m_views.patient->returnToTherapist();
    }
    if (n.kind == es::NoticeKind::HandClearRefused) {
        m_clearRefusal = text; // in the release prompt, where the therapist is looking
    }
    const bool handPrompt = m_hand.readiness == es::HandReadiness::Unpowered ||
                            m_hand.readiness == es::HandReadiness::Latched;
    if (m_views.hand != nullptr && !handPrompt) {
        // What paused the session stays until it resumes; the rest is said for a few seconds.
        m_views.hand->showMessage(text, n.paused, n.paused ? 0 : kNoticeShownMs);
    } else if (handPrompt) {
        showHandPrompt();
    }
}

void SessionController::onCue(const es::CueView& cue) {
    if (m_views.patient != nullptr) {
        m_views.patient->showCue(toPatientCue(cue));
    }
    const int seconds = static_cast<int>(std::ceil(cue.secondsLeft));
    if (cue.calibration) {
        auto* page = m_views.calibration;
        if (page == nullptr) {
            return;
        }
        if (cue.stage == es::CueView::Stage::GetReady) {
            page->showCue(tr("Get ready"), false, seconds);
            page->showProgress(0, cue.total);
        } else if (cue.stage == es::CueView::Stage::Cue) {
            page->showCue(cueText(cue.move), cue.move, seconds);
            page->showProgress(cue.trial, cue.total);
        } else if (cue.stage == es::CueView::Stage::Finished) {
            page->showProgress(cue.total, cue.total);
        }
        return;
    }
    auto* live = m_views.live;
    if (live == nullptr) {
        return;
    }
    switch (cue.stage) {
    case es::CueView::Stage::GetReady:
        live->setCue(tr("Get ready (%1 s)").arg(QLocale().toString(seconds)), false);
        break;
    case es::CueView::Stage::Cue:
        live->setCue(cueText(cue.move), cue.move);
        live->setTrialProgress(cue.trial, cue.total);
        break;
    case es::CueView::Stage::Paused:
        live->setCue(tr("Paused"), false);
        break;
    case es::CueView::Stage::Break:
    case es::CueView::Stage::Finished:
        break;
    }
}

void SessionController::onTrial(const TrialResult& result, int done, int total) {
    m_results.push_back(result);
    if (m_views.patient != nullptr) {
        m_views.patient->showTrialFeedback(result.cue == Cue::Move, result.correct,
                                           result.usableDecisions > 0);
    }
    auto* live = m_views.live;
    if (live == nullptr) {
        return;
    }
    const db::CueResults cues = cueResultsOf(m_results, m_setup.mode);
    live->setCueCounts(cues.moveCues.successes, cues.moveCues.n, cues.restCues.successes,
                       cues.restCues.n);
    live->setTrialProgress(done, total);
    if (m_setup.mode != ui::TherapyMode::Passive) {
        const bool moveTrial = result.cue == Cue::Move;
        QString text;
        if (result.usableDecisions == 0) {
            text = tr("No decision: the signal was not clean enough");
        } else if (result.correct) {
            text = moveTrial ? tr("Well done: movement detected") : tr("Well done: relaxed");
        } else {
            text = moveTrial ? tr("No movement detected") : tr("Movement detected during rest");
        }
        live->showTrialFeedback(result.correct, text);
    }
}

void SessionController::onDecision(const WindowDecision& d, double sessionSec) {
    if (m_step != Step::Therapy || m_views.live == nullptr) {
        return;
    }
    if (std::isnan(m_therapyStartSec)) {
        m_therapyStartSec = sessionSec;
    }
    m_therapySec = sessionSec - m_therapyStartSec;
    m_views.live->setElapsed(*m_therapySec);
    // While paused the status line keeps what paused the session; the trace goes on.
    const bool paused = m_views.live->isPaused();
    if (d.cueHold) {
        // Not the decoder's answer: the windows just after a cue are not used. A gap in the
        // intent trace, and the status says why.
        m_views.live->appendProbability(sessionSec, std::numeric_limits<double>::quiet_NaN(),
                                        d.decision.move);
        if (paused) {
            return;
        }
        m_views.live->setStatus(
            tr("Decision: rest, the first %1 s after each cue are not used")
                .arg(QLocale().toString(engine::DecisionPolicyConfig{}.cueHoldSec, 'f', 1)));
        return;
    }
    m_views.live->appendProbability(sessionSec, d.decision.probability, d.decision.move);
    if (paused) {
        return;
    }
    //: %1 "move" or "rest", %2 how sure the decoder is of a movement, in percent
    m_views.live->setStatus(tr("Decision: %1, movement intent %2 %")
                                .arg(d.decision.move ? tr("move") : tr("rest"))
                                .arg(QLocale().toString(static_cast<int>(
                                    std::lround(d.decision.probability * 100.0)))));
}

void SessionController::onCalibrationFitted(
    const std::shared_ptr<const calibration::CalibrationResult>& result, bool previousAvailable) {
    if (!result || m_views.calibration == nullptr) {
        return;
    }
    const auto& r = *result;
    ui::CalibrationSummary summary;
    summary.trials = r.trialsRest + r.trialsMove;
    summary.decoder = QString::fromStdString(r.chosen);
    summary.decodersCompared = static_cast<int>(r.candidates.size());
    summary.accuracy = r.calibratedAccuracy.value;
    summary.accuracyLow = r.calibratedAccuracy.low;
    summary.accuracyHigh = r.calibratedAccuracy.high;
    summary.baseAccuracy = r.baseAccuracy.value;
    summary.baseAccuracyLow = r.baseAccuracy.low;
    summary.baseAccuracyHigh = r.baseAccuracy.high;
    for (int c : r.icaComponentsRemoved) {
        summary.icaComponentsRemoved << c;
    }
    summary.previousAvailable = previousAvailable;
    qCInfo(lcController) << "calibration:" << summary.trials << "trials, calibrated"
                         << summary.accuracy << "base" << summary.baseAccuracy;
    m_views.calibration->showResult(summary);
}

void SessionController::onEnded(const es::SessionOutcome& o) {
    m_ended = true;
    m_displayWatch.stop();
    setArmed(false);
    if (m_views.hand != nullptr) {
        m_views.hand->clear();
    }
    if (o.stopPressed && m_views.live != nullptr) {
        m_views.live->setStopped(true);
    }
    if (m_views.patient != nullptr) {
        m_views.patient->setStopped(o.stopPressed);
        m_views.patient->showSessionOver();
    }
    m_results = o.results;
    ui::SessionSummaryData summary;
    summary.patientCode = m_patient.fields.code;
    summary.mode = m_setup.mode;
    summary.interrupted = o.interrupted;
    summary.endedEarly = o.end == es::SessionEnd::EndedByTherapist;
    summary.notStarted = o.cause == es::NoticeKind::StartFailed;
    // The engine's reasons are for the log; STOP is said in the therapist's language.
    summary.interruptReason =
        o.stopPressed ? tr("STOP pressed")
        : o.cause     ? QStringLiteral("%1 (%2)").arg(
                            o.reason, noticeText(es::SessionNotice{*o.cause, 0, {}, false}))
                  : o.reason;
    summary.trials = static_cast<int>(o.results.size());
    summary.cues = cueResultsOf(o.results, m_setup.mode);
    summary.patientId = m_patient.id;
    summary.fatigueBefore = m_setup.fatigueBefore;
    summary.painBefore = m_setup.painBefore;
    summary.truePositiveRate = o.truePositiveRate;
    summary.falsePositiveRate = o.falsePositiveRate;
    summary.durationSec = o.durationSec;
    summary.therapySec = m_therapySec;
    summary.trialsNotSaved = m_records != nullptr ? o.trialsNotStored : 0;
    summary.writesFailed = m_records != nullptr ? o.failedWrites : 0;
    std::vector<double> latencies;
    for (const auto& r : o.results) {
        if (r.usableDecisions > 0) {
            latencies.push_back(r.meanLatencyMs);
        }
    }
    if (!latencies.empty()) {
        std::nth_element(latencies.begin(),
                         latencies.begin() + static_cast<std::ptrdiff_t>(latencies.size() / 2),
                         latencies.end());
        summary.medianLatencyMs = latencies[latencies.size() / 2];
    }
    qCInfo(lcController) << "session ended"
                         << (summary.interrupted ? "(interrupted:" : "(completed") << o.reason
                         << ")" << summary.trials << "trials," << summary.cues.moveCues.successes
                         << "of" << summary.cues.moveCues.n
                         << (summary.cues.fromHandEvents ? "move cues closed by the patient,"
                                                         : "move cues decoded as move,")
                         << summary.cues.assistedClosures << "closed by the assist or the device,"
                         << summary.trialsNotSaved << "not saved";
    if (m_views.summary != nullptr) {
        m_views.summary->setSummary(summary);
    }
    if (m_records != nullptr && m_sink) {
        // The session's row id, read on the worker thread that wrote it (after begin()): the
        // summary's notes and adverse events are stored against it.
        m_records->submit<std::optional<db::RowId>>(
            [sink = m_sink](const db::Connection&) -> Result<std::optional<db::RowId>> {
                return sink->sessionId();
            },
            this,
            [this, summary](Result<std::optional<db::RowId>> id) mutable {
                if (id && *id && m_views.summary != nullptr) {
                    summary.sessionId = **id;
                    m_views.summary->setSummary(summary);
                }
            });
    }
    setStep(Step::Summary);
    Q_EMIT sessionEnded(summary);
}

void SessionController::emergencyStop() {
    if (m_thread) {
        // Thread-safe: the ESTOP frame is written by the session's thread at once.
        m_thread->session()->emergencyStop();
    }
    qCWarning(lcController) << "STOP pressed: e-stop sent";
    if (m_views.live != nullptr) {
        m_views.live->setStopped(true);
    }
    if (m_views.patient != nullptr) {
        m_views.patient->setStopped(true);
    }
}

void SessionController::end(const QString& reason) {
    if (auto* s = session()) {
        s->end(reason.isEmpty() ? tr("ended early") : reason, es::SessionEnd::EndedByTherapist);
    }
}

} // namespace neurohand::app
