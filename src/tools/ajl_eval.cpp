// SPDX-License-Identifier: BSD-3-Clause
// ajl_eval: the headless evaluation of the BO loop (DESIGN.md "Evaluation tool contract"); runs without ROS.
#include <iostream>

#include "active_jammer_localization/cli/command_line.h"
#include "active_jammer_localization/evaluation/eval_command_line.h"

int main(int argc, char** argv)
{
  namespace ajl = active_jammer_localization;
  return ajl::evaluation::evalMain(ajl::cli::arguments(argc, argv), std::cout, std::cerr);
}
