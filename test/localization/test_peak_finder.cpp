// SPDX-License-Identifier: BSD-3-Clause
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "active_jammer_localization/localization/mean_argmax.h"
#include "active_jammer_localization/localization/peak_finder.h"
#include "open_field_fixtures.h"

using namespace active_jammer_localization;
using namespace active_jammer_localization::localization;
using namespace ajl_localization_test;

TEST(PeakFinder, ProminenceAndBasinsOnAHandMadeProfile)
{
  // One row of 9 cells: peaks 10 (global), 6 (saddle 2), 5 (saddle 1) and a 0.5 dB bump 4.5 next to the 5.
  const OpenGrid w(9, 1);
  Eigen::VectorXd mean(9);
  mean << 0.0, 6.0, 2.0, 10.0, 1.0, 5.0, 4.0, 4.5, 0.0;
  const PeakFinder finder(w.F, w.g, PeakParams(), kFloor);
  const PeakFinder::Peaks p = finder.peaks(mean);
  ASSERT_EQ(p.peak, (std::vector<int>{3, 1, 5}));
  EXPECT_DOUBLE_EQ(p.prominence_db[0], 10.0);  // over the lowest cell
  EXPECT_DOUBLE_EQ(p.prominence_db[1], 4.0);   // 6 over the saddle 2
  EXPECT_DOUBLE_EQ(p.prominence_db[2], 4.0);   // 5 over the saddle 1
  EXPECT_DOUBLE_EQ(p.saddle_dbm[2], 1.0);
  // The bump (prominence 0.5 < 3 dB) is part of the 5's basin; cells below a saddle join the higher peak.
  EXPECT_EQ(p.basin, (std::vector<int>{0, 1, 0, 0, 0, 2, 2, 2, 0}));

  PeakParams strict;
  strict.peak_prominence_db = 4.5;  // now only the global maximum is a candidate
  const PeakFinder::Peaks q = PeakFinder(w.F, w.g, strict, kFloor).peaks(mean);
  EXPECT_EQ(q.peak, (std::vector<int>{3}));
  EXPECT_EQ(q.basin, std::vector<int>(9, 0));
}

TEST(PeakFinder, TheFirstPeakIsMeanArgmaxAndNonFiniteCellsHaveNoBasin)
{
  const OpenGrid w(6, 1);
  Eigen::VectorXd mean(6);
  mean << -80.0, -50.0, std::numeric_limits<double>::quiet_NaN(), -51.0, -50.0, -90.0;
  const PeakFinder::Peaks p = PeakFinder(w.F, w.g, PeakParams(), kFloor).peaks(mean);
  ASSERT_FALSE(p.peak.empty());
  EXPECT_EQ(p.peak[0], meanArgmax(mean));  // first on ties
  EXPECT_EQ(p.basin[2], -1);
  EXPECT_TRUE(PeakFinder(w.F, w.g, PeakParams(), kFloor).peaks(Eigen::VectorXd()).peak.empty());
}

TEST(PeakFinder, TwoSourcesGiveTwoEstimates)
{
  const OpenGrid w(60, 30);  // 120 m x 60 m
  const Eigen::VectorXd f = field(w, {{21.0, 31.0, -10.0}, {101.0, 31.0, -12.0}});
  const int a = w.at(21.0, 31.0), b = w.at(101.0, 31.0);
  const std::vector<PeakReading> readings = readingsOf(w, f, 97, {a, b});
  const PeakFinder finder(w.F, w.g, PeakParams(), kFloor);
  const std::vector<JammerEstimate> e = finder.find(f, uniformVariance(w, 1.0), readings, 2.0);
  ASSERT_EQ(e.size(), 2u);
  // Strongest first: the first estimate is the best reading and the mean's argmax.
  EXPECT_EQ(w.F.indexOf(e[0].boe.cell), a);
  EXPECT_EQ(w.F.indexOf(e[0].sme.cell), meanArgmax(f));
  EXPECT_EQ(meanArgmax(f), a);
  EXPECT_DOUBLE_EQ(e[0].peak_dbm, f[a]);
  EXPECT_EQ(w.F.indexOf(e[1].boe.cell), b);
  EXPECT_EQ(w.F.indexOf(e[1].sme.cell), b);
  EXPECT_GT(e[1].prominence_db, 20.0);
  for (const JammerEstimate& j : e)
  {
    EXPECT_GT(j.confidence, 0.99);
    EXPECT_TRUE(std::isfinite(j.region_radius_m));
  }
  // Without variance: the same estimates, no region and no confidence.
  const std::vector<JammerEstimate> nv = finder.find(f, Eigen::VectorXd(), readings, 2.0);
  ASSERT_EQ(nv.size(), 2u);
  EXPECT_EQ(nv[1].boe.cell, e[1].boe.cell);
  EXPECT_TRUE(std::isnan(nv[1].confidence));
  EXPECT_TRUE(std::isnan(nv[0].region_radius_m));
  // max_jammers caps the list.
  PeakParams one;
  one.max_jammers = 1;
  EXPECT_EQ(PeakFinder(w.F, w.g, one, kFloor).find(f, uniformVariance(w, 1.0), readings, 2.0).size(), 1u);
}

