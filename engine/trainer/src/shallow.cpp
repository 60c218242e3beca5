// SPDX-License-Identifier: GPL-3.0-or-later
#include "training_common.h"

#include <neurohand/trainer/shallow.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <limits>
#include <string>

namespace neurohand::trainer {

namespace F = torch::nn::functional;
using engine::model::FeatureMatrix;
using engine::model::WindowDataset;

int shallowPooledLength(const ShallowOptions& o) noexcept {
    const int convolved = o.samples - o.temporalKernel + 1;
    if (convolved < o.poolKernel || o.poolStride < 1) {
        return 0;
    }
    return (convolved - o.poolKernel) / o.poolStride + 1;
}

ShallowNetImpl::ShallowNetImpl(const ShallowOptions& options)
    : m_options(options) {
    // No bias before the batch normalisation, which has its own.
    if (options.factorised) {
        temporal = register_module(
            "temporal", torch::nn::Conv2d(torch::nn::Conv2dOptions(1, options.temporalFilters,
                                                                   {1, options.temporalKernel})));
        spatial = register_module(
            "spatial", torch::nn::Conv2d(torch::nn::Conv2dOptions(options.temporalFilters,
                                                                  options.spatialFilters,
                                                                  {options.channels, 1})
                                             .bias(false)));
    } else {
        folded = register_module(
            "folded",
            torch::nn::Conv2d(torch::nn::Conv2dOptions(options.channels, options.spatialFilters,
                                                       {1, options.temporalKernel})
                                  .bias(false)));
    }
    norm = register_module("bn", torch::nn::BatchNorm2d(options.spatialFilters));
    m_latentDims = options.spatialFilters * shallowPooledLength(options);
    m_dropout = register_module("dropout", torch::nn::Dropout(options.dropout));
    m_head = register_module("head", torch::nn::Linear(std::max(1, m_latentDims), 2));
}

torch::Tensor ShallowNetImpl::encode(const torch::Tensor& x) {
    torch::Tensor h;
    if (m_options.factorised) {
        // (N, C, 1, T) and (N, 1, C, T) have the same memory layout.
        h = spatial->forward(
            temporal->forward(x.reshape({x.size(0), 1, m_options.channels, m_options.samples})));
    } else {
        h = folded->forward(x);
    }
    h = norm->forward(h);
    h = h * h;
    h = F::avg_pool2d(
        h, F::AvgPool2dFuncOptions({1, m_options.poolKernel}).stride({1, m_options.poolStride}));
    h = torch::log(h + m_options.logEpsilon);
    return h.flatten(1);
}

torch::Tensor ShallowNetImpl::classify(const torch::Tensor& latent) {
    return m_head->forward(m_dropout->forward(latent));
}

FeatureMatrix encodeWithTorch(ShallowNet& model, const WindowDataset& dataset,
                              const std::vector<std::size_t>& indices) {
    model->eval();
    torch::NoGradGuard noGrad;
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), model->latentDims());
    for (std::size_t first = 0; first < indices.size(); first += 256) {
        const std::vector<std::size_t> part(
            indices.begin() + static_cast<std::ptrdiff_t>(first),
            indices.begin() + static_cast<std::ptrdiff_t>(std::min(first + 256, indices.size())));
        const torch::Tensor z = model->encode(toTensor(dataset, part)).contiguous();
        std::memcpy(out.row(static_cast<Eigen::Index>(first)).data(), z.data_ptr<float>(),
                    static_cast<std::size_t>(z.numel()) * sizeof(float));
    }
    return out;
}

