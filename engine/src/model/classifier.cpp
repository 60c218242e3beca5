// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/classifier.h>
#include <neurohand/engine/model/riemann.h>

#include <Eigen/Cholesky>
#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>
#include <opencv2/ml.hpp>
#include <sstream>

namespace neurohand::engine::model {

std::vector<int> Classifier::predictAll(const FeatureMatrix& features) const {
    std::vector<int> out(static_cast<std::size_t>(features.rows()));
    for (Eigen::Index r = 0; r < features.rows(); ++r) {
        out[static_cast<std::size_t>(r)] = predict(std::span<const float>(
            features.row(r).data(), static_cast<std::size_t>(features.cols())));
    }
    return out;
}

std::vector<double> Classifier::probabilityAll(const FeatureMatrix& features) const {
    std::vector<double> out(static_cast<std::size_t>(features.rows()));
    for (Eigen::Index r = 0; r < features.rows(); ++r) {
        out[static_cast<std::size_t>(r)] = probability(std::span<const float>(
            features.row(r).data(), static_cast<std::size_t>(features.cols())));
    }
    return out;
}

double agreeWithClass(double p, int predicted) noexcept {
    if (std::isnan(p)) {
        p = 0.5;
    }
    p = std::clamp(p, 0.0, 1.0);
    if (predicted == 1 && p < 0.5) {
        return 0.5;
    }
    if (predicted != 1 && p >= 0.5) {
        return std::nextafter(0.5, 0.0);
    }
    return p;
}

std::string toString(const Params& params) {
    std::ostringstream out;
    bool first = true;
    for (const auto& [name, value] : params) {
        out << (first ? "" : ",") << name << '=' << value;
        first = false;
    }
    return out.str();
}

namespace {

double logistic(double z) noexcept {
    // Written so that neither branch overflows for large |z|.
    if (z >= 0.0) {
        return 1.0 / (1.0 + std::exp(-z));
    }
    const double e = std::exp(z);
    return e / (1.0 + e);
}

struct KindInfo {
    const char* kind;
    Params defaults;
    std::vector<Params> grid; // overrides of the defaults
};

const std::vector<KindInfo>& kinds() {
    static const std::vector<KindInfo> table = {
        {"adaboost-real",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 50}}, {{"weak_count", 200}, {"max_depth", 2}}}},
        {"adaboost-discrete",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 200}, {"max_depth", 2}}}},
        {"adaboost-gentle",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 200}, {"max_depth", 2}}}},
        {"svm-rbf", {{"C", 1.0}, {"gamma", -1.0}}, {{}, {{"C", 0.1}}, {{"C", 10.0}}}},
        {"dtrees",
         {{"max_depth", 5}, {"min_sample_count", 5}},
         {{}, {{"max_depth", 3}}, {{"max_depth", 8}}}},
        {"rtrees",
         {{"max_depth", 8}, {"trees", 100}, {"min_sample_count", 2}},
         {{}, {{"max_depth", 4}}, {{"max_depth", 16}}}},
        {"logreg-opencv",
         {{"learning_rate", 0.01}, {"iterations", 500}, {"lambda", 0.01}},
         {{}, {{"lambda", 1.0}}}},
        {"knn", {{"k", 7}}, {{}, {{"k", 3}}, {{"k", 15}}}},
        {"normal-bayes", {}, {{}}},
        {"ann-mlp", {{"hidden", 32}, {"iterations", 300}}, {{}, {{"hidden", 8}}}},
        {"lda-shrinkage", {{"shrinkage", -1.0}}, {{}}},
        {"logreg", {{"C", 1.0}}, {{}, {{"C", 0.1}}, {{"C", 10.0}}}},
        {"mdm", {{"calibrate", 1.0}}, {{}}},
    };
    return table;
}

const KindInfo* findKind(std::string_view kind) {
    for (const auto& k : kinds()) {
        if (kind == k.kind) {
            return &k;
        }
    }
    return nullptr;
}

Result<Params> withDefaults(const KindInfo& info, const Params& params) {
    Params merged = info.defaults;
    for (const auto& [name, value] : params) {
        if (!merged.contains(name)) {
            return fail(ErrorCode::InvalidInput,
                        std::string(info.kind) + ": unknown parameter '" + name + "'");
        }
        merged[name] = value;
    }
    return merged;
}

Result<void> checkTrainingData(const FeatureMatrix& features, std::span<const int> labels) {
    if (features.rows() == 0 || features.cols() == 0) {
        return fail(ErrorCode::InvalidInput, "no training features");
    }
    if (static_cast<std::size_t>(features.rows()) != labels.size()) {
        return fail(ErrorCode::InvalidInput, "feature rows (" + std::to_string(features.rows()) +
                                                 ") and labels (" + std::to_string(labels.size()) +
                                                 ") differ");
    }
    const bool hasZero = std::find(labels.begin(), labels.end(), 0) != labels.end();
    const bool hasOne = std::find(labels.begin(), labels.end(), 1) != labels.end();
    if (!hasZero || !hasOne ||
        std::any_of(labels.begin(), labels.end(), [](int l) { return l != 0 && l != 1; })) {
        return fail(ErrorCode::InvalidInput, "training needs labels 0 and 1, and only those");
    }
    if (!features.allFinite()) {
        return fail(ErrorCode::InvalidInput, "training features contain NaN or infinity");
    }
    return {};
}

