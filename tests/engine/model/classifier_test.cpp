// SPDX-License-Identifier: GPL-3.0-or-later
#include "synthetic.h"

#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/features.h>
#include <neurohand/engine/model/riemann.h>

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <random>
#include <sstream>

using namespace neurohand::engine::model;
namespace fs = std::filesystem;

namespace {

double accuracy(const std::vector<int>& a, const std::vector<int>& b) {
    std::size_t same = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        same += a[i] == b[i] ? 1U : 0U;
    }
    return static_cast<double>(same) / static_cast<double>(a.size());
}

// Two Gaussian blobs in 4-D, class 1 shifted by 3 along the first axis.
void blobs(int n, std::uint32_t seed, FeatureMatrix& x, std::vector<int>& y) {
    std::mt19937 rng(seed);
    std::normal_distribution<float> g(0.0F, 1.0F);
    x.resize(n, 4);
    y.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) {
        const int label = i % 2;
        for (int c = 0; c < 4; ++c) {
            x(i, c) = g(rng) + (c == 0 && label == 1 ? 3.0F : 0.0F);
        }
        y[static_cast<std::size_t>(i)] = label;
    }
}

fs::path scratchDir(const std::string& name) {
    const fs::path dir =
        fs::temp_directory_path() / ("nh_model_test_" + name + "_" + std::to_string(::getpid()));
    fs::create_directories(dir);
    return dir;
}

TEST(ShrinkageLda, HandWorkedBoundary) {
    // Class 0 around (0,0), class 1 around (4,0), within-class covariance 0.5·I:
    // w = S⁻¹(μ1 − μ0) = (8, 0), b = −w·(μ0 + μ1)/2 = −16, so the boundary is x = 2.
    FeatureMatrix x(8, 2);
    x << -1, 0, 1, 0, 0, -1, 0, 1, 3, 0, 5, 0, 4, -1, 4, 1;
    const std::vector<int> y = {0, 0, 0, 0, 1, 1, 1, 1};
    auto lda = makeClassifier("lda-shrinkage", {{"shrinkage", 0.0}});
    ASSERT_TRUE(lda);
    ASSERT_TRUE((*lda)->fit(x, y));
    const float left[] = {1.95F, 3.0F};
    const float right[] = {2.05F, -3.0F};
    EXPECT_EQ((*lda)->predict(left), 0);
    EXPECT_EQ((*lda)->predict(right), 1);
}

// Covariances (vectorised, 5 x 5) of windows whose class shows in the variance of one channel:
// the input mdm takes.
struct Covariances {
    FeatureMatrix x;
    std::vector<int> y;
};

Covariances covariances(std::uint32_t seed) {
    const WindowDataset d = neurohand::test::makeVarianceDataset(1, 10, 3, 5, 200, 2.0, 1, 4, seed);
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    return {*CovarianceExtractor().transform(d, all), labelsAt(d, all)};
}

TEST(Classifiers, EveryKindLearnsBlobsAndRoundTripsThroughAFile) {
    FeatureMatrix train;
    FeatureMatrix test;
    std::vector<int> yTrain;
    std::vector<int> yTest;
    blobs(300, 1, train, yTrain);
    blobs(200, 2, test, yTest);
    const Covariances covTrain = covariances(11);
    const Covariances covTest = covariances(12);
    const fs::path dir = scratchDir("roundtrip");
    for (const std::string& kind : classifierKinds()) {
        const bool onCovariances = kind == "mdm";
        const FeatureMatrix& x = onCovariances ? covTrain.x : train;
        const FeatureMatrix& xTest = onCovariances ? covTest.x : test;
        const std::vector<int>& labelsTest = onCovariances ? covTest.y : yTest;
        // Every entry of the grid, so that the file carries parameters other than the defaults.
        const std::vector<Params> grid = parameterGrid(kind);
        ASSERT_FALSE(grid.empty()) << kind;
        for (std::size_t g = 0; g < grid.size(); ++g) {
            SCOPED_TRACE(kind + " " + toString(grid[g]));
            auto model = makeClassifier(kind, grid[g]);
            ASSERT_TRUE(model);
            for (const auto& [name, value] : grid[g]) {
                EXPECT_EQ((*model)->params().at(name), value) << name;
            }
            ASSERT_TRUE((*model)->fit(x, onCovariances ? covTrain.y : yTrain));
            const std::vector<int> predicted = (*model)->predictAll(xTest);
            const std::vector<double> p = (*model)->probabilityAll(xTest);
            if (g == 0) {
                // Bayes accuracy for a shift of 3 sd is Φ(1.5) = 0.933.
                EXPECT_GT(accuracy(predicted, labelsTest), 0.85);
            }
            const fs::path file = dir / (kind + "_" + std::to_string(g) + ".xml");
            ASSERT_TRUE((*model)->save(file));
            auto loaded = loadClassifier(file);
            ASSERT_TRUE(loaded) << loaded.error().detail;
            EXPECT_EQ((*loaded)->kind(), kind);
            EXPECT_EQ((*loaded)->params(), (*model)->params());
            EXPECT_EQ((*loaded)->dims(), static_cast<int>(x.cols()));
            EXPECT_EQ((*loaded)->predictAll(xTest), predicted);
            EXPECT_EQ((*loaded)->probabilityAll(xTest), p); // bit for bit
        }
    }
    fs::remove_all(dir);
}