TEST(PeakFinder, ABestReadingOutsideTheArgmaxBasinKeepsBothJammers)
{
  // The model smooths source a's peak below source b's although a's reading is the best one: the first estimate
  // pairs that reading with its own basin's peak, and b (the mean's argmax) is the second, not hidden behind it.
  const OpenGrid w(60, 30);
  const Eigen::VectorXd f = field(w, {{21.0, 31.0, -10.0}, {101.0, 31.0, -12.0}});
  const int a = w.at(21.0, 31.0), b = w.at(101.0, 31.0);
  Eigen::VectorXd mean = f;
  mean[a] = f[b] - 1.0;  // still a's basin peak: its neighbours are lower
  ASSERT_EQ(meanArgmax(mean), b);
  const std::vector<PeakReading> readings = readingsOf(w, f, 97, {a, b});
  const PeakFinder finder(w.F, w.g, PeakParams(), kFloor);
  const std::vector<JammerEstimate> e = finder.find(mean, uniformVariance(w, 1.0), readings, 2.0);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(w.F.indexOf(e[0].boe.cell), a);
  EXPECT_EQ(w.F.indexOf(e[0].sme.cell), a);
  EXPECT_DOUBLE_EQ(e[0].peak_dbm, f[a]);
  EXPECT_EQ(w.F.indexOf(e[1].boe.cell), b);
  EXPECT_EQ(w.F.indexOf(e[1].sme.cell), b);
  // Each region is its own basin's: neither reaches the other source 80 m away.
  EXPECT_LT(e[0].region_radius_m, 40.0);
  EXPECT_LT(e[1].region_radius_m, 40.0);
}

TEST(PeakFinder, AMultipathLobeOfOneSourceIsNotASecondJammer)
{
  // One source and a lobe 30 m away: a local bump 10 dB above the source's free-space field there, with a dip
  // between (a reflection off a facade), i.e. a prominent peak of the mean with a reading at its top.
  const OpenGrid w(60, 30);
  Eigen::VectorXd f = field(w, {{21.0, 31.0, -10.0}});
  const double lx = 51.0, ly = 31.0;
  for (Eigen::Index k = 0; k < f.size(); ++k)
  {
    const double d = std::hypot(w.x(static_cast<int>(k)) - lx, w.y(static_cast<int>(k)) - ly);
    f[k] += 10.0 * std::exp(-d * d / 18.0) - 6.0 * std::exp(-(d - 8.0) * (d - 8.0) / 8.0);
  }
  const int src = w.at(21.0, 31.0), lobe = w.at(lx, ly);
  const std::vector<PeakReading> readings = readingsOf(w, f, 97, {src, lobe});
  const PeakFinder finder(w.F, w.g, PeakParams(), kFloor);
  const PeakFinder::Peaks p = finder.peaks(f);
  ASSERT_GE(p.peak.size(), 2u);  // the lobe is a prominent peak of the mean ...
  EXPECT_NE(std::find(p.peak.begin(), p.peak.end(), lobe), p.peak.end());
  const std::vector<JammerEstimate> e = finder.find(f, uniformVariance(w, 1.0), readings, 2.0);
  ASSERT_EQ(e.size(), 1u);  // ... but the source's free-space envelope explains it
  EXPECT_EQ(w.F.indexOf(e[0].boe.cell), src);

  // A second (weaker) source there, 22.5 dB above the first one's envelope (-10 - 20 log10(30 / 2) dBm), is reported.
  const Eigen::VectorXd g = field(w, {{21.0, 31.0, -10.0}, {lx, ly, -11.0}});
  const std::vector<JammerEstimate> two =
      finder.find(g, uniformVariance(w, 1.0), readingsOf(w, g, 97, {src, lobe}), 2.0);
  ASSERT_EQ(two.size(), 2u);
  EXPECT_EQ(w.F.indexOf(two[1].boe.cell), lobe);
  // With no lobe margin the lobe of the first field counts as a jammer: the margin is what rejects it.
  PeakParams loose;
  loose.lobe_margin_db = 0.0;
  EXPECT_EQ(PeakFinder(w.F, w.g, loose, kFloor).find(f, uniformVariance(w, 1.0), readings, 2.0).size(), 2u);
}