// OpenCV's own Eigen bridge (opencv2/core/eigen.hpp) copies the values; CV_64F.
cv::Mat toMat(const Eigen::MatrixXd& m) {
    cv::Mat out;
    cv::eigen2cv(m, out);
    return out;
}

Eigen::MatrixXd fromMat(const cv::Mat& m) {
    Eigen::MatrixXd out;
    cv::cv2eigen(m, out); // converts any depth to double
    return out;
}

// Per-feature standardisation kept with the model (for distance- and gradient-based models).
struct Scaler {
    Eigen::RowVectorXd mean;
    Eigen::RowVectorXd scale;

    void fit(const FeatureMatrix& x) {
        const Eigen::MatrixXd d = x.cast<double>();
        mean = d.colwise().mean();
        const Eigen::MatrixXd centred = d.rowwise() - mean;
        scale = (centred.array().square().colwise().sum() /
                 std::max<double>(1.0, static_cast<double>(d.rows())))
                    .sqrt();
        for (Eigen::Index i = 0; i < scale.size(); ++i) {
            if (!(scale(i) > 1e-12)) {
                scale(i) = 1.0;
            }
        }
    }
    [[nodiscard]] Eigen::RowVectorXd apply(std::span<const float> x) const {
        Eigen::RowVectorXd out(static_cast<Eigen::Index>(x.size()));
        for (std::size_t i = 0; i < x.size(); ++i) {
            const auto k = static_cast<Eigen::Index>(i);
            out(k) = (static_cast<double>(x[i]) - mean(k)) / scale(k);
        }
        return out;
    }
};

class BaseClassifier : public Classifier {
public:
    BaseClassifier(std::string kind, Params params)
        : m_kind(std::move(kind))
        , m_params(std::move(params)) {}
    [[nodiscard]] std::string kind() const override { return m_kind; }
    [[nodiscard]] const Params& params() const noexcept override { return m_params; }
    [[nodiscard]] int dims() const noexcept override { return m_dims; }

    [[nodiscard]] Result<void> save(const std::filesystem::path& path) const override {
        if (m_dims == 0) {
            return fail(ErrorCode::InvalidInput, m_kind + ": cannot save an untrained model");
        }
        try {
            cv::FileStorage fs(path.string(), cv::FileStorage::WRITE);
            if (!fs.isOpened()) {
                return fail(ErrorCode::Io, path.string() + ": cannot open for writing");
            }
            fs << "kind" << m_kind;
            fs << "dims" << m_dims;
            fs << "params"
               << "{";
            for (const auto& [name, value] : m_params) {
                fs << name << value;
            }
            fs << "}";
            writeBody(fs);
            fs.release();
        } catch (const cv::Exception& e) {
            return fail(ErrorCode::Io, path.string() + ": " + e.what());
        }
        return {};
    }

    /// Reads what writeBody wrote; false when the node is unusable.
    [[nodiscard]] virtual bool readBody(const cv::FileStorage& fs) = 0;
    void setDims(int dims) noexcept { m_dims = dims; }

protected:
    virtual void writeBody(cv::FileStorage& fs) const = 0;
    [[nodiscard]] double param(const char* name) const { return m_params.at(name); }

    std::string m_kind;
    Params m_params;
    int m_dims = 0;
};

// ---------------------------------------------------------------- OpenCV ml

