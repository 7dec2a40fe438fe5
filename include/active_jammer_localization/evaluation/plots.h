// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PLOTS_H
#define ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PLOTS_H

#include <ostream>
#include <string>
#include <vector>

namespace active_jammer_localization
{
namespace evaluation
{
/** @brief Where a plot script was looked for: one of these, in order, or none at all. */
struct PlotSearch
{
  std::string explicit_script;    //!< --plot-script (empty = not given)
  std::string env_script;         //!< $AJL_PLOT_SCRIPT (empty = not set)
  std::string cmake_prefix_path;  //!< $CMAKE_PREFIX_PATH (catkin's devel / install prefixes, ':'-separated)
  std::string ros_package_path;   //!< $ROS_PACKAGE_PATH (package source directories, ':'-separated)
  std::string executable;         //!< this program, <prefix>/lib/active_jammer_localization/ajl_eval

  /** @brief This process's environment and executable (/proc/self/exe), with the given --plot-script. */
  static PlotSearch fromEnvironment(const std::string& explicit_script);
};

/**
 * @brief Paths plot_results.py may have, in search order: the explicit script alone if given, else the
 *        environment's alone if set, else `<p>/share/active_jammer_localization/scripts/plot_results.py` for every
 *        CMAKE_PREFIX_PATH entry p, the package's `scripts/plot_results.py` under every ROS_PACKAGE_PATH entry (the
 *        entry itself when it is the package, else `<entry>/active_jammer_localization`), and the share directory of
 *        the executable's own prefix. The build puts the script in the devel space's share directory, the install
 *        in the install space's.
 */
std::vector<std::string> plotScriptCandidates(const PlotSearch& search);

/** @brief The first candidate that is a regular file, or "" when none is. */
std::string findPlotScript(const PlotSearch& search);

/**
 * @brief Start argv[0] (looked up in PATH when it has no '/') with argv, stdout to /dev/null (stderr too when
 *        quiet), and wait for it. No shell: arguments are passed as they are.
 * @return its exit status; 128 + signal when a signal ended it; -1 when it could not be started
 */
int runProgram(const std::vector<std::string>& argv, bool quiet);

/**
 * @brief Make the figures of a result directory: python3 plot_results.py OUT. A missing script, python3 or
 *        matplotlib is a logged skip; a failing script a logged warning. Never throws for those.
 * @param[in] out_dir result directory (iterations.csv, ...)
 * @param[in] search where to look for the script
 * @param[in] log where the skip / warning / success line goes
 * @return true when the figures were written
 */
bool makePlots(const std::string& out_dir, const PlotSearch& search, std::ostream& log);

}  // namespace evaluation
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_EVALUATION_PLOTS_H
