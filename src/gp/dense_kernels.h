// SPDX-License-Identifier: BSD-3-Clause
// Private: dense products of the GP hot paths with a runtime-dispatched AVX2/FMA micro-kernel (not installed).
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_DENSE_KERNELS_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_DENSE_KERNELS_H

#include <initializer_list>

#include <Eigen/Dense>

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
/** @brief Structure of the left factor A in C = A * B: zero above / below the diagonal lets blocks be skipped. */
enum class Shape
{
  kDense,
  kLower,  //!< A(i, k) = 0 for k > i
  kUpper,  //!< A(i, k) = 0 for k < i
};

/**
 * @brief C = A * B (column-major doubles). The package is compiled for SSE2; when the CPU has AVX2 and FMA
 *        this uses a hand-written 8 x 4 register-blocked kernel (about 3x Eigen's SSE2 product here), else Eigen.
 *        Zeros implied by the shape are skipped, not read; b_lower says B(k, j) = 0 for k < j.
 */
void multiply(const Eigen::MatrixXd& A, Shape shape, const Eigen::MatrixXd& B, Eigen::MatrixXd& C,
              bool b_lower = false);

/**
 * @brief C += A * B (C = A * B with assign: C's old values are not read) in single precision (column-major floats, any outer strides). The posterior cache's V = L^-1 K
 *        and its rank-b updates are float products of n x |Q| matrices; on AVX2/FMA CPUs this runs an 8-wide FMA
 *        kernel (16 x 4 register block, masked loads for the last rows) instead of Eigen's 4-wide SSE2 one.
 *        Zeros implied by the shape are skipped, not read.
 */
void multiplyAccumulate(const Eigen::Ref<const Eigen::MatrixXf>& A, Shape shape,
                        const Eigen::Ref<const Eigen::MatrixXf>& B, Eigen::Ref<Eigen::MatrixXf> C,
                        bool assign = false);

/** @brief Inverse of a lower-triangular matrix (zeros stored above the diagonal) by blocked recursion on multiply(). */
Eigen::MatrixXd lowerInverse(const Eigen::MatrixXd& L);

/** @brief One term variance * exp(-0.5 sum_d (a_d - b_d)^2 / l_d^2) of seCross(). */
struct SeTerm
{
  const Eigen::VectorXd& lengthscales;
  double variance;
};

/**
 * @brief out(i, j) = sum over the terms (one or two) of variance * exp(-0.5 sum_d (X1(i, d) - X2(j, d))^2 / l_d^2)
 *        for all i, j, in one pass (out is resized to rows(X1) x rows(X2)). AVX2/FMA with a Cephes-style exp
 *        (about 1 ulp) when available; returns false (out untouched) when not, so the caller falls back to Eigen.
 */
bool seCross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2, std::initializer_list<SeTerm> terms,
             Eigen::MatrixXd& out);

/** @brief True when multiply() runs the AVX2/FMA kernel on this CPU. */
bool haveAvx2Kernel();

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_DENSE_KERNELS_H
