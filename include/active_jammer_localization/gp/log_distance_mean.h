// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_GP_LOG_DISTANCE_MEAN_H
#define ACTIVE_JAMMER_LOCALIZATION_GP_LOG_DISTANCE_MEAN_H

#include "active_jammer_localization/gp/mean_function.h"

namespace active_jammer_localization
{
namespace gp
{
/** @brief Settings of LogDistanceMean. */
struct LogDistanceMeanParams
{
  double length_scale_m = 1.0;  //!< L: metres per normalised feature unit (WorldModel::featureLengthScale())
  double d0_m = 1.0;            //!< distance floor [m] of the log term
  double gamma_min = 1.0;       //!< path-loss exponent bounds
  double gamma_max = 6.0;
  double gamma_init = 2.5;
  double p0_margin_db = 80.0;   //!< P0 box: [max(y) - 10, max(y) + p0_margin_db] [dBm]
  double best_reading_fraction = 0.5;  //!< share of restarts whose theta comes from the best readings
  int best_readings = 5;               //!< theta starts drawn near the best this-many readings
};

/**
 * @brief Physics mean: m(x) = P0 - 10 gamma log10(max(L |p - theta|, d0)) [dBm], p = (px, py) = columns 0, 1.
 *
 * theta is the source position in normalised feature coordinates (px, py); L = feature length scale [m]
 * converts normalised distances to metres, so P0 is the power at 1 m [dBm] and d0 is in metres.
 * Parameters (natural units): [theta_x, theta_y, P0 [dBm], gamma [-]]. value() returns the mean in
 * standardised units, (m(x) - offset) / scale.
 *
 * adaptToData() sets theta's box to the candidate points' (or data's) bounding box and P0's box
 * around the readings; startPoints() draws theta from the best readings and from the candidate points
 * (e.g. the cells of F) and sets P0, gamma by least squares for that theta.
 */
class LogDistanceMean : public MeanFunction
{
public:
  using Params = LogDistanceMeanParams;

  explicit LogDistanceMean(const Params& params = Params());

  std::unique_ptr<MeanFunction> clone() const override { return std::make_unique<LogDistanceMean>(*this); }
  std::string name() const override { return "log_distance"; }
  int numParams() const override { return 4; }
  Eigen::VectorXd params() const override;
  void setParams(const Eigen::VectorXd& params) override;
  Eigen::VectorXd lowerBounds() const override { return lower_; }
  Eigen::VectorXd upperBounds() const override { return upper_; }
  std::vector<std::string> paramNames() const override { return {"theta_x", "theta_y", "p0_dbm", "gamma"}; }
  Eigen::VectorXd value(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;
  Eigen::MatrixXd gradient(const Eigen::MatrixXd& X, const TargetScaling& scaling) const override;
  void adaptToData(const Eigen::MatrixXd& X, const Eigen::VectorXd& y) override;
  std::vector<Eigen::VectorXd> startPoints(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, int count,
                                           std::mt19937& rng) const override;

  /** @brief Candidate source positions (rows = normalised px, py; extra columns ignored), e.g. gpFeatures(). */
  void setCandidatePoints(const Eigen::MatrixXd& candidates);

  /** @brief Raw physics mean [dBm] at every row. */
  Eigen::VectorXd rawValue(const Eigen::MatrixXd& X) const;

  /** @brief Source position in normalised coordinates (px, py); metres = grid origin + L * theta. */
  Eigen::Vector2d theta() const { return theta_; }

  /** @brief Least-squares (P0, gamma) for a fixed theta, gamma clamped to its bounds. */
  Eigen::Vector2d fitAmplitude(const Eigen::MatrixXd& X, const Eigen::VectorXd& y, const Eigen::Vector2d& theta) const;

private:
  Params params_;
  Eigen::Vector2d theta_{0.5, 0.5};
  double p0_ = -30.0;
  double gamma_ = 2.5;
  Eigen::VectorXd lower_, upper_;
  Eigen::MatrixXd candidates_;  //!< n x 2
  bool initialized_ = false;    //!< params set from data at least once
};

}  // namespace gp
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_GP_LOG_DISTANCE_MEAN_H
