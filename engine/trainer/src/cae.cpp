// SPDX-License-Identifier: GPL-3.0-or-later
#include "training_common.h"

#include <neurohand/trainer/cae.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstring>

namespace neurohand::trainer {

namespace F = torch::nn::functional;
using engine::model::FeatureMatrix;
using engine::model::WindowDataset;

using detail::labelTensor;
using detail::SplitMix64;

CaeImpl::CaeImpl(const CaeOptions& options)
    : m_options(options) {
    int inChannels = options.channels;
    int length = options.samples;
    std::vector<int> lengths = {length};
    for (std::size_t b = 0; b < options.filters.size(); ++b) {
        const int k = options.kernels[b];
        convs.push_back(register_module(
            "conv" + std::to_string(b),
            torch::nn::Conv2d(torch::nn::Conv2dOptions(inChannels, options.filters[b], {1, k})
                                  .padding({0, k / 2}))));
        norms.push_back(
            register_module("bn" + std::to_string(b), torch::nn::BatchNorm2d(options.filters[b])));
        inChannels = options.filters[b];
        length /= options.pool;
        lengths.push_back(length);
    }
    m_encodedLength = length;
    const int flat = inChannels * length;
    latentDropout = register_module("latent_dropout", torch::nn::Dropout(options.dropout));
    toLatent = register_module(
        "to_latent", torch::nn::Linear(options.globalPool ? inChannels : flat, options.latentDims));
    m_fromLatent = register_module("from_latent", torch::nn::Linear(options.latentDims, flat));
    const int last = inChannels;
    m_up1 = register_module(
        "up1", torch::nn::Conv2d(torch::nn::Conv2dOptions(last, last / 2, {1, 5}).padding({0, 2})));
    m_up2 = register_module(
        "up2",
        torch::nn::Conv2d(torch::nn::Conv2dOptions(last / 2, last / 4, {1, 5}).padding({0, 2})));
    m_out = register_module(
        "out", torch::nn::Conv2d(
                   torch::nn::Conv2dOptions(last / 4, options.channels, {1, 7}).padding({0, 3})));
    m_headDropout = register_module("head_dropout", torch::nn::Dropout(options.dropout));
    m_head = register_module("head", torch::nn::Linear(options.latentDims, 2));
}

torch::Tensor CaeImpl::encode(const torch::Tensor& x) {
    torch::Tensor h = x;
    for (std::size_t b = 0; b < convs.size(); ++b) {
        h = convs[b]->forward(h);
        h = norms[b]->forward(h);
        h = F::leaky_relu(h, F::LeakyReLUFuncOptions().negative_slope(m_options.leakySlope));
        h = F::max_pool2d(h,
                          F::MaxPool2dFuncOptions({1, m_options.pool}).stride({1, m_options.pool}));
    }
    h = m_options.globalPool ? h.mean({2, 3}) : h.flatten(1);
    h = latentDropout->forward(h);
    return toLatent->forward(h);
}

torch::Tensor CaeImpl::decode(const torch::Tensor& latent) {
    const auto n = latent.size(0);
    const int last = m_options.filters.back();
    torch::Tensor h = m_fromLatent->forward(latent).view({n, last, 1, m_encodedLength});
    h = F::leaky_relu(h, F::LeakyReLUFuncOptions().negative_slope(m_options.leakySlope));
    const auto up = [&](const torch::Tensor& t, std::int64_t length) {
        return F::interpolate(t, F::InterpolateFuncOptions()
                                     .size(std::vector<std::int64_t>{1, length})
                                     .mode(torch::kNearest));
    };
    const std::int64_t quarter = m_options.samples / (m_options.pool * m_options.pool);
    h = up(h, std::max<std::int64_t>(quarter, m_encodedLength));
    h = F::leaky_relu(m_up1->forward(h),
                      F::LeakyReLUFuncOptions().negative_slope(m_options.leakySlope));
    h = up(h, m_options.samples / m_options.pool);
    h = F::leaky_relu(m_up2->forward(h),
                      F::LeakyReLUFuncOptions().negative_slope(m_options.leakySlope));
    h = up(h, m_options.samples);
    return m_out->forward(h);
}

torch::Tensor CaeImpl::classify(const torch::Tensor& latent) {
    return m_head->forward(m_headDropout->forward(latent));
}

torch::Tensor toTensor(const WindowDataset& dataset, const std::vector<std::size_t>& indices) {
    if (indices.empty()) {
        return torch::empty({0});
    }
    const auto& first = dataset.samples[indices[0]];
    const std::int64_t c = first.rows();
    const std::int64_t t = first.cols();
    torch::Tensor x =
        torch::empty({static_cast<std::int64_t>(indices.size()), c, 1, t}, torch::kFloat32);
    float* out = x.data_ptr<float>();
    const auto per = static_cast<std::size_t>(c * t);
    for (std::size_t k = 0; k < indices.size(); ++k) {
        std::memcpy(out + k * per, dataset.samples[indices[k]].data(), per * sizeof(float));
    }
    return x;
}

FeatureMatrix encodeWithTorch(Cae& model, const WindowDataset& dataset,
                              const std::vector<std::size_t>& indices) {
    model->eval();
    torch::NoGradGuard noGrad;
    FeatureMatrix out(static_cast<Eigen::Index>(indices.size()), model->options().latentDims);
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

Result<TrainOutcome> trainCae(const WindowDataset& dataset, const std::vector<std::size_t>& train,
                              const std::vector<std::size_t>& validation,
                              const WindowDataset& unlabelled, const CaeOptions& cae,
                              const TrainOptions& options, const Progress& progress) {
    if (train.empty()) {
        return fail(ErrorCode::InvalidInput, "no training windows");
    }
    if (cae.filters.size() != cae.kernels.size() || cae.filters.empty()) {
        return fail(ErrorCode::InvalidInput, "one kernel size per convolution block is needed");
    }
    if (auto shapes = detail::checkWindowShapes(dataset, train, validation, cae.channels,
                                                cae.samples, "the CAE");
        !shapes) {
        return std::unexpected(shapes.error());
    }
    const auto start = std::chrono::steady_clock::now();
    const auto elapsed = [&] {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    };
    torch::manual_seed(options.seed);
    at::set_num_threads(std::max(1, options.threads));
    TrainOutcome outcome;
    outcome.model = Cae(cae);
    Cae& model = outcome.model;
    torch::optim::AdamW optimiser(
        model->parameters(),
        torch::optim::AdamWOptions(options.learningRate).weight_decay(options.weightDecay));
    SplitMix64 rng(options.seed);

    const torch::Tensor x = toTensor(dataset, train);
    const torch::Tensor y = labelTensor(dataset, train);
    const torch::Tensor xv = validation.empty() ? torch::Tensor() : toTensor(dataset, validation);
    const torch::Tensor yv =
        validation.empty() ? torch::Tensor() : labelTensor(dataset, validation);
    const torch::Tensor classWeights = detail::balancedClassWeights(y);

    const auto runEpoch = [&](const torch::Tensor& inputs, const torch::Tensor& labels,
                              bool supervised, double& mseOut, double& ceOut) {
        model->train();
        const std::int64_t count = inputs.size(0);
        double mseSum = 0.0;
        double ceSum = 0.0;
        std::int64_t seen = 0;
        for (const torch::Tensor& index : detail::shuffledBatches(count, options.batchSize, rng)) {
            const std::int64_t size = index.size(0);
            const torch::Tensor clean = inputs.index_select(0, index);
            const torch::Tensor z = model->encode(detail::augmentBatch(clean, options));
            const torch::Tensor mse = F::mse_loss(model->decode(z), clean);
            torch::Tensor loss = mse;
            torch::Tensor ce;
            if (supervised) {
                ce = F::cross_entropy(model->classify(z), labels.index_select(0, index),
                                      F::CrossEntropyFuncOptions().weight(classWeights));
                loss = mse + options.lambda * ce;
                ceSum += ce.item<double>() * static_cast<double>(size);
            }
            optimiser.zero_grad();
            loss.backward();
            optimiser.step();
            mseSum += mse.item<double>() * static_cast<double>(size);
            seen += size;
            if (progress.onBatch) {
                progress.onBatch(static_cast<double>(seen) / static_cast<double>(count));
            }
        }
        mseOut = seen > 0 ? mseSum / static_cast<double>(seen) : 0.0;
        ceOut = seen > 0 ? ceSum / static_cast<double>(seen) : 0.0;
    };

    const int totalEpochs = options.pretrainEpochs + options.epochs;
    int epochIndex = 0;
    if (options.pretrainEpochs > 0 && !unlabelled.empty()) {
        std::vector<std::size_t> all(unlabelled.size());
        for (std::size_t i = 0; i < all.size(); ++i) {
            all[i] = i;
        }
        const torch::Tensor u = toTensor(unlabelled, all);
        for (int e = 0; e < options.pretrainEpochs; ++e) {
            EpochReport report;
            report.pretraining = true;
            report.epoch = ++epochIndex;
            report.epochs = totalEpochs;
            runEpoch(u, torch::Tensor(), false, report.trainMse, report.trainCe);
            report.elapsedSec = elapsed();
            report.remainingSec = report.elapsedSec / epochIndex * (totalEpochs - epochIndex);
            if (progress.onEpoch) {
                progress.onEpoch(report);
            }
        }
    }

    detail::BestEpoch best(*model);
    for (int e = 0; e < options.epochs; ++e) {
        EpochReport report;
        report.epoch = ++epochIndex;
        report.epochs = totalEpochs;
        runEpoch(x, y, true, report.trainMse, report.trainCe);
        if (xv.defined()) {
            model->eval();
            torch::NoGradGuard noGrad;
            const torch::Tensor z = model->encode(xv);
            report.validationMse = F::mse_loss(model->decode(z), xv).item<double>();
            const torch::Tensor logits = model->classify(z);
            report.validationCe =
                F::cross_entropy(logits, yv, F::CrossEntropyFuncOptions().weight(classWeights))
                    .item<double>();
            report.validationAccuracy =
                logits.argmax(1).eq(yv).to(torch::kFloat64).mean().item<double>();
            report.improved = best.offer(
                *model, e + 1, report.validationMse + options.lambda * report.validationCe);
        } else {
            best.keep(*model, e + 1);
            report.improved = true;
        }
        outcome.bestEpoch = best.epoch();
        report.elapsedSec = elapsed();
        const int remainingEpochs =
            std::min(totalEpochs - epochIndex, options.patience - best.sinceBest());
        report.remainingSec =
            report.elapsedSec / epochIndex *
            std::max(0, xv.defined() ? remainingEpochs : totalEpochs - epochIndex);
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