class OpenCvClassifier final : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;

    [[nodiscard]] Result<void> fit(const FeatureMatrix& features,
                                   std::span<const int> labels) override {
        if (auto ok = checkTrainingData(features, labels); !ok) {
            return ok;
        }
        m_scaled = needsScaling();
        if (m_scaled) {
            m_scaler.fit(features);
        }
        const int n = static_cast<int>(features.rows());
        const int d = static_cast<int>(features.cols());
        cv::Mat samples(n, d, CV_32F);
        for (int r = 0; r < n; ++r) {
            const Eigen::RowVectorXd row =
                m_scaled ? m_scaler.apply(std::span<const float>(features.row(r).data(),
                                                                 static_cast<std::size_t>(d)))
                         : features.row(r).cast<double>().eval();
            for (int c = 0; c < d; ++c) {
                samples.at<float>(r, c) = static_cast<float>(row(c));
            }
        }
        cv::Mat responses(n, 1, CV_32S);
        for (int r = 0; r < n; ++r) {
            responses.at<int>(r, 0) = labels[static_cast<std::size_t>(r)];
        }
        try {
            m_dims = d; // the MLP's input layer
            m_model = create();
            cv::Ptr<cv::ml::TrainData> data;
            if (m_kind == "logreg-opencv") {
                cv::Mat fResponses;
                responses.convertTo(fResponses, CV_32F);
                data = cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, fResponses);
            } else if (m_kind == "ann-mlp") {
                cv::Mat oneHot = cv::Mat::zeros(n, 2, CV_32F);
                for (int r = 0; r < n; ++r) {
                    oneHot.at<float>(r, responses.at<int>(r, 0)) = 1.0F;
                }
                data = cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, oneHot);
            } else {
                data = cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses);
            }
            if (m_kind == "svm-rbf" && param("gamma") <= 0.0) {
                // gamma = 1 / (features · variance), scikit-learn's "scale" on standardised data.
                m_model.dynamicCast<cv::ml::SVM>()->setGamma(1.0 / static_cast<double>(d));
            }
            if (!m_model->train(data)) {
                m_dims = 0;
                return fail(ErrorCode::InvalidInput, m_kind + ": OpenCV training failed");
            }
            if (m_kind == "dtrees") {
                countLeaves(samples, responses);
            }
            if (m_kind == "normal-bayes") {
                // The Gaussians as OpenCV stored them, for log-space posteriors.
                cv::FileStorage out(".xml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY);
                out << "model"
                    << "{";
                m_model->write(out);
                out << "}";
                const cv::FileStorage in(out.releaseAndGetString(),
                                         cv::FileStorage::READ | cv::FileStorage::MEMORY);
                if (!readBayes(in["model"])) {
                    m_dims = 0;
                    return fail(ErrorCode::InvalidInput,
                                m_kind + ": OpenCV model has an unexpected layout");
                }
            }
        } catch (const cv::Exception& e) {
            m_dims = 0;
            m_model.reset();
            return fail(ErrorCode::InvalidInput, m_kind + ": " + e.what());
        }
        m_dims = d;
        return {};
    }

    [[nodiscard]] int predict(std::span<const float> features) const override {
        const cv::Mat row = inputRow(features);
        if (m_kind == "ann-mlp") {
            cv::Mat out;
            m_model->predict(row, out);
            return out.at<float>(0, 1) > out.at<float>(0, 0) ? 1 : 0;
        }
        if (m_kind.starts_with("adaboost-")) {
            // The boosted sum; OpenCV's own class is (sum > 0), see Boost::predictTrees.
            return m_model->predict(row, cv::noArray(), cv::ml::DTrees::PREDICT_SUM) > 0.0F ? 1 : 0;
        }
        const float value = m_model->predict(row);
        return value >= 0.5F ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        const cv::Mat row = inputRow(features);
        if (m_kind.starts_with("adaboost-")) {
            const double sum = m_model->predict(row, cv::noArray(), cv::ml::DTrees::PREDICT_SUM);
            const double p = logistic(m_kind == "adaboost-discrete" ? sum : 2.0 * sum);
            return agreeWithClass(p, sum > 0.0 ? 1 : 0);
        }
        if (m_kind == "ann-mlp") {
            cv::Mat out;
            m_model->predict(row, out);
            const double o0 = out.at<float>(0, 0);
            const double o1 = out.at<float>(0, 1);
            return agreeWithClass(logistic(o1 - o0), o1 > o0 ? 1 : 0);
        }
        if (m_kind == "normal-bayes") {
            // -2 log-likelihood (+ const) per class, exactly the quantity OpenCV minimises.
            const double c0 = bayesCost(0, features);
            const double c1 = bayesCost(1, features);
            return agreeWithClass(logistic(0.5 * (c0 - c1)), c1 < c0 ? 1 : 0);
        }
        const int predicted = m_model->predict(row) >= 0.5F ? 1 : 0;
        if (m_kind == "svm-rbf") {
            // |decision| is the distance from the boundary; its sign convention depends on
            // OpenCV's class order, so the side comes from the class itself.
            const double d = std::abs(static_cast<double>(
                m_model->predict(row, cv::noArray(), cv::ml::StatModel::RAW_OUTPUT)));
            return agreeWithClass(logistic(predicted == 1 ? d : -d), predicted);
        }
        if (m_kind == "rtrees") {
            cv::Mat votes;
            m_model.dynamicCast<cv::ml::RTrees>()->getVotes(row, votes, 0);
            // Row 0 holds the class labels, row 1 the vote counts of this sample.
            double ones = 0.0;
            double total = 0.0;
            for (int c = 0; c < votes.cols; ++c) {
                const double v = votes.at<int>(1, c);
                total += v;
                ones += votes.at<int>(0, c) == 1 ? v : 0.0;
            }
            return agreeWithClass(total > 0.0 ? ones / total : 0.5, predicted);
        }
        if (m_kind == "knn") {
            auto knn = m_model.dynamicCast<cv::ml::KNearest>();
            cv::Mat results;
            cv::Mat neighbours;
            knn->findNearest(row, knn->getDefaultK(), results, neighbours);
            double ones = 0.0;
            for (int c = 0; c < neighbours.cols; ++c) {
                ones += neighbours.at<float>(0, c) >= 0.5F ? 1.0 : 0.0;
            }
            return agreeWithClass(ones / std::max(1, neighbours.cols), predicted);
        }
        if (m_kind == "logreg-opencv") {
            cv::Mat raw;
            m_model->predict(row, raw, cv::ml::StatModel::RAW_OUTPUT);
            return agreeWithClass(raw.empty() ? 0.5 : static_cast<double>(raw.at<float>(0, 0)),
                                  predicted);
        }
        // dtrees: the share of class-1 training vectors in the leaf this vector falls into.
        const Eigen::Index leaf = leafOf(row);
        if (leaf >= 0 && leaf < m_leafTotal.size() && m_leafTotal(leaf) > 0.0) {
            return agreeWithClass(m_leafOnes(leaf) / m_leafTotal(leaf), predicted);
        }
        return predicted == 1 ? 1.0 : 0.0;
    }

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        m_scaled = needsScaling();
        if (m_scaled) {
            cv::Mat mean;
            cv::Mat scale;
            fs["scaler_mean"] >> mean;
            fs["scaler_scale"] >> scale;
            if (mean.empty() || scale.empty() || mean.cols != m_dims || scale.cols != m_dims) {
                return false;
            }
            m_scaler.mean = fromMat(mean);
            m_scaler.scale = fromMat(scale);
        }
        m_model = create();
        m_model->read(fs["model"]);
        if (m_kind == "normal-bayes" && !readBayes(fs["model"])) {
            return false;
        }
        if (m_kind == "dtrees") {
            cv::Mat ones;
            cv::Mat total;
            fs["leaf_ones"] >> ones;
            fs["leaf_total"] >> total;
            const auto nodes = m_model.dynamicCast<cv::ml::DTrees>()->getNodes().size();
            if (ones.total() != nodes || total.total() != nodes) {
                return false;
            }
            m_leafOnes = fromMat(ones.reshape(1, 1)).row(0).transpose();
            m_leafTotal = fromMat(total.reshape(1, 1)).row(0).transpose();
        }
        // LogisticRegression reports its variable count differently (thetas include the bias).
        return m_model->isTrained() &&
               (m_kind == "logreg-opencv" || m_model->getVarCount() == m_dims);
    }