TEST(Classifiers, AgreeWithClassIsTheTieRule) {
    EXPECT_EQ(agreeWithClass(0.3, 1), 0.5);
    EXPECT_LT(agreeWithClass(0.5, 0), 0.5);
    EXPECT_GT(agreeWithClass(0.5, 0), 0.4999999);
    EXPECT_EQ(agreeWithClass(0.7, 1), 0.7);
    EXPECT_EQ(agreeWithClass(0.2, 0), 0.2);
    EXPECT_EQ(agreeWithClass(1.5, 1), 1.0);
    EXPECT_EQ(agreeWithClass(-0.5, 0), 0.0);
    EXPECT_EQ(agreeWithClass(std::nan(""), 1), 0.5);
}

TEST(Classifiers, EveryKindGivesAProbabilityOnTheSideOfItsClass) {
    FeatureMatrix train;
    FeatureMatrix test;
    std::vector<int> yTrain;
    std::vector<int> yTest;
    blobs(300, 3, train, yTrain);
    blobs(200, 4, test, yTest);
    const fs::path dir = scratchDir("probability");
    for (const std::string& kind : classifierKinds()) {
        if (kind == "mdm") {
            continue; // covariance features: ProbabilityOfMdmIsASoftmaxOfDistances
        }
        SCOPED_TRACE(kind);
        auto model = makeClassifier(kind);
        ASSERT_TRUE(model);
        ASSERT_TRUE((*model)->fit(train, yTrain));
        const std::vector<int> predicted = (*model)->predictAll(test);
        const std::vector<double> p = (*model)->probabilityAll(test);
        double meanP[2] = {0.0, 0.0};
        double count[2] = {0.0, 0.0};
        std::size_t atBoundary = 0;
        std::vector<double> distinct;
        for (std::size_t i = 0; i < p.size(); ++i) {
            ASSERT_GE(p[i], 0.0);
            ASSERT_LE(p[i], 1.0);
            ASSERT_EQ(p[i] >= 0.5, predicted[i] == 1) << "window " << i << " p " << p[i];
            atBoundary += p[i] == 0.5 || p[i] == std::nextafter(0.5, 0.0) ? 1U : 0U;
            meanP[yTest[i]] += p[i];
            count[yTest[i]] += 1.0;
            distinct.push_back(p[i]);
        }
        // The soft output itself sides with the class; the tie rule corrects rare ties only.
        EXPECT_LE(atBoundary, 2U);
        // Blobs 3 sd apart: the probability ranks the classes, not just the labels.
        EXPECT_GT(meanP[1] / count[1], meanP[0] / count[0] + (kind == "logreg-opencv" ? 0.0 : 0.2));
        if (kind == "logreg-opencv") {
            // Documented: OpenCV's gradient descent (rate 0.01, 500 steps) leaves the thetas
            // near 0, so its sigmoid stays near 0.5 on the right side.
            EXPECT_NEAR(meanP[1] / count[1], 0.5, 0.05);
        }
        std::sort(distinct.begin(), distinct.end());
        distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
        EXPECT_GT(distinct.size(), 3U) << "not a soft output";
        if (kind == "knn") {
            for (const double v : distinct) {
                EXPECT_NEAR(v * 7.0, std::round(v * 7.0), 1e-9) << "not a share of 7 neighbours";
            }
        }
        const fs::path file = dir / (kind + ".xml");
        ASSERT_TRUE((*model)->save(file));
        auto loaded = loadClassifier(file);
        ASSERT_TRUE(loaded) << loaded.error().detail;
        EXPECT_EQ((*loaded)->probabilityAll(test), p);
    }
    fs::remove_all(dir);
}

