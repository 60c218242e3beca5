// SPDX-License-Identifier: GPL-3.0-or-later
// The exported ONNX encoders (CAE and ShallowConvNet, folded and factorised) run by OpenCV dnn
// reproduce the libtorch encoders on real windows; training is deterministic for a seed; the
// command line is checked; a ShallowConvNet bundle written by the command loads and decodes; the
// bundle's latent classifier is fitted only on blocks its encoder never saw.
#include "shared_data.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/encoder.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/windows_io.h>
#include <neurohand/trainer/cae.h>
#include <neurohand/trainer/onnx_export.h>
#include <neurohand/trainer/shallow.h>
#include <neurohand/trainer/train_command.h>

#include <gtest/gtest.h>
#include <onnx/onnx_pb.h>
#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <sstream>

using namespace neurohand;
using namespace neurohand::engine;
namespace fs = std::filesystem;

namespace {

model::WindowDataset realWindows() {
    auto rule = data::LabelRule::parse("eegmmidb");
    dsp::PreprocessConfig config;
    data::WindowOptions options;
    options.hopSec = 0.5;
    auto windows = model::loadLabelledWindows({test::sharedDataFile("eegmmidb/S001/S001R03.edf")},
                                              *rule, config, options);
    EXPECT_TRUE(windows) << windows.error().detail;
    std::vector<std::size_t> all(windows->size());
    std::iota(all.begin(), all.end(), 0);
    model::normalise(*windows, model::computeNormalisation(*windows, all));
    return std::move(*windows);
}

float halfToFloat(std::uint16_t h) {
    const int sign = (h >> 15) & 1;
    const int exponent = (h >> 10) & 0x1F;
    const int mantissa = h & 0x3FF;
    float value = 0.0F;
    if (exponent == 0) {
        value = std::ldexp(static_cast<float>(mantissa), -24);
    } else {
        value = std::ldexp(static_cast<float>(mantissa + 1024), exponent - 25);
    }
    return sign != 0 ? -value : value;
}

trainer::TrainOptions quickOptions() {
    trainer::TrainOptions o;
    o.epochs = 2;
    o.patience = 5;
    o.threads = 1;
    o.seed = 3;
    return o;
}

TEST(Trainer, OnnxEncoderOnOpenCvMatchesLibtorchOnRealWindows) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const model::WindowDataset d = realWindows();
    ASSERT_GT(d.size(), 100U);
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    for (std::size_t i = 0; i < d.size(); ++i) {
        (i % 5 == 0 ? validation : train).push_back(i);
    }
    auto trained = trainer::trainCae(d, train, validation, {}, {}, quickOptions());
    ASSERT_TRUE(trained) << trained.error().detail;
    // Training moved the BatchNorm statistics away from (0, 1), so the folding is exercised.
    EXPECT_GT(trained->model->norms[0]->running_var.sub(1.0).abs().max().item<double>(), 1e-3);
    const fs::path dir =
        fs::temp_directory_path() / ("nh_trainer_test_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    ASSERT_TRUE(trainer::exportEncoderOnnx(trained->model, dir / "e32.onnx"));
    ASSERT_TRUE(trainer::exportEncoderOnnx(trained->model, dir / "e16.onnx",
                                           trainer::OnnxPrecision::Float16));
    auto e32 = model::OnnxEncoder::load(dir / "e32.onnx", 12, 250);
    ASSERT_TRUE(e32) << e32.error().detail;
    EXPECT_EQ(e32->latentDims(), 64);
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    const model::FeatureMatrix reference = trainer::encodeWithTorch(trained->model, d, all);
    auto latents = e32->encodeAll(d.samples);
    ASSERT_TRUE(latents);
    const double maxDiff = (reference - *latents).cwiseAbs().maxCoeff();
    EXPECT_LT(maxDiff, 1e-4) << "FP32 ONNX on OpenCV dnn vs libtorch";
    EXPECT_GT(reference.cwiseAbs().maxCoeff(), 0.1); // not a degenerate all-zero latent
    // FP16 copy: every weight stored as float16 equals the FP32 weight rounded to half precision
    // (OpenCV 4.6 dnn cannot import FLOAT16 initializers, so this is checked on the ONNX content).
    onnx::ModelProto m32;
    onnx::ModelProto m16;
    std::ifstream in32(dir / "e32.onnx", std::ios::binary);
    std::ifstream in16(dir / "e16.onnx", std::ios::binary);
    ASSERT_TRUE(m32.ParseFromIstream(&in32));
    ASSERT_TRUE(m16.ParseFromIstream(&in16));
    ASSERT_EQ(m32.graph().initializer_size(), m16.graph().initializer_size());
    int casts = 0;
    for (const auto& node : m16.graph().node()) {
        casts += node.op_type() == "Cast" ? 1 : 0;
    }
    EXPECT_EQ(casts, m16.graph().initializer_size()); // one Cast back to float32 per weight
    for (int t = 0; t < m32.graph().initializer_size(); ++t) {
        const auto& w32 = m32.graph().initializer(t);
        const auto& w16 = m16.graph().initializer(t);
        ASSERT_EQ(w16.data_type(), onnx::TensorProto::FLOAT16);
        const std::size_t n = w32.raw_data().size() / 4;
        ASSERT_EQ(w16.raw_data().size(), 2 * n);
        for (std::size_t i = 0; i < n; ++i) {
            float f = 0.0F;
            std::memcpy(&f, w32.raw_data().data() + 4 * i, 4);
            std::uint16_t h = 0;
            std::memcpy(&h, w16.raw_data().data() + 2 * i, 2);
            const float back = halfToFloat(h);
            ASSERT_LE(std::abs(back - f), std::abs(f) * 0x1.0p-11F + 0x1.0p-24F) << w32.name() << i;
        }
    }
    EXPECT_LT(fs::file_size(dir / "e16.onnx"),
              0.6 * static_cast<double>(fs::file_size(dir / "e32.onnx")));
    fs::remove_all(dir);
}

TEST(Trainer, DeterministicForASeed) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const model::WindowDataset d = realWindows();
    std::vector<std::size_t> train(d.size());
    std::iota(train.begin(), train.end(), 0);
    trainer::TrainOptions o = quickOptions();
    o.epochs = 1;
    auto a = trainer::trainCae(d, train, {}, {}, {}, o);
    auto b = trainer::trainCae(d, train, {}, {}, {}, o);
    ASSERT_TRUE(a && b);
    const std::vector<std::size_t> some = {0, 7, 42};
    const model::FeatureMatrix za = trainer::encodeWithTorch(a->model, d, some);
    const model::FeatureMatrix zb = trainer::encodeWithTorch(b->model, d, some);
    EXPECT_EQ((za - zb).cwiseAbs().maxCoeff(), 0.0F);
    o.seed = 4;
    auto c = trainer::trainCae(d, train, {}, {}, {}, o);
    ASSERT_TRUE(c);
    EXPECT_GT((za - trainer::encodeWithTorch(c->model, d, some)).cwiseAbs().maxCoeff(), 1e-4F);
}

