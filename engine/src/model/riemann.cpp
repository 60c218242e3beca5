// SPDX-License-Identifier: GPL-3.0-or-later
#include <neurohand/engine/model/riemann.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

namespace neurohand::engine::model {

namespace {

template <class F>
Eigen::MatrixXd applySym(const Eigen::MatrixXd& m, F f) {
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(0.5 * (m + m.transpose()));
    Eigen::VectorXd values = eig.eigenvalues();
    for (Eigen::Index i = 0; i < values.size(); ++i) {
        values(i) = f(values(i));
    }
    return eig.eigenvectors() * values.asDiagonal() * eig.eigenvectors().transpose();
}

constexpr double kFloor = 1e-12;

} // namespace

Eigen::MatrixXd spdSqrt(const Eigen::MatrixXd& m) {
    return applySym(m, [](double v) { return std::sqrt(std::max(v, kFloor)); });
}

Eigen::MatrixXd spdInvSqrt(const Eigen::MatrixXd& m) {
    return applySym(m, [](double v) { return 1.0 / std::sqrt(std::max(v, kFloor)); });
}

Eigen::MatrixXd spdLog(const Eigen::MatrixXd& m) {
    return applySym(m, [](double v) { return std::log(std::max(v, kFloor)); });
}

Eigen::MatrixXd symExp(const Eigen::MatrixXd& m) {
    return applySym(m, [](double v) { return std::exp(v); });
}

Eigen::MatrixXd windowCovariance(const SampleMatrix& window, double shrinkage) {
    const Eigen::MatrixXd x = window.cast<double>();
    const Eigen::MatrixXd centred = x.colwise() - x.rowwise().mean();
    const double denominator = std::max<double>(1.0, static_cast<double>(x.cols() - 1));
    Eigen::MatrixXd c = centred * centred.transpose() / denominator;
    const auto n = static_cast<double>(c.rows());
    const double mu = c.trace() / n;
    c = (1.0 - shrinkage) * c;
    c.diagonal().array() += shrinkage * mu + kFloor;
    return c;
}

double riemannDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
    const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> eig(b, a);
    double sum = 0.0;
    for (Eigen::Index i = 0; i < eig.eigenvalues().size(); ++i) {
        const double l = std::log(std::max(eig.eigenvalues()(i), kFloor));
        sum += l * l;
    }
    return std::sqrt(sum);
}

Eigen::MatrixXd riemannMean(std::span<const Eigen::MatrixXd> matrices, int maxIterations,
                            double tolerance) {
    if (matrices.empty()) {
        return {};
    }
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(matrices[0].rows(), matrices[0].cols());
    for (const auto& m : matrices) {
        mean += m;
    }
    mean /= static_cast<double>(matrices.size());
    for (int it = 0; it < maxIterations; ++it) {
        const Eigen::MatrixXd s = spdSqrt(mean);
        const Eigen::MatrixXd is = spdInvSqrt(mean);
        Eigen::MatrixXd t = Eigen::MatrixXd::Zero(mean.rows(), mean.cols());
        for (const auto& m : matrices) {
            t += spdLog(is * m * is);
        }
        t /= static_cast<double>(matrices.size());
        mean = s * symExp(t) * s;
        mean = 0.5 * (mean + mean.transpose());
        if (t.norm() < tolerance) {
            break;
        }
    }
    return mean;
}

Eigen::VectorXd tangentVector(const Eigen::MatrixXd& c, const Eigen::MatrixXd& referenceInvSqrt) {
    const Eigen::MatrixXd l = spdLog(referenceInvSqrt * c * referenceInvSqrt);
    const Eigen::Index n = l.rows();
    Eigen::VectorXd v(n * (n + 1) / 2);
    Eigen::Index k = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
        v(k++) = l(i, i);
        for (Eigen::Index j = i + 1; j < n; ++j) {
            v(k++) = std::sqrt(2.0) * l(i, j);
        }
    }
    return v;
}

std::optional<Eigen::VectorXd> spdEigenvalues(const Eigen::MatrixXd& m) {
    if (m.rows() != m.cols() || m.size() == 0 || !m.allFinite() ||
        (m - m.transpose()).cwiseAbs().maxCoeff() > 1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff())) {
        return std::nullopt;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m, Eigen::EigenvaluesOnly);
    if (eig.info() != Eigen::Success || !(eig.eigenvalues().minCoeff() > 0.0)) {
        return std::nullopt;
    }
    return eig.eigenvalues();
}

} // namespace neurohand::engine::model
