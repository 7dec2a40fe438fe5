// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/acquisition/acquisition_function.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <stdexcept>

namespace active_jammer_localization
{
namespace acquisition
{
namespace
{
constexpr double kInvSqrt2 = 0.70710678118654752440;
constexpr double kInvSqrt2Pi = 0.39894228040143267794;

void checkSizes(const Eigen::MatrixXd& query, const Eigen::VectorXd& mean, const Eigen::VectorXd& variance,
                const char* who)
{
  if (mean.size() != query.rows() || variance.size() != query.rows())
  {
    throw std::invalid_argument(std::string(who) + ": mean/variance sizes (" + std::to_string(mean.size()) + ", " +
                                std::to_string(variance.size()) + ") differ from the " +
                                std::to_string(query.rows()) + " query rows");
  }
}

double normalCdf(double z)
{
  return 0.5 * std::erfc(-z * kInvSqrt2);
}
}  // namespace

Eigen::VectorXd AcquisitionFunction::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query)
{
  Eigen::VectorXd mean, variance;
  gp.predict(query, mean, variance);
  return evaluate(gp, query, mean, variance);
}

UcbAcquisition::UcbAcquisition(double kappa) : kappa_(kappa)
{
  if (!std::isfinite(kappa) || kappa < 0.0)
  {
    throw std::invalid_argument("UcbAcquisition: kappa must be finite and >= 0");
  }
}

Eigen::VectorXd UcbAcquisition::evaluate(const gp::GpRegressor&, const Eigen::MatrixXd& query,
                                         const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance, "UcbAcquisition");
  return (mean.array() + kappa_ * variance.array().max(0.0).sqrt()).matrix();
}

ExpectedImprovement::ExpectedImprovement(double xi_db) : xi_(xi_db)
{
  if (!std::isfinite(xi_db))
  {
    throw std::invalid_argument("ExpectedImprovement: xi must be finite");
  }
}

Eigen::VectorXd ExpectedImprovement::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                              const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance, "ExpectedImprovement");
  const double best = gp.size() ? gp.bestObserved() + xi_ : mean.maxCoeff();
  Eigen::VectorXd out(mean.size());
  for (Eigen::Index i = 0; i < mean.size(); ++i)
  {
    const double sd = std::sqrt(std::max(variance(i), 0.0));
    const double d = mean(i) - best;
    if (sd <= 1e-12 * std::max(1.0, std::abs(d)))
    {
      out(i) = std::max(d, 0.0);
      continue;
    }
    const double z = d / sd;
    out(i) = d * normalCdf(z) + sd * kInvSqrt2Pi * std::exp(-0.5 * z * z);
  }
  return out;
}

ProbabilityOfImprovement::ProbabilityOfImprovement(double xi_db) : xi_(xi_db)
{
  if (!std::isfinite(xi_db))
  {
    throw std::invalid_argument("ProbabilityOfImprovement: xi must be finite");
  }
}

Eigen::VectorXd ProbabilityOfImprovement::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                                   const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance, "ProbabilityOfImprovement");
  const double best = gp.size() ? gp.bestObserved() + xi_ : mean.maxCoeff();
  Eigen::VectorXd out(mean.size());
  for (Eigen::Index i = 0; i < mean.size(); ++i)
  {
    const double sd = std::sqrt(std::max(variance(i), 0.0));
    const double d = mean(i) - best;
    out(i) = sd <= 1e-12 * std::max(1.0, std::abs(d)) ? (d > 0.0 ? 1.0 : 0.0) : normalCdf(d / sd);
  }
  return out;
}

ThompsonSampling::ThompsonSampling(unsigned int seed, int num_features) : rng_(seed), num_features_(num_features)
{
  if (num_features < 1)
  {
    throw std::invalid_argument("ThompsonSampling: num_features must be >= 1");
  }
}

Eigen::VectorXd ThompsonSampling::evaluate(const gp::GpRegressor& gp, const Eigen::MatrixXd& query,
                                           const Eigen::VectorXd& mean, const Eigen::VectorXd& variance)
{
  checkSizes(query, mean, variance, "ThompsonSampling");
  return gp.samplePosterior(query, rng_, num_features_);
}

AcquisitionFunctionPtr makeAcquisition(const std::string& name, double kappa, unsigned int seed)
{
  if (name == "ucb")
  {
    return std::make_unique<UcbAcquisition>(kappa);
  }
  if (name == "ei")
  {
    return std::make_unique<ExpectedImprovement>();
  }
  if (name == "pi")
  {
    return std::make_unique<ProbabilityOfImprovement>();
  }
  if (name == "thompson")
  {
    return std::make_unique<ThompsonSampling>(seed);
  }
  throw std::invalid_argument("makeAcquisition: unknown acquisition '" + name + "' (ucb, ei, pi, thompson)");
}

}  // namespace acquisition
}  // namespace active_jammer_localization
