// SPDX-License-Identifier: GPL-3.0-or-later
// Probabilities on real latents and real covariance features (eegmmidb S001), and window-decoder
// bundles (MDM, CSP+LDA) trained without libtorch: they load, are verified like CAE bundles, and
// reproduce the matching row of compareDecoders() under protocol d exactly.
#include "shared_data.h"

#include <neurohand/engine/data/label_rule.h>
#include <neurohand/engine/model/bundle.h>
#include <neurohand/engine/model/evaluation.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/sha256.h>
#include <neurohand/engine/model/splits.h>
#include <neurohand/engine/model/window_decoder.h>
#include <neurohand/engine/model/windows_io.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>

using namespace neurohand::engine;
using namespace neurohand::engine::model;
namespace fs = std::filesystem;

namespace {

constexpr const char* kR03 = "eegmmidb/S001/S001R03.edf";
constexpr const char* kR07 = "eegmmidb/S001/S001R07.edf";

std::vector<std::size_t> iota(std::size_t n) {
    std::vector<std::size_t> v(n);
    std::iota(v.begin(), v.end(), 0);
    return v;
}

WindowDataset windowsOf(const char* file, const dsp::PreprocessConfig& config, double hop) {
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions options;
    options.hopSec = hop;
    auto w = loadLabelledWindows({neurohand::test::sharedDataFile(file)}, *rule, config, options);
    EXPECT_TRUE(w) << w.error().detail;
    return w ? std::move(*w) : WindowDataset{};
}

// p in [0, 1], p >= 0.5 exactly when predict() == 1, and the tie rule rarely needed.
void expectConsistent(const Classifier& c, const FeatureMatrix& x, bool soft) {
    const std::vector<int> predicted = c.predictAll(x);
    const std::vector<double> p = c.probabilityAll(x);
    std::size_t atBoundary = 0;
    std::size_t inside = 0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        ASSERT_GE(p[i], 0.0);
        ASSERT_LE(p[i], 1.0);
        ASSERT_EQ(p[i] >= 0.5, predicted[i] == 1) << "row " << i << " p " << p[i];
        atBoundary += p[i] == 0.5 || p[i] == std::nextafter(0.5, 0.0) ? 1U : 0U;
        inside += p[i] > 0.0 && p[i] < 1.0 ? 1U : 0U;
    }
    EXPECT_LE(atBoundary, p.size() / 50) << "the soft output disagrees with the class";
    if (soft) {
        // (k-NN with k = 7 is unanimous on many real windows; every soft kind has some inside.)
        EXPECT_GT(inside, p.size() / 10) << "probabilities are (almost) all 0 or 1";
    }
}

class RealData : public ::testing::Test {
protected:
    void SetUp() override {
        m_dir = fs::temp_directory_path() / ("nh_window_decoder_" + std::to_string(::getpid()));
        fs::remove_all(m_dir);
        fs::create_directories(m_dir);
    }
    void TearDown() override { fs::remove_all(m_dir); }
    fs::path m_dir;
};

TEST_F(RealData, DefaultBundleProbabilityMatchesItsClassOnRealWindows) {
    NEUROHAND_REQUIRE_DATA(kR07);
    auto bundle = ModelBundle::load(NEUROHAND_CAE_MODEL_DIR);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    const WindowDataset w = windowsOf(kR07, bundle->preprocess(), 0.5);
    ASSERT_GT(w.size(), 100U);
    std::vector<double> distinct;
    for (const auto& window : w.samples) {
        auto p = bundle->probability(window);
        auto c = bundle->predict(window);
        ASSERT_TRUE(p && c);
        ASSERT_GE(*p, 0.0);
        ASSERT_LE(*p, 1.0);
        ASSERT_EQ(*p >= 0.5, *c == 1);
        distinct.push_back(*p);
    }
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    EXPECT_GT(distinct.size(), w.size() / 2) << "Real AdaBoost should give graded p(move)";
}

