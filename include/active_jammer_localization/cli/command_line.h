// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_CLI_COMMAND_LINE_H
#define ACTIVE_JAMMER_LOCALIZATION_CLI_COMMAND_LINE_H

#include <deque>
#include <functional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <boost/any.hpp>
#include <boost/program_options.hpp>

namespace active_jammer_localization
{
namespace cli
{
/** @brief Exit codes of every tool: success, a failure while running, a bad command line or bad input. */
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;
constexpr int kExitUsage = 2;

/** @brief A bad command line, or bad input named on it (exit code kExitUsage). what() names the flag or file. */
class UsageError : public std::runtime_error
{
public:
  explicit UsageError(const std::string& message) : std::runtime_error(message) {}
};

/** @brief argv[1..argc) as strings. */
std::vector<std::string> arguments(int argc, const char* const* argv);

/**
 * @brief Parse a command line (without the program name) against `options`: store, then notify (range checks).
 *
 * Long options must be spelled out (no prefix guessing), an unknown option is an error, and so is a stray
 * positional argument unless `positional` takes it.
 * @throw UsageError naming the flag (or the stray argument) on an unknown flag, a missing or malformed value, an
 *        option given twice, or a failed range check
 */
boost::program_options::variables_map parse(const std::vector<std::string>& args,
                                            const boost::program_options::options_description& options,
                                            const boost::program_options::positional_options_description* positional =
                                                nullptr);

/**
 * @brief A tool's command line: its options (with -h/--help), optional positional arguments and the help text that
 *        Program_options generates from them (flags, value names, defaults).
 *
 * Use: add options to options() (and further groups made by group()), then
 * `if (!cl.parse(args, std::cout, vm)) return 0;`.
 */
class CommandLine
{
public:
  /**
   * @param[in] synopsis usage line(s), printed after "usage: "
   * @param[in] about what the tool does, printed before the options
   */
  CommandLine(std::string synopsis, std::string about);

  /** @brief The main group ("Options", -h/--help first); add the tool's options here. */
  boost::program_options::options_description& options() { return groups_.front(); }
  /** @brief A further group of options, printed after the earlier ones under its caption. */
  boost::program_options::options_description& group(const std::string& caption);
  /** @brief Positional arguments go to the (hidden) option `name`, e.g. a vector of scenario directories. */
  CommandLine& positional(const std::string& name, const boost::program_options::value_semantic* value);

  /** @brief "usage: <synopsis>\n\n<about>\n\n<the option table>". */
  std::string help() const;

  /**
   * @brief Parse args (see cli::parse) into vm.
   * @return false when -h/--help was given: help() was written to `out` and the tool should exit 0
   * @throw UsageError as cli::parse
   */
  bool parse(const std::vector<std::string>& args, std::ostream& out,
             boost::program_options::variables_map& vm) const;

private:
  std::string synopsis_;
  std::string about_;
  std::deque<boost::program_options::options_description> groups_;  // stable references for options()/group()
  boost::program_options::options_description hidden_;
  boost::program_options::positional_options_description positional_;
  bool has_positional_ = false;
};

/**
 * @brief Run a tool's body and map what it throws to an exit code, with one line "<tool>: error: <what>" on err:
 *        UsageError -> kExitUsage (plus a hint to --help), any other std::exception -> kExitFailure.
 * @return the body's own exit code when it returns
 */
int run(const std::string& tool, std::ostream& err, const std::function<int()>& body);

/** @brief Items of a list, empty items dropped ("a,,b" -> a, b); comma-separated unless told otherwise. */
std::vector<std::string> splitList(const std::string& text, char separator = ',');
/** @brief Items of a repeated flag whose values are comma lists (`--scenario a,b --scenario c` -> a, b, c). */
std::vector<std::string> splitLists(const std::vector<std::string>& values);
/**
 * @brief A real number ("inf" and "-inf" allowed, NaN not).
 * @throw UsageError "<flag>: expected a number, got '<text>'"
 */
double parseNumber(const std::string& flag, const std::string& text);
/** @brief A comma list of parseNumber() values. @throw UsageError naming the flag on a bad item or an empty list */
std::vector<double> parseNumberList(const std::string& flag, const std::string& text);
/** @brief A comma list of integers. @throw UsageError naming the flag on a bad item or an empty list */
std::vector<int> parseIntList(const std::string& flag, const std::string& text);

/** @brief Text of a value as the range-check messages print it. */
template <typename T>
std::string valueText(const T& v)
{
  std::ostringstream s;
  s << v;
  return s.str();
}

/** @brief Notifier: the value must be >= lo (NaN fails). @throw UsageError "<flag> must be >= lo (got v)" */
template <typename T>
std::function<void(const T&)> atLeast(const std::string& flag, T lo)
{
  return [flag, lo](const T& v) {
    if (!(v >= lo))
      throw UsageError(flag + " must be >= " + valueText(lo) + " (got " + valueText(v) + ")");
  };
}

/** @brief Notifier: the value must lie in [lo, hi] (NaN fails). @throw UsageError naming the flag */
template <typename T>
std::function<void(const T&)> inRange(const std::string& flag, T lo, T hi)
{
  return [flag, lo, hi](const T& v) {
    if (!(v >= lo && v <= hi))
      throw UsageError(flag + " must be in [" + valueText(lo) + ", " + valueText(hi) + "] (got " + valueText(v) + ")");
  };
}

/** @brief Notifier: any number but NaN ("inf" passes). @throw UsageError naming the flag */
std::function<void(const double&)> notNan(const std::string& flag);

/** @brief Notifier: the value must be one of `allowed`. @throw UsageError "<flag>: unknown 'v' (known: a, b)" */
std::function<void(const std::string&)> oneOf(const std::string& flag, const std::vector<std::string>& allowed);

/** @brief A switch written as a value: on|off (also true|false, yes|no, 1|0). */
struct OnOff
{
  bool value = false;
};

/** @brief Program_options validator of OnOff (found by argument-dependent lookup). */
void validate(boost::any& target, const std::vector<std::string>& values, OnOff*, int);

}  // namespace cli
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_CLI_COMMAND_LINE_H
