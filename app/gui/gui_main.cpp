// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand: the therapist's GUI. Composition root: paths, logging, settings, main window.
#include "app_paths.h"
#include "file_logging.h"
#include "workstation.h"

#include <neurohand/engine/version.h>
#include <neurohand/ui/main_window.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QLoggingCategory>
#include <QTextStream>
#include <QTimer>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <optional>

Q_LOGGING_CATEGORY(lcApp, "neurohand.app")

namespace {

constexpr const char* kHelp =
    "Usage: neurohand [options]\n"
    "NeuroHand: brain-computer interface for stroke hand rehabilitation.\n\n"
    "Options:\n"
    "  -h, --help           Show this help and exit.\n"
    "  -v, --version        Print the version and exit.\n"
    "  --data-dir DIR       Data folder (default: the per-user data folder).\n"
    "  --db PATH            SQLite database file or PostgreSQL URL\n"
    "                       (default: DATA-DIR/neurohand.sqlite).\n"
    "  --demo               Demo and training mode: the whole workflow with the simulated\n"
    "                       EPOC+ headset and exoskeleton, a demo therapist and patient,\n"
    "                       records kept apart in DATA-DIR/demo.sqlite.\n"
    "  --kiosk              Full screen for the clinic's touchscreen; only an administrator\n"
    "                       can leave the program.\n"
    "  --page NAME          Open on a page: patients, session, records, reports, settings.\n"
    "  --demo-therapy       With --demo: start an active therapy session by itself (simulated\n"
    "                       headset and hand switched on, electrode check passed, no\n"
    "                       calibration) so that the live therapy screen runs unattended;\n"
    "                       for measurements (packaging/measure-gui-cpu.sh) and screenshots.\n"
    "  --patient-view       Show the patient's full-screen cue view over this screen when a\n"
    "                       therapy starts (with a second display attached it opens there\n"
    "                       by itself).\n";

// SIGTERM (systemd stopping the kiosk, a shutdown) and SIGINT end the program like the window's
// close: the session is ended as interrupted with its trials stored and the hand relaxed.
std::atomic<bool> g_stopRequested{false};

extern "C" void onStopSignal(int) {
    g_stopRequested.store(true);
}

// --help and --version must work without a display, so they are answered before QApplication.
bool answerWithoutDisplay(int argc, char** argv, int& exitCode) {
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--version") == 0 || std::strcmp(argv[i], "-v") == 0) {
            std::printf("neurohand %s\n", neurohand::versionString().data());
            exitCode = 0;
            return true;
        }
        if (std::strcmp(argv[i], "--help") == 0 || std::strcmp(argv[i], "-h") == 0) {
            std::fputs(kHelp, stdout);
            exitCode = 0;
            return true;
        }
    }
    return false;
}

bool haveDisplay() {
    return !qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") ||
           !qEnvironmentVariableIsEmpty("DISPLAY") ||
           !qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY");
}

int run(int argc, char** argv) {
    QApplication app(argc, argv);
    neurohand::app::setApplicationIdentity();
    neurohand::ui::useTouchFont(); // readable at arm's length on the 7–10" touchscreen

    QCommandLineParser parser;
    const QCommandLineOption dataDir(QStringLiteral("data-dir"), QStringLiteral("Data folder."),
                                     QStringLiteral("DIR"));
    const QCommandLineOption database(QStringLiteral("db"), QStringLiteral("Database."),
                                      QStringLiteral("PATH"));
    const QCommandLineOption demo(QStringLiteral("demo"), QStringLiteral("Demo mode."));
    const QCommandLineOption kiosk(QStringLiteral("kiosk"), QStringLiteral("Kiosk mode."));
    parser.addOption(kiosk);
    parser.addOption(dataDir);
    parser.addOption(database);
    const QCommandLineOption page(QStringLiteral("page"), QStringLiteral("First page."),
                                  QStringLiteral("NAME"));
    const QCommandLineOption demoTherapy(QStringLiteral("demo-therapy"),
                                         QStringLiteral("Unattended demo therapy."));
    parser.addOption(demo);
    parser.addOption(page);
    parser.addOption(demoTherapy);
    const QCommandLineOption patientView(QStringLiteral("patient-view"),
                                         QStringLiteral("Patient view over this screen."));
    parser.addOption(patientView);
    if (!parser.parse(QCoreApplication::arguments())) {
        std::fprintf(stderr, "neurohand: %s (see --help)\n", qPrintable(parser.errorText()));
        return 2;
    }

    const auto paths = neurohand::app::resolvePaths(parser.value(dataDir), parser.value(database));
    neurohand::app::publishPaths(paths);
    app.setProperty("neurohandDemo", parser.isSet(demo));
    if (auto logging = neurohand::app::installFileLogging(paths.logFile); !logging) {
        std::fprintf(stderr, "neurohand: %s\n", logging.error().message().c_str());
    }
    qCInfo(lcApp) << "NeuroHand" << QCoreApplication::applicationVersion() << "starting;"
                  << "data" << paths.dataDir << "database" << paths.database
                  << (parser.isSet(demo) ? "demo mode" : "");

    std::optional<neurohand::ui::MainWindow::Page> firstPage;
    if (parser.isSet(page)) {
        firstPage = neurohand::ui::MainWindow::pageFromKey(parser.value(page));
        if (!firstPage) {
            std::fprintf(stderr, "neurohand: unknown page '%s' (see --help)\n",
                         qPrintable(parser.value(page)));
            return 2;
        }
    }

    neurohand::app::WorkstationOptions options;
    options.paths = paths;
    options.demo = parser.isSet(demo);
    options.kiosk = parser.isSet(kiosk);
    if (parser.isSet(demoTherapy) && !options.demo) {
        std::fprintf(stderr, "neurohand: --demo-therapy needs --demo\n");
        return 2;
    }
    options.demoTherapy = parser.isSet(demoTherapy);
    options.patientViewOnTouchscreen = parser.isSet(patientView);
    options.guideFile = neurohand::app::userGuidePath();
    if (firstPage) {
        options.startPage = static_cast<int>(*firstPage);
    }
    auto workstation = std::make_unique<neurohand::app::Workstation>(options);
    if (auto started = workstation->start(); !started) {
        qCWarning(lcApp) << "records unavailable:" << started.error().message().c_str();
    }
    if (options.kiosk) {
        workstation->window().showFullScreen();
    } else {
        workstation->window().show();
    }
    std::signal(SIGTERM, onStopSignal);
    std::signal(SIGINT, onStopSignal);
    QTimer stopWatch;
    QObject::connect(&stopWatch, &QTimer::timeout, &app, [] {
        if (g_stopRequested.load()) {
            qCWarning(lcApp) << "stop signal received: ending";
            QCoreApplication::exit(0);
        }
    });
    stopWatch.start(200);
    const int code = QApplication::exec();
    workstation.reset(); // relax the hand and stop the engine thread before the window goes
    qCInfo(lcApp) << "NeuroHand exiting with code" << code;
    neurohand::app::uninstallFileLogging();
    return code;
}

} // namespace

int main(int argc, char** argv) {
    int exitCode = 0;
    if (answerWithoutDisplay(argc, argv, exitCode)) {
        return exitCode;
    }
    if (!haveDisplay()) {
        std::fputs("neurohand: no display found (DISPLAY, WAYLAND_DISPLAY and QT_QPA_PLATFORM are "
                   "unset); run 'neurohand-cli demo' for the headless demo\n",
                   stderr);
        return 3;
    }
    try {
        return run(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "neurohand: internal error: %s\n", e.what());
        return 1;
    }
}