TEST_F(RealData, EveryClassifierGivesConsistentProbabilitiesOnRealLatents) {
    NEUROHAND_REQUIRE_DATA(kR03);
    NEUROHAND_REQUIRE_DATA(kR07);
    auto bundle = ModelBundle::load(NEUROHAND_CAE_MODEL_DIR);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    const WindowDataset train = windowsOf(kR03, bundle->preprocess(), 0.5);
    const WindowDataset test = windowsOf(kR07, bundle->preprocess(), 0.5);
    auto xTrain = bundle->encoder().encodeAll(train.samples);
    auto xTest = bundle->encoder().encodeAll(test.samples);
    ASSERT_TRUE(xTrain && xTest);
    for (const std::string& kind : classifierKinds()) {
        if (kind == "mdm") {
            continue; // needs covariances: below
        }
        SCOPED_TRACE(kind);
        auto c = makeClassifier(kind);
        ASSERT_TRUE(c);
        ASSERT_TRUE((*c)->fit(*xTrain, train.labels));
        expectConsistent(**c, *xTest, kind != "dtrees"); // deep leaves are often pure
    }
}

TEST_F(RealData, RiemannianDecodersGiveConsistentProbabilitiesOnRealCovariances) {
    NEUROHAND_REQUIRE_DATA(kR03);
    NEUROHAND_REQUIRE_DATA(kR07);
    const dsp::PreprocessConfig config;
    const WindowDataset train = windowsOf(kR03, config, 0.5);
    const WindowDataset test = windowsOf(kR07, config, 0.5);
    const auto a = iota(train.size());
    const auto b = iota(test.size());
    CovarianceExtractor cov;
    ASSERT_TRUE(cov.fit(train, a));
    auto mdm = makeClassifier("mdm");
    ASSERT_TRUE((*mdm)->fit(*cov.transform(train, a), train.labels));
    expectConsistent(**mdm, *cov.transform(test, b), true);
    TangentSpaceExtractor ts;
    ASSERT_TRUE(ts.fit(train, a));
    for (const std::string kind : {"logreg", "lda-shrinkage"}) {
        auto c = makeClassifier(kind);
        ASSERT_TRUE((*c)->fit(*ts.transform(train, a), train.labels));
        expectConsistent(**c, *ts.transform(test, b), true);
    }
}

TEST_F(RealData, WindowDecoderBundlesReproduceCompareUnderProtocolD) {
    NEUROHAND_REQUIRE_DATA(kR03);
    NEUROHAND_REQUIRE_DATA(kR07);
    const std::string r03 = neurohand::test::sharedDataFile(kR03).string();
    const std::string r07 = neurohand::test::sharedDataFile(kR07).string();
    // compare's way: both files, protocol d, baselines on µV windows.
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions options;
    options.hopSec = 0.5;
    auto both = loadLabelledWindows({r03, r07}, *rule, dsp::PreprocessConfig{}, options);
    ASSERT_TRUE(both) << both.error().detail;
    SplitOptions split;
    split.protocol = Protocol::TrainTest;
    split.trainFiles = {r03};
    split.testFiles = {r07};
    split.seed = 1;
    auto folds = makeFolds(*both, split);
    ASSERT_TRUE(folds) << folds.error().detail;
    CompareOptions compare;
    compare.latentClassifiers.clear();
    compare.bootstrapIterations = 0;
    auto reports = compareDecoders(*both, *folds, {}, compare);
    ASSERT_TRUE(reports) << reports.error().detail;

    // The nested row: the decoder with the best validation accuracy (training side only), and
    // exactly that decoder's test figure, never the best test figure.
    ASSERT_EQ(reports->back().name, kAutoRow);
    const DecoderReport& autoRow = reports->back();
    ASSERT_EQ(autoRow.chosenParams.size(), 1U);
    const DecoderReport* bestOnValidation = nullptr;
    for (const DecoderReport& r : *reports) {
        if (r.name != kAutoRow && r.error.empty() &&
            (bestOnValidation == nullptr ||
             r.validationAccuracy > bestOnValidation->validationAccuracy + 1e-12)) {
            bestOnValidation = &r;
        }
    }
    ASSERT_NE(bestOnValidation, nullptr);
    EXPECT_EQ(autoRow.chosenParams[0], bestOnValidation->name);
    EXPECT_DOUBLE_EQ(autoRow.window.accuracy.value, bestOnValidation->window.accuracy.value);
    EXPECT_DOUBLE_EQ(autoRow.validationAccuracy, bestOnValidation->validationAccuracy);

    const WindowDataset test = windowsOf(kR07, dsp::PreprocessConfig{}, 0.5);
    for (const std::string name : {"mdm", "csp+lda-shrinkage", "ts+logreg"}) {
        SCOPED_TRACE(name);
        auto spec = parseWindowDecoder(name);
        ASSERT_TRUE(spec && spec->has_value());
        WindowDecoderTraining training;
        training.data = {r03};
        training.out = m_dir / name;
        training.decoder = **spec;
        training.hopSec = 0.5;
        training.recentre = false; // compare above ran on PreprocessConfig{} (no re-centring)
        std::ostringstream log;
        auto trained = trainWindowDecoderBundle(training, log);
        ASSERT_TRUE(trained) << trained.error().detail;
        EXPECT_EQ(trained->trainWindows, (*folds)[0].train.size());
        EXPECT_EQ(trained->validationWindows, (*folds)[0].validation.size());
        EXPECT_FALSE(fs::exists(training.out / kEncoderFile));

        auto bundle = ModelBundle::load(training.out);
        ASSERT_TRUE(bundle) << bundle.error().detail;
        EXPECT_FALSE(bundle->hasEncoder());
        EXPECT_EQ(bundle->info().decoder, "features:" + (**spec).featureKind);
        EXPECT_EQ(bundle->info().classifierKind, (**spec).classifier);
        // The normalisation stage is the identity, so the run-time path sees µV like compare.
        std::size_t correct = 0;
        for (std::size_t i = 0; i < test.size(); ++i) {
            auto p = bundle->probability(test.samples[i]);
            auto c = bundle->predict(test.samples[i]);
            ASSERT_TRUE(p && c) << (p ? c.error().detail : p.error().detail);
            ASSERT_EQ(*p >= 0.5, *c == 1);
            correct += *c == test.labels[i] ? 1U : 0U;
        }
        const auto row = std::find_if(reports->begin(), reports->end(),
                                      [&](const DecoderReport& r) { return r.name == name; });
        ASSERT_NE(row, reports->end());
        ASSERT_TRUE(row->error.empty()) << row->error;
        EXPECT_EQ(row->window.n, test.size());
        EXPECT_DOUBLE_EQ(static_cast<double>(correct) / static_cast<double>(test.size()),
                         row->window.accuracy.value);
        // One training recording: nothing to leave out, so C is chosen on the validation
        // blocks (logistic regression) or there is nothing to choose (MDM, LDA), in both tools.
        ASSERT_EQ(row->chosenBy.size(), 1U);
        const std::string expected = name == "ts+logreg" ? kChosenByValidation : kChosenByDefault;
        EXPECT_EQ(row->chosenBy[0], expected);
        EXPECT_EQ(trained->chosenBy, expected);
        EXPECT_EQ(trained->chosenParams, row->chosenParams[0]);
    }
}