protected:
    void writeBody(cv::FileStorage& fs) const override {
        if (m_scaled) {
            fs << "scaler_mean" << toMat(m_scaler.mean);
            fs << "scaler_scale" << toMat(m_scaler.scale);
        }
        if (m_kind == "dtrees") {
            fs << "leaf_ones" << toMat(m_leafOnes.transpose());
            fs << "leaf_total" << toMat(m_leafTotal.transpose());
        }
        fs << "model"
           << "{";
        m_model->write(fs);
        fs << "}";
    }

private:
    [[nodiscard]] cv::Mat inputRow(std::span<const float> features) const {
        const int d = static_cast<int>(features.size());
        cv::Mat row(1, d, CV_32F);
        if (m_scaled) {
            const Eigen::RowVectorXd s = m_scaler.apply(features);
            for (int c = 0; c < d; ++c) {
                row.at<float>(0, c) = static_cast<float>(s(c));
            }
        } else {
            std::copy(features.begin(), features.end(), row.ptr<float>(0));
        }
        return row;
    }

    // The leaf `row` reaches, walking the tree as DTrees::predict does for ordered variables
    // without surrogates (x <= c goes left, an inversed split swaps the sides); -1 if the model
    // has no tree.
    [[nodiscard]] int leafOf(const cv::Mat& row) const {
        const auto tree = m_model.dynamicCast<cv::ml::DTrees>();
        const auto& roots = tree->getRoots();
        const auto& nodes = tree->getNodes();
        const auto& splits = tree->getSplits();
        if (roots.empty()) {
            return -1;
        }
        int n = roots.front();
        while (n >= 0 && static_cast<std::size_t>(n) < nodes.size()) {
            const cv::ml::DTrees::Node& node = nodes[static_cast<std::size_t>(n)];
            if (node.split < 0 || node.left < 0 || node.right < 0) {
                return n;
            }
            const cv::ml::DTrees::Split& split = splits[static_cast<std::size_t>(node.split)];
            int dir = row.at<float>(0, split.varIdx) <= split.c ? -1 : 1;
            if (split.inversed) {
                dir = -dir;
            }
            n = dir < 0 ? node.left : node.right;
        }
        return -1;
    }

    void countLeaves(const cv::Mat& samples, const cv::Mat& responses) {
        const auto nodes =
            static_cast<Eigen::Index>(m_model.dynamicCast<cv::ml::DTrees>()->getNodes().size());
        m_leafOnes = Eigen::VectorXd::Zero(nodes);
        m_leafTotal = Eigen::VectorXd::Zero(nodes);
        for (int r = 0; r < samples.rows; ++r) {
            const int leaf = leafOf(samples.row(r));
            if (leaf >= 0) {
                m_leafTotal(leaf) += 1.0;
                m_leafOnes(leaf) += responses.at<int>(r, 0) == 1 ? 1.0 : 0.0;
            }
        }
    }

    // One Gaussian of OpenCV's NormalBayesClassifier: cost(x) = c + sum_j w_j (R (mean - x))_j^2
    // with R the (transposed) eigenvectors and w the inverse eigenvalues of the covariance.
    struct BayesClass {
        Eigen::VectorXd mean;
        Eigen::VectorXd invEigen;
        Eigen::MatrixXd rotation;
        double logDet = 0.0;
    };

    [[nodiscard]] bool readBayes(const cv::FileNode& node) {
        cv::Mat labels;
        node["cls_labels"] >> labels;
        if (labels.total() != 2) {
            return false;
        }
        cv::Mat labelsInt;
        labels.convertTo(labelsInt, CV_32S);
        if (labelsInt.at<int>(0) != 0 || labelsInt.at<int>(1) != 1) {
            return false;
        }
        cv::Mat c;
        node["c"] >> c;
        const cv::FileNode avg = node["avg"];
        const cv::FileNode inv = node["inv_eigen_values"];
        const cv::FileNode rot = node["cov_rotate_mats"];
        if (c.total() != 2 || avg.size() != 2 || inv.size() != 2 || rot.size() != 2) {
            return false;
        }
        cv::Mat cd;
        c.convertTo(cd, CV_64F);
        for (int k = 0; k < 2; ++k) {
            cv::Mat a;
            cv::Mat w;
            cv::Mat r;
            avg[k] >> a;
            inv[k] >> w;
            rot[k] >> r;
            if (static_cast<int>(a.total()) != m_dims || static_cast<int>(w.total()) != m_dims ||
                r.rows != m_dims || r.cols != m_dims) {
                return false;
            }
            BayesClass& b = m_bayes[static_cast<std::size_t>(k)];
            b.mean = fromMat(a.reshape(1, m_dims)).col(0);
            b.invEigen = fromMat(w.reshape(1, m_dims)).col(0);
            b.rotation = fromMat(r);
            b.logDet = cd.at<double>(k);
        }
        return true;
    }

    [[nodiscard]] double bayesCost(int k, std::span<const float> x) const {
        const BayesClass& b = m_bayes[static_cast<std::size_t>(k)];
        Eigen::VectorXd diff(b.mean.size());
        for (Eigen::Index j = 0; j < diff.size(); ++j) {
            diff(j) = b.mean(j) - static_cast<double>(x[static_cast<std::size_t>(j)]);
        }
        const Eigen::VectorXd rotated = b.rotation * diff;
        return b.logDet + (rotated.array().square() * b.invEigen.array()).sum();
    }

    [[nodiscard]] bool needsScaling() const {
        return m_kind == "svm-rbf" || m_kind == "knn" || m_kind == "logreg-opencv" ||
               m_kind == "ann-mlp";
    }

    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const {
        if (m_kind.starts_with("adaboost-")) {
            auto boost = cv::ml::Boost::create();
            boost->setBoostType(m_kind == "adaboost-real"       ? cv::ml::Boost::REAL
                                : m_kind == "adaboost-discrete" ? cv::ml::Boost::DISCRETE
                                                                : cv::ml::Boost::GENTLE);
            boost->setWeakCount(static_cast<int>(param("weak_count")));
            boost->setMaxDepth(static_cast<int>(param("max_depth")));
            boost->setWeightTrimRate(param("weight_trim"));
            boost->setUseSurrogates(false);
            boost->setCVFolds(0);
            return boost;
        }
        if (m_kind == "svm-rbf") {
            auto svm = cv::ml::SVM::create();
            svm->setType(cv::ml::SVM::C_SVC);
            svm->setKernel(cv::ml::SVM::RBF);
            svm->setC(param("C"));
            svm->setGamma(param("gamma") > 0.0 ? param("gamma") : 1.0);
            svm->setTermCriteria(
                cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 10000, 1e-6));
            return svm;
        }
        if (m_kind == "dtrees") {
            auto tree = cv::ml::DTrees::create();
            tree->setMaxDepth(static_cast<int>(param("max_depth")));
            tree->setMinSampleCount(static_cast<int>(param("min_sample_count")));
            tree->setCVFolds(0);
            tree->setUseSurrogates(false);
            return tree;
        }
        if (m_kind == "rtrees") {
            auto forest = cv::ml::RTrees::create();
            forest->setMaxDepth(static_cast<int>(param("max_depth")));
            forest->setMinSampleCount(static_cast<int>(param("min_sample_count")));
            forest->setCVFolds(0);
            forest->setUseSurrogates(false);
            forest->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER,
                                                     static_cast<int>(param("trees")), 0.0));
            return forest;
        }
        if (m_kind == "logreg-opencv") {
            auto lr = cv::ml::LogisticRegression::create();
            lr->setLearningRate(param("learning_rate"));
            lr->setIterations(static_cast<int>(param("iterations")));
            lr->setRegularization(cv::ml::LogisticRegression::REG_L2);
            lr->setTrainMethod(cv::ml::LogisticRegression::BATCH);
            return lr;
        }
        if (m_kind == "knn") {
            auto knn = cv::ml::KNearest::create();
            knn->setDefaultK(static_cast<int>(param("k")));
            knn->setIsClassifier(true);
            return knn;
        }
        if (m_kind == "normal-bayes") {
            return cv::ml::NormalBayesClassifier::create();
        }
        auto mlp = cv::ml::ANN_MLP::create();
        cv::Mat layers =
            (cv::Mat_<int>(1, 3) << std::max(m_dims, 1), static_cast<int>(param("hidden")), 2);
        if (m_dims == 0) {
            layers.at<int>(0, 0) = 1;
        }
        mlp->setLayerSizes(layers); // first: it resets the activation parameters
        mlp->setActivationFunction(cv::ml::ANN_MLP::SIGMOID_SYM, 1.0, 1.0);
        mlp->setTrainMethod(cv::ml::ANN_MLP::RPROP);
        mlp->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS,
                                              static_cast<int>(param("iterations")), 1e-6));
        return mlp;
    }

