// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/encoder.h>
#include <neurohand/engine/model/metrics.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/window_decoder.h>
#include <neurohand/engine/model/windows_io.h>
#include <neurohand/engine/version.h>
#include <neurohand/trainer/onnx_export.h>
#include <neurohand/trainer/train_command.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>
#include <sstream>

namespace neurohand::trainer {

namespace fs = std::filesystem;
namespace model = engine::model;

namespace {

Result<double> number(const std::string& option, const std::string& text) {
    double value = 0.0;
    const auto* end = text.data() + text.size();
    const auto [ptr, ec] = std::from_chars(text.data(), end, value);
    if (ec != std::errc() || ptr != end || !std::isfinite(value)) {
        return fail(ErrorCode::InvalidInput, option + ": '" + text + "' is not a number");
    }
    return value;
}

Result<int> integer(const std::string& option, const std::string& text, int minimum) {
    auto v = number(option, text);
    if (!v) {
        return std::unexpected(v.error());
    }
    if (*v != std::floor(*v) || *v < minimum || *v > 1e9) {
        return fail(ErrorCode::InvalidInput,
                    option + ": '" + text +
                        "' must be a whole number >= " + std::to_string(minimum));
    }
    return static_cast<int>(*v);
}

std::string fixed(double v, int digits) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(digits) << v;
    return s.str();
}

nlohmann::json toJson(const model::Estimate& e) {
    return {{"value", e.value}, {"ci95", {e.low, e.high}}};
}

// Decorrelates the classifier's block split from the validation split of the same seed.
constexpr std::uint64_t kClassifierSplitSalt = 0xC1A551F1E5ULL;

std::array<std::size_t, 2> countPerClass(const model::WindowDataset& dataset,
                                         const std::vector<std::size_t>& indices) {
    std::array<std::size_t, 2> counts = {0, 0};
    for (const std::size_t i : indices) {
        ++counts[dataset.labels[i] == 1 ? 1 : 0];
    }
    return counts;
}

// {file: [block ids]} of the windows at `indices` (blockKey() = file#id).
nlohmann::json blocksByFile(const model::WindowDataset& dataset,
                            const std::vector<std::size_t>& indices) {
    std::map<std::string, std::set<int>> byFile;
    for (const std::size_t i : indices) {
        byFile[dataset.files[i]].insert(dataset.groups[i]);
    }
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [file, blocks] : byFile) {
        out[file] = std::vector<int>(blocks.begin(), blocks.end());
    }
    return out;
}

// The trained network behind one interface: export, libtorch reference latents, summary.
struct TrainedEncoder {
    int bestEpoch = 0;
    int epochsRun = 0;
    double seconds = 0.0;
    std::function<Result<void>(const fs::path&, OnnxPrecision)> exportOnnx;
    std::function<model::FeatureMatrix(const model::WindowDataset&,
                                       const std::vector<std::size_t>&)>
        encodeWithTorch;
};

} // namespace

const char* toString(EncoderKind kind) noexcept {
    return kind == EncoderKind::Shallow ? "shallow" : "cae";
}

const char* toString(LatentFit fit) noexcept {
    return fit == LatentFit::SameWindows ? "same-windows" : "held-out-blocks";
}