TEST_F(RealData, AutoRowChoosesByLeaveOneRecordingOutInsideTheTrainingSide) {
    // Protocol e over three runs: in each fold the auto row takes the decoder that is best when
    // each of the two training runs is left out in turn, a choice that never sees the test run.
    const std::vector<std::string> runs = {kR03, "eegmmidb/S001/S001R04.edf", kR07};
    std::vector<std::filesystem::path> paths;
    for (const std::string& run : runs) {
        NEUROHAND_REQUIRE_DATA(run);
        paths.push_back(neurohand::test::sharedDataFile(run));
    }
    auto rule = data::LabelRule::parse("eegmmidb");
    data::WindowOptions options;
    options.hopSec = 0.5;
    auto windows = loadLabelledWindows(paths, *rule, dsp::PreprocessConfig{}, options);
    ASSERT_TRUE(windows) << windows.error().detail;
    SplitOptions split;
    split.protocol = Protocol::LeaveOneRunOut;
    auto folds = makeFolds(*windows, split);
    ASSERT_TRUE(folds) << folds.error().detail;
    ASSERT_EQ(folds->size(), 3U);
    CompareOptions compare;
    compare.latentClassifiers.clear();
    compare.bootstrapIterations = 0;
    auto reports = compareDecoders(*windows, *folds, {}, compare);
    ASSERT_TRUE(reports) << reports.error().detail;
    const DecoderReport& autoRow = reports->back();
    ASSERT_EQ(autoRow.name, kAutoRow);
    ASSERT_EQ(autoRow.chosenParams.size(), folds->size());

    CompareOptions inner = compare;
    inner.autoRow = false;
    for (std::size_t f = 0; f < folds->size(); ++f) {
        SCOPED_TRACE((*folds)[f].name);
        // The inner folds by hand: each training run left out of the fold's training side.
        std::vector<Fold> innerFolds;
        for (const std::filesystem::path& left : paths) {
            Fold k;
            for (const auto* side : {&(*folds)[f].train, &(*folds)[f].validation}) {
                for (const std::size_t i : *side) {
                    if (windows->files[i] == left.string()) {
                        k.test.push_back(i);
                    } else {
                        (side == &(*folds)[f].train ? k.train : k.validation).push_back(i);
                    }
                }
            }
            if (!k.test.empty()) {
                innerFolds.push_back(std::move(k));
            }
        }
        ASSERT_EQ(innerFolds.size(), 2U);
        auto innerReports = compareDecoders(*windows, innerFolds, {}, inner);
        ASSERT_TRUE(innerReports) << innerReports.error().detail;
        const auto best =
            std::max_element(innerReports->begin(), innerReports->end(),
                             [](const DecoderReport& a, const DecoderReport& b) {
                                 return a.meanFoldAccuracy < b.meanFoldAccuracy - 1e-12;
                             });
        EXPECT_EQ(autoRow.chosenParams[f], best->name);
        const auto row = std::find_if(reports->begin(), reports->end(),
                                      [&](const DecoderReport& r) { return r.name == best->name; });
        ASSERT_NE(row, reports->end());
        EXPECT_DOUBLE_EQ(autoRow.perFold[f].window.accuracy.value,
                         row->perFold[f].window.accuracy.value);
    }

    // The logistic regression's C: in every fold the grid entry that is best when each training
    // run is left out in turn (tangent space re-fitted without it), not the validation blocks'.
    const auto tsRow = std::find_if(reports->begin(), reports->end(),
                                    [](const DecoderReport& r) { return r.name == "ts+logreg"; });
    ASSERT_NE(tsRow, reports->end());
    ASSERT_TRUE(tsRow->error.empty()) << tsRow->error;
    const std::vector<Params> grid = parameterGrid("logreg");
    ASSERT_GE(grid.size(), 2U);
    for (std::size_t f = 0; f < folds->size(); ++f) {
        SCOPED_TRACE((*folds)[f].name);
        const Fold& outer = (*folds)[f];
        std::vector<double> meanAccuracy(grid.size(), 0.0);
        std::size_t leftOut = 0;
        for (const std::filesystem::path& left : paths) {
            std::vector<std::size_t> train;
            std::vector<std::size_t> test;
            for (const auto* side : {&outer.train, &outer.validation}) {
                for (const std::size_t i : *side) {
                    (windows->files[i] == left.string() ? test : train).push_back(i);
                }
            }
            if (test.empty()) {
                continue; // the outer test run
            }
            ++leftOut;
            TangentSpaceExtractor ts;
            ASSERT_TRUE(ts.fit(*windows, train));
            const FeatureMatrix trainX = *ts.transform(*windows, train);
            const FeatureMatrix testX = *ts.transform(*windows, test);
            for (std::size_t g = 0; g < grid.size(); ++g) {
                auto c = makeClassifier("logreg", grid[g]);
                ASSERT_TRUE((*c)->fit(trainX, labelsAt(*windows, train)));
                const std::vector<int> predicted = (*c)->predictAll(testX);
                std::size_t correct = 0;
                for (std::size_t k = 0; k < test.size(); ++k) {
                    correct += predicted[k] == windows->labels[test[k]] ? 1U : 0U;
                }
                meanAccuracy[g] +=
                    static_cast<double>(correct) / static_cast<double>(test.size()) / 2.0;
            }
        }
        ASSERT_EQ(leftOut, 2U);
        std::size_t best = 0;
        for (std::size_t g = 1; g < grid.size(); ++g) {
            best = meanAccuracy[g] > meanAccuracy[best] + 1e-12 ? g : best;
        }
        auto expected = makeClassifier("logreg", grid[best]);
        EXPECT_EQ(tsRow->chosenParams[f], toString((*expected)->params()));
        EXPECT_EQ(tsRow->chosenBy[f], kChosenByRecordings);
        std::vector<std::size_t> side = outer.train;
        side.insert(side.end(), outer.validation.begin(), outer.validation.end());
        auto choice = chooseParamsByRecordings(*windows, side, "tangent-space", "logreg");
        ASSERT_TRUE(choice && choice->has_value());
        EXPECT_EQ((*choice)->recordings, 2U);
        EXPECT_NEAR((*choice)->meanAccuracy, meanAccuracy[best], 1e-12);
    }
    // A grid of one entry (MDM) or a single recording: nothing is chosen this way.
    auto single = chooseParamsByRecordings(*windows, iota(windows->size()), "covariance", "mdm");
    ASSERT_TRUE(single);
    EXPECT_FALSE(single->has_value());
}