TEST(Trainer, RejectsBadShapesAndArguments) {
    model::WindowDataset d;
    for (int i = 0; i < 4; ++i) {
        d.add(SampleMatrix::Zero(8, 250), i % 2, i, "x.edf", i);
    }
    auto r = trainer::trainCae(d, {0, 1, 2, 3}, {}, {}, {}, quickOptions());
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(r.error().detail.find("x.edf: window at 0.000000 s is 8x250, the CAE needs 12x250"),
              std::string::npos)
        << r.error().detail;
    // The same check, with the same words, for the other encoder and on the validation side.
    auto s = trainer::trainShallow(d, {0, 1, 2, 3}, {}, {}, quickOptions());
    ASSERT_FALSE(s);
    EXPECT_NE(s.error().detail.find("x.edf: window at 0.000000 s is 8x250, the shallow encoder "
                                    "needs 12x250"),
              std::string::npos)
        << s.error().detail;
    model::WindowDataset e;
    for (int i = 0; i < 4; ++i) {
        e.add(SampleMatrix::Zero(12, 250), i % 2, i, "x.edf", i);
    }
    e.add(SampleMatrix::Zero(12, 200), 0, 9, "y.edf", 7.5);
    auto v = trainer::trainShallow(e, {0, 1, 2, 3}, {4}, {}, quickOptions());
    ASSERT_FALSE(v);
    EXPECT_NE(v.error().detail.find("y.edf: window at 7.500000 s is 12x200"), std::string::npos)
        << v.error().detail;

    const std::vector<std::string> noOut = {"--data", "a.edf", "b.edf", "--labels", "eegmmidb"};
    auto c = trainer::parseTrainArguments(noOut);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--out"), std::string::npos);
    const std::vector<std::string> badEpochs = {"--data", "a.edf", "--out", "b", "--epochs", "x"};
    c = trainer::parseTrainArguments(badEpochs);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--epochs"), std::string::npos);
    const std::vector<std::string> good = {
        "--data", "a.edf",  "b.edf", "--out",         "m",     "--lambda",     "2",    "--protocol",
        "d",      "--fold", "0",     "--train-files", "a.edf", "--test-files", "b.edf"};
    c = trainer::parseTrainArguments(good);
    ASSERT_TRUE(c) << c.error().detail;
    EXPECT_EQ(c->data.size(), 2U);
    EXPECT_DOUBLE_EQ(c->train.lambda, 2.0);
    ASSERT_TRUE(c->split.has_value());
    EXPECT_EQ(c->split->testFiles, std::vector<std::string>{"b.edf"});
}

