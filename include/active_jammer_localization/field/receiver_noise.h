// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_FIELD_RECEIVER_NOISE_H
#define ACTIVE_JAMMER_LOCALIZATION_FIELD_RECEIVER_NOISE_H

#include <random>
#include <string>

namespace active_jammer_localization
{
namespace field
{
/** @brief The receiver noise of simulated readings. */
enum class NoiseModel
{
  kIid,  //!< N(0, sigma^2) per reading, independent (the paper)
  kAr1,  //!< a constant receiver offset per trial plus AR(1) noise along the reading sequence
};

/** @brief "iid" or "ar1". @throw std::invalid_argument naming the value */
NoiseModel noiseModelFromString(const std::string& name);
const char* noiseModelName(NoiseModel model);

/** @brief Settings of ReceiverNoise. Defaults in brackets. */
struct ReceiverNoiseParams
{
  NoiseModel model = NoiseModel::kIid;
  double sigma_db = 4.0;   //!< marginal standard deviation of the AR(1) noise [dB] [4]
  double rho = 0.9;        //!< correlation of consecutive readings' noise [0.9]
  double offset_sd_db = 3.0;  //!< standard deviation of the per-trial receiver offset [dB] [3]
  /** @brief Fraction of readings replaced by an outlier (half +60 dB spikes on the true reading, half -200 dBm),
   *         in both models [0]. */
  double outlier_rate = 0.0;
};

/**
 * @brief Heavier, correlated receiver noise for the evaluation: a streaming receiver's errors are not independent
 *        from reading to reading (AGC and C/N0 estimates are filtered), and an uncalibrated receiver has an offset.
 *
 * kAr1: e_t = rho e_{t-1} + sqrt(1 - rho^2) sigma eps_t (stationary, marginal sd sigma, e_0 ~ N(0, sigma^2)), plus an
 * offset o ~ N(0, offset_sd^2) drawn once; next() returns o + e_t. kIid: sigma eps_t (callers keep the paper's iid
 * draw in the reading simulator; this model is for the outliers only then). Outliers come from a second generator,
 * so the noise sequence is the same with and without them. Same seeds, same sequence.
 */
class ReceiverNoise
{
public:
  /** @throw std::invalid_argument on sigma < 0, |rho| >= 1, offset_sd < 0, outlier_rate outside [0, 1] */
  ReceiverNoise(const ReceiverNoiseParams& params, std::mt19937 noise_rng, std::mt19937 outlier_rng);

  /** @brief Noise of the next reading [dB]. */
  double next();
  /** @brief The next reading given its noise-free value max(f, floor) [dBm]: outlier(expected_dbm + next()). */
  double read(double expected_dbm);
  /** @brief y, or (with probability outlier_rate) an outlier: y + 60 dB or -200 dBm, half each [dBm]. */
  double outlier(double y);

  const ReceiverNoiseParams& params() const { return params_; }
  double offset() const { return offset_; }  //!< the trial's receiver offset [dB]
  long outliers() const { return outliers_; }  //!< outliers drawn so far

private:
  ReceiverNoiseParams params_;
  std::mt19937 rng_, outlier_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  double state_ = 0.0;
  bool started_ = false;
  double offset_ = 0.0;
  long outliers_ = 0;
};

}  // namespace field
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_FIELD_RECEIVER_NOISE_H