TEST_F(RealData, TrainedWindowDecoderChoosesItsParametersByLeavingOutEachRecording) {
    NEUROHAND_REQUIRE_DATA(kR03);
    NEUROHAND_REQUIRE_DATA(kR07);
    WindowDecoderTraining training;
    training.data = {neurohand::test::sharedDataFile(kR03), neurohand::test::sharedDataFile(kR07)};
    training.out = m_dir / "ts-logreg";
    training.decoder = **parseWindowDecoder("ts+logreg");
    training.hopSec = 0.5;
    std::ostringstream log;
    auto trained = trainWindowDecoderBundle(training, log);
    ASSERT_TRUE(trained) << trained.error().detail;
    EXPECT_EQ(trained->chosenBy, kChosenByRecordings);

    // The same windows the trainer saw (re-centred, hop 0.5 s), all of them.
    dsp::PreprocessConfig config;
    config.recentre.enabled = true;
    data::WindowOptions options;
    options.hopSec = 0.5;
    auto windows =
        loadLabelledWindows(training.data, *data::LabelRule::parse("eegmmidb"), config, options);
    ASSERT_TRUE(windows) << windows.error().detail;
    auto choice =
        chooseParamsByRecordings(*windows, iota(windows->size()), "tangent-space", "logreg");
    ASSERT_TRUE(choice && choice->has_value());
    EXPECT_EQ(trained->chosenParams, toString((*choice)->params));
    auto bundle = ModelBundle::load(training.out);
    ASSERT_TRUE(bundle) << bundle.error().detail;
    EXPECT_EQ(bundle->info().training.at("classifier_params_chosen_by").get<std::string>(),
              kChosenByRecordings);
    EXPECT_EQ(bundle->info().training.at("classifier_params").get<std::string>(),
              trained->chosenParams);
    EXPECT_NE(log.str().find("chosen by leaving out each of 2 recordings"), std::string::npos)
        << log.str();
}

