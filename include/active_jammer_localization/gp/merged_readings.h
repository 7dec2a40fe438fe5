// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_MERGED_READINGS_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_MERGED_READINGS_H

#include <string>
#include <unordered_map>
#include <vector>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace gp
{
/**
 * @brief Readings merged per distinct input row (a grid cell has one feature row): the sufficient statistics of a
 *        GP with Gaussian noise, so a model of many readings costs what a model of the visited cells costs.
 *
 * Per cell: the count k, the precision sum sum 1/w_i, the precision-weighted mean ybar, the weighted scatter
 * sum (y_i - ybar)^2 / w_i and sum log w_i (West's weighted update, stable for long runs); over all readings their
 * mean and population std (Welford), which give the standardisation. rows() and replicates() are what
 * GpRegressor::fit(X, y, w, replicates) needs to equal the GP on the readings themselves.
 */
class MergedReadings
{
public:
  /** @param[in] dimension feature columns d */
  explicit MergedReadings(int dimension);

  /**
   * @brief Add readings (finite rows and noise scales > 0: the caller filters).
   * @param[in] X b x d features; y b readings [dBm]; w b noise scales (empty = all 1)
   * @return the cell index of every reading (new cells get the next indices)
   * @throw std::invalid_argument on inconsistent sizes or the wrong dimension
   */
  std::vector<Eigen::Index> add(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::VectorXd& w);

  Eigen::Index cells() const { return static_cast<Eigen::Index>(count_.size()); }
  long readings() const { return n_; }
  /** @brief Feature row of cell k. */
  Eigen::RowVectorXd feature(Eigen::Index k) const { return X_.row(k); }
  /** @brief cells() x d feature rows (the first cells() rows of the storage). */
  Eigen::Ref<const Eigen::MatrixXd> features() const { return X_.topRows(cells()); }
  long count(Eigen::Index k) const { return count_[static_cast<std::size_t>(k)]; }
  /** @brief Precision-weighted mean of cell k [dBm]. */
  double mean(Eigen::Index k) const { return mean_[static_cast<std::size_t>(k)]; }
  /** @brief Noise scale of the merged row of cell k: 1 / sum 1/w_i. */
  double noiseScale(Eigen::Index k) const { return 1.0 / precision_[static_cast<std::size_t>(k)]; }
  /** @brief Weighted within-cell scatter sum (y_i - ybar)^2 / w_i of cell k [dB^2]. */
  double scatter(Eigen::Index k) const { return scatter_[static_cast<std::size_t>(k)]; }

  /** @brief Standardisation of all readings (standardScaling(); identity when !standardize). */
  TargetScaling scaling(bool standardize = true) const;
  /** @brief Mean of all readings [dBm] and their population std [dB]. */
  double readingMean() const { return raw_mean_; }
  double readingStd() const;

  /** @brief Merged rows (features, weighted means [dBm], noise scales) of the given cells, in that order. */
  void rows(const std::vector<Eigen::Index>& cells, Eigen::MatrixXd& X, Eigen::VectorXd& y, Eigen::VectorXd& w) const;
  /** @brief The replicate terms of the given cells' readings, with scaling. */
  ReplicateTerms replicates(const std::vector<Eigen::Index>& cells, const TargetScaling& scaling) const;
  /** @brief 0, 1, ..., cells() - 1. */
  std::vector<Eigen::Index> all() const;

private:
  std::string key(const Eigen::Ref<const Eigen::RowVectorXd>& x) const;

  int dimension_;
  std::unordered_map<std::string, Eigen::Index> index_;
  Eigen::MatrixXd X_;  // capacity x d, first cells() rows used
  std::vector<long> count_;
  std::vector<double> precision_, mean_, scatter_, log_w_;
  long n_ = 0;
  double raw_mean_ = 0.0, raw_m2_ = 0.0;
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_MERGED_READINGS_H
