// SPDX-License-Identifier: GPL-3.0-or-later
#include "random.h"

#include <neurohand/engine/model/projection.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace neurohand::engine::model {

namespace {

// Scores on the k leading principal components of standardised rows (n × k).
Eigen::MatrixXd principalScores(const FeatureMatrix& x, int k) {
    Eigen::MatrixXd d = x.cast<double>();
    const Eigen::RowVectorXd mean = d.colwise().mean();
    d.rowwise() -= mean;
    const Eigen::RowVectorXd sd =
        (d.array().square().colwise().sum() / std::max<double>(1.0, static_cast<double>(d.rows())))
            .sqrt()
            .max(1e-12)
            .matrix();
    d = d.array().rowwise() / sd.array();
    const Eigen::Index keep = std::min<Eigen::Index>({k, d.rows(), d.cols()});
    if (d.rows() <= d.cols()) {
        // Gram route: eigenvectors of X Xᵀ scaled by sqrt(eigenvalue) are the scores.
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d * d.transpose());
        Eigen::MatrixXd scores(d.rows(), keep);
        for (Eigen::Index j = 0; j < keep; ++j) {
            const Eigen::Index col = d.rows() - 1 - j;
            scores.col(j) =
                eig.eigenvectors().col(col) * std::sqrt(std::max(eig.eigenvalues()(col), 0.0));
        }
        return scores;
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(d.transpose() * d);
    Eigen::MatrixXd axes(d.cols(), keep);
    for (Eigen::Index j = 0; j < keep; ++j) {
        axes.col(j) = eig.eigenvectors().col(d.cols() - 1 - j);
    }
    return d * axes;
}

std::string svgEscape(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

} // namespace

Eigen::MatrixX2d pca2d(const FeatureMatrix& x) {
    Eigen::MatrixXd s = principalScores(x, 2);
    Eigen::MatrixX2d out = Eigen::MatrixX2d::Zero(x.rows(), 2);
    out.leftCols(s.cols()) = s;
    return out;
}

Result<Eigen::MatrixX2d> tsne2d(const FeatureMatrix& x, double perplexity, int iterations,
                                std::uint64_t seed) {
    const Eigen::Index n = x.rows();
    if (static_cast<double>(n) < 3.0 * perplexity + 1.0) {
        return fail(ErrorCode::InvalidInput,
                    "t-SNE needs at least " + std::to_string(static_cast<int>(3 * perplexity + 1)) +
                        " points, got " + std::to_string(n));
    }
    const Eigen::MatrixXd z = principalScores(x, 30);
    // Squared distances.
    const Eigen::VectorXd sq = z.rowwise().squaredNorm();
    Eigen::MatrixXd dist = (-2.0 * z * z.transpose()).colwise() + sq;
    dist.rowwise() += sq.transpose();
    dist = dist.cwiseMax(0.0);
    // Conditional affinities with bisection on beta = 1 / (2 sigma²).
    Eigen::MatrixXd p = Eigen::MatrixXd::Zero(n, n);
    const double targetEntropy = std::log(perplexity);
    for (Eigen::Index i = 0; i < n; ++i) {
        double beta = 1.0;
        double lo = 0.0;
        double hi = std::numeric_limits<double>::infinity();
        Eigen::VectorXd row(n);
        for (int step = 0; step < 64; ++step) {
            double sum = 0.0;
            for (Eigen::Index j = 0; j < n; ++j) {
                row(j) = j == i ? 0.0 : std::exp(-beta * dist(i, j));
                sum += row(j);
            }
            sum = std::max(sum, 1e-300);
            double entropy = 0.0;
            for (Eigen::Index j = 0; j < n; ++j) {
                entropy += beta * dist(i, j) * row(j);
            }
            entropy = std::log(sum) + entropy / sum;
            row /= sum;
            const double diff = entropy - targetEntropy;
            if (std::abs(diff) < 1e-5) {
                break;
            }
            if (diff > 0.0) {
                lo = beta;
                beta = std::isinf(hi) ? beta * 2.0 : 0.5 * (beta + hi);
            } else {
                hi = beta;
                beta = 0.5 * (beta + lo);
            }
        }
        p.row(i) = row.transpose();
    }
    p = (p + p.transpose()) / (2.0 * static_cast<double>(n));
    p = p.cwiseMax(1e-12);

    detail::SplitMix64 rng(seed);
    Eigen::MatrixX2d y(n, 2);
    for (Eigen::Index i = 0; i < n; ++i) {
        // Box–Muller, sd 1e-4.
        const double u1 = std::max(rng.uniform(), 1e-300);
        const double u2 = rng.uniform();
        const double r = std::sqrt(-2.0 * std::log(u1)) * 1e-4;
        y(i, 0) = r * std::cos(2.0 * M_PI * u2);
        y(i, 1) = r * std::sin(2.0 * M_PI * u2);
    }
    Eigen::MatrixX2d velocity = Eigen::MatrixX2d::Zero(n, 2);
    Eigen::MatrixX2d gains = Eigen::MatrixX2d::Ones(n, 2);
    const double learningRate = std::max(static_cast<double>(n) / 12.0 / 4.0, 50.0);
    Eigen::MatrixXd num(n, n);
    for (int it = 0; it < iterations; ++it) {
        const double exaggeration = it < 250 ? 12.0 : 1.0;
        const double momentum = it < 250 ? 0.5 : 0.8;
        const Eigen::VectorXd ysq = y.rowwise().squaredNorm();
        num = (-2.0 * y * y.transpose()).colwise() + ysq;
        num.rowwise() += ysq.transpose();
        num = (num.array() + 1.0).inverse().matrix();
        num.diagonal().setZero();
        const double qSum = std::max(num.sum(), 1e-300);
        const Eigen::MatrixXd w = (exaggeration * p - num / qSum).cwiseProduct(num);
        Eigen::MatrixX2d gradient = 4.0 * (w.rowwise().sum().asDiagonal() * y - w * y);
        for (Eigen::Index i = 0; i < n; ++i) {
            for (int c = 0; c < 2; ++c) {
                const bool sameSign = (gradient(i, c) > 0.0) == (velocity(i, c) > 0.0);
                gains(i, c) = sameSign ? std::max(gains(i, c) * 0.8, 0.01) : gains(i, c) + 0.2;
            }
        }
        velocity = momentum * velocity - learningRate * gains.cwiseProduct(gradient);
        y += velocity;
        y.rowwise() -= y.colwise().mean();
    }
    return y;
}

Result<void> writeScatterSvg(const std::filesystem::path& path,
                             std::span<const ScatterPanel> panels, const std::string& caption) {
    constexpr double kPanel = 420.0;
    constexpr double kMargin = 30.0;
    const double width = static_cast<double>(panels.size()) * (kPanel + kMargin) + kMargin;
    const double height = kPanel + 3.0 * kMargin + 30.0;
    std::ostringstream svg;
    svg << R"(<svg xmlns="http://www.w3.org/2000/svg" width=")" << width << R"(" height=")"
        << height << R"(" font-family="sans-serif" font-size="13">)" << '\n'
        << R"(<rect width="100%" height="100%" fill="white"/>)" << '\n';
    const char* colours[] = {"#1f77b4", "#ff7f0e"};
    for (std::size_t k = 0; k < panels.size(); ++k) {
        const ScatterPanel& panel = panels[k];
        const double x0 = kMargin + static_cast<double>(k) * (kPanel + kMargin);
        const double y0 = 2.0 * kMargin;
        svg << "<text x=\"" << x0 << "\" y=\"" << y0 - 8.0 << "\" font-weight=\"bold\">"
            << svgEscape(panel.title) << "</text>\n";
        svg << "<rect x=\"" << x0 << "\" y=\"" << y0 << "\" width=\"" << kPanel << "\" height=\""
            << kPanel << "\" fill=\"none\" stroke=\"#888\"/>\n";
        if (panel.points.rows() == 0) {
            continue;
        }
        const Eigen::Vector2d lo = panel.points.colwise().minCoeff();
        const Eigen::Vector2d hi = panel.points.colwise().maxCoeff();
        const Eigen::Vector2d span = (hi - lo).cwiseMax(1e-12);
        for (Eigen::Index i = 0; i < panel.points.rows(); ++i) {
            const double px = x0 + 10.0 + (panel.points(i, 0) - lo(0)) / span(0) * (kPanel - 20.0);
            const double py = y0 + 10.0 + (hi(1) - panel.points(i, 1)) / span(1) * (kPanel - 20.0);
            const int label = i < static_cast<Eigen::Index>(panel.labels.size())
                                  ? panel.labels[static_cast<std::size_t>(i)]
                                  : 0;
            svg << "<circle cx=\"" << px << "\" cy=\"" << py << "\" r=\"2.5\" fill=\""
                << colours[label == 1 ? 1 : 0] << "\" fill-opacity=\"0.6\"/>\n";
        }
    }
    const double legendY = height - kMargin;
    svg << "<circle cx=\"" << kMargin + 5 << "\" cy=\"" << legendY - 4 << "\" r=\"5\" fill=\""
        << colours[0] << "\"/><text x=\"" << kMargin + 15 << "\" y=\"" << legendY
        << "\">class 0 rest</text>\n";
    svg << "<circle cx=\"" << kMargin + 125 << "\" cy=\"" << legendY - 4 << "\" r=\"5\" fill=\""
        << colours[1] << "\"/><text x=\"" << kMargin + 135 << "\" y=\"" << legendY
        << "\">class 1 move</text>\n";
    svg << "<text x=\"" << kMargin + 260 << "\" y=\"" << legendY << "\">" << svgEscape(caption)
        << "</text>\n</svg>\n";
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out << svg.str();
    out.close();
    if (!out) {
        return fail(ErrorCode::Io, path.string() + ": cannot write SVG");
    }
    return {};
}

} // namespace neurohand::engine::model