TEST_F(RealData, DefaultBundleIsReproducedByItsDocumentedCommand) {
    // resources/models/default is the protocol-e winner (docs/models/default.md): MDM on
    // re-centred windows, trained on S001 R03, R04, R07, R08 by `neurohand-cli train
    // --classifier mdm --seed 1`. Training it again here must give the same parts, byte for byte.
    const std::vector<std::string> runs = {kR03, "eegmmidb/S001/S001R04.edf", kR07,
                                           "eegmmidb/S001/S001R08.edf"};
    WindowDecoderTraining training;
    for (const std::string& run : runs) {
        NEUROHAND_REQUIRE_DATA(run);
        training.data.push_back(neurohand::test::sharedDataFile(run));
    }
    auto shipped = ModelBundle::load(NEUROHAND_DEFAULT_MODEL_DIR);
    ASSERT_TRUE(shipped) << shipped.error().detail;
    EXPECT_EQ(shipped->info().decoder, "features:covariance");
    EXPECT_EQ(shipped->info().classifierKind, "mdm");
    EXPECT_TRUE(shipped->preprocess().recentre.enabled);
    ASSERT_EQ(shipped->info().trainingFiles.size(), runs.size());

    training.out = m_dir / "default-again";
    training.decoder = **parseWindowDecoder("mdm");
    training.seed = 1;
    std::ostringstream log;
    auto trained = trainWindowDecoderBundle(training, log);
    ASSERT_TRUE(trained) << trained.error().detail;
    auto again = ModelBundle::load(training.out);
    ASSERT_TRUE(again) << again.error().detail;
    for (std::size_t i = 0; i < runs.size(); ++i) {
        EXPECT_EQ(again->info().trainingFiles[i].sha256, shipped->info().trainingFiles[i].sha256)
            << runs[i];
    }
    for (const char* part : {"features.xml", "classifier.xml", "preprocess.json"}) {
        const auto bytesOf = [](const fs::path& path) {
            std::ifstream in(path, std::ios::binary);
            std::ostringstream content;
            content << in.rdbuf();
            return content.str();
        };
        const std::string shippedBytes = bytesOf(fs::path(NEUROHAND_DEFAULT_MODEL_DIR) / part);
        const std::string againBytes = bytesOf(training.out / part);
        ASSERT_FALSE(shippedBytes.empty()) << part;
        EXPECT_EQ(shippedBytes, againBytes) << part << " differs from the shipped one";
    }
}

