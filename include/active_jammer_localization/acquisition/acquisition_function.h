// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H
#define ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H

#include <memory>
#include <random>
#include <string>

#include <Eigen/Dense>

#include "active_jammer_localization/gp/gp_regressor.h"

namespace active_jammer_localization
{
namespace acquisition
{
/**
 * @brief Acquisition map over the query rows (the cells of F, in F order): larger = more worth measuring.
 *
 * evaluate() gets the GP, the query rows and the posterior mean [dBm] / variance [dB^2] already computed
 * for them (the loop needs them anyway for the SME estimate), and returns one value per row, indexed
 * like the rows. Values are in dBm-like units; normalizeMinMax() maps them to [0, 1] for the planner.
 */
class AcquisitionFunction
{
public:
  virtual ~AcquisitionFunction() = default;
  virtual std::string name() const = 0;

  /** @throw std::invalid_argument when mean/variance sizes differ from query.rows() */
  virtual Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                   const Eigen::VectorXd& mean, const Eigen::VectorXd& variance) = 0;

  /** @brief Convenience: predict, then evaluate(). */
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query);
};

using AcquisitionFunctionPtr = std::unique_ptr<AcquisitionFunction>;

/** @brief UCB a = mu + kappa sigma (the paper, kappa = 2). */
class UcbAcquisition : public AcquisitionFunction
{
public:
  /** @throw std::invalid_argument on kappa < 0 or non-finite */
  explicit UcbAcquisition(double kappa = 2.0);
  std::string name() const override { return "ucb"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;
  double kappa() const { return kappa_; }

private:
  double kappa_;
};

/**
 * @brief Expected improvement over the incumbent y* = max reading + xi:
 *        EI = (mu - y*) Phi(z) + sigma phi(z), z = (mu - y*) / sigma; EI = max(mu - y*, 0) where sigma = 0.
 */
class ExpectedImprovement : public AcquisitionFunction
{
public:
  explicit ExpectedImprovement(double xi_db = 0.0);
  std::string name() const override { return "ei"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  double xi_;
};

/** @brief Probability of improvement Phi((mu - y* ) / sigma), y* = max reading + xi (sigma = 0: 0 or 1). */
class ProbabilityOfImprovement : public AcquisitionFunction
{
public:
  explicit ProbabilityOfImprovement(double xi_db = 0.0);
  std::string name() const override { return "pi"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  double xi_;
};

/**
 * @brief Thompson sampling: one joint posterior sample over the rows (GpRegressor::samplePosterior, random
 *        Fourier features + pathwise update), from a generator seeded at construction; each call draws anew.
 */
class ThompsonSampling : public AcquisitionFunction
{
public:
  explicit ThompsonSampling(unsigned int seed = 1, int num_features = 1024);
  std::string name() const override { return "thompson"; }
  using AcquisitionFunction::evaluate;
  Eigen::VectorXd evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query, const Eigen::VectorXd& mean,
                           const Eigen::VectorXd& variance) override;

private:
  std::mt19937 rng_;
  int num_features_;
};

/**
 * @brief Factory by name: "ucb" (kappa), "ei", "pi" (xi = 0), "thompson" (seed).
 * @throw std::invalid_argument on an unknown name
 */
AcquisitionFunctionPtr makeAcquisition(const std::string& name, double kappa = 2.0, unsigned int seed = 1);

}  // namespace acquisition
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_ACQUISITION_ACQUISITION_FUNCTION_H
