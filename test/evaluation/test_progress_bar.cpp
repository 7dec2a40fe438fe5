// SPDX-License-Identifier: BSD-3-Clause
#include <limits>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "active_jammer_localization/evaluation/progress_bar.h"

using namespace active_jammer_localization::evaluation;

TEST(ProgressBar, DurationText)
{
  EXPECT_EQ(formatDuration(0.4), "0m00s");
  EXPECT_EQ(formatDuration(725.0), "12m05s");
  EXPECT_EQ(formatDuration(3720.0), "1h02m");
  EXPECT_EQ(formatDuration(-1.0), "--");
  EXPECT_EQ(formatDuration(std::numeric_limits<double>::quiet_NaN()), "--");
}

TEST(ProgressBar, LinesOffATerminalAndTheLastTaskAlwaysPrints)
{
  std::ostringstream log;
  ProgressBar bar(log, 4, true, false);
  bar.advance();  // the first one prints at once
  bar.advance();  // within 10 s of it: silent
  bar.advance();
  bar.advance();  // the last one
  EXPECT_EQ(bar.done(), 4u);
  const std::string text = log.str();
  EXPECT_EQ(text.find('\r'), std::string::npos);
  EXPECT_NE(text.find("] 1/4 trials"), std::string::npos) << text;
  EXPECT_EQ(text.find("] 2/4 trials"), std::string::npos) << text;
  EXPECT_NE(text.find("[" + std::string(30, '=') + "] 4/4 trials"), std::string::npos) << text;
  EXPECT_EQ(text.back(), '\n');
}

TEST(ProgressBar, ATerminalRewritesOneLineAndDisabledIsSilent)
{
  std::ostringstream tty;
  ProgressBar bar(tty, 2, true, true);
  bar.advance();
  EXPECT_EQ(tty.str().front(), '\r');
  EXPECT_NE(tty.str().back(), '\n');
  std::ostringstream quiet;
  ProgressBar off(quiet, 2, false, false);
  off.advance();
  off.advance();
  EXPECT_EQ(off.done(), 2u);
  EXPECT_TRUE(quiet.str().empty());
}