TEST_F(RealData, WindowDecoderBundleDamageIsRefused) {
    NEUROHAND_REQUIRE_DATA(kR03);
    WindowDecoderTraining training;
    training.data = {neurohand::test::sharedDataFile(kR03)};
    training.out = m_dir / "mdm";
    training.decoder = **parseWindowDecoder("mdm");
    training.hopSec = 1.0;
    std::ostringstream log;
    ASSERT_TRUE(trainWindowDecoderBundle(training, log));
    {
        auto loaded = ModelBundle::load(training.out);
        ASSERT_TRUE(loaded);
        // Re-centred by default: the stored start reference is the recording's own.
        const auto& recentre = loaded->preprocess().recentre;
        EXPECT_TRUE(recentre.enabled);
        ASSERT_EQ(recentre.reference.rows(), 12);
        std::vector<Eigen::MatrixXd> references;
        data::WindowOptions o;
        o.hopSec = 1.0;
        dsp::PreprocessConfig config;
        config.recentre.enabled = true;
        auto windows = loadLabelledWindows(training.data, *data::LabelRule::parse("eegmmidb"),
                                           config, o, true, &references);
        ASSERT_TRUE(windows);
        ASSERT_EQ(references.size(), 1U);
        EXPECT_LT((recentre.reference - references[0]).cwiseAbs().maxCoeff(),
                  1e-6 * references[0].cwiseAbs().maxCoeff());
        EXPECT_EQ(loaded->info().training.at("recentre").get<std::string>().rfind("euclidean", 0),
                  0U);
    }
    // Existing output without overwrite: refused, the bundle stays.
    auto again = trainWindowDecoderBundle(training, log);
    ASSERT_FALSE(again);
    EXPECT_EQ(again.error().code, neurohand::ErrorCode::InvalidInput);
    { std::ofstream(training.out / kFeaturesFile, std::ios::app) << "<!-- changed -->\n"; }
    auto changed = ModelBundle::load(training.out);
    ASSERT_FALSE(changed);
    EXPECT_EQ(changed.error().detail.rfind("features.xml: content changed", 0), 0U)
        << changed.error().detail;
    fs::remove(training.out / kFeaturesFile);
    auto missing = ModelBundle::load(training.out);
    ASSERT_FALSE(missing);
    EXPECT_EQ(missing.error().detail.rfind("features.xml: part missing", 0), 0U)
        << missing.error().detail;
    // Unknown decoders are refused by name.
    EXPECT_FALSE(parseWindowDecoder("csp+perceptron"));
    EXPECT_FALSE(parseWindowDecoder("ts+mdm"));
    auto latent = parseWindowDecoder("adaboost-real");
    ASSERT_TRUE(latent);
    EXPECT_FALSE(latent->has_value());
}

/// Replaces `from` by `to` in `file` of `bundle` and writes that part's checksum and size into
/// model.json again, as somebody who edits a bundle by hand would.
void editPartWithChecksum(const fs::path& bundle, const std::string& file, const std::string& from,
                          const std::string& to) {
    std::string text;
    {
        std::ifstream in(bundle / file, std::ios::binary);
        std::ostringstream s;
        s << in.rdbuf();
        text = s.str();
    }
    const auto at = text.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    std::ofstream(bundle / file, std::ios::binary | std::ios::trunc) << text;
    nlohmann::json model;
    {
        std::ifstream in(bundle / kModelFile);
        model = nlohmann::json::parse(in);
    }
    model["parts"][file]["sha256"] = *sha256OfFile(bundle / file);
    model["parts"][file]["bytes"] = fs::file_size(bundle / file);
    std::ofstream(bundle / kModelFile, std::ios::trunc) << model.dump(2);
}