std::string trainUsage() {
    return "Usage: neurohand-train --data FILE... --labels RULE --out BUNDLE [options]\n"
           "Trains an encoder (the supervised convolutional autoencoder, or a ShallowConvNet)\n"
           "and a classifier on its latents, and writes a model bundle (encoder.onnx,\n"
           "encoder_fp16.onnx, classifier.xml, preprocess.json, model.json).\n\n"
           "  --data FILE...          labelled recordings "
           "(EDF/BDF/GDF/BrainVision/XDF/WAY-EEG-GAL)\n"
           "  --labels RULE           eegmmidb | way-eeg-gal | T0=rest,T1=move,... (default "
           "eegmmidb)\n"
           "  --out BUNDLE            bundle folder to create\n"
           "  --overwrite             replace an existing bundle\n"
           "  --encoder cae|shallow   the network producing the latent (default cae):\n"
           "                          cae = the method's supervised convolutional autoencoder;\n"
           "                          shallow = ShallowConvNet (Schirrmeister et al. 2017):\n"
           "                          temporal conv -> spatial conv -> batch norm -> square ->\n"
           "                          mean-pool -> log, trained with a linear head\n"
           "                          (cross-entropy); latent = the log-power features\n"
           "  --seed S                random seed (default 1)\n"
           "  --epochs N              supervised epochs (default 60)\n"
           "  --dropout P             cae: before the latent and in the head; shallow: before\n"
           "                          the head (default 0.5)\n"
           "  CAE only:\n"
           "  --lambda L              loss = MSE + L * cross-entropy (default 1)\n"
           "  --latent D              latent size (default 64)\n"
           "  --global-pool           average the last conv block over time before the latent\n"
           "  --pretrain FILE...      recordings for reconstruction-only pre-training\n"
           "  --pretrain-epochs N     epochs of that pre-training (default 0)\n"
           "  ShallowConvNet only (latent = filters x pooled steps, 40 x 11 = 440 by default):\n"
           "  --shallow-filters N     temporal and spatial filters (default 40)\n"
           "  --shallow-kernel K      temporal kernel, samples at 250 Hz (default 25)\n"
           "  --shallow-pool K        mean-pool length, samples (default 75)\n"
           "  --shallow-stride S      mean-pool stride, samples (default 15)\n"
           "  --shallow-factorised    train the published temporal conv -> spatial conv pair\n"
           "                          instead of the one 12 -> N conv [1, K] it equals (slower)\n"
           "  Both:\n"
           "  --lr R                  AdamW learning rate (default 1e-3)\n"
           "  --weight-decay W        AdamW weight decay (default 1e-2)\n"
           "  --batch B               batch size (default 64)\n"
           "  --patience N            early stopping patience in epochs (default 10)\n"
           "  --noise S               Gaussian noise std on normalised inputs (default 0.1)\n"
           "  --channel-dropout P     probability of zeroing a channel (default 0.1)\n"
           "  --hop SEC               hop between window starts (default 0.25)\n"
           "  --cue-offset SEC        windows start from block onset + SEC (default 0.5)\n"
           "  --recentre on|off       re-centre each recording by its own reference covariance\n"
           "                          (Euclidean alignment; default on)\n"
           "  --notch HZ              mains notch (default none)\n"
           "  --classifier KIND       classifier on the latents (default adaboost-real); the\n"
           "                          window decoders mdm, csp+KIND and ts+KIND are trained by\n"
           "                          neurohand-cli train itself, without libtorch\n"
           "  --latent-fit same|held-out\n"
           "                          same (default): the classifier is fitted on the latents of\n"
           "                          the encoder's own training windows (which it memorised);\n"
           "                          held-out: on latents of training blocks the encoder never\n"
           "                          saw (--classifier-share of them, kept out of its training\n"
           "                          and early stopping)\n"
           "  --classifier-share F    held-out: share of the training blocks held out for the\n"
           "                          classifier (default 0.3)\n"
           "  --validation F          share of training blocks for early stopping and the\n"
           "                          classifier's hyper-parameters (default 0.15)\n"
           "  --threads N             libtorch threads (default 2)\n"
           "  --protocol a|b|c|d --fold K [--folds N] [--group-by file|run|subject]\n"
           "     [--train-files F...] [--test-files F...]\n"
           "                          train only on the training side of fold K (used by "
           "compare)\n";
}