TEST(Trainer, FileWithoutTheRequestedLabelsIsBadInputAndLeavesNoBundle) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R01.edf");
    const fs::path out =
        fs::temp_directory_path() / ("nh_trainer_nobundle_" + std::to_string(::getpid()));
    trainer::TrainCommand c;
    c.data = {test::sharedDataFile("eegmmidb/S001/S001R01.edf")}; // baseline run: rest only
    c.out = out;
    std::ostringstream log;
    auto r = trainer::runTrainCommand(c, log, false);
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().code, ErrorCode::InvalidInput);
    EXPECT_NE(r.error().detail.find("no 'move' windows"), std::string::npos) << r.error().detail;
    EXPECT_FALSE(fs::exists(out));
}

class ShallowForm : public testing::TestWithParam<bool> {};

TEST_P(ShallowForm, OnnxEncoderOnOpenCvMatchesLibtorchOnRealWindows) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const model::WindowDataset d = realWindows();
    std::vector<std::size_t> train;
    std::vector<std::size_t> validation;
    for (std::size_t i = 0; i < d.size(); ++i) {
        (i % 5 == 0 ? validation : train).push_back(i);
    }
    trainer::ShallowOptions shape; // the published shape: 40 filters, 25 / 75 / 15
    shape.factorised = GetParam();
    ASSERT_EQ(trainer::shallowPooledLength(shape), 11);
    auto trained = trainer::trainShallow(d, train, validation, shape, quickOptions());
    ASSERT_TRUE(trained) << trained.error().detail;
    EXPECT_EQ(trained->model->latentDims(), 440);
    EXPECT_GT(trained->model->norm->running_var.sub(1.0).abs().max().item<double>(), 1e-3);
    const fs::path dir =
        fs::temp_directory_path() / ("nh_trainer_shallow_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    ASSERT_TRUE(trainer::exportEncoderOnnx(trained->model, dir / "s32.onnx"));
    ASSERT_TRUE(trainer::exportEncoderOnnx(trained->model, dir / "s16.onnx",
                                           trainer::OnnxPrecision::Float16));
    // Only operators OpenCV 4.6 dnn imports; the two convolutions and BatchNorm are one Conv.
    onnx::ModelProto m32;
    std::ifstream in32(dir / "s32.onnx", std::ios::binary);
    ASSERT_TRUE(m32.ParseFromIstream(&in32));
    std::vector<std::string> ops;
    for (const auto& node : m32.graph().node()) {
        ops.push_back(node.op_type());
    }
    EXPECT_EQ(ops,
              (std::vector<std::string>{"Conv", "Mul", "AveragePool", "Add", "Log", "Flatten"}));
    auto e32 = model::OnnxEncoder::load(dir / "s32.onnx", 12, 250);
    ASSERT_TRUE(e32) << e32.error().detail;
    EXPECT_EQ(e32->latentDims(), 440);
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    const model::FeatureMatrix reference = trainer::encodeWithTorch(trained->model, d, all);
    auto latents = e32->encodeAll(d.samples);
    ASSERT_TRUE(latents);
    const double maxDiff = (reference - *latents).cwiseAbs().maxCoeff();
    EXPECT_LT(maxDiff, 1e-4) << "FP32 ONNX on OpenCV dnn vs libtorch";
    // Log powers of normalised EEG: finite, spread over several units, not a constant.
    EXPECT_TRUE(reference.allFinite());
    EXPECT_GT(reference.maxCoeff() - reference.minCoeff(), 1.0F);
    // FP16 copy: every learned weight is cast back once; the log epsilon stays float32.
    onnx::ModelProto m16;
    std::ifstream in16(dir / "s16.onnx", std::ios::binary);
    ASSERT_TRUE(m16.ParseFromIstream(&in16));
    int casts = 0;
    int halves = 0;
    for (const auto& node : m16.graph().node()) {
        casts += node.op_type() == "Cast" ? 1 : 0;
    }
    for (const auto& t : m16.graph().initializer()) {
        halves += t.data_type() == onnx::TensorProto::FLOAT16 ? 1 : 0;
    }
    EXPECT_EQ(halves, 2);
    EXPECT_EQ(casts, 2);
    fs::remove_all(dir);
}