TEST_F(RealData, WrongNumbersUnderRecomputedChecksumsAreRefused) {
    // The checksums only say that a part is what model.json lists; the numbers must also be
    // usable: MDM class means that are not covariances, and calibrated thresholds outside what
    // the online policy accepts, are refused when the bundle loads, not decoded with silently.
    const fs::path means = m_dir / "means";
    fs::copy(NEUROHAND_DEFAULT_MODEL_DIR, means, fs::copy_options::recursive);
    ASSERT_TRUE(ModelBundle::load(means));
    editPartWithChecksum(means, kClassifierFile, "<data>\n    7.", "<data>\n    -7.");
    auto notSpd = ModelBundle::load(means);
    ASSERT_FALSE(notSpd);
    EXPECT_EQ(notSpd.error().code, neurohand::ErrorCode::ModelInvalid);
    EXPECT_NE(notSpd.error().detail.find("classifier.xml"), std::string::npos)
        << notSpd.error().detail;

    const fs::path thresholds = m_dir / "thresholds";
    fs::copy(NEUROHAND_DEFAULT_MODEL_DIR, thresholds, fs::copy_options::recursive);
    const auto withDecision = [&thresholds](double on, double off) {
        nlohmann::json model;
        {
            std::ifstream in(thresholds / kModelFile);
            model = nlohmann::json::parse(in);
        }
        model["training"]["calibration"]["decision"] = {{"on_threshold", on},
                                                        {"off_threshold", off}};
        std::ofstream(thresholds / kModelFile, std::ios::trunc) << model.dump(2);
        return ModelBundle::load(thresholds);
    };
    EXPECT_TRUE(withDecision(0.7, 0.4));
    EXPECT_FALSE(withDecision(1e-300, 1e-300)) << "thresholds no calibration writes";
    auto above = withDecision(1.5, 0.4);
    ASSERT_FALSE(above);
    EXPECT_NE(above.error().detail.find("training.calibration.decision.on_threshold is 1.5"),
              std::string::npos)
        << above.error().detail;
    auto crossed = withDecision(0.4, 0.7);
    ASSERT_FALSE(crossed);
    EXPECT_NE(crossed.error().detail.find("off_threshold 0.7 is above on_threshold 0.4"),
              std::string::npos)
        << crossed.error().detail;
    // A calibrated bundle whose thresholds were taken out, or whose structure was changed
    // around them, is refused too (a trained bundle, without training.calibration, is not).
    const auto withTraining = [&thresholds](const nlohmann::json& training) {
        nlohmann::json model;
        {
            std::ifstream in(thresholds / kModelFile);
            model = nlohmann::json::parse(in);
        }
        model["training"] = training;
        std::ofstream(thresholds / kModelFile, std::ios::trunc) << model.dump(2);
        return ModelBundle::load(thresholds);
    };
    EXPECT_TRUE(withTraining(nlohmann::json::object()));
    EXPECT_FALSE(withTraining({{"calibration", {{"accuracy", 0.8}}}}));
    EXPECT_FALSE(withTraining({{"calibration", "x"}}));
    EXPECT_FALSE(withTraining(nlohmann::json::array({1})));
    // A number beyond a double's range in model.json is refused, not thrown.
    ASSERT_TRUE(withTraining(nlohmann::json::object()));
    {
        std::ifstream in(thresholds / kModelFile);
        std::ostringstream text;
        text << in.rdbuf();
        std::string t = text.str();
        const auto at = t.find("\"training\": {}");
        ASSERT_NE(at, std::string::npos) << t;
        t.replace(at, std::string("\"training\": {}").size(), "\"training\": {\"x\": 1e400}");
        std::ofstream(thresholds / kModelFile, std::ios::trunc) << t;
    }
    auto overflow = ModelBundle::load(thresholds);
    ASSERT_FALSE(overflow);
    EXPECT_EQ(overflow.error().code, neurohand::ErrorCode::ModelInvalid);
    EXPECT_EQ(overflow.error().detail.rfind("model.json", 0), 0U) << overflow.error().detail;

    // MDM numbers no fit writes: a temperature that is not a number (OpenCV would read it as
    // DBL_MAX) or outside [1e-3, 1e3], and means scaled beyond a float.
    for (const auto& [from, to] : std::initializer_list<std::pair<std::string, std::string>>{
             {"<scale>2.3130299199690030e+00</scale>", "<scale>abc</scale>"},
             {"<scale>2.3130299199690030e+00</scale>", "<scale>1e-5</scale>"},
             {"<data>\n    7.0575498806668602e-01", "<data>\n    7.0575498806668602e+150"}}) {
        const fs::path edited = m_dir / "edited";
        fs::remove_all(edited);
        fs::copy(NEUROHAND_DEFAULT_MODEL_DIR, edited, fs::copy_options::recursive);
        editPartWithChecksum(edited, kClassifierFile, from, to);
        EXPECT_FALSE(ModelBundle::load(edited)) << to << " was accepted";
    }
}

} // namespace