TEST(ShrinkageLda, ProbabilityIsTheGaussianPosterior) {
    // The hand-worked model of HandWorkedBoundary: log-odds = 8 x0 - 16 (equal priors).
    FeatureMatrix x(8, 2);
    x << -1, 0, 1, 0, 0, -1, 0, 1, 3, 0, 5, 0, 4, -1, 4, 1;
    const std::vector<int> y = {0, 0, 0, 0, 1, 1, 1, 1};
    auto lda = makeClassifier("lda-shrinkage", {{"shrinkage", 0.0}});
    ASSERT_TRUE((*lda)->fit(x, y));
    const float a[] = {2.1F, 0.0F};
    const float b[] = {1.8F, 7.0F};
    EXPECT_NEAR((*lda)->probability(a), 1.0 / (1.0 + std::exp(-(8.0 * 2.1 - 16.0))), 1e-5);
    EXPECT_NEAR((*lda)->probability(b), 1.0 / (1.0 + std::exp(-(8.0 * 1.8 - 16.0))), 1e-5);
}

TEST(Mdm, ProbabilityIsASoftmaxOfNegativeSquaredDistances) {
    // Class means I and 4·I (each class: two copies), so the Karcher means are exact.
    FeatureMatrix x(4, 4);
    x << 1, 0, 0, 1, 1, 0, 0, 1, 4, 0, 0, 4, 4, 0, 0, 4;
    const std::vector<int> y = {0, 0, 1, 1};
    auto mdm = makeClassifier("mdm", {{"calibrate", 0.0}});
    ASSERT_TRUE((*mdm)->fit(x, y));
    // C = e·I: d0² = 2·1², d1² = 2·(1 − ln 4)².
    const float e = static_cast<float>(std::exp(1.0));
    const float c[] = {e, 0.0F, 0.0F, e};
    const double d0 = 2.0;
    const double d1 = 2.0 * std::pow(1.0 - std::log(4.0), 2.0);
    EXPECT_NEAR((*mdm)->probability(c), 1.0 / (1.0 + std::exp(-(d0 - d1))), 1e-6);
    EXPECT_EQ((*mdm)->predict(c), 1);
    // 2·I is (up to rounding) equally far from both means: p is 0.5 on predict()'s side.
    const float tie[] = {2.0F, 0.0F, 0.0F, 2.0F};
    EXPECT_NEAR((*mdm)->probability(tie), 0.5, 1e-6);
    EXPECT_EQ((*mdm)->probability(tie) >= 0.5, (*mdm)->predict(tie) == 1);
}

TEST(Mdm, CalibratedTemperatureFitsTheTrainingLikelihood) {
    // Overlapping classes: diag(1, 1) vs diag(1.5, 1) scaled by noise, so p is not 0/1.
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> u(0.6F, 1.6F);
    FeatureMatrix x(200, 4);
    std::vector<int> y(200);
    for (int i = 0; i < 200; ++i) {
        y[static_cast<std::size_t>(i)] = i % 2;
        const float a = u(rng) * (i % 2 == 1 ? 1.5F : 1.0F);
        const float b = u(rng);
        x.row(i) << a, 0.0F, 0.0F, b;
    }
    auto raw = makeClassifier("mdm", {{"calibrate", 0.0}});
    auto calibrated = makeClassifier("mdm");
    ASSERT_TRUE((*raw)->fit(x, y));
    ASSERT_TRUE((*calibrated)->fit(x, y));
    const auto logLoss = [&](const Classifier& c) {
        double loss = 0.0;
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            const double p = c.probability(std::span<const float>(x.row(r).data(), 4));
            loss -= std::log(y[static_cast<std::size_t>(r)] == 1 ? p : 1.0 - p);
        }
        return loss / static_cast<double>(x.rows());
    };
    EXPECT_LT(logLoss(**calibrated), logLoss(**raw));
    // The temperature never moves the boundary.
    EXPECT_EQ((*calibrated)->predictAll(x), (*raw)->predictAll(x));
    for (Eigen::Index r = 0; r < x.rows(); ++r) {
        const std::span<const float> row(x.row(r).data(), 4);
        EXPECT_EQ((*calibrated)->probability(row) >= 0.5, (*calibrated)->predict(row) == 1);
    }
}