INSTANTIATE_TEST_SUITE_P(Trainer, ShallowForm, testing::Values(false, true),
                         [](const testing::TestParamInfo<bool>& param) {
                             return param.param ? "Factorised" : "Folded";
                         });

TEST(Trainer, FoldedShallowHasOneConvOfTheFactorisedShape) {
    trainer::ShallowOptions shape;
    trainer::ShallowNet folded(shape);
    ASSERT_TRUE(folded->folded);
    EXPECT_FALSE(folded->temporal);
    EXPECT_EQ(folded->folded->weight.sizes(), (std::vector<std::int64_t>{40, 12, 1, 25}));
    shape.factorised = true;
    trainer::ShallowNet factorised(shape);
    EXPECT_FALSE(factorised->folded);
    ASSERT_TRUE(factorised->temporal && factorised->spatial);
    const torch::Tensor x = torch::randn({3, 12, 1, 250});
    folded->eval();
    factorised->eval();
    EXPECT_EQ(folded->encode(x).sizes(), factorised->encode(x).sizes());
}

TEST(Trainer, ShallowDeterministicForASeed) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const model::WindowDataset d = realWindows();
    std::vector<std::size_t> train(d.size());
    std::iota(train.begin(), train.end(), 0);
    trainer::TrainOptions o = quickOptions();
    o.epochs = 1;
    trainer::ShallowOptions small;
    small.temporalFilters = 8;
    small.spatialFilters = 8;
    auto a = trainer::trainShallow(d, train, {}, small, o);
    auto b = trainer::trainShallow(d, train, {}, small, o);
    ASSERT_TRUE(a && b);
    const std::vector<std::size_t> some = {0, 7, 42};
    const model::FeatureMatrix za = trainer::encodeWithTorch(a->model, d, some);
    EXPECT_EQ((za - trainer::encodeWithTorch(b->model, d, some)).cwiseAbs().maxCoeff(), 0.0F);
    EXPECT_EQ(za.cols(), 8 * 11);
}

