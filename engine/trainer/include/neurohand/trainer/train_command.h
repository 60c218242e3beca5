// SPDX-License-Identifier: GPL-3.0-or-later
// What `neurohand-train` (and `neurohand-cli train`, which runs it) does: recordings → windows →
// encoder (the CAE, or a ShallowConvNet) → ONNX encoder → classifier on the latents → bundle.
#pragma once

#include <neurohand/engine/data/windows.h>
#include <neurohand/engine/error.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/trainer/cae.h>
#include <neurohand/trainer/shallow.h>

#include <filesystem>
#include <iosfwd>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace neurohand::trainer {

/// Which network produces the latent.
enum class EncoderKind {
    Cae,     ///< the method's supervised convolutional autoencoder (default)
    Shallow, ///< ShallowConvNet-style log band-power features
};

/// "cae" or "shallow" (the names of --encoder and of model.json training.encoder_kind).
[[nodiscard]] const char* toString(EncoderKind kind) noexcept;

/// Which windows the classifier on the latents is fitted on (model.json training.latent_fit).
enum class LatentFit {
    /// The classifier is fitted on the latents of the encoder's own training windows, which the
    /// supervised encoder has memorised (default: it measured better on unseen runs, see
    /// docs/models/default.md).
    SameWindows,
    /// A share of the training blocks is kept out of the encoder's training and early stopping;
    /// the classifier is fitted on the encoder's latents of those blocks only.
    HeldOutBlocks,
};

/// "held-out-blocks" or "same-windows" (model.json training.latent_fit.mode).
[[nodiscard]] const char* toString(LatentFit fit) noexcept;

/// Parsed command line of neurohand-train.
struct TrainCommand {
    std::vector<std::filesystem::path> data;     ///< labelled recordings
    std::vector<std::filesystem::path> pretrain; ///< unlabelled use: reconstruction pre-training
    std::string labels = "eegmmidb";
    std::filesystem::path out;
    bool overwrite = false;
    double hopSec = 0.25;
    double cueOffsetSec = engine::data::kCueOffsetSec; ///< windows from block onset + this
    bool recentre = true; ///< re-centre each recording by its own reference (RecentreSpec)
    double notchHz = 0.0;
    std::string classifier = "adaboost-real";
    double validationFraction = 0.15;
    LatentFit latentFit = LatentFit::SameWindows;
    /// HeldOutBlocks: share of each class's training blocks (after the validation blocks are
    /// carved off) held out of the encoder for the classifier.
    double classifierShare = 0.3;
    EncoderKind encoder = EncoderKind::Cae;
    CaeOptions cae;
    ShallowOptions shallow;
    TrainOptions train;
    /// When set, train only on the training side of fold `foldIndex` of this protocol, computed
    /// on the windows of `data` exactly as `neurohand-cli compare` computes it.
    std::optional<engine::model::SplitOptions> split;
    std::size_t foldIndex = 0;
    bool help = false;
};

/// Parses arguments (without the program name). Multi-valued options (--data, --pretrain,
/// --train-files, --test-files) take every following argument up to the next "--option".
/// InvalidInput naming the option on unknown options, missing or malformed values, and on an
/// option of one encoder kind given with the other (e.g. --lambda with --encoder shallow).
[[nodiscard]] Result<TrainCommand> parseTrainArguments(std::span<const std::string> arguments);

/// Help text.
[[nodiscard]] std::string trainUsage();

/// Runs the whole command, writing one progress line per epoch to `log` (and a progress bar
/// when `terminal`). Errors: InvalidInput for bad input (no labelled windows of a class, too few
/// windows, bad files), ModelInvalid/Io when the export or the bundle fails; nothing is left at
/// `out` on failure.
[[nodiscard]] Result<void> runTrainCommand(const TrainCommand& command, std::ostream& log,
                                           bool terminal);

} // namespace neurohand::trainer