Result<ShallowOutcome> trainShallow(const WindowDataset& dataset,
                                    const std::vector<std::size_t>& train,
                                    const std::vector<std::size_t>& validation,
                                    const ShallowOptions& shallow, const TrainOptions& options,
                                    const Progress& progress) {
    if (train.empty()) {
        return fail(ErrorCode::InvalidInput, "no training windows");
    }
    if (shallow.temporalFilters < 1 || shallow.spatialFilters < 1 || shallow.temporalKernel < 1 ||
        shallow.poolKernel < 1 || shallow.poolStride < 1 || !(shallow.logEpsilon > 0.0) ||
        shallowPooledLength(shallow) < 1) {
        return fail(ErrorCode::InvalidInput,
                    "shallow encoder: a " + std::to_string(shallow.samples) +
                        "-sample window leaves no pooling step after a " +
                        std::to_string(shallow.temporalKernel) + "-sample convolution and a " +
                        std::to_string(shallow.poolKernel) + "-sample pool (or a size is < 1)");
    }
    if (auto shapes = detail::checkWindowShapes(dataset, train, validation, shallow.channels,
                                                shallow.samples, "the shallow encoder");
        !shapes) {
        return std::unexpected(shapes.error());
    }
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    torch::manual_seed(options.seed);
    at::set_num_threads(std::max(1, options.threads));
    ShallowOutcome outcome;
    outcome.model = ShallowNet(shallow);
    ShallowNet& model = outcome.model;
    torch::optim::AdamW optimiser(
        model->parameters(),
        torch::optim::AdamWOptions(options.learningRate).weight_decay(options.weightDecay));
    detail::SplitMix64 rng(options.seed);

    const torch::Tensor x = toTensor(dataset, train);
    const torch::Tensor y = detail::labelTensor(dataset, train);
    const torch::Tensor xv = validation.empty() ? torch::Tensor() : toTensor(dataset, validation);
    const torch::Tensor yv =
        validation.empty() ? torch::Tensor() : detail::labelTensor(dataset, validation);
    const auto ceOptions =
        F::CrossEntropyFuncOptions().weight(detail::balancedClassWeights(y)); // as for the CAE

    detail::BestEpoch best(*model);
    const std::int64_t count = x.size(0);
    for (int e = 0; e < options.epochs; ++e) {
        EpochReport report;
        report.epoch = e + 1;
        report.epochs = options.epochs;
        model->train();
        double ceSum = 0.0;
        std::int64_t seen = 0;
        for (const torch::Tensor& index : detail::shuffledBatches(count, options.batchSize, rng)) {
            const std::int64_t size = index.size(0);
            const torch::Tensor logits = model->classify(
                model->encode(detail::augmentBatch(x.index_select(0, index), options)));
            const torch::Tensor ce = F::cross_entropy(logits, y.index_select(0, index), ceOptions);
            optimiser.zero_grad();
            ce.backward();
            optimiser.step();
            ceSum += ce.item<double>() * static_cast<double>(size);
            seen += size;
            if (progress.onBatch) {
                progress.onBatch(static_cast<double>(seen) / static_cast<double>(count));
            }
        }
        report.trainCe = seen > 0 ? ceSum / static_cast<double>(seen) : 0.0;
        if (xv.defined()) {
            model->eval();
            torch::NoGradGuard noGrad;
            const torch::Tensor logits = model->classify(model->encode(xv));
            report.validationCe = F::cross_entropy(logits, yv, ceOptions).item<double>();
            report.validationAccuracy =
                logits.argmax(1).eq(yv).to(torch::kFloat64).mean().item<double>();
            report.improved = best.offer(*model, e + 1, report.validationCe);
        } else {
            best.keep(*model, e + 1);
            report.improved = true;
        }
        outcome.bestEpoch = best.epoch();
        report.elapsedSec = elapsed();
        const int left = options.epochs - (e + 1);
        report.remainingSec =
            report.elapsedSec / (e + 1) *
            std::max(0, xv.defined() ? std::min(left, options.patience - best.sinceBest()) : left);
        if (progress.onEpoch) {
            progress.onEpoch(report);
        }
        outcome.epochsRun = e + 1;
        if (xv.defined() && best.sinceBest() >= options.patience) {
            break;
        }
    }
    best.restore(*model);
    model->eval();
    outcome.bestValidationLoss = best.loss();
    outcome.seconds = elapsed();
    return outcome;
}

} // namespace neurohand::trainer
