// SPDX-License-Identifier: BSD-3-Clause
#include <cmath>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/field/receiver_noise.h"

using namespace active_jammer_localization::field;

namespace
{
std::vector<double> draw(const ReceiverNoiseParams& p, unsigned seed, int n)
{
  ReceiverNoise noise(p, std::mt19937(seed), std::mt19937(seed + 1));
  std::vector<double> v;
  for (int i = 0; i < n; ++i)
    v.push_back(noise.next() - noise.offset());
  return v;
}
}  // namespace

TEST(ReceiverNoise, Ar1HasTheAskedSigmaAndCorrelationAndAnOffsetPerTrial)
{
  ReceiverNoiseParams p;
  p.model = NoiseModel::kAr1;
  const int n = 200000;
  const std::vector<double> e = draw(p, 3, n);
  double m = 0, v = 0, c = 0;
  for (int i = 0; i < n; ++i)
    m += e[i] / n;
  for (int i = 0; i < n; ++i)
    v += (e[i] - m) * (e[i] - m) / n;
  for (int i = 1; i < n; ++i)
    c += (e[i] - m) * (e[i - 1] - m) / (n - 1);
  EXPECT_NEAR(std::sqrt(v), 4.0, 0.1);
  EXPECT_NEAR(c / v, 0.9, 0.01);
  // The offset differs between trials (seeds), with sd 3 dB over many trials.
  double s2 = 0;
  for (unsigned t = 0; t < 2000; ++t)
  {
    const ReceiverNoise r(p, std::mt19937(t), std::mt19937(t + 7));
    s2 += r.offset() * r.offset() / 2000;
  }
  EXPECT_NEAR(std::sqrt(s2), 3.0, 0.15);
  // Same seeds, same sequence.
  EXPECT_EQ(draw(p, 11, 50), draw(p, 11, 50));
  EXPECT_NE(draw(p, 11, 50), draw(p, 12, 50));
}

TEST(ReceiverNoise, OutliersComeFromTheirOwnStream)
{
  ReceiverNoiseParams p;
  p.model = NoiseModel::kAr1;
  ReceiverNoiseParams q = p;
  q.outlier_rate = 0.1;
  ReceiverNoise clean(p, std::mt19937(5), std::mt19937(6)), dirty(q, std::mt19937(5), std::mt19937(6));
  int spikes = 0, lows = 0;
  for (int i = 0; i < 20000; ++i)
  {
    const double a = clean.read(-80.0), b = dirty.read(-80.0);
    if (b == -200.0)
      ++lows;
    else if (b != a)
    {
      EXPECT_NEAR(b - a, 60.0, 1e-9);
      ++spikes;
    }
  }
  EXPECT_EQ(spikes + lows, dirty.outliers());
  EXPECT_NEAR(spikes, 1000, 120);
  EXPECT_NEAR(lows, 1000, 120);
  EXPECT_EQ(clean.outliers(), 0);
  EXPECT_THROW(noiseModelFromString("pink"), std::invalid_argument);
  EXPECT_EQ(noiseModelFromString("ar1"), NoiseModel::kAr1);
  q.rho = 1.0;
  EXPECT_THROW(ReceiverNoise(q, std::mt19937(1), std::mt19937(2)), std::invalid_argument);
}