private:
    cv::Ptr<cv::ml::StatModel> m_model;
    Scaler m_scaler;
    bool m_scaled = false;
    std::array<BayesClass, 2> m_bayes;
    Eigen::VectorXd m_leafOnes; // dtrees: class-1 training vectors per node
    Eigen::VectorXd m_leafTotal;
};

// ---------------------------------------------------------------- shrinkage LDA (Eigen)

class ShrinkageLda final : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;

    [[nodiscard]] Result<void> fit(const FeatureMatrix& features,
                                   std::span<const int> labels) override {
        if (auto ok = checkTrainingData(features, labels); !ok) {
            return ok;
        }
        const Eigen::MatrixXd x = features.cast<double>();
        const Eigen::Index d = x.cols();
        Eigen::VectorXd mean[2] = {Eigen::VectorXd::Zero(d), Eigen::VectorXd::Zero(d)};
        double count[2] = {0.0, 0.0};
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            const int k = labels[static_cast<std::size_t>(r)];
            mean[k] += x.row(r).transpose();
            count[k] += 1.0;
        }
        mean[0] /= count[0];
        mean[1] /= count[1];
        Eigen::MatrixXd centred = x;
        for (Eigen::Index r = 0; r < x.rows(); ++r) {
            centred.row(r) -= mean[labels[static_cast<std::size_t>(r)]].transpose();
        }
        const auto n = static_cast<double>(x.rows());
        const Eigen::MatrixXd s = centred.transpose() * centred / n;
        double shrink = param("shrinkage");
        const double mu = s.trace() / static_cast<double>(d);
        if (shrink < 0.0) {
            // Ledoit–Wolf: shrink = min(b², d²) / d² with d² = ||S − μI||², b² = mean ||x xᵀ − S||²
            // / n.
            Eigen::MatrixXd target = s;
            target.diagonal().array() -= mu;
            const double d2 = target.squaredNorm();
            const double sNorm2 = s.squaredNorm();
            double b2 = 0.0;
            for (Eigen::Index r = 0; r < centred.rows(); ++r) {
                const Eigen::VectorXd v = centred.row(r).transpose();
                const double vv = v.squaredNorm();
                b2 += vv * vv - 2.0 * v.dot(s * v) + sNorm2;
            }
            b2 /= n * n;
            shrink = d2 > 0.0 ? std::clamp(std::min(b2, d2) / d2, 0.0, 1.0) : 1.0;
        }
        m_shrinkage = shrink;
        Eigen::MatrixXd sigma = (1.0 - shrink) * s;
        sigma.diagonal().array() += shrink * mu + 1e-12;
        const Eigen::LDLT<Eigen::MatrixXd> ldlt(sigma);
        m_w = ldlt.solve(mean[1] - mean[0]);
        const double prior = std::log(count[1] / count[0]);
        m_b = -0.5 * m_w.dot(mean[1] + mean[0]) + prior;
        m_dims = static_cast<int>(d);
        return {};
    }

    [[nodiscard]] int predict(std::span<const float> features) const override {
        return decision(features) > 0.0 ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        const double z = decision(features);
        return agreeWithClass(logistic(z), z > 0.0 ? 1 : 0);
    }

    [[nodiscard]] double decision(std::span<const float> features) const {
        double value = m_b;
        for (std::size_t i = 0; i < features.size() && i < static_cast<std::size_t>(m_w.size());
             ++i) {
            value += m_w(static_cast<Eigen::Index>(i)) * static_cast<double>(features[i]);
        }
        return value;
    }

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat w;
        fs["weights"] >> w;
        fs["bias"] >> m_b;
        fs["shrinkage_used"] >> m_shrinkage;
        if (w.empty() || w.rows != m_dims || w.cols != 1) {
            return false;
        }
        m_w = fromMat(w).col(0);
        return m_w.allFinite() && std::isfinite(m_b);
    }

