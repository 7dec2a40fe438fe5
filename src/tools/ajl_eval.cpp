// SPDX-License-Identifier: BSD-3-Clause
// ajl_eval: the headless evaluation of the BO loop (DESIGN.md "Evaluation tool contract"); runs without ROS.
#include <iostream>
#include <string>
#include <vector>

#include "active_jammer_localization/localization/evaluation.h"

int main(int argc, char** argv)
{
  const std::vector<std::string> args(argv + 1, argv + argc);
  return active_jammer_localization::localization::evalMain(args, std::cout, std::cerr);
}
