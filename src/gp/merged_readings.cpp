// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/gp/merged_readings.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <stdexcept>

namespace active_jammer_localization
{
namespace gp
{
MergedReadings::MergedReadings(int dimension) : dimension_(dimension)
{
  if (dimension < 1)
    throw std::invalid_argument("MergedReadings: dimension must be >= 1");
  X_.resize(16, dimension_);
}

std::string MergedReadings::key(const Eigen::Ref<const Eigen::RowVectorXd>& x) const
{
  std::string k(sizeof(double) * static_cast<std::size_t>(dimension_), '\0');
  for (int d = 0; d < dimension_; ++d)
  {
    const double v = x(d) + 0.0;  // -0.0 and 0.0 are one input
    std::memcpy(&k[sizeof(double) * static_cast<std::size_t>(d)], &v, sizeof(double));
  }
  return k;
}

std::vector<Eigen::Index> MergedReadings::add(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                                              const Eigen::VectorXd& w)
{
  if (X.rows() != y.size() || (w.size() != 0 && w.size() != y.size()) || (X.rows() > 0 && X.cols() != dimension_))
  {
    throw std::invalid_argument("MergedReadings::add: " + std::to_string(X.rows()) + " x " + std::to_string(X.cols()) +
                                " features, " + std::to_string(y.size()) + " readings, " + std::to_string(w.size()) +
                                " noise scales (need equal counts and " + std::to_string(dimension_) + " columns)");
  }
  std::vector<Eigen::Index> out(static_cast<std::size_t>(y.size()));
  for (Eigen::Index i = 0; i < y.size(); ++i)
  {
    const auto [it, inserted] = index_.emplace(key(X.row(i)), cells());
    const Eigen::Index c = it->second;
    if (inserted)
    {
      if (c >= X_.rows())
        X_.conservativeResize(2 * X_.rows(), Eigen::NoChange);
      X_.row(c) = X.row(i);
      count_.push_back(0);
      precision_.push_back(0.0);
      mean_.push_back(0.0);
      scatter_.push_back(0.0);
      log_w_.push_back(0.0);
    }
    const std::size_t k = static_cast<std::size_t>(c);
    const double wi = w.size() ? w(i) : 1.0, p = 1.0 / wi;
    // West's weighted update: mean and scatter without the cancellation of sum y^2 - (sum y)^2 / n.
    const double p_new = precision_[k] + p, d = y(i) - mean_[k];
    mean_[k] += d * p / p_new;
    scatter_[k] += p * d * (y(i) - mean_[k]);
    precision_[k] = p_new;
    log_w_[k] += std::log(wi);
    ++count_[k];
    // Welford over all readings (the standardisation).
    ++n_;
    const double dr = y(i) - raw_mean_;
    raw_mean_ += dr / static_cast<double>(n_);
    raw_m2_ += dr * (y(i) - raw_mean_);
    out[static_cast<std::size_t>(i)] = c;
  }
  return out;
}

double MergedReadings::readingStd() const
{
  return n_ > 0 ? std::sqrt(std::max(raw_m2_, 0.0) / static_cast<double>(n_)) : 0.0;
}

TargetScaling MergedReadings::scaling(bool standardize) const
{
  if (!standardize || n_ == 0)
    return TargetScaling();
  return standardScaling(n_, raw_mean_, readingStd());
}

void MergedReadings::rows(const std::vector<Eigen::Index>& cells, Eigen::MatrixXd& X, Eigen::VectorXd& y,
                          Eigen::VectorXd& w) const
{
  const Eigen::Index m = static_cast<Eigen::Index>(cells.size());
  X.resize(m, dimension_);
  y.resize(m);
  w.resize(m);
  for (Eigen::Index r = 0; r < m; ++r)
  {
    const Eigen::Index c = cells[static_cast<std::size_t>(r)];
    X.row(r) = X_.row(c);
    y(r) = mean(c);
    w(r) = noiseScale(c);
  }
}

ReplicateTerms MergedReadings::replicates(const std::vector<Eigen::Index>& cells, const TargetScaling& scaling) const
{
  ReplicateTerms t;
  t.scaling = scaling;
  for (const Eigen::Index c : cells)
  {
    const std::size_t k = static_cast<std::size_t>(c);
    if (count_[k] < 2)
      continue;  // a single reading is its own row: no terms (exactly 0, so unmerged data is bit for bit unchanged)
    t.extra_readings += count_[k] - 1;
    t.log_scale += 0.5 * std::log(noiseScale(c)) - 0.5 * log_w_[k];
    t.scatter_db2 += std::max(scatter_[k], 0.0);
  }
  return t;
}

std::vector<Eigen::Index> MergedReadings::all() const
{
  std::vector<Eigen::Index> v(static_cast<std::size_t>(cells()));
  std::iota(v.begin(), v.end(), Eigen::Index(0));
  return v;
}

}  // namespace gp
}  // namespace active_jammer_localization