protected:
    void writeBody(cv::FileStorage& fs) const override {
        fs << "weights" << toMat(m_w);
        fs << "bias" << m_b;
        fs << "shrinkage_used" << m_shrinkage;
    }

private:
    Eigen::VectorXd m_w;
    double m_b = 0.0;
    double m_shrinkage = 0.0;
};

// ---------------------------------------------------------------- L2 logistic regression (Eigen)

class LogisticRegression final : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;

    [[nodiscard]] Result<void> fit(const FeatureMatrix& features,
                                   std::span<const int> labels) override {
        if (auto ok = checkTrainingData(features, labels); !ok) {
            return ok;
        }
        m_scaler.fit(features);
        const Eigen::Index n = features.rows();
        const Eigen::Index d = features.cols();
        Eigen::MatrixXd x(n, d + 1);
        for (Eigen::Index r = 0; r < n; ++r) {
            x.row(r).head(d) = m_scaler.apply(
                std::span<const float>(features.row(r).data(), static_cast<std::size_t>(d)));
            x(r, d) = 1.0;
        }
        Eigen::VectorXd y(n);
        for (Eigen::Index r = 0; r < n; ++r) {
            y(r) = labels[static_cast<std::size_t>(r)];
        }
        // Newton–Raphson (IRLS) on sum log-loss + ||w||² / (2C); the bias is not penalised.
        const double lambda = 1.0 / param("C");
        Eigen::VectorXd w = Eigen::VectorXd::Zero(d + 1);
        for (int it = 0; it < 50; ++it) {
            const Eigen::VectorXd p = ((-(x * w).array()).exp() + 1.0).inverse().matrix();
            Eigen::VectorXd gradient = x.transpose() * (p - y);
            gradient.head(d) += lambda * w.head(d);
            const Eigen::VectorXd weights = (p.array() * (1.0 - p.array())).max(1e-10).matrix();
            Eigen::MatrixXd hessian = x.transpose() * weights.asDiagonal() * x;
            hessian.diagonal().head(d).array() += lambda;
            hessian(d, d) += 1e-10;
            const Eigen::VectorXd step = hessian.ldlt().solve(gradient);
            w -= step;
            if (step.norm() < 1e-8) {
                break;
            }
        }
        m_w = w;
        m_dims = static_cast<int>(d);
        return {};
    }

    [[nodiscard]] int predict(std::span<const float> features) const override {
        return logit(features) > 0.0 ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        const double z = logit(features);
        return agreeWithClass(logistic(z), z > 0.0 ? 1 : 0);
    }

    [[nodiscard]] double logit(std::span<const float> features) const {
        const Eigen::RowVectorXd s = m_scaler.apply(features);
        return s.dot(m_w.head(s.size())) + m_w(m_w.size() - 1);
    }

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat w;
        cv::Mat mean;
        cv::Mat scale;
        fs["weights"] >> w;
        fs["scaler_mean"] >> mean;
        fs["scaler_scale"] >> scale;
        if (w.empty() || w.rows != m_dims + 1 || mean.cols != m_dims || scale.cols != m_dims) {
            return false;
        }
        m_w = fromMat(w).col(0);
        m_scaler.mean = fromMat(mean);
        m_scaler.scale = fromMat(scale);
        return m_w.allFinite();
    }