TEST(Classifiers, RejectsBadInputAndCorruptFiles) {
    EXPECT_FALSE(makeClassifier("perceptron"));
    EXPECT_FALSE(makeClassifier("knn", {{"neighbours", 3}}));
    auto knn = makeClassifier("knn");
    FeatureMatrix x(4, 2);
    x.setOnes();
    const std::vector<int> oneClass = {1, 1, 1, 1};
    EXPECT_FALSE((*knn)->fit(x, oneClass));
    const fs::path dir = scratchDir("corrupt");
    const fs::path file = dir / "classifier.xml";
    std::ofstream(file) << "<?xml version=\"1.0\"?>\n<opencv_storage>\n<kind>adaboost-real";
    auto loaded = loadClassifier(file);
    ASSERT_FALSE(loaded);
    EXPECT_EQ(loaded.error().code, neurohand::ErrorCode::ModelInvalid);
    EXPECT_NE(loaded.error().detail.find("classifier.xml"), std::string::npos);
    EXPECT_FALSE(loadClassifier(dir / "missing.xml"));
    fs::remove_all(dir);
}

TEST(Classifiers, ARefusedModelFileNamesTheFieldAndWhatIsWrong) {
    // A hand-edited or damaged classifier file names the field it cannot use: "incomplete or
    // inconsistent" alone sent the technician through every number of the file.
    const WindowDataset d = neurohand::test::makeVarianceDataset(1, 20, 3, 4, 200, 3.0, 0, 3, 5);
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    CovarianceExtractor covariance;
    ASSERT_TRUE(covariance.fit(d, all));
    TangentSpaceExtractor tangent;
    ASSERT_TRUE(tangent.fit(d, all));
    const fs::path dir = scratchDir("named");
    struct Edit {
        std::string kind;
        std::string from;
        std::string to;
        std::string named;
    };
    for (const Edit& edit : std::initializer_list<Edit>{
             {"mdm", "mean_1:", "mean_9:", "field 'mean_1' missing or not 4 × 4 (dims 16)"},
             {"mdm", "scale: ", "scale: abc #", "field 'scale' is not a number"},
             {"mdm", "scale: ", "scale: 1.0e+05 #", "field 'scale' (the temperature) is outside"},
             {"logreg",
              "scaler_scale:", "scaler_scalx:", "field 'scaler_scale' missing or not 10 values"},
             {"logreg", "weights:", "weightz:", "field 'weights' missing or not 11 values"},
             {"lda-shrinkage", "bias: ", "bias: .nan #", "field 'bias' is not a number"}}) {
        auto clf = makeClassifier(edit.kind);
        ASSERT_TRUE(clf);
        const FeatureMatrix x =
            edit.kind == "mdm" ? *covariance.transform(d, all) : *tangent.transform(d, all);
        ASSERT_TRUE((*clf)->fit(x, labelsAt(d, all)));
        const fs::path file = dir / (edit.kind + ".yml");
        ASSERT_TRUE((*clf)->save(file));
        ASSERT_TRUE(loadClassifier(file)) << edit.kind;
        std::string text;
        {
            std::ifstream in(file);
            std::ostringstream read;
            read << in.rdbuf();
            text = read.str();
        }
        const auto at = text.find(edit.from);
        ASSERT_NE(at, std::string::npos) << edit.from << " in\n" << text;
        text.replace(at, edit.from.size(), edit.to);
        std::ofstream(file, std::ios::trunc) << text;
        auto loaded = loadClassifier(file);
        ASSERT_FALSE(loaded) << edit.kind << ": " << edit.to;
        EXPECT_EQ(loaded.error().code, neurohand::ErrorCode::ModelInvalid);
        EXPECT_NE(loaded.error().detail.find(edit.named), std::string::npos)
            << loaded.error().detail;
        EXPECT_NE(loaded.error().detail.find(file.filename().string()), std::string::npos);
    }
    fs::remove_all(dir);
}

