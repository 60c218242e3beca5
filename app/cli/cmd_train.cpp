// SPDX-License-Identifier: GPL-3.0-or-later
// neurohand-cli train: runs neurohand-train (the only program linking libtorch, installed next to
// neurohand-cli when built with NEUROHAND_WITH_TRAINER) with the same arguments.
#include "commands.h"
#include "trainer_process.h"

#include <QProcess>
#include <QTextStream>

namespace neurohand::cli {

int runTrain(const QStringList& arguments) {
    const QString trainer = trainerExecutable();
    if (trainer.isEmpty()) {
        if (arguments.contains(QStringLiteral("--help"))) {
            QTextStream(stdout) << "Usage: neurohand-cli train --data FILE... --labels RULE --out "
                                   "BUNDLE [--seed S] [--epochs N] ...\n"
                                   "(the trainer is not installed on this machine)\n";
            return kExitOk;
        }
        return reportError(QStringLiteral("train: the trainer (neurohand-train) is not installed "
                                          "next to neurohand-cli; build with "
                                          "-DNEUROHAND_WITH_TRAINER=ON (needs libtorch-dev and "
                                          "libonnx-dev) or use a trained model bundle"),
                           kExitFailure);
    }
    QProcess process;
    process.setProcessChannelMode(QProcess::ForwardedChannels);
    process.start(trainer, arguments.mid(1));
    if (!process.waitForStarted(10000)) {
        return reportError(
            QStringLiteral("train: cannot start %1: %2").arg(trainer, process.errorString()),
            kExitFailure);
    }
    process.waitForFinished(-1);
    if (process.exitStatus() != QProcess::NormalExit) {
        return reportError(QStringLiteral("train: %1 crashed").arg(trainer), kExitFailure);
    }
    return process.exitCode();
}

} // namespace neurohand::cli