protected:
    void writeBody(cv::FileStorage& fs) const override {
        fs << "weights" << toMat(m_w);
        fs << "scaler_mean" << toMat(m_scaler.mean);
        fs << "scaler_scale" << toMat(m_scaler.scale);
    }

private:
    Eigen::VectorXd m_w;
    Scaler m_scaler;
};

// ---------------------------------------------------------------- minimum distance to mean

class MinimumDistanceToMean final : public BaseClassifier {
public:
    using BaseClassifier::BaseClassifier;

    [[nodiscard]] Result<void> fit(const FeatureMatrix& features,
                                   std::span<const int> labels) override {
        if (auto ok = checkTrainingData(features, labels); !ok) {
            return ok;
        }
        const auto c = static_cast<Eigen::Index>(std::lround(std::sqrt(features.cols())));
        if (c * c != features.cols()) {
            return fail(ErrorCode::InvalidInput,
                        "mdm needs vectorised square covariance matrices (covariance features)");
        }
        std::vector<Eigen::MatrixXd> ofClass[2];
        for (Eigen::Index r = 0; r < features.rows(); ++r) {
            ofClass[labels[static_cast<std::size_t>(r)]].push_back(toSquare(
                std::span<const float>(features.row(r).data(), static_cast<std::size_t>(c * c)),
                c));
        }
        for (int k = 0; k < 2; ++k) {
            m_means[k] = riemannMean(ofClass[k]);
        }
        m_dims = static_cast<int>(c * c);
        m_scale = 1.0;
        if (param("calibrate") != 0.0) {
            std::vector<double> z;
            for (Eigen::Index r = 0; r < features.rows(); ++r) {
                z.push_back(margin(std::span<const float>(features.row(r).data(),
                                                          static_cast<std::size_t>(c * c))));
            }
            m_scale = fitScale(z, labels);
        }
        return {};
    }

