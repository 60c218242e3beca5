// SPDX-License-Identifier: GPL-3.0-or-later
#include "model/classifiers/opencv_classifier.h"

#include <algorithm>

namespace neurohand::engine::model::detail {

Result<void> OpenCvClassifier::train(const FeatureMatrix& features, std::span<const int> labels) {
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
        m_dims = d; // create() may size the model by it (the MLP's input layer)
        m_model = create();
        if (!m_model->train(trainData(samples, responses))) {
            m_dims = 0;
            return fail(ErrorCode::InvalidInput, m_kind + ": OpenCV training failed");
        }
        if (!afterTrain(samples, responses)) {
            m_dims = 0;
            return fail(ErrorCode::InvalidInput,
                        m_kind + ": OpenCV model has an unexpected layout");
        }
    } catch (const cv::Exception& e) {
        m_dims = 0;
        m_model.reset();
        return fail(ErrorCode::InvalidInput, m_kind + ": " + e.what());
    }
    m_dims = d;
    return {};
}

int OpenCvClassifier::predict(std::span<const float> features) const {
    return classOf(inputRow(features));
}

bool OpenCvClassifier::readBody(const cv::FileStorage& fs) {
    if (m_scaled) {
        if (std::string why = m_scaler.read(fs, m_dims); !why.empty()) {
            return refuse(std::move(why));
        }
    }
    m_model = create();
    m_model->read(fs["model"]);
    return readExtra(fs) && m_model->isTrained() && varCountMatches();
}

void OpenCvClassifier::writeBody(cv::FileStorage& fs) const {
    if (m_scaled) {
        m_scaler.write(fs);
    }
    writeExtra(fs);
    fs << "model"
       << "{";
    m_model->write(fs);
    fs << "}";
}

cv::Ptr<cv::ml::TrainData> OpenCvClassifier::trainData(const cv::Mat& samples,
                                                       const cv::Mat& responses) const {
    return cv::ml::TrainData::create(samples, cv::ml::ROW_SAMPLE, responses);
}

bool OpenCvClassifier::afterTrain(const cv::Mat& /*samples*/, const cv::Mat& /*responses*/) {
    return true;
}

void OpenCvClassifier::writeExtra(cv::FileStorage& /*fs*/) const {}

bool OpenCvClassifier::readExtra(const cv::FileStorage& /*fs*/) {
    return true;
}

bool OpenCvClassifier::varCountMatches() const {
    return m_model->getVarCount() == m_dims;
}

cv::Mat OpenCvClassifier::inputRow(std::span<const float> features) const {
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

int OpenCvClassifier::classOf(const cv::Mat& row) const {
    return m_model->predict(row) >= 0.5F ? 1 : 0;
}

} // namespace neurohand::engine::model::detail