Result<TrainCommand> parseTrainArguments(std::span<const std::string> arguments) {
    TrainCommand c;
    model::SplitOptions split;
    bool haveSplit = false;
    std::set<std::string> caeOnly;
    std::set<std::string> shallowOnly;
    bool shareGiven = false;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& option = arguments[i];
        if (option == "--lambda" || option == "--latent" || option == "--global-pool" ||
            option == "--pretrain" || option == "--pretrain-epochs") {
            caeOnly.insert(option);
        } else if (option.starts_with("--shallow-")) {
            shallowOnly.insert(option);
        }
        const auto many = [&]() {
            std::vector<std::string> values;
            while (i + 1 < arguments.size() && !arguments[i + 1].starts_with("--")) {
                values.push_back(arguments[++i]);
            }
            return values;
        };
        const auto one = [&]() -> Result<std::string> {
            if (i + 1 >= arguments.size()) {
                return fail(ErrorCode::InvalidInput, option + ": missing value");
            }
            return arguments[++i];
        };
        if (option == "--help" || option == "-h") {
            c.help = true;
            continue;
        }
        if (option == "--overwrite") {
            c.overwrite = true;
            continue;
        }
        if (option == "--global-pool") {
            c.cae.globalPool = true;
            continue;
        }
        if (option == "--shallow-factorised") {
            c.shallow.factorised = true;
            continue;
        }
        if (option == "--data" || option == "--pretrain") {
            auto values = many();
            if (values.empty()) {
                return fail(ErrorCode::InvalidInput, option + ": needs at least one file");
            }
            auto& target = option == "--data" ? c.data : c.pretrain;
            target.insert(target.end(), values.begin(), values.end());
            continue;
        }
        if (option == "--train-files" || option == "--test-files") {
            auto values = many();
            if (values.empty()) {
                return fail(ErrorCode::InvalidInput, option + ": needs at least one file");
            }
            (option == "--train-files" ? split.trainFiles : split.testFiles) = values;
            continue;
        }
        auto value = one();
        if (!value) {
            return std::unexpected(value.error());
        }
        Result<void> ok;
        const auto setNumber = [&](double& target, double lo, double hi) {
            auto v = number(option, *value);
            if (!v) {
                ok = std::unexpected(v.error());
            } else if (*v < lo || *v > hi) {
                ok = fail(ErrorCode::InvalidInput, option + ": " + *value + " is outside [" +
                                                       fixed(lo, 4) + ", " + fixed(hi, 4) + "]");
            } else {
                target = *v;
            }
        };
        const auto setInt = [&](int& target, int lo) {
            auto v = integer(option, *value, lo);
            if (!v) {
                ok = std::unexpected(v.error());
            } else {
                target = *v;
            }
        };
        if (option == "--encoder") {
            if (*value == "cae") {
                c.encoder = EncoderKind::Cae;
            } else if (*value == "shallow") {
                c.encoder = EncoderKind::Shallow;
            } else {
                return fail(ErrorCode::InvalidInput,
                            "--encoder: '" + *value + "' is not cae or shallow");
            }
        } else if (option == "--shallow-filters") {
            setInt(c.shallow.temporalFilters, 1);
            c.shallow.spatialFilters = c.shallow.temporalFilters;
        } else if (option == "--shallow-kernel") {
            setInt(c.shallow.temporalKernel, 1);
        } else if (option == "--shallow-pool") {
            setInt(c.shallow.poolKernel, 1);
        } else if (option == "--shallow-stride") {
            setInt(c.shallow.poolStride, 1);
        } else if (option == "--labels") {
            c.labels = *value;
        } else if (option == "--out") {
            c.out = *value;
        } else if (option == "--seed") {
            int seed = 0;
            setInt(seed, 0);
            c.train.seed = static_cast<std::uint64_t>(seed);
            split.seed = c.train.seed;
        } else if (option == "--epochs") {
            setInt(c.train.epochs, 1);
        } else if (option == "--lambda") {
            setNumber(c.train.lambda, 0.0, 1000.0);
        } else if (option == "--latent") {
            setInt(c.cae.latentDims, 2);
        } else if (option == "--dropout") {
            setNumber(c.cae.dropout, 0.0, 0.95);
            c.shallow.dropout = c.cae.dropout;
        } else if (option == "--lr") {
            setNumber(c.train.learningRate, 1e-7, 1.0);
        } else if (option == "--weight-decay") {
            setNumber(c.train.weightDecay, 0.0, 10.0);
        } else if (option == "--batch") {
            setInt(c.train.batchSize, 2);
        } else if (option == "--patience") {
            setInt(c.train.patience, 1);
        } else if (option == "--noise") {
            setNumber(c.train.noiseStd, 0.0, 10.0);
        } else if (option == "--channel-dropout") {
            setNumber(c.train.channelDropout, 0.0, 0.9);
        } else if (option == "--hop") {
            setNumber(c.hopSec, 0.01, 10.0);
        } else if (option == "--cue-offset") {
            setNumber(c.cueOffsetSec, 0.0, 10.0);
        } else if (option == "--recentre") {
            if (*value != "on" && *value != "off") {
                return fail(ErrorCode::InvalidInput, "--recentre: expected on or off");
            }
            c.recentre = *value == "on";
        } else if (option == "--notch") {
            setNumber(c.notchHz, 0.0, 1000.0);
        } else if (option == "--pretrain-epochs") {
            setInt(c.train.pretrainEpochs, 0);
        } else if (option == "--classifier") {
            c.classifier = *value;
        } else if (option == "--latent-fit") {
            if (*value != "held-out" && *value != "same") {
                return fail(ErrorCode::InvalidInput,
                            "--latent-fit: '" + *value + "' is not same or held-out");
            }
            c.latentFit = *value == "same" ? LatentFit::SameWindows : LatentFit::HeldOutBlocks;
        } else if (option == "--classifier-share") {
            setNumber(c.classifierShare, 0.05, 0.8);
            shareGiven = true;
        } else if (option == "--validation") {
            setNumber(c.validationFraction, 0.0, 0.5);
        } else if (option == "--threads") {
            setInt(c.train.threads, 1);
        } else if (option == "--protocol") {
            auto p = model::parseProtocol(*value);
            if (!p) {
                return std::unexpected(p.error());
            }
            split.protocol = *p;
            haveSplit = true;
        } else if (option == "--fold") {
            int fold = 0;
            setInt(fold, 0);
            c.foldIndex = static_cast<std::size_t>(fold);
        } else if (option == "--folds") {
            int folds = 0;
            setInt(folds, 2);
            split.folds = static_cast<std::size_t>(folds);
        } else if (option == "--group-by") {
            auto g = model::parseGroupBy(*value);
            if (!g) {
                return std::unexpected(g.error());
            }
            split.groupBy = *g;
        } else {
            return fail(ErrorCode::InvalidInput, "unknown option '" + option + "'");
        }
        if (!ok) {
            return std::unexpected(ok.error());
        }
    }
    if (c.help) {
        return c;
    }
    if (c.data.empty()) {
        return fail(ErrorCode::InvalidInput, "--data: at least one recording is needed");
    }
    if (c.out.empty()) {
        return fail(ErrorCode::InvalidInput, "--out: the bundle folder is needed");
    }
    const auto& mismatched = c.encoder == EncoderKind::Shallow ? caeOnly : shallowOnly;
    if (!mismatched.empty()) {
        return fail(ErrorCode::InvalidInput,
                    *mismatched.begin() + ": not an option of --encoder " + toString(c.encoder));
    }
    if (shareGiven && c.latentFit != LatentFit::HeldOutBlocks) {
        return fail(ErrorCode::InvalidInput, "--classifier-share: only with --latent-fit held-out");
    }
    if (c.encoder == EncoderKind::Shallow && shallowPooledLength(c.shallow) < 1) {
        return fail(ErrorCode::InvalidInput, "--shallow-kernel/--shallow-pool: a " +
                                                 std::to_string(c.shallow.samples) +
                                                 "-sample window leaves no pooling step");
    }
    auto spec = model::parseWindowDecoder(c.classifier);
    if (!spec) {
        return fail(ErrorCode::InvalidInput, "--classifier: " + spec.error().detail);
    }
    if (spec->has_value()) {
        return fail(ErrorCode::InvalidInput,
                    "--classifier " + c.classifier +
                        ": a window decoder (covariance / CSP / tangent-space features, not the "
                        "CAE latent); train it with neurohand-cli train, which needs no libtorch");
    }
    if (auto k = model::makeClassifier(c.classifier); !k) {
        return fail(ErrorCode::InvalidInput, "--classifier: " + k.error().detail);
    }
    if (haveSplit) {
        split.validationFraction = c.validationFraction;
        c.split = split;
    }
    return c;
}