TEST(Trainer, ShallowBundleFromTheCommandLoadsAndDecodes) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    const fs::path out =
        fs::temp_directory_path() / ("nh_trainer_shallow_bundle_" + std::to_string(::getpid()));
    const std::vector<std::string> arguments = {
        "--data",       test::sharedDataFile("eegmmidb/S001/S001R03.edf").string(),
        "--out",        out.string(),
        "--encoder",    "shallow",
        "--epochs",     "3",
        "--hop",        "0.5",
        "--threads",    "1",
        "--classifier", "lda-shrinkage",
        "--overwrite"};
    auto command = trainer::parseTrainArguments(arguments);
    ASSERT_TRUE(command) << command.error().detail;
    EXPECT_EQ(command->encoder, trainer::EncoderKind::Shallow);
    std::ostringstream log;
    auto ok = trainer::runTrainCommand(*command, log, false);
    ASSERT_TRUE(ok) << ok.error().message() << "\n" << log.str();
    EXPECT_NE(log.str().find("ShallowConvNet trained"), std::string::npos) << log.str();
    auto bundle = model::ModelBundle::load(out);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    EXPECT_TRUE(bundle->hasEncoder());
    EXPECT_EQ(bundle->info().latentDims, 440);
    EXPECT_EQ(bundle->info().training.value("encoder_kind", ""), "shallow");
    EXPECT_LT(bundle->info().training.value("onnx_fp32_max_abs_diff", 1.0), 1e-4);
    EXPECT_EQ(bundle->info().training.at("shallow").value("temporal_filters", 0), 40);
    EXPECT_FALSE(bundle->info().training.contains("lambda")); // a CAE-only setting
    // Decodes real, preprocessed and normalised windows as the station does.
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions windowOptions;
    windowOptions.hopSec = 0.5;
    dsp::PreprocessConfig config = bundle->preprocess();
    config.normMean.clear();
    config.normStd.clear();
    auto windows = model::loadLabelledWindows({test::sharedDataFile("eegmmidb/S001/S001R03.edf")},
                                              *rule, config, windowOptions);
    ASSERT_TRUE(windows) << windows.error().detail;
    model::normalise(*windows, {bundle->preprocess().normMean, bundle->preprocess().normStd});
    std::set<int> classes;
    for (std::size_t i = 0; i < windows->size(); i += 5) {
        auto p = bundle->probability(windows->samples[i]);
        ASSERT_TRUE(p) << p.error().detail;
        EXPECT_GE(*p, 0.0);
        EXPECT_LE(*p, 1.0);
        classes.insert(*p >= 0.5 ? 1 : 0);
    }
    EXPECT_EQ(classes.size(), 2U) << "a fitted LDA on the log powers separates some windows";
    fs::remove_all(out);
}

// The windows of `dataset` in the blocks a model.json latent_fit lists under `key`.
std::vector<std::size_t> windowsInBlocks(const nlohmann::json& latentFit, const std::string& key,
                                         const model::WindowDataset& dataset) {
    std::set<std::string> blocks;
    for (const auto& [file, ids] : latentFit.at(key).items()) {
        for (const auto& id : ids) {
            blocks.insert(file + '#' + std::to_string(id.get<int>()));
        }
    }
    std::vector<std::size_t> out;
    for (std::size_t i = 0; i < dataset.size(); ++i) {
        if (blocks.contains(dataset.blockKey(i))) {
            out.push_back(i);
        }
    }
    return out;
}

model::FeatureMatrix rowsAt(const model::FeatureMatrix& m, const std::vector<std::size_t>& idx) {
    model::FeatureMatrix out(static_cast<Eigen::Index>(idx.size()), m.cols());
    for (std::size_t r = 0; r < idx.size(); ++r) {
        out.row(static_cast<Eigen::Index>(r)) = m.row(static_cast<Eigen::Index>(idx[r]));
    }
    return out;
}

