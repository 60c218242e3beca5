// SPDX-License-Identifier: GPL-3.0-or-later
// dtrees (one decision tree, with the class shares of its leaves) and rtrees (random forest).
#include "model/classifiers/opencv_classifier.h"

namespace neurohand::engine::model::detail {
namespace {

/// The tree settings both kinds share.
template <class Trees>
cv::Ptr<Trees> createTrees(int maxDepth, int minSampleCount) {
    auto trees = Trees::create();
    trees->setMaxDepth(maxDepth);
    trees->setMinSampleCount(minSampleCount);
    trees->setCVFolds(0);
    trees->setUseSurrogates(false);
    return trees;
}

class DecisionTree final : public OpenCvClassifier {
public:
    DecisionTree(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), false) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // The share of class-1 training vectors in the leaf this vector falls into.
        const cv::Mat row = inputRow(features);
        const int predicted = classOf(row);
        const Eigen::Index leaf = leafOf(row);
        if (leaf >= 0 && leaf < m_leafTotal.size() && m_leafTotal(leaf) > 0.0) {
            return agreeWithClass(m_leafOnes(leaf) / m_leafTotal(leaf), predicted);
        }
        return predicted == 1 ? 1.0 : 0.0;
    }

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        return createTrees<cv::ml::DTrees>(static_cast<int>(param("max_depth")),
                                           static_cast<int>(param("min_sample_count")));
    }

    [[nodiscard]] bool afterTrain(const cv::Mat& samples, const cv::Mat& responses) override {
        const auto nodes = static_cast<Eigen::Index>(modelAs<cv::ml::DTrees>()->getNodes().size());
        m_leafOnes = Eigen::VectorXd::Zero(nodes);
        m_leafTotal = Eigen::VectorXd::Zero(nodes);
        for (int r = 0; r < samples.rows; ++r) {
            const int leaf = leafOf(samples.row(r));
            if (leaf >= 0) {
                m_leafTotal(leaf) += 1.0;
                m_leafOnes(leaf) += responses.at<int>(r, 0) == 1 ? 1.0 : 0.0;
            }
        }
        return true;
    }

    void writeExtra(cv::FileStorage& fs) const override {
        fs << "leaf_ones" << toMat(m_leafOnes.transpose());
        fs << "leaf_total" << toMat(m_leafTotal.transpose());
    }

    [[nodiscard]] bool readExtra(const cv::FileStorage& fs) override {
        cv::Mat ones;
        cv::Mat total;
        fs["leaf_ones"] >> ones;
        fs["leaf_total"] >> total;
        const auto nodes = modelAs<cv::ml::DTrees>()->getNodes().size();
        if (ones.total() != nodes || total.total() != nodes) {
            return false;
        }
        m_leafOnes = fromMat(ones.reshape(1, 1)).row(0).transpose();
        m_leafTotal = fromMat(total.reshape(1, 1)).row(0).transpose();
        return true;
    }

private:
    // The leaf `row` reaches, walking the tree as DTrees::predict does for ordered variables
    // without surrogates (x <= c goes left, an inversed split swaps the sides); -1 if the model
    // has no tree.
    [[nodiscard]] int leafOf(const cv::Mat& row) const {
        const auto tree = modelAs<cv::ml::DTrees>();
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

    Eigen::VectorXd m_leafOnes; // class-1 training vectors per node
    Eigen::VectorXd m_leafTotal;
};

class RandomForest final : public OpenCvClassifier {
public:
    RandomForest(std::string kind, Params params)
        : OpenCvClassifier(std::move(kind), std::move(params), false) {}

    [[nodiscard]] double probability(std::span<const float> features) const override {
        // The share of the trees voting for class 1.
        const cv::Mat row = inputRow(features);
        const int predicted = classOf(row);
        cv::Mat votes;
        modelAs<cv::ml::RTrees>()->getVotes(row, votes, 0);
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

protected:
    [[nodiscard]] cv::Ptr<cv::ml::StatModel> create() const override {
        auto forest = createTrees<cv::ml::RTrees>(static_cast<int>(param("max_depth")),
                                                  static_cast<int>(param("min_sample_count")));
        forest->setTermCriteria(
            cv::TermCriteria(cv::TermCriteria::MAX_ITER, static_cast<int>(param("trees")), 0.0));
        return forest;
    }
};

} // namespace

std::unique_ptr<BaseClassifier> makeDecisionTree(std::string kind, Params params) {
    return std::make_unique<DecisionTree>(std::move(kind), std::move(params));
}

std::unique_ptr<BaseClassifier> makeRandomForest(std::string kind, Params params) {
    return std::make_unique<RandomForest>(std::move(kind), std::move(params));
}

} // namespace neurohand::engine::model::detail
