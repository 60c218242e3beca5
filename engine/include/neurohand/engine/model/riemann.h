// SPDX-License-Identifier: GPL-3.0-or-later
// Riemannian geometry of symmetric positive-definite matrices (affine-invariant metric), Eigen.
#pragma once

#include <neurohand/engine/eeg_types.h>

#include <Eigen/Core>
#include <optional>
#include <span>
#include <vector>

namespace neurohand::engine::model {

/// Spatial covariance of a channels × samples window (each channel centred), shrunk towards
/// trace/C · I by `shrinkage` in [0, 1] so that rank-deficient (ICA-cleaned) windows stay SPD.
[[nodiscard]] Eigen::MatrixXd windowCovariance(const SampleMatrix& window, double shrinkage = 0.01);

/// Affine-invariant distance: sqrt(sum_i log^2 lambda_i(A^-1 B)).
[[nodiscard]] double riemannDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b);

/// Fréchet (Karcher) mean under the affine-invariant metric, by fixed-point iteration from the
/// arithmetic mean; stops when the update norm is below `tolerance` or after `maxIterations`.
[[nodiscard]] Eigen::MatrixXd riemannMean(std::span<const Eigen::MatrixXd> matrices,
                                          int maxIterations = 50, double tolerance = 1e-9);

/// Tangent vector of `c` at `reference`: upper triangle of logm(P^-1/2 C P^-1/2) with the
/// off-diagonal entries scaled by sqrt(2) (so the Euclidean norm equals the Riemann distance).
[[nodiscard]] Eigen::VectorXd tangentVector(const Eigen::MatrixXd& c,
                                            const Eigen::MatrixXd& referenceInvSqrt);

/// The eigenvalues (ascending) of `m` when it is a square, finite, symmetric (to 1e-9 of its
/// largest entry, at least 1e-9) and positive-definite matrix, as a loaded model's reference or
/// class mean must be; std::nullopt otherwise.
[[nodiscard]] std::optional<Eigen::VectorXd> spdEigenvalues(const Eigen::MatrixXd& m);

/// Matrix functions of a symmetric matrix through its eigen-decomposition.
[[nodiscard]] Eigen::MatrixXd spdSqrt(const Eigen::MatrixXd& m);
[[nodiscard]] Eigen::MatrixXd spdInvSqrt(const Eigen::MatrixXd& m);
[[nodiscard]] Eigen::MatrixXd spdLog(const Eigen::MatrixXd& m);
[[nodiscard]] Eigen::MatrixXd symExp(const Eigen::MatrixXd& m);

} // namespace neurohand::engine::model
