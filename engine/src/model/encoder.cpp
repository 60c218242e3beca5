// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/encoder.h>

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/dnn.hpp>

namespace neurohand::engine::model {

struct OnnxEncoder::Impl {
    mutable cv::dnn::Net net;
    int channels = 0;
    int samples = 0;
    int latent = 0;

    // Runs `count` windows starting at `first`; returns (count × latent).
    Result<cv::Mat> run(std::span<const SampleMatrix> windows) const {
        const int count = static_cast<int>(windows.size());
        const int sizes[] = {count, channels, 1, samples};
        cv::Mat blob(4, sizes, CV_32F);
        auto* out = blob.ptr<float>();
        const std::size_t perWindow =
            static_cast<std::size_t>(channels) * static_cast<std::size_t>(samples);
        for (int i = 0; i < count; ++i) {
            const SampleMatrix& w = windows[static_cast<std::size_t>(i)];
            if (w.rows() != channels || w.cols() != samples) {
                return fail(ErrorCode::InvalidInput,
                            "encoder input " + std::to_string(i) + " is " +
                                std::to_string(w.rows()) + "x" + std::to_string(w.cols()) +
                                ", the encoder needs " + std::to_string(channels) + "x" +
                                std::to_string(samples));
            }
            std::copy(w.data(), w.data() + perWindow,
                      out + static_cast<std::size_t>(i) * perWindow);
        }
        try {
            net.setInput(blob);
            cv::Mat result = net.forward();
            return result.reshape(1, count).clone();
        } catch (const cv::Exception& e) {
            return fail(ErrorCode::ModelInvalid, std::string("encoder inference failed: ") + e.msg);
        }
    }
};

OnnxEncoder::OnnxEncoder()
    : m_impl(std::make_unique<Impl>()) {}
OnnxEncoder::~OnnxEncoder() = default;
OnnxEncoder::OnnxEncoder(OnnxEncoder&&) noexcept = default;
OnnxEncoder& OnnxEncoder::operator=(OnnxEncoder&&) noexcept = default;

Result<OnnxEncoder> OnnxEncoder::load(const std::filesystem::path& path, int channels,
                                      int samples) {
    OnnxEncoder encoder;
    std::error_code ec;
    if (!std::filesystem::is_regular_file(path, ec)) {
        return fail(ErrorCode::ModelInvalid, path.string() + ": encoder file missing");
    }
    if (channels <= 0 || samples <= 0) {
        return fail(ErrorCode::InvalidInput, "encoder window shape must be positive");
    }
    try {
        encoder.m_impl->net = cv::dnn::readNetFromONNX(path.string());
    } catch (const cv::Exception& e) {
        return fail(ErrorCode::ModelInvalid,
                    path.string() + ": not a loadable ONNX encoder (" + e.msg + ")");
    }
    if (encoder.m_impl->net.empty()) {
        return fail(ErrorCode::ModelInvalid, path.string() + ": ONNX graph is empty");
    }
    encoder.m_impl->net.setPreferableBackend(cv::dnn::DNN_BACKEND_OPENCV);
    encoder.m_impl->net.setPreferableTarget(cv::dnn::DNN_TARGET_CPU);
    encoder.m_impl->channels = channels;
    encoder.m_impl->samples = samples;
    const SampleMatrix zero = SampleMatrix::Zero(channels, samples);
    auto probe = encoder.m_impl->run(std::span<const SampleMatrix>(&zero, 1));
    if (!probe) {
        return fail(ErrorCode::ModelInvalid,
                    path.string() + ": does not accept " + std::to_string(channels) + "x" +
                        std::to_string(samples) + " windows (" + probe.error().detail + ")");
    }
    encoder.m_impl->latent = probe->cols;
    return encoder;
}

int OnnxEncoder::channels() const noexcept {
    return m_impl->channels;
}
int OnnxEncoder::samples() const noexcept {
    return m_impl->samples;
}
int OnnxEncoder::latentDims() const noexcept {
    return m_impl->latent;
}

Result<Eigen::VectorXf> OnnxEncoder::encode(const SampleMatrix& window) const {
    auto out = m_impl->run(std::span<const SampleMatrix>(&window, 1));
    if (!out) {
        return std::unexpected(out.error());
    }
    Eigen::VectorXf v(out->cols);
    std::copy(out->ptr<float>(), out->ptr<float>() + out->cols, v.data());
    return v;
}

Result<FeatureMatrix> OnnxEncoder::encodeAll(std::span<const SampleMatrix> windows,
                                             int batch) const {
    FeatureMatrix out(static_cast<Eigen::Index>(windows.size()), m_impl->latent);
    const std::size_t step = static_cast<std::size_t>(std::max(batch, 1));
    for (std::size_t first = 0; first < windows.size(); first += step) {
        const std::size_t count = std::min(step, windows.size() - first);
        auto part = m_impl->run(windows.subspan(first, count));
        if (!part) {
            return std::unexpected(part.error());
        }
        for (std::size_t r = 0; r < count; ++r) {
            std::copy(part->ptr<float>(static_cast<int>(r)),
                      part->ptr<float>(static_cast<int>(r)) + m_impl->latent,
                      out.row(static_cast<Eigen::Index>(first + r)).data());
        }
    }
    return out;
}

} // namespace neurohand::engine::model
