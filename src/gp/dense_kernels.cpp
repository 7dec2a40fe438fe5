// SPDX-License-Identifier: BSD-3-Clause
#include "dense_kernels.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define AJL_GP_HAVE_X86_DISPATCH 1
#endif

namespace active_jammer_localization
{
namespace gp
{
namespace detail
{
namespace
{
inline Eigen::Index kBegin(Shape shape, bool b_lower, Eigen::Index i0, Eigen::Index j0)
{
  Eigen::Index k = 0;
  if (shape == Shape::kUpper)
  {
    k = i0;
  }
  if (b_lower)
  {
    k = std::max(k, j0);
  }
  return k;
}

inline Eigen::Index kEnd(Shape shape, Eigen::Index p, Eigen::Index i_last)
{
  return shape == Shape::kLower ? std::min(p, i_last + 1) : p;
}

#ifdef AJL_GP_HAVE_X86_DISPATCH
__attribute__((target("avx2,fma"))) void multiplyAvx2(const double* A, Eigen::Index lda, const double* B,
                                                      Eigen::Index ldb, double* C, Eigen::Index ldc, Eigen::Index n,
                                                      Eigen::Index p, Eigen::Index m, Shape shape, bool b_lower)
{
  const Eigen::Index n8 = n - n % 8, m4 = m - m % 4;
  // Columns of B outer (4 columns stay in L1), row blocks of A inner (A stays in L2).
  for (Eigen::Index j0 = 0; j0 < m4; j0 += 4)
  {
    const double* b0 = B + (j0 + 0) * ldb;
    const double* b1 = B + (j0 + 1) * ldb;
    const double* b2 = B + (j0 + 2) * ldb;
    const double* b3 = B + (j0 + 3) * ldb;
    for (Eigen::Index i0 = 0; i0 < n8; i0 += 8)
    {
      __m256d c00 = _mm256_setzero_pd(), c01 = _mm256_setzero_pd(), c02 = _mm256_setzero_pd(),
              c03 = _mm256_setzero_pd(), c10 = _mm256_setzero_pd(), c11 = _mm256_setzero_pd(),
              c12 = _mm256_setzero_pd(), c13 = _mm256_setzero_pd();
      const Eigen::Index kb = kBegin(shape, b_lower, i0, j0), ke = kEnd(shape, p, i0 + 7);
      for (Eigen::Index k = kb; k < ke; ++k)
      {
        const double* a = A + k * lda + i0;
        const __m256d a0 = _mm256_loadu_pd(a), a1 = _mm256_loadu_pd(a + 4);
        __m256d b = _mm256_broadcast_sd(b0 + k);
        c00 = _mm256_fmadd_pd(a0, b, c00);
        c10 = _mm256_fmadd_pd(a1, b, c10);
        b = _mm256_broadcast_sd(b1 + k);
        c01 = _mm256_fmadd_pd(a0, b, c01);
        c11 = _mm256_fmadd_pd(a1, b, c11);
        b = _mm256_broadcast_sd(b2 + k);
        c02 = _mm256_fmadd_pd(a0, b, c02);
        c12 = _mm256_fmadd_pd(a1, b, c12);
        b = _mm256_broadcast_sd(b3 + k);
        c03 = _mm256_fmadd_pd(a0, b, c03);
        c13 = _mm256_fmadd_pd(a1, b, c13);
      }
      double* c = C + j0 * ldc + i0;
      _mm256_storeu_pd(c, c00);
      _mm256_storeu_pd(c + 4, c10);
      _mm256_storeu_pd(c + ldc, c01);
      _mm256_storeu_pd(c + ldc + 4, c11);
      _mm256_storeu_pd(c + 2 * ldc, c02);
      _mm256_storeu_pd(c + 2 * ldc + 4, c12);
      _mm256_storeu_pd(c + 3 * ldc, c03);
      _mm256_storeu_pd(c + 3 * ldc + 4, c13);
    }
  }
  // Remainders (rows n8..n for every column, columns m4..m for every row): plain loops.
  auto scalar = [&](Eigen::Index i, Eigen::Index j) {
    double s = 0.0;
    const Eigen::Index kb = kBegin(shape, b_lower, i, j), ke = kEnd(shape, p, i);
    for (Eigen::Index k = kb; k < ke; ++k)
    {
      s += A[k * lda + i] * B[j * ldb + k];
    }
    C[j * ldc + i] = s;
  };
  for (Eigen::Index j = 0; j < m; ++j)
  {
    for (Eigen::Index i = (j < m4 ? n8 : 0); i < n; ++i)
    {
      scalar(i, j);
    }
  }
}

// Rows i0 .. i0 + rows - 1 (rows <= 16) and columns j0 .. j0 + NC - 1 of C += A * B; kFull: rows == 16.
template <int NC, bool kFull>
__attribute__((target("avx2,fma"))) inline void accumulateBlockAvx2(const float* A, Eigen::Index lda, const float* B,
                                                                   Eigen::Index ldb, float* C, Eigen::Index ldc,
                                                                   Eigen::Index i0, Eigen::Index rows, Eigen::Index j0,
                                                                   Eigen::Index kb, Eigen::Index ke, bool assign)
{
  __m256i m0 = _mm256_set1_epi32(-1), m1 = m0;
  if (!kFull)
  {
    const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
    m0 = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(rows)), lane);
    m1 = _mm256_cmpgt_epi32(_mm256_set1_epi32(static_cast<int>(rows) - 8), lane);
  }
  __m256 c0[NC], c1[NC];
  for (int j = 0; j < NC; ++j)
  {
    c0[j] = _mm256_setzero_ps();
    c1[j] = _mm256_setzero_ps();
  }
  for (Eigen::Index k = kb; k < ke; ++k)
  {
    const float* a = A + k * lda + i0;
    const __m256 a0 = kFull ? _mm256_loadu_ps(a) : _mm256_maskload_ps(a, m0);
    const __m256 a1 = kFull ? _mm256_loadu_ps(a + 8) : _mm256_maskload_ps(a + 8, m1);
    for (int j = 0; j < NC; ++j)
    {
      const __m256 b = _mm256_broadcast_ss(B + (j0 + j) * ldb + k);
      c0[j] = _mm256_fmadd_ps(a0, b, c0[j]);
      c1[j] = _mm256_fmadd_ps(a1, b, c1[j]);
    }
  }
  for (int j = 0; j < NC; ++j)
  {
    float* c = C + (j0 + j) * ldc + i0;
    if (kFull)
    {
      _mm256_storeu_ps(c, assign ? c0[j] : _mm256_add_ps(_mm256_loadu_ps(c), c0[j]));
      _mm256_storeu_ps(c + 8, assign ? c1[j] : _mm256_add_ps(_mm256_loadu_ps(c + 8), c1[j]));
    }
    else
    {
      _mm256_maskstore_ps(c, m0, assign ? c0[j] : _mm256_add_ps(_mm256_maskload_ps(c, m0), c0[j]));
      _mm256_maskstore_ps(c + 8, m1, assign ? c1[j] : _mm256_add_ps(_mm256_maskload_ps(c + 8, m1), c1[j]));
    }
  }
}

__attribute__((target("avx2,fma"))) void multiplyAccumulateAvx2(const float* A, Eigen::Index lda, const float* B,
                                                                Eigen::Index ldb, float* C, Eigen::Index ldc,
                                                                Eigen::Index n, Eigen::Index p, Eigen::Index m,
                                                                Shape shape, bool assign)
{
  const Eigen::Index m4 = m - m % 4;
  // Columns of B outer (4 columns stay in L1), row blocks of A inner (A stays in L2).
  for (Eigen::Index j0 = 0; j0 < m; j0 += (j0 < m4 ? 4 : 1))
  {
    for (Eigen::Index i0 = 0; i0 < n; i0 += 16)
    {
      const Eigen::Index rows = std::min<Eigen::Index>(16, n - i0);
      const Eigen::Index kb = kBegin(shape, false, i0, j0), ke = kEnd(shape, p, i0 + rows - 1);
      if (j0 < m4)
      {
        if (rows == 16)
          accumulateBlockAvx2<4, true>(A, lda, B, ldb, C, ldc, i0, rows, j0, kb, ke, assign);
        else
          accumulateBlockAvx2<4, false>(A, lda, B, ldb, C, ldc, i0, rows, j0, kb, ke, assign);
      }
      else if (rows == 16)
        accumulateBlockAvx2<1, true>(A, lda, B, ldb, C, ldc, i0, rows, j0, kb, ke, assign);
      else
        accumulateBlockAvx2<1, false>(A, lda, B, ldb, C, ldc, i0, rows, j0, kb, ke, assign);
    }
  }
}

// exp(x) for x <= 0 (Cephes exp: x = n ln2 + r, Pade approximant of e^r), inputs clamped to [-708, 0].
__attribute__((target("avx2,fma"))) inline __m256d expNonPositive(__m256d x)
{
  x = _mm256_max_pd(x, _mm256_set1_pd(-708.0));
  x = _mm256_min_pd(x, _mm256_setzero_pd());
  const __m256d fx = _mm256_round_pd(_mm256_fmadd_pd(x, _mm256_set1_pd(1.4426950408889634074), _mm256_set1_pd(0.5)),
                                     _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC);
  x = _mm256_fnmadd_pd(fx, _mm256_set1_pd(0.693145751953125), x);
  x = _mm256_fnmadd_pd(fx, _mm256_set1_pd(1.42860682030941723212e-6), x);
  const __m256d xx = _mm256_mul_pd(x, x);
  __m256d px = _mm256_fmadd_pd(_mm256_set1_pd(1.26177193074810590878e-4), xx, _mm256_set1_pd(3.02994407707441961300e-2));
  px = _mm256_fmadd_pd(px, xx, _mm256_set1_pd(9.99999999999999999910e-1));
  px = _mm256_mul_pd(px, x);
  __m256d qx = _mm256_fmadd_pd(_mm256_set1_pd(3.00198505138664455042e-6), xx, _mm256_set1_pd(2.52448340349684104192e-3));
  qx = _mm256_fmadd_pd(qx, xx, _mm256_set1_pd(2.27265548208155028766e-1));
  qx = _mm256_fmadd_pd(qx, xx, _mm256_set1_pd(2.00000000000000000009e0));
  __m256d e = _mm256_div_pd(px, _mm256_sub_pd(qx, px));
  e = _mm256_fmadd_pd(_mm256_set1_pd(2.0), e, _mm256_set1_pd(1.0));
  // Multiply by 2^fx through the exponent bits (fx in [-1022, 0]).
  const __m128i n32 = _mm256_cvtpd_epi32(fx);
  const __m256i n64 = _mm256_slli_epi64(_mm256_add_epi64(_mm256_cvtepi32_epi64(n32), _mm256_set1_epi64x(1023)), 52);
  return _mm256_mul_pd(e, _mm256_castsi256_pd(n64));
}

// One term of seCross() with the inputs already divided by its lengthscales.
struct ScaledSeTerm
{
  Eigen::MatrixXd A, B;
  double variance = 0.0;
};

template <int NT>
__attribute__((target("avx2,fma"))) void seCrossAvx2(const ScaledSeTerm* terms, int d, double* out, Eigen::Index ldo)
{
  const Eigen::Index n = terms[0].A.rows(), n4 = n - n % 4;
  const __m256d half = _mm256_set1_pd(-0.5);
  const double* a[NT][3];
  __m256d var[NT];
  for (int t = 0; t < NT; ++t)
  {
    for (int c = 0; c < 3; ++c)
      a[t][c] = c < d ? terms[t].A.col(c).data() : nullptr;
    var[t] = _mm256_set1_pd(terms[t].variance);
  }
  for (Eigen::Index j = 0; j < terms[0].B.rows(); ++j)
  {
    __m256d b[NT][3];
    for (int t = 0; t < NT; ++t)
      for (int c = 0; c < 3; ++c)
        b[t][c] = _mm256_set1_pd(c < d ? terms[t].B(j, c) : 0.0);
    double* o = out + j * ldo;
    for (Eigen::Index i = 0; i < n4; i += 4)
    {
      __m256d sum = _mm256_setzero_pd();
      for (int t = 0; t < NT; ++t)
      {
        __m256d u = _mm256_sub_pd(_mm256_loadu_pd(a[t][0] + i), b[t][0]);
        __m256d r = _mm256_mul_pd(u, u);
        for (int c = 1; c < d; ++c)
        {
          u = _mm256_sub_pd(_mm256_loadu_pd(a[t][c] + i), b[t][c]);
          r = _mm256_fmadd_pd(u, u, r);
        }
        sum = _mm256_fmadd_pd(var[t], expNonPositive(_mm256_mul_pd(half, r)), sum);
      }
      _mm256_storeu_pd(o + i, sum);
    }
    for (Eigen::Index i = n4; i < n; ++i)
    {
      double sum = 0.0;
      for (int t = 0; t < NT; ++t)
      {
        double r = 0.0;
        for (int c = 0; c < d; ++c)
          r += (a[t][c][i] - terms[t].B(j, c)) * (a[t][c][i] - terms[t].B(j, c));
        sum += terms[t].variance * std::exp(-0.5 * r);
      }
      o[i] = sum;
    }
  }
}

bool cpuHasAvx2Fma()
{
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
}
#endif
}  // namespace

bool haveAvx2Kernel()
{
#ifdef AJL_GP_HAVE_X86_DISPATCH
  static const bool have = cpuHasAvx2Fma();
  return have;
#else
  return false;
#endif
}

void multiply(const Eigen::MatrixXd& A, Shape shape, const Eigen::MatrixXd& B, Eigen::MatrixXd& C, bool b_lower)
{
  C.resize(A.rows(), B.cols());
  if (A.rows() == 0 || B.cols() == 0)
  {
    return;
  }
  if (A.cols() == 0)
  {
    C.setZero();
    return;
  }
#ifdef AJL_GP_HAVE_X86_DISPATCH
  if (haveAvx2Kernel())
  {
    multiplyAvx2(A.data(), A.outerStride(), B.data(), B.outerStride(), C.data(), C.outerStride(), A.rows(), A.cols(),
                 B.cols(), shape, b_lower);
    return;
  }
#endif
  // Zeros implied by the shape are stored as zeros by every caller, so the plain product is exact.
  if (shape == Shape::kLower)
  {
    C.noalias() = A.triangularView<Eigen::Lower>() * B;
  }
  else if (shape == Shape::kUpper)
  {
    C.noalias() = A.triangularView<Eigen::Upper>() * B;
  }
  else
  {
    C.noalias() = A * B;
  }
}

void multiplyAccumulate(const Eigen::Ref<const Eigen::MatrixXf>& A, Shape shape,
                        const Eigen::Ref<const Eigen::MatrixXf>& B, Eigen::Ref<Eigen::MatrixXf> C, bool assign)
{
  if (A.cols() != B.rows() || C.rows() != A.rows() || C.cols() != B.cols())
    throw std::invalid_argument("multiplyAccumulate: " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                                " * " + std::to_string(B.rows()) + "x" + std::to_string(B.cols()) + " into " +
                                std::to_string(C.rows()) + "x" + std::to_string(C.cols()));
  if (A.rows() == 0 || B.cols() == 0)
    return;
  if (A.cols() == 0)
  {
    if (assign)
      C.setZero();
    return;
  }
#ifdef AJL_GP_HAVE_X86_DISPATCH
  if (haveAvx2Kernel())
  {
    multiplyAccumulateAvx2(A.data(), A.outerStride(), B.data(), B.outerStride(), C.data(), C.outerStride(), A.rows(),
                           A.cols(), B.cols(), shape, assign);
    return;
  }
#endif
  if (assign)
    C.setZero();
  if (shape == Shape::kLower)
    C.noalias() += A.triangularView<Eigen::Lower>() * B;
  else if (shape == Shape::kUpper)
    C.noalias() += A.triangularView<Eigen::Upper>() * B;
  else
    C.noalias() += A * B;
}

bool seCross(const Eigen::MatrixXd& X1, const Eigen::MatrixXd& X2, std::initializer_list<SeTerm> terms,
             Eigen::MatrixXd& out)
{
#ifdef AJL_GP_HAVE_X86_DISPATCH
  const int d = static_cast<int>(X1.cols());
  if (!haveAvx2Kernel() || d > 3 || d < 1 || X2.cols() != d || terms.size() < 1 || terms.size() > 2)
    return false;
  ScaledSeTerm scaled[2];
  int nt = 0;
  for (const SeTerm& t : terms)
  {
    if (t.lengthscales.size() != d)
      return false;
    scaled[nt].A = X1 * t.lengthscales.cwiseInverse().asDiagonal();
    scaled[nt].B = X2 * t.lengthscales.cwiseInverse().asDiagonal();
    scaled[nt].variance = t.variance;
    ++nt;
  }
  out.resize(X1.rows(), X2.rows());
  if (nt == 1)
    seCrossAvx2<1>(scaled, d, out.data(), out.outerStride());
  else
    seCrossAvx2<2>(scaled, d, out.data(), out.outerStride());
  return true;
#else
  (void)X1;
  (void)X2;
  (void)terms;
  (void)out;
  return false;
#endif
}

Eigen::MatrixXd lowerInverse(const Eigen::MatrixXd& L)
{
  const Eigen::Index n = L.rows();
  if (n <= 64 || !haveAvx2Kernel())
  {
    return L.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(n, n));
  }
  // inv([A 0; B C]) = [Ai 0; -Ci B Ai, Ci]
  const Eigen::Index h = (n / 2 + 7) / 8 * 8;
  const Eigen::MatrixXd Ai = lowerInverse(L.topLeftCorner(h, h));
  const Eigen::MatrixXd Ci = lowerInverse(L.bottomRightCorner(n - h, n - h));
  const Eigen::MatrixXd B = L.bottomLeftCorner(n - h, h);
  Eigen::MatrixXd BAi, lower_left;
  multiply(B, Shape::kDense, Ai, BAi, true);
  multiply(Ci, Shape::kLower, BAi, lower_left);
  Eigen::MatrixXd out = Eigen::MatrixXd::Zero(n, n);
  out.topLeftCorner(h, h) = Ai;
  out.bottomRightCorner(n - h, n - h) = Ci;
  out.bottomLeftCorner(n - h, h) = -lower_left;
  return out;
}

}  // namespace detail
}  // namespace gp
}  // namespace active_jammer_localization