// Largest |P(move)| difference between `bundle`'s classifier and one of its kind and parameters
// fitted on `latents` at `fitOn`, over every window.
double probabilityGapToRefit(const model::ModelBundle& bundle, const model::FeatureMatrix& latents,
                             const model::WindowDataset& windows,
                             const std::vector<std::size_t>& fitOn) {
    auto refit = model::makeClassifier(bundle.info().classifierKind, bundle.classifier().params());
    EXPECT_TRUE(refit);
    EXPECT_TRUE((*refit)->fit(rowsAt(latents, fitOn), model::labelsAt(windows, fitOn)));
    double gap = 0.0;
    for (Eigen::Index r = 0; r < latents.rows(); ++r) {
        const std::span<const float> z(latents.row(r).data(),
                                       static_cast<std::size_t>(latents.cols()));
        gap =
            std::max(gap, std::abs(bundle.classifier().probability(z) - (*refit)->probability(z)));
    }
    return gap;
}

struct LatentFitRun {
    fs::path out;
    std::optional<model::ModelBundle> bundle;
    model::WindowDataset windows; ///< as the trainer cut and normalised them
    model::FeatureMatrix latents; ///< of every window, through the bundle's encoder
    trainer::TrainCommand command;
};

// Trains a small ShallowConvNet + shrinkage LDA bundle on R03 with `extra` options.
LatentFitRun trainSmallBundle(const std::string& name, const std::vector<std::string>& extra) {
    LatentFitRun run;
    run.out = fs::temp_directory_path() / (name + std::to_string(::getpid()));
    std::vector<std::string> arguments = {
        "--data",
        test::sharedDataFile("eegmmidb/S001/S001R03.edf").string(),
        "--out",
        run.out.string(),
        "--encoder",
        "shallow",
        "--shallow-filters",
        "8",
        "--epochs",
        "2",
        "--hop",
        "0.5",
        "--threads",
        "1",
        "--recentre",
        "off",
        "--classifier",
        "lda-shrinkage",
        "--overwrite"};
    arguments.insert(arguments.end(), extra.begin(), extra.end());
    auto command = trainer::parseTrainArguments(arguments);
    EXPECT_TRUE(command) << command.error().detail;
    run.command = *command;
    std::ostringstream log;
    auto ok = trainer::runTrainCommand(*command, log, false);
    EXPECT_TRUE(ok) << ok.error().detail << "\n" << log.str();
    auto bundle = model::ModelBundle::load(run.out);
    EXPECT_TRUE(bundle) << bundle.error().detail;
    run.bundle = std::move(*bundle);
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions windowOptions;
    windowOptions.hopSec = 0.5;
    dsp::PreprocessConfig config = run.bundle->preprocess();
    config.normMean.clear();
    config.normStd.clear();
    auto windows = model::loadLabelledWindows({test::sharedDataFile("eegmmidb/S001/S001R03.edf")},
                                              *rule, config, windowOptions);
    EXPECT_TRUE(windows) << windows.error().detail;
    run.windows = std::move(*windows);
    model::normalise(run.windows,
                     {run.bundle->preprocess().normMean, run.bundle->preprocess().normStd});
    auto latents = run.bundle->encoder().encodeAll(run.windows.samples);
    EXPECT_TRUE(latents);
    run.latents = std::move(*latents);
    return run;
}

