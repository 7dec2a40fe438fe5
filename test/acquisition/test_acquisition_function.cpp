// SPDX-License-Identifier: BSD-3-Clause
// The AcquisitionFunction base: the predicting overload and the size check every acquisition runs.
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "acquisition_test_utils.h"
#include "active_jammer_localization/acquisition/make_acquisition.h"

using namespace active_jammer_localization;
using ajl_acquisition_test::fittedGp;

TEST(AcquisitionFunction, ThePredictingOverloadUsesThePosteriorOverTheQuery)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  for (const char* name : {"ucb", "ei", "pi"})
  {
    const acquisition::AcquisitionFunctionPtr a = acquisition::makeAcquisition(name);
    EXPECT_EQ(a->evaluate(model, Q), a->evaluate(model, Q, mean, var)) << name;
  }
}

TEST(AcquisitionFunction, SizeMismatchNamesTheAcquisition)
{
  Eigen::MatrixXd Q;
  const gp::GpRegressor model = fittedGp(Q);
  Eigen::VectorXd mean, var;
  model.predict(Q, mean, var);
  for (const char* name : {"ucb", "ei", "pi", "thompson"})
  {
    const acquisition::AcquisitionFunctionPtr a = acquisition::makeAcquisition(name);
    try
    {
      a->evaluate(model, Q, mean, var.head(5));
      FAIL() << name << " accepted a short variance";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(std::string("'") + name + "'"), std::string::npos) << e.what();
    }
  }
}
