// SPDX-License-Identifier: BSD-3-Clause
// ImprovementAcquisition's incumbent and spread, seen through a subclass whose value is the improvement itself.
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/expected_improvement.h"
#include "active_jammer_localization/acquisition/probability_of_improvement.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

namespace
{
/** value = d + 1000 sigma: both inputs of value() visible in one number. */
class RawImprovement : public acquisition::ImprovementAcquisition
{
public:
  explicit RawImprovement(double xi) : ImprovementAcquisition(xi, "RawImprovement") {}
  std::string name() const override { return "raw"; }

protected:
  double value(double d, double sigma) const override { return d + 1000.0 * sigma; }
};
}  // namespace

TEST(ImprovementAcquisition, IncumbentIsTheBestReadingPlusXi)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean(3), var(3);
  mean << -50.0, -60.0, -70.0;
  var << 0.0, 4.0, -1e-9;  // a tiny negative variance counts as 0
  RawImprovement a(1.5);
  EXPECT_EQ(a.xi(), 1.5);
  const Eigen::VectorXd v = a.evaluate(model, Q.topRows(3), mean, var);
  const double y_star = model.bestObserved() + 1.5;
  EXPECT_DOUBLE_EQ(v(0), -50.0 - y_star);
  EXPECT_DOUBLE_EQ(v(1), -60.0 - y_star + 2000.0);
  EXPECT_DOUBLE_EQ(v(2), -70.0 - y_star);
}

TEST(ImprovementAcquisition, WithoutReadingsTheIncumbentIsTheLargestMean)
{
  Eigen::MatrixXd Q;
  fittedGp(Q);
  const gp::GpRegressor empty;
  Eigen::VectorXd mean(2), var(2);
  mean << -70.0, -60.0;
  var << 0.0, 0.0;
  const Eigen::VectorXd v = RawImprovement(5.0).evaluate(empty, Q.topRows(2), mean, var);  // xi needs readings
  EXPECT_DOUBLE_EQ(v(0), -10.0);
  EXPECT_DOUBLE_EQ(v(1), 0.0);
}

TEST(ImprovementAcquisition, RejectsANonFiniteXiAndMismatchedSizes)
{
  EXPECT_THROW(RawImprovement{std::numeric_limits<double>::quiet_NaN()}, std::invalid_argument);
  EXPECT_THROW(acquisition::ExpectedImprovement{std::numeric_limits<double>::infinity()}, std::invalid_argument);
  EXPECT_THROW(acquisition::ProbabilityOfImprovement{std::numeric_limits<double>::quiet_NaN()},
               std::invalid_argument);
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  EXPECT_THROW(RawImprovement(0.0).evaluate(model, Q, Eigen::VectorXd::Zero(3), Eigen::VectorXd::Zero(3)),
               std::invalid_argument);
}
