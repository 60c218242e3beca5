// SPDX-License-Identifier: GPL-3.0-or-later
// The registry of classifier kinds; each kind is implemented under classifiers/.
#include "model/classifiers/classifier_base.h"

#include <neurohand/engine/model/classifier.h>

#include <algorithm>
#include <cmath>
#include <opencv2/core.hpp>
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

using detail::BaseClassifier;
using detail::BoostType;

struct KindInfo {
    const char* kind;
    Params defaults;
    std::vector<Params> grid; // overrides of the defaults
    /// An untrained object of this kind; a file is loaded into one by BaseClassifier::readBody.
    detail::ClassifierFactory create;
};

const std::vector<KindInfo>& kinds() {
    static const std::vector<KindInfo> table = {
        {"adaboost-real",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 50}}, {{"weak_count", 200}, {"max_depth", 2}}},
         [](std::string kind, Params params) {
             return detail::makeBoost(BoostType::Real, std::move(kind), std::move(params));
         }},
        {"adaboost-discrete",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 200}, {"max_depth", 2}}},
         [](std::string kind, Params params) {
             return detail::makeBoost(BoostType::Discrete, std::move(kind), std::move(params));
         }},
        {"adaboost-gentle",
         {{"weak_count", 100}, {"max_depth", 1}, {"weight_trim", 0.0}},
         {{}, {{"weak_count", 200}, {"max_depth", 2}}},
         [](std::string kind, Params params) {
             return detail::makeBoost(BoostType::Gentle, std::move(kind), std::move(params));
         }},
        {"svm-rbf",
         {{"C", 1.0}, {"gamma", -1.0}},
         {{}, {{"C", 0.1}}, {{"C", 10.0}}},
         detail::makeSvmRbf},
        {"dtrees",
         {{"max_depth", 5}, {"min_sample_count", 5}},
         {{}, {{"max_depth", 3}}, {{"max_depth", 8}}},
         detail::makeDecisionTree},
        {"rtrees",
         {{"max_depth", 8}, {"trees", 100}, {"min_sample_count", 2}},
         {{}, {{"max_depth", 4}}, {{"max_depth", 16}}},
         detail::makeRandomForest},
        {"logreg-opencv",
         {{"learning_rate", 0.01}, {"iterations", 500}, {"lambda", 0.01}},
         {{}, {{"lambda", 1.0}}},
         detail::makeOpenCvLogReg},
        {"knn", {{"k", 7}}, {{}, {{"k", 3}}, {{"k", 15}}}, detail::makeKNearest},
        {"normal-bayes", {}, {{}}, detail::makeNormalBayes},
        {"ann-mlp", {{"hidden", 32}, {"iterations", 300}}, {{}, {{"hidden", 8}}}, detail::makeMlp},
        {"lda-shrinkage", {{"shrinkage", -1.0}}, {{}}, detail::makeShrinkageLda},
        {"logreg",
         {{"C", 1.0}},
         {{}, {{"C", 0.1}}, {{"C", 10.0}}, {{"C", 0.01}}, {{"C", 0.001}}},
         detail::makeLogisticRegression},
        {"mdm", {{"calibrate", 1.0}}, {{}}, detail::makeMinimumDistanceToMean},
    };
    return table;
}

const KindInfo* findKind(std::string_view kind) {
    const auto& table = kinds();
    const auto it = std::find_if(table.begin(), table.end(),
                                 [kind](const KindInfo& k) { return kind == k.kind; });
    return it == table.end() ? nullptr : &*it;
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
    return std::unique_ptr<Classifier>(info->create(info->kind, std::move(*merged)));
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
        std::unique_ptr<BaseClassifier> object = info->create(info->kind, std::move(params));
        object->setDims(dims);
        if (!object->readBody(fs)) {
            const std::string& why = object->readError();
            return fail(ErrorCode::ModelInvalid, name + ": " + kind +
                                                     " model data incomplete or inconsistent" +
                                                     (why.empty() ? std::string() : ": " + why));
        }
        return std::unique_ptr<Classifier>(std::move(object));
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::ModelInvalid, name + ": corrupt classifier file (" + e.msg + ")");
    }
}

} // namespace neurohand::engine::model
