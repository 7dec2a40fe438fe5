// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/evaluation/plots.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "active_jammer_localization/cli/command_line.h"

extern char** environ;

namespace active_jammer_localization
{
namespace evaluation
{
namespace fs = std::filesystem;

namespace
{
const char* const kPackage = "active_jammer_localization";
const char* const kScript = "plot_results.py";

std::string shareScript(const fs::path& prefix)
{
  return (prefix / "share" / kPackage / "scripts" / kScript).string();
}

/** True when dir/package.xml declares this package. */
bool isThisPackage(const fs::path& dir)
{
  std::ifstream in(dir / "package.xml");
  std::stringstream s;
  s << in.rdbuf();
  return s.str().find(std::string("<name>") + kPackage + "</name>") != std::string::npos;
}

std::string getenvOrEmpty(const char* name)
{
  const char* v = std::getenv(name);
  return v ? v : "";
}
}  // namespace

PlotSearch PlotSearch::fromEnvironment(const std::string& explicit_script)
{
  PlotSearch s;
  s.explicit_script = explicit_script;
  s.env_script = getenvOrEmpty("AJL_PLOT_SCRIPT");
  s.cmake_prefix_path = getenvOrEmpty("CMAKE_PREFIX_PATH");
  s.ros_package_path = getenvOrEmpty("ROS_PACKAGE_PATH");
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    s.executable = exe.string();
  return s;
}

std::vector<std::string> plotScriptCandidates(const PlotSearch& search)
{
  if (!search.explicit_script.empty())
    return {search.explicit_script};
  if (!search.env_script.empty())
    return {search.env_script};
  std::vector<std::string> out;
  for (const std::string& prefix : cli::splitList(search.cmake_prefix_path, ':'))
    out.push_back(shareScript(prefix));
  for (const std::string& entry : cli::splitList(search.ros_package_path, ':'))
  {
    const fs::path dir = isThisPackage(entry) ? fs::path(entry) : fs::path(entry) / kPackage;
    out.push_back((dir / "scripts" / kScript).string());
  }
  if (!search.executable.empty())  // <prefix>/lib/<package>/<exe>
    out.push_back(shareScript(fs::path(search.executable).parent_path().parent_path().parent_path()));
  return out;
}

std::string findPlotScript(const PlotSearch& search)
{
  for (const std::string& c : plotScriptCandidates(search))
  {
    std::error_code ec;
    if (fs::is_regular_file(c, ec))
      return c;
  }
  return "";
}

int runProgram(const std::vector<std::string>& argv, bool quiet)
{
  if (argv.empty())
    return -1;
  std::vector<char*> args;
  for (const std::string& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  if (quiet)
    posix_spawn_file_actions_addopen(&actions, STDERR_FILENO, "/dev/null", O_WRONLY, 0);
  pid_t pid = 0;
  const int rc = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0)
    return -1;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR)
      return -1;
  if (WIFEXITED(status))
    return WEXITSTATUS(status);
  if (WIFSIGNALED(status))
    return 128 + WTERMSIG(status);
  return -1;
}

bool makePlots(const std::string& out_dir, const PlotSearch& search, std::ostream& log)
{
  const std::string script = findPlotScript(search);
  if (script.empty())
  {
    log << "ajl_eval: plots skipped (no " << kScript << " found: give --plot-script or source the workspace's "
        << "setup.bash)\n";
    return false;
  }
  // Debian's interpreter first: a pyenv/virtualenv python3 earlier on PATH rarely has matplotlib.
  std::error_code ec;
  const std::string python = fs::exists("/usr/bin/python3", ec) ? "/usr/bin/python3" : "python3";
  const int probe = runProgram({python, "-c", "import matplotlib"}, true);
  if (probe == -1 || probe == 127)
  {
    log << "ajl_eval: plots skipped (" << python << " not found)\n";
    return false;
  }
  if (probe != 0)
  {
    log << "ajl_eval: plots skipped (" << python << " has no matplotlib)\n";
    return false;
  }
  const int rc = runProgram({python, script, out_dir}, false);
  if (rc != 0)
  {
    log << "ajl_eval: warning: plot script failed (exit " << rc << "): " << python << " " << script << " " << out_dir
        << "\n";
    return false;
  }
  log << "ajl_eval: figures written to " << out_dir << "\n";
  return true;
}

}  // namespace evaluation
}  // namespace active_jammer_localization