TEST(Trainer, LatentClassifierIsFittedOnlyOnBlocksTheEncoderNeverSaw) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    LatentFitRun run = trainSmallBundle("nh_trainer_latent_fit_", {"--latent-fit", "held-out"});
    ASSERT_TRUE(run.bundle);
    const nlohmann::json& training = run.bundle->info().training;
    ASSERT_EQ(training.value("windows_total", std::size_t{0}), run.windows.size());
    const nlohmann::json& fit = training.at("latent_fit");
    EXPECT_EQ(fit.value("mode", ""), "held-out-blocks");
    EXPECT_DOUBLE_EQ(fit.value("classifier_share", 0.0), 0.3);
    const auto encoderSide = windowsInBlocks(fit, "encoder_blocks", run.windows);
    const auto classifierSide = windowsInBlocks(fit, "classifier_blocks", run.windows);
    const auto validationSide = windowsInBlocks(fit, "validation_blocks", run.windows);
    EXPECT_EQ(encoderSide.size(), fit.value("encoder_windows", std::size_t{0}));
    EXPECT_EQ(classifierSide.size(), fit.value("classifier_windows", std::size_t{0}));
    // Three disjoint sets of whole blocks covering every window; the classifier's holds both
    // classes and about 30 % of the training windows.
    std::set<std::size_t> seen;
    for (const auto* side : {&encoderSide, &classifierSide, &validationSide}) {
        for (const std::size_t i : *side) {
            EXPECT_TRUE(seen.insert(i).second) << "window " << i << " is in two sides";
        }
    }
    EXPECT_EQ(seen.size(), run.windows.size());
    const std::vector<int> classifierLabels = model::labelsAt(run.windows, classifierSide);
    EXPECT_EQ(std::set<int>(classifierLabels.begin(), classifierLabels.end()).size(), 2U);
    const double share = static_cast<double>(classifierSide.size()) /
                         static_cast<double>(classifierSide.size() + encoderSide.size());
    EXPECT_GT(share, 0.2);
    EXPECT_LT(share, 0.4);
    // compare fits its latent classifiers on the same windows.
    std::vector<std::size_t> all(run.windows.size());
    std::iota(all.begin(), all.end(), 0);
    auto forCompare = model::latentClassifierWindows(training, run.windows, all);
    ASSERT_TRUE(forCompare) << forCompare.error().detail;
    EXPECT_EQ(*forCompare, classifierSide);

    // The bundle's classifier is exactly the one fitted on the classifier side's latents, and not
    // one fitted on windows the encoder was trained on.
    EXPECT_LT(probabilityGapToRefit(*run.bundle, run.latents, run.windows, classifierSide), 1e-6);
    std::vector<std::size_t> withEncoderWindows = classifierSide;
    withEncoderWindows.insert(withEncoderWindows.end(), encoderSide.begin(), encoderSide.end());
    EXPECT_GT(probabilityGapToRefit(*run.bundle, run.latents, run.windows, withEncoderWindows),
              1e-3);
    EXPECT_GT(probabilityGapToRefit(*run.bundle, run.latents, run.windows, encoderSide), 1e-3);

    // The encoder was trained on the encoder side only: retraining it there (deterministic for a
    // seed) reproduces its latents; training on the encoder and classifier sides does not.
    const auto retrained = [&](const std::vector<std::size_t>& on) {
        auto net = trainer::trainShallow(run.windows, on, validationSide, run.command.shallow,
                                         run.command.train);
        EXPECT_TRUE(net) << net.error().detail;
        return (trainer::encodeWithTorch(net->model, run.windows, all) - run.latents)
            .cwiseAbs()
            .maxCoeff();
    };
    EXPECT_LT(retrained(encoderSide), 1e-4F);
    EXPECT_GT(retrained(withEncoderWindows), 1e-2F);
    fs::remove_all(run.out);
}

TEST(Trainer, DefaultLatentFitIsSameWindowsAndCompareKeepsTheTrainingSide) {
    NEUROHAND_REQUIRE_DATA("eegmmidb/S001/S001R03.edf");
    LatentFitRun run = trainSmallBundle("nh_trainer_latent_same_", {}); // the default
    ASSERT_TRUE(run.bundle);
    const nlohmann::json& fit = run.bundle->info().training.at("latent_fit");
    EXPECT_EQ(fit.value("mode", ""), "same-windows");
    EXPECT_FALSE(fit.contains("classifier_share"));
    const auto encoderSide = windowsInBlocks(fit, "encoder_blocks", run.windows);
    EXPECT_EQ(windowsInBlocks(fit, "classifier_blocks", run.windows), encoderSide);
    EXPECT_LT(probabilityGapToRefit(*run.bundle, run.latents, run.windows, encoderSide), 1e-6);
    auto forCompare =
        model::latentClassifierWindows(run.bundle->info().training, run.windows, encoderSide);
    ASSERT_TRUE(forCompare);
    EXPECT_TRUE(forCompare->empty()); // compare keeps the fold's whole training side
    fs::remove_all(run.out);
}