TEST(Csp, FindsTheDiscriminativeChannels) {
    // Class 1 has 3× amplitude on channel 0, class 0 on channel 3.
    const WindowDataset d = neurohand::test::makeVarianceDataset(1, 20, 3, 6, 200, 3.0, 0, 3, 5);
    std::vector<std::size_t> all(d.size());
    std::iota(all.begin(), all.end(), 0);
    CspExtractor csp(4);
    ASSERT_TRUE(csp.fit(d, all));
    const Eigen::MatrixXd& w = csp.filters();
    ASSERT_EQ(w.rows(), 4);
    Eigen::Index argmax = 0;
    w.row(0).cwiseAbs().maxCoeff(&argmax);
    EXPECT_EQ(argmax, 3); // first filter: most rest (class 0) variance
    w.row(3).cwiseAbs().maxCoeff(&argmax);
    EXPECT_EQ(argmax, 0); // last filter: most movement variance
    const WindowDataset test = neurohand::test::makeVarianceDataset(1, 10, 3, 6, 200, 3.0, 0, 3, 6);
    std::vector<std::size_t> testIdx(test.size());
    std::iota(testIdx.begin(), testIdx.end(), 0);
    auto lda = makeClassifier("lda-shrinkage");
    ASSERT_TRUE((*lda)->fit(*csp.transform(d, all), labelsAt(d, all)));
    EXPECT_GT(accuracy((*lda)->predictAll(*csp.transform(test, testIdx)), labelsAt(test, testIdx)),
              0.97);
}

TEST(Riemann, KnownMeansAndDistances) {
    Eigen::MatrixXd a = Eigen::Vector2d(1.0, 4.0).asDiagonal();
    Eigen::MatrixXd b = Eigen::Vector2d(4.0, 1.0).asDiagonal();
    const std::vector<Eigen::MatrixXd> both = {a, b};
    const Eigen::MatrixXd mean = riemannMean(both);
    EXPECT_NEAR(mean(0, 0), 2.0, 1e-9); // geometric mean of commuting matrices
    EXPECT_NEAR(mean(1, 1), 2.0, 1e-9);
    EXPECT_NEAR(mean(0, 1), 0.0, 1e-9);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(2, 2);
    const Eigen::MatrixXd c = Eigen::Vector2d(std::exp(1.0), std::exp(2.0)).asDiagonal();
    EXPECT_NEAR(riemannDistance(identity, c), std::sqrt(5.0), 1e-9);
    // Affine invariance: d(M A Mᵀ, M B Mᵀ) = d(A, B).
    Eigen::MatrixXd m(2, 2);
    m << 2.0, 1.0, 0.5, 3.0;
    EXPECT_NEAR(riemannDistance(m * a * m.transpose(), m * b * m.transpose()),
                riemannDistance(a, b), 1e-9);
    // The tangent vector's norm is the distance to the reference.
    const Eigen::VectorXd v = tangentVector(c, spdInvSqrt(identity));
    EXPECT_NEAR(v.norm(), std::sqrt(5.0), 1e-9);
    EXPECT_NEAR(tangentVector(a, spdInvSqrt(a)).norm(), 0.0, 1e-9);
}

TEST(Riemann, TangentSpaceAndMdmSeparateCovarianceClasses) {
    const WindowDataset train =
        neurohand::test::makeVarianceDataset(1, 20, 3, 5, 200, 2.0, 1, 4, 8);
    const WindowDataset test = neurohand::test::makeVarianceDataset(1, 10, 3, 5, 200, 2.0, 1, 4, 9);
    std::vector<std::size_t> a(train.size());
    std::iota(a.begin(), a.end(), 0);
    std::vector<std::size_t> b(test.size());
    std::iota(b.begin(), b.end(), 0);
    TangentSpaceExtractor ts;
    ASSERT_TRUE(ts.fit(train, a));
    for (const std::string kind : {"logreg", "lda-shrinkage"}) {
        auto clf = makeClassifier(kind);
        ASSERT_TRUE((*clf)->fit(*ts.transform(train, a), labelsAt(train, a)));
        EXPECT_GT(accuracy((*clf)->predictAll(*ts.transform(test, b)), labelsAt(test, b)), 0.97)
            << kind;
    }
    CovarianceExtractor cov;
    auto mdm = makeClassifier("mdm");
    ASSERT_TRUE((*mdm)->fit(*cov.transform(train, a), labelsAt(train, a)));
    EXPECT_GT(accuracy((*mdm)->predictAll(*cov.transform(test, b)), labelsAt(test, b)), 0.97);
    const fs::path dir = scratchDir("mdm");
    ASSERT_TRUE((*mdm)->save(dir / "mdm.yml"));
    auto loaded = loadClassifier(dir / "mdm.yml");
    ASSERT_TRUE(loaded);
    EXPECT_EQ((*loaded)->predictAll(*cov.transform(test, b)),
              (*mdm)->predictAll(*cov.transform(test, b)));
    fs::remove_all(dir);
}

} // namespace