TEST(PeakFinder, EveryReadingAtTheFloorGivesNoEstimate)
{
  const OpenGrid w(30, 20);
  Eigen::VectorXd mean = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(w.F.size()), kFloor);
  std::vector<PeakReading> readings;
  for (int k = 0; k < static_cast<int>(w.F.size()); k += 7)
  {
    // Floor readings with noise up to +4 dB, and a mean with bumps of the same size.
    const double noise = 4.0 * std::sin(0.7 * k);
    readings.push_back(PeakReading{w.F.cell(static_cast<std::size_t>(k)), kFloor + noise});
    mean[k] += std::max(noise, 0.0);
  }
  EXPECT_TRUE(PeakFinder(w.F, w.g, PeakParams(), kFloor).find(mean, uniformVariance(w, 1.0), readings, 2.0).empty());
  // Without a floor there is no such test: the best reading is an estimate.
  EXPECT_FALSE(
      PeakFinder(w.F, w.g, PeakParams(), std::nullopt).find(mean, uniformVariance(w, 1.0), readings, 2.0).empty());
  // No reading, or no mean: nothing.
  EXPECT_TRUE(PeakFinder(w.F, w.g, PeakParams(), kFloor).find(mean, Eigen::VectorXd(), {}, 2.0).empty());
  EXPECT_TRUE(
      PeakFinder(w.F, w.g, PeakParams(), kFloor).find(Eigen::VectorXd(), Eigen::VectorXd(), readings, 2.0).empty());
}

TEST(PeakFinder, TheTestLevelIsTheFloorTestOrTheStrongestLobeTest)
{
  const OpenGrid w(60, 1);
  const PeakFinder peaks(w.F, w.g, PeakParams(), kFloor);
  EXPECT_DOUBLE_EQ(peaks.testLevel({}, 30.0, 1.0), kFloor + PeakParams().peak_floor_margin_db);
  JammerEstimate near, far;
  near.boe.x = 10.0;
  far.boe.x = 100.0;
  near.boe.y = far.boe.y = 1.0;
  near.peak_dbm = far.peak_dbm = -10.0;
  // Next to near its lobe test rules; far from both the floor test does.
  EXPECT_DOUBLE_EQ(peaks.testLevel({&near, &far}, 14.0, 1.0), peaks.lobeLevel(near, 14.0, 1.0));
  EXPECT_DOUBLE_EQ(peaks.testLevel({&far, &near}, 96.0, 1.0), peaks.lobeLevel(far, 96.0, 1.0));
  JammerEstimate weak = near;
  weak.peak_dbm = kFloor;
  EXPECT_DOUBLE_EQ(peaks.testLevel({&weak}, 110.0, 1.0), peaks.floorLevel());
  // Without a floor only the lobe tests count.
  EXPECT_EQ(PeakFinder(w.F, w.g, PeakParams(), std::nullopt).testLevel({}, 0.0, 0.0),
            -std::numeric_limits<double>::infinity());
}

TEST(PeakFinder, RegionOfABasinAndOfAllOfF)
{
  const OpenGrid w(5, 1);
  Eigen::VectorXd mean(5), var(5);
  mean << 0.0, 10.0, 0.0, 8.0, 0.0;
  var << 1.0, 1.0, 1.0, 4.0, 1.0;
  // Global: LCB max = 10 - 2 = 8; UCB >= 8: cell 1 (12) and cell 3 (12).
  const CredibleRegion all = credibleRegion(w.F, w.g, mean, var, 2.0, w.x(1), w.y(1));
  EXPECT_EQ(all.cells, (std::vector<int>{1, 3}));
  EXPECT_DOUBLE_EQ(all.radius_m, 4.0);
  EXPECT_DOUBLE_EQ(all.max_sigma_db, 2.0);
  // Basin 1 = cells 3, 4: LCB max = 8 - 4 = 4; UCB >= 4: cell 3 only.
  const std::vector<int> basin{0, 0, 0, 1, 1};
  const CredibleRegion one = credibleRegion(w.F, w.g, mean, var, 2.0, w.x(3), w.y(3), &basin, 1);
  EXPECT_EQ(one.cells, (std::vector<int>{3}));
  EXPECT_DOUBLE_EQ(one.radius_m, 0.0);
  EXPECT_TRUE(std::isnan(credibleRegion(w.F, w.g, mean, Eigen::VectorXd(), 2.0, 0.0, 0.0).radius_m));
}

TEST(PeakFinder, ValidationNamesTheField)
{
  const OpenGrid w(3, 1);
  PeakParams p;
  p.max_jammers = 0;
  EXPECT_THROW(PeakFinder(w.F, w.g, p, kFloor), std::invalid_argument);
  p = PeakParams();
  p.lobe_ref_distance_m = 0.0;
  try
  {
    PeakFinder::validate(p);
    ADD_FAILURE() << "no error";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("lobe_ref_distance_m"), std::string::npos) << e.what();
  }
  p = PeakParams();
  p.peak_prominence_db = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(PeakFinder::validate(p), std::invalid_argument);
}