TEST(Trainer, LatentFitOptionsAreChecked) {
    const std::vector<std::string> base = {"--data", "a.edf", "--out", "m"};
    auto c = trainer::parseTrainArguments(base);
    ASSERT_TRUE(c);
    EXPECT_EQ(c->latentFit, trainer::LatentFit::SameWindows);
    EXPECT_DOUBLE_EQ(c->classifierShare, 0.3);
    const auto with = [&](std::vector<std::string> extra) {
        extra.insert(extra.begin(), base.begin(), base.end());
        return trainer::parseTrainArguments(extra);
    };
    c = with({"--latent-fit", "held-out"});
    ASSERT_TRUE(c);
    EXPECT_EQ(c->latentFit, trainer::LatentFit::HeldOutBlocks);
    c = with({"--latent-fit", "held-out", "--classifier-share", "0.5"});
    ASSERT_TRUE(c);
    EXPECT_DOUBLE_EQ(c->classifierShare, 0.5);
    c = with({"--classifier-share", "0.5"}); // meaningless with the default, same windows
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--latent-fit held-out"), std::string::npos);
    c = with({"--latent-fit", "oof"});
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--latent-fit"), std::string::npos) << c.error().detail;
    c = with({"--latent-fit", "held-out", "--classifier-share", "0.9"});
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--classifier-share"), std::string::npos) << c.error().detail;
    EXPECT_STREQ(trainer::toString(trainer::LatentFit::HeldOutBlocks), "held-out-blocks");
    EXPECT_STREQ(trainer::toString(trainer::LatentFit::SameWindows), "same-windows");
}

TEST(Trainer, EncoderOptionsOfTheOtherKindAreRejected) {
    const std::vector<std::string> shallowWithLambda = {
        "--data", "a.edf", "--out", "m", "--lambda", "2", "--encoder", "shallow"};
    auto c = trainer::parseTrainArguments(shallowWithLambda);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--lambda"), std::string::npos) << c.error().detail;
    const std::vector<std::string> caeWithShallow = {
        "--data", "a.edf", "--out", "m", "--shallow-filters", "8"};
    c = trainer::parseTrainArguments(caeWithShallow);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--shallow-filters"), std::string::npos) << c.error().detail;
    const std::vector<std::string> unknown = {"--data", "a.edf", "--out", "m", "--encoder", "x"};
    c = trainer::parseTrainArguments(unknown);
    ASSERT_FALSE(c);
    EXPECT_NE(c.error().detail.find("--encoder"), std::string::npos);
    const std::vector<std::string> tooShort = {"--data",    "a.edf",   "--out",          "m",
                                               "--encoder", "shallow", "--shallow-pool", "300"};
    c = trainer::parseTrainArguments(tooShort);
    ASSERT_FALSE(c);
    const std::vector<std::string> good = {
        "--data", "a.edf",     "--out", "m", "--encoder", "shallow", "--shallow-filters",
        "8",      "--dropout", "0.3"};
    c = trainer::parseTrainArguments(good);
    ASSERT_TRUE(c) << c.error().detail;
    EXPECT_EQ(c->shallow.temporalFilters, 8);
    EXPECT_EQ(c->shallow.spatialFilters, 8);
    EXPECT_DOUBLE_EQ(c->shallow.dropout, 0.3);
    EXPECT_EQ(trainer::parseTrainArguments(std::vector<std::string>{"--data", "a", "--out", "m"})
                  ->encoder,
              trainer::EncoderKind::Cae);
}

} // namespace