    [[nodiscard]] int predict(std::span<const float> features) const override {
        const Eigen::MatrixXd m = toSquare(features, m_means[0].rows());
        return riemannDistance(m_means[1], m) < riemannDistance(m_means[0], m) ? 1 : 0;
    }

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // softmax(-s·d0², -s·d1²)[1] = logistic(s·(d0² − d1²)): pyRiemann's MDM.predict_proba
        // for s = 1; with calibrate=1 the temperature s is fitted on the training set.
        const Eigen::MatrixXd m = toSquare(features, m_means[0].rows());
        const double d0 = riemannDistance(m_means[0], m);
        const double d1 = riemannDistance(m_means[1], m);
        return agreeWithClass(logistic(m_scale * (d0 * d0 - d1 * d1)), d1 < d0 ? 1 : 0);
    }

    /// d0² − d1² of one vectorised covariance.
    [[nodiscard]] double margin(std::span<const float> features) const {
        const Eigen::MatrixXd m = toSquare(features, m_means[0].rows());
        const double d0 = riemannDistance(m_means[0], m);
        const double d1 = riemannDistance(m_means[1], m);
        return d0 * d0 - d1 * d1;
    }

    // The s > 0 that maximises the training log-likelihood of logistic(s·z) (temperature
    // scaling: the class boundary z = 0 and the tie rule stay), by Newton's method on log s
    // within [1e-3, 1e3].
    static double fitScale(const std::vector<double>& z, std::span<const int> labels) {
        double logS = 0.0;
        for (int it = 0; it < 100; ++it) {
            const double s = std::exp(logS);
            double gradient = 0.0; // d/d(log s) of the log-likelihood
            double curvature = 0.0;
            for (std::size_t i = 0; i < z.size(); ++i) {
                const double y = labels[i] == 1 ? 1.0 : 0.0;
                const double p = logistic(s * z[i]);
                const double u = s * z[i];
                gradient += (y - p) * u;
                curvature += p * (1.0 - p) * u * u - (y - p) * u;
            }
            const double step = curvature > 1e-12 ? gradient / curvature : (gradient > 0 ? 1 : -1);
            logS = std::clamp(logS + std::clamp(step, -2.0, 2.0), std::log(1e-3), std::log(1e3));
            if (std::abs(step) < 1e-10) {
                break;
            }
        }
        return std::exp(logS);
    }

    [[nodiscard]] bool readBody(const cv::FileStorage& fs) override {
        cv::Mat m0;
        cv::Mat m1;
        fs["mean_0"] >> m0;
        fs["mean_1"] >> m1;
        if (m0.empty() || m1.empty() || m0.rows * m0.cols != m_dims || m0.size() != m1.size()) {
            return false;
        }
        m_means[0] = fromMat(m0);
        m_means[1] = fromMat(m1);
        m_scale = 1.0;
        if (!fs["scale"].empty()) {
            fs["scale"] >> m_scale;
        }
        return std::isfinite(m_scale) && m_scale > 0.0;
    }

protected:
    void writeBody(cv::FileStorage& fs) const override {
        fs << "mean_0" << toMat(m_means[0]);
        fs << "mean_1" << toMat(m_means[1]);
        fs << "scale" << m_scale;
    }

private:
    static Eigen::MatrixXd toSquare(std::span<const float> v, Eigen::Index c) {
        Eigen::MatrixXd m(c, c);
        for (Eigen::Index i = 0; i < c; ++i) {
            for (Eigen::Index j = 0; j < c; ++j) {
                m(i, j) = static_cast<double>(v[static_cast<std::size_t>(i * c + j)]);
            }
        }
        return 0.5 * (m + m.transpose());
    }

    Eigen::MatrixXd m_means[2];
    double m_scale = 1.0;
};

std::unique_ptr<BaseClassifier> instantiate(const std::string& kind, Params params) {
    if (kind == "lda-shrinkage") {
        return std::make_unique<ShrinkageLda>(kind, std::move(params));
    }
    if (kind == "logreg") {
        return std::make_unique<LogisticRegression>(kind, std::move(params));
    }
    if (kind == "mdm") {
        return std::make_unique<MinimumDistanceToMean>(kind, std::move(params));
    }
    return std::make_unique<OpenCvClassifier>(kind, std::move(params));
}

} // namespace

std::vector<std::string> classifierKinds() {
    std::vector<std::string> out;
    for (const auto& k : kinds()) {
        out.emplace_back(k.kind);
    }
    return out;
}

std::vector<Params> parameterGrid(std::string_view kind) {
    const KindInfo* info = findKind(kind);
    return info == nullptr ? std::vector<Params>{} : info->grid;
}

Result<std::unique_ptr<Classifier>> makeClassifier(std::string_view kind, const Params& params) {
    const KindInfo* info = findKind(kind);
    if (info == nullptr) {
        return fail(ErrorCode::InvalidInput, "unknown classifier '" + std::string(kind) + "'");
    }
    auto merged = withDefaults(*info, params);
    if (!merged) {
        return std::unexpected(merged.error());
    }
    auto object = instantiate(info->kind, std::move(*merged));
    return std::unique_ptr<Classifier>(std::move(object));
}

Result<std::unique_ptr<Classifier>> loadClassifier(const std::filesystem::path& path) {
    const std::string name = path.string();
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return fail(ErrorCode::ModelInvalid, name + ": classifier file missing");
    }
    try {
        cv::FileStorage fs(name, cv::FileStorage::READ);
        if (!fs.isOpened()) {
            return fail(ErrorCode::ModelInvalid, name + ": classifier file unreadable");
        }
        std::string kind;
        int dims = 0;
        fs["kind"] >> kind;
        fs["dims"] >> dims;
        const KindInfo* info = findKind(kind);
        if (info == nullptr) {
            return fail(ErrorCode::ModelInvalid, name + ": unknown classifier kind '" + kind + "'");
        }
        if (dims <= 0) {
            return fail(ErrorCode::ModelInvalid, name + ": field 'dims' missing or not positive");
        }
        Params params = info->defaults;
        const cv::FileNode node = fs["params"];
        for (auto& [pname, value] : params) {
            if (!node[pname].empty()) {
                node[pname] >> value;
            }
        }
        auto object = instantiate(info->kind, std::move(params));
        object->setDims(dims);
        if (!object->readBody(fs)) {
            return fail(ErrorCode::ModelInvalid,
                        name + ": " + kind + " model data incomplete or inconsistent");
        }
        return std::unique_ptr<Classifier>(std::move(object));
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::ModelInvalid, name + ": corrupt classifier file (" + e.msg + ")");
    }
}

} // namespace neurohand::engine::model