Result<void> runTrainCommand(const TrainCommand& command, std::ostream& log, bool terminal) {
    const auto start = std::chrono::steady_clock::now();
    const auto seconds = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    auto rule = engine::data::LabelRule::parse(command.labels);
    if (!rule) {
        return fail(ErrorCode::InvalidInput, "--labels: " + rule.error().detail);
    }
    std::error_code ec;
    if (fs::exists(command.out, ec) && !command.overwrite) {
        return fail(ErrorCode::InvalidInput,
                    command.out.string() + ": already exists (use --overwrite to replace it)");
    }
    engine::dsp::PreprocessConfig config;
    config.notchHz = command.notchHz;
    engine::data::WindowOptions windowOptions;
    windowOptions.windowSec = static_cast<double>(command.cae.samples) / config.targetRateHz;
    windowOptions.hopSec = command.hopSec;
    windowOptions.cueOffsetSec = command.cueOffsetSec;
    config.recentre.enabled = command.recentre;

    std::vector<Eigen::MatrixXd> references;
    auto loaded =
        model::loadLabelledWindows(command.data, *rule, config, windowOptions, true, &references);
    if (!loaded) {
        return std::unexpected(loaded.error());
    }
    model::WindowDataset dataset = std::move(*loaded);
    config.inputRateHz = 0.0;
    if (config.recentre.enabled) {
        config.recentre.reference = model::pooledReference(references);
    }
    // Training and validation sides.
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    std::string sideDescription;
    if (command.split) {
        auto folds = model::makeFolds(dataset, *command.split);
        if (!folds) {
            return std::unexpected(folds.error());
        }
        if (command.foldIndex >= folds->size()) {
            return fail(ErrorCode::InvalidInput, "--fold " + std::to_string(command.foldIndex) +
                                                     ": the protocol has " +
                                                     std::to_string(folds->size()) + " folds");
        }
        const model::Fold& fold = (*folds)[command.foldIndex];
        train = fold.train;
        validation = fold.validation;
        sideDescription = std::string(model::toString(command.split->protocol)) + " fold " +
                          std::to_string(command.foldIndex) + " (" + fold.name + ")";
    } else {
        std::vector<std::size_t> all(dataset.size());
        for (std::size_t i = 0; i < all.size(); ++i) {
            all[i] = i;
        }
        model::splitBlocks(dataset, all, command.validationFraction, command.train.seed, train,
                           validation);
        sideDescription = "all windows; " + fixed(100.0 * command.validationFraction, 0) +
                          " % of blocks held out for early stopping";
    }
    const std::array<std::size_t, 2> perClass = countPerClass(dataset, train);
    if (perClass[0] < 10 || perClass[1] < 10) {
        return fail(ErrorCode::InvalidInput,
                    "too few training windows per class (rest " + std::to_string(perClass[0]) +
                        ", move " + std::to_string(perClass[1]) + "; at least 10 each are needed)");
    }
    // held-out: the classifier does not see what the encoder memorised of its own training
    // windows, because it gets blocks the encoder never sees; see docs/models/default.md.
    std::vector<std::size_t> encoderTrain = train;
    std::vector<std::size_t> classifierTrain = train;
    if (command.latentFit == LatentFit::HeldOutBlocks) {
        model::splitBlocks(dataset, train, command.classifierShare,
                           command.train.seed ^ kClassifierSplitSalt, encoderTrain,
                           classifierTrain);
        const std::array<std::size_t, 2> enc = countPerClass(dataset, encoderTrain);
        const std::array<std::size_t, 2> cls = countPerClass(dataset, classifierTrain);
        if (std::min(enc[0], enc[1]) < 10 || std::min(cls[0], cls[1]) < 5) {
            return fail(ErrorCode::InvalidInput,
                        "--classifier-share " + fixed(command.classifierShare, 2) +
                            " leaves the encoder rest " + std::to_string(enc[0]) + " / move " +
                            std::to_string(enc[1]) + " windows and the classifier rest " +
                            std::to_string(cls[0]) + " / move " + std::to_string(cls[1]) +
                            " (at least 10 and 5 per class are needed; or --latent-fit same)");
        }
    }
    const model::Normalisation norm = model::computeNormalisation(dataset, train);
    model::normalise(dataset, norm);
    config.normMean = norm.mean;
    config.normStd = norm.std;

    const bool shallow = command.encoder == EncoderKind::Shallow;
    model::WindowDataset unlabelled;
    if (!shallow && !command.pretrain.empty() && command.train.pretrainEpochs > 0) {
        auto pre =
            model::loadLabelledWindows(command.pretrain, *rule, config, windowOptions, false);
        if (!pre) {
            return std::unexpected(pre.error());
        }
        unlabelled = std::move(*pre); // normalised with the training statistics
    }
    log << "neurohand-train: " << dataset.size() << " windows from " << command.data.size()
        << " file(s); training on " << train.size() << " (rest " << perClass[0] << ", move "
        << perClass[1] << "), validating on " << validation.size() << "; " << sideDescription
        << '\n';
    if (command.latentFit == LatentFit::HeldOutBlocks) {
        log << "neurohand-train: encoder on " << encoderTrain.size() << " of them, classifier on "
            << classifierTrain.size() << " windows of " << fixed(100.0 * command.classifierShare, 0)
            << " % of the training blocks, which the encoder never sees\n";
    }
    if (!unlabelled.empty()) {
        log << "neurohand-train: reconstruction pre-training on " << unlabelled.size()
            << " windows from " << command.pretrain.size() << " file(s), labels unused\n";
    }
    log.flush();

    Progress progress;
    progress.onEpoch = [&](const EpochReport& r) {
        if (terminal) {
            log << "\r\033[K";
        }
        log << (r.pretraining ? "pretrain " : "epoch ") << std::setw(3) << r.epoch << '/'
            << r.epochs;
        if (shallow) {
            log << "  ce " << fixed(r.trainCe, 4) << "  | val ce " << fixed(r.validationCe, 4)
                << " acc " << fixed(r.validationAccuracy, 3) << (r.improved ? " *" : "  ");
        } else {
            log << "  mse " << fixed(r.trainMse, 4);
        }
        if (!r.pretraining && !shallow) {
            log << "  ce " << fixed(r.trainCe, 4) << "  | val mse " << fixed(r.validationMse, 4)
                << " ce " << fixed(r.validationCe, 4) << " acc " << fixed(r.validationAccuracy, 3)
                << (r.improved ? " *" : "  ");
        }
        log << "  | " << fixed(r.elapsedSec, 1) << " s elapsed, ~" << fixed(r.remainingSec, 0)
            << " s left\n";
        log.flush();
    };
    if (terminal) {
        progress.onBatch = [&](double fraction) {
            const int filled = static_cast<int>(fraction * 30.0);
            log << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
                << std::string(static_cast<std::size_t>(30 - filled), '.') << "] "
                << static_cast<int>(fraction * 100.0) << " %";
            log.flush();
        };
    }
    TrainedEncoder trained;
    if (shallow) {
        auto net = trainShallow(dataset, encoderTrain, validation, command.shallow, command.train,
                                progress);
        if (!net) {
            return std::unexpected(net.error());
        }
        trained.bestEpoch = net->bestEpoch;
        trained.epochsRun = net->epochsRun;
        trained.seconds = net->seconds;
        trained.exportOnnx = [m = net->model](const fs::path& p, OnnxPrecision precision) mutable {
            return exportEncoderOnnx(m, p, precision);
        };
        trained.encodeWithTorch = [m = net->model](const model::WindowDataset& d,
                                                   const std::vector<std::size_t>& idx) mutable {
            return encodeWithTorch(m, d, idx);
        };
    } else {
        auto cae = trainCae(dataset, encoderTrain, validation, unlabelled, command.cae,
                            command.train, progress);
        if (!cae) {
            return std::unexpected(cae.error());
        }
        trained.bestEpoch = cae->bestEpoch;
        trained.epochsRun = cae->epochsRun;
        trained.seconds = cae->seconds;
        trained.exportOnnx = [m = cae->model](const fs::path& p, OnnxPrecision precision) mutable {
            return exportEncoderOnnx(m, p, precision);
        };
        trained.encodeWithTorch = [m = cae->model](const model::WindowDataset& d,
                                                   const std::vector<std::size_t>& idx) mutable {
            return encodeWithTorch(m, d, idx);
        };
    }
    const double trainSeconds = trained.seconds;
    log << "neurohand-train: " << (shallow ? "ShallowConvNet" : "CAE") << " trained in "
        << fixed(trainSeconds, 1) << " s, best epoch " << trained.bestEpoch << " of "
        << trained.epochsRun << '\n';

    // Export to a scratch folder, then check OpenCV dnn reproduces the libtorch latents.
    const fs::path scratch =
        fs::temp_directory_path() /
        ("neurohand-train-" +
         std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    fs::create_directories(scratch, ec);
    struct Cleanup {
        fs::path path;
        ~Cleanup() {
            std::error_code e;
            fs::remove_all(path, e);
        }
    } cleanup{scratch};
    const fs::path onnx32 = scratch / model::kEncoderFile;
    const fs::path onnx16 = scratch / model::kEncoderFp16File;
    if (auto ok = trained.exportOnnx(onnx32, OnnxPrecision::Float32); !ok) {
        return ok;
    }
    if (auto ok = trained.exportOnnx(onnx16, OnnxPrecision::Float16); !ok) {
        return ok;
    }
    auto encoder = model::OnnxEncoder::load(onnx32, command.cae.channels, command.cae.samples);
    if (!encoder) {
        return std::unexpected(encoder.error());
    }
    std::vector<std::size_t> all(dataset.size());
    for (std::size_t i = 0; i < all.size(); ++i) {
        all[i] = i;
    }
    const model::FeatureMatrix torchLatents = trained.encodeWithTorch(dataset, all);
    auto latents = encoder->encodeAll(dataset.samples);
    if (!latents) {
        return std::unexpected(latents.error());
    }
    const double maxDiff = (torchLatents - *latents).cwiseAbs().maxCoeff();
    log << "neurohand-train: OpenCV dnn vs libtorch latent, max |difference| " << maxDiff << '\n';
    if (!(maxDiff < 1e-3)) {
        return fail(ErrorCode::ModelInvalid,
                    "exported encoder differs from the trained one (max |difference| " +
                        std::to_string(maxDiff) + ")");
    }
    // Classifier on the latents of classifierTrain; hyper-parameters chosen on the validation
    // blocks (the encoder never trained on them: they only chose its best epoch).
    const auto rows = [&](const std::vector<std::size_t>& idx) {
        model::FeatureMatrix m(static_cast<Eigen::Index>(idx.size()), latents->cols());
        for (std::size_t r = 0; r < idx.size(); ++r) {
            m.row(static_cast<Eigen::Index>(r)) = latents->row(static_cast<Eigen::Index>(idx[r]));
        }
        return m;
    };
    const model::FeatureMatrix trainX = rows(classifierTrain);
    const model::FeatureMatrix valX = rows(validation);
    const std::vector<int> trainY = model::labelsAt(dataset, classifierTrain);
    const std::vector<int> valY = model::labelsAt(dataset, validation);
    std::unique_ptr<model::Classifier> best;
    double bestAcc = -1.0;
    std::string lastError;
    for (const model::Params& p : model::parameterGrid(command.classifier)) {
        auto k = model::makeClassifier(command.classifier, p);
        if (!k) {
            return std::unexpected(k.error());
        }
        if (auto ok = (*k)->fit(trainX, trainY); !ok) {
            lastError = ok.error().detail;
            continue;
        }
        const std::vector<int> predicted = (*k)->predictAll(valX);
        const double acc = model::metricsFrom(model::confusionMatrix(valY, predicted)).accuracy;
        if (acc > bestAcc || validation.empty()) {
            bestAcc = acc;
            best = std::move(*k);
        }
        if (validation.empty()) {
            break;
        }
    }
    if (!best) {
        return fail(ErrorCode::InvalidInput, command.classifier + ": " + lastError);
    }
    const std::vector<int> trainPred = best->predictAll(trainX);
    const std::vector<int> valPred = best->predictAll(valX);
    std::vector<std::string> valBlocks;
    for (const std::size_t i : validation) {
        valBlocks.push_back(dataset.blockKey(i));
    }
    const model::MetricsWithCi valMetrics =
        model::bootstrapMetrics(valY, valPred, valBlocks, 1000, command.train.seed);
    const double trainAcc = model::metricsFrom(model::confusionMatrix(trainY, trainPred)).accuracy;
    const bool heldOut = command.latentFit == LatentFit::HeldOutBlocks;
    log << "neurohand-train: " << command.classifier << " (" << model::toString(best->params())
        << ") accuracy on the " << classifierTrain.size() << " latents it was fitted on ("
        << (heldOut ? "blocks the encoder never saw" : "the encoder's own training windows") << ") "
        << fixed(trainAcc, 3) << "; on the " << validation.size() << " held-out validation latents "
        << fixed(valMetrics.accuracy.value, 3) << " [" << fixed(valMetrics.accuracy.low, 3) << ", "
        << fixed(valMetrics.accuracy.high, 3) << "]";
    double encoderWindowsAcc = trainAcc;
    if (heldOut) {
        encoderWindowsAcc =
            model::metricsFrom(model::confusionMatrix(model::labelsAt(dataset, encoderTrain),
                                                      best->predictAll(rows(encoderTrain))))
                .accuracy;
        log << "; on the encoder's " << encoderTrain.size() << " training windows (not fitted on) "
            << fixed(encoderWindowsAcc, 3);
    }
    log << '\n';

    model::BundleParts parts;
    parts.encoderOnnx = onnx32;
    parts.encoderFp16Onnx = onnx16;
    parts.classifier = best.get();
    parts.preprocess = config;
    model::ModelInfo& info = parts.info;
    info.createdUtc = model::utcNow();
    info.generator = std::string("neurohand-train ") + std::string(neurohand::versionString());
    info.classifierKind = command.classifier;
    info.labelRule = command.labels;
    info.channels = command.cae.channels;
    info.samples = command.cae.samples;
    info.latentDims = encoder->latentDims();
    for (const auto& file : command.data) {
        auto hash = model::sha256OfFile(file);
        if (!hash) {
            return std::unexpected(hash.error());
        }
        std::size_t windows = 0;
        for (const std::size_t i : all) {
            windows += dataset.files[i] == file.string() ? 1U : 0U;
        }
        info.trainingFiles.push_back({file.string(), *hash, windows});
    }
    info.windowsPerClass = {{"rest", perClass[0]}, {"move", perClass[1]}};
    nlohmann::json latentFit = {
        {"mode", toString(command.latentFit)},
        {"encoder_windows", encoderTrain.size()},
        {"classifier_windows", classifierTrain.size()},
        {"validation_windows", validation.size()},
        {"encoder_blocks", blocksByFile(dataset, encoderTrain)},
        {"classifier_blocks", blocksByFile(dataset, classifierTrain)},
        {"validation_blocks", blocksByFile(dataset, validation)},
        {"classifier_params_chosen_on", "validation_blocks (early stopping of the encoder)"}};
    if (heldOut) {
        latentFit["classifier_share"] = command.classifierShare;
    }
    info.training = {{"side", sideDescription},
                     {"encoder_kind", toString(command.encoder)},
                     {"windows_total", dataset.size()},
                     {"seed", command.train.seed},
                     {"epochs_max", command.train.epochs},
                     {"epochs_run", trained.epochsRun},
                     {"best_epoch", trained.bestEpoch},
                     {"learning_rate", command.train.learningRate},
                     {"weight_decay", command.train.weightDecay},
                     {"batch_size", command.train.batchSize},
                     {"patience", command.train.patience},
                     {"noise_std", command.train.noiseStd},
                     {"channel_dropout", command.train.channelDropout},
                     {"hop_sec", command.hopSec},
                     {"cue_offset_sec", command.cueOffsetSec},
                     {"recentre", command.recentre ? "euclidean: each recording by its own "
                                                     "unlabelled reference; stored reference = "
                                                     "mean of theirs"
                                                   : "off"},
                     {"threads", command.train.threads},
                     {"encoder_train_seconds", trainSeconds},
                     {"classifier_params", model::toString(best->params())},
                     {"latent_fit", latentFit},
                     {"onnx_fp32_max_abs_diff", maxDiff},
                     {"encoder_fp16",
                      "float16 weights cast to float32 in the graph; OpenCV 4.6 dnn cannot "
                      "import FLOAT16 initializers, so the run time uses encoder.onnx"}};
    if (shallow) {
        const ShallowOptions& o = command.shallow;
        info.training["shallow"] = {
            {"loss", "balanced cross-entropy of a linear head on the latent"},
            {"form", o.factorised ? "factorised: temporal conv then spatial conv"
                                  : "folded: one conv channels -> spatial_filters [1, kernel]"},
            {"temporal_filters", o.temporalFilters},
            {"temporal_kernel", o.temporalKernel},
            {"spatial_filters", o.spatialFilters},
            {"pool_kernel", o.poolKernel},
            {"pool_stride", o.poolStride},
            {"pooled_length", shallowPooledLength(o)},
            {"log_epsilon", o.logEpsilon},
            {"dropout", o.dropout},
            {"latent", "log mean-power features, filter-major (filter * pooled_length + step)"}};
    } else {
        info.training["pretrain_epochs"] = unlabelled.empty() ? 0 : command.train.pretrainEpochs;
        info.training["pretrain_windows"] = unlabelled.size();
        info.training["lambda"] = command.train.lambda;
        info.training["dropout"] = command.cae.dropout;
        info.training["latent_dims"] = command.cae.latentDims;
        info.training["filters"] = command.cae.filters;
        info.training["kernels"] = command.cae.kernels;
        info.training["pool"] = command.cae.pool;
        info.training["global_pool"] = command.cae.globalPool;
        info.training["cae_train_seconds"] = trainSeconds;
    }
    info.metrics = {{"protocol", "validation = held-out blocks of the training files (grouped; "
                                 "not an independent test)"},
                    {"train_accuracy", trainAcc},
                    {"train_accuracy_of", heldOut ? "classifier_blocks (not seen by the encoder)"
                                                  : "the encoder's training windows"},
                    {"encoder_windows_accuracy", encoderWindowsAcc},
                    {"validation_windows", validation.size()},
                    {"validation_accuracy", toJson(valMetrics.accuracy)},
                    {"validation_f1", toJson(valMetrics.f1)},
                    {"validation_macro_f1", toJson(valMetrics.macroF1)},
                    {"validation_confusion", valMetrics.confusion.counts}};
    if (auto ok = model::writeBundle(command.out, parts, command.overwrite); !ok) {
        return ok;
    }
    log << "neurohand-train: wrote " << command.out.string() << " in " << fixed(seconds(), 1)
        << " s total\n";
    return {};
}

} // namespace neurohand::trainer
