// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/cli/command_line.h"

#include <cmath>
#include <exception>
#include <limits>
#include <utility>

namespace active_jammer_localization
{
namespace cli
{
namespace po = boost::program_options;

namespace
{
const char* const kStray = "cli-unexpected-argument";
constexpr unsigned kLineLength = 110;  // of the help's option table

// Everything Program_options' default style allows, except completing an abbreviated long option: a typo must be an
// error, not another flag.
constexpr int kStyle = po::command_line_style::default_style & ~po::command_line_style::allow_guessing;
}  // namespace

std::vector<std::string> arguments(int argc, const char* const* argv)
{
  return argc > 1 ? std::vector<std::string>(argv + 1, argv + argc) : std::vector<std::string>();
}

po::variables_map parse(const std::vector<std::string>& args, const po::options_description& options,
                        const po::positional_options_description* positional)
{
  po::options_description all;
  all.add(options);
  po::positional_options_description stray;
  if (positional == nullptr)
  {
    // Collect stray arguments under a hidden name, so the error can name the first one.
    all.add_options()(kStray, po::value<std::vector<std::string>>());
    stray.add(kStray, -1);
    positional = &stray;
  }
  po::variables_map vm;
  try
  {
    po::store(po::command_line_parser(args).options(all).positional(*positional).style(kStyle).run(), vm);
    if (vm.count(kStray))
      throw UsageError("unexpected argument '" + vm[kStray].as<std::vector<std::string>>().front() + "'");
    po::notify(vm);
  }
  catch (const po::error& e)
  {
    throw UsageError(e.what());
  }
  return vm;
}

CommandLine::CommandLine(std::string synopsis, std::string about)
  : synopsis_(std::move(synopsis)), about_(std::move(about))
{
  group("Options").add_options()("help,h", "print this help and exit");
}

po::options_description& CommandLine::group(const std::string& caption)
{
  groups_.emplace_back(caption, kLineLength, kLineLength / 2);
  return groups_.back();
}

CommandLine& CommandLine::positional(const std::string& name, const po::value_semantic* value)
{
  hidden_.add_options()(name.c_str(), value);
  positional_.add(name.c_str(), -1);
  has_positional_ = true;
  return *this;
}

std::string CommandLine::help() const
{
  std::ostringstream s;
  s << "usage: " << synopsis_ << "\n\n" << about_ << "\n";
  for (const po::options_description& g : groups_)
    s << "\n" << g;
  return s.str();
}

bool CommandLine::parse(const std::vector<std::string>& args, std::ostream& out, po::variables_map& vm) const
{
  po::options_description all;
  for (const po::options_description& g : groups_)
    all.add(g);
  all.add(hidden_);
  vm = cli::parse(args, all, has_positional_ ? &positional_ : nullptr);
  if (vm.count("help"))
  {
    out << help();
    return false;
  }
  return true;
}

int run(const std::string& tool, std::ostream& err, const std::function<int()>& body)
{
  try
  {
    return body();
  }
  catch (const UsageError& e)
  {
    err << tool << ": error: " << e.what() << "\n";
    return kExitUsage;
  }
  catch (const std::exception& e)
  {
    err << tool << ": error: " << e.what() << "\n";
    return kExitFailure;
  }
}

std::vector<std::string> splitList(const std::string& text, char separator)
{
  std::vector<std::string> out;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, separator))
    if (!item.empty())
      out.push_back(item);
  return out;
}

std::vector<std::string> splitLists(const std::vector<std::string>& values)
{
  std::vector<std::string> out;
  for (const std::string& v : values)
    for (const std::string& item : splitList(v))
      out.push_back(item);
  return out;
}

double parseNumber(const std::string& flag, const std::string& text)
{
  if (text == "inf" || text == "Inf" || text == "INF" || text == "+inf")
    return std::numeric_limits<double>::infinity();
  if (text == "-inf" || text == "-Inf" || text == "-INF")
    return -std::numeric_limits<double>::infinity();
  try
  {
    std::size_t used = 0;
    const double v = std::stod(text, &used);
    if (used == text.size() && !std::isnan(v))
      return v;
  }
  catch (const std::exception&)
  {
  }
  throw UsageError(flag + ": expected a number, got '" + text + "'");
}

std::vector<double> parseNumberList(const std::string& flag, const std::string& text)
{
  std::vector<double> out;
  for (const std::string& item : splitList(text))
    out.push_back(parseNumber(flag, item));
  if (out.empty())
    throw UsageError(flag + ": empty list");
  return out;
}

std::vector<int> parseIntList(const std::string& flag, const std::string& text)
{
  std::vector<int> out;
  for (const std::string& item : splitList(text))
  {
    try
    {
      std::size_t used = 0;
      const int v = std::stoi(item, &used);
      if (used == item.size())
      {
        out.push_back(v);
        continue;
      }
    }
    catch (const std::exception&)
    {
    }
    throw UsageError(flag + ": expected an integer, got '" + item + "'");
  }
  if (out.empty())
    throw UsageError(flag + ": empty list");
  return out;
}

std::function<void(const double&)> notNan(const std::string& flag)
{
  return [flag](const double& v) {
    if (std::isnan(v))
      throw UsageError(flag + ": expected a number, got 'nan'");
  };
}

std::function<void(const std::string&)> oneOf(const std::string& flag, const std::vector<std::string>& allowed)
{
  return [flag, allowed](const std::string& v) {
    for (const std::string& a : allowed)
      if (v == a)
        return;
    std::string known;
    for (const std::string& a : allowed)
      known += (known.empty() ? "" : ", ") + a;
    throw UsageError(flag + ": unknown '" + v + "' (known: " + known + ")");
  };
}

void validate(boost::any& target, const std::vector<std::string>& values, OnOff*, int)
{
  po::validators::check_first_occurrence(target);
  const std::string& s = po::validators::get_single_string(values);
  if (s == "on" || s == "true" || s == "yes" || s == "1")
    target = OnOff{true};
  else if (s == "off" || s == "false" || s == "no" || s == "0")
    target = OnOff{false};
  else
  {
    po::error_with_option_name e("the argument '%value%' for option '%canonical_option%' is invalid (expected on or "
                                 "off)");
    e.set_substitute("value", s);
    throw e;
  }
}

}  // namespace cli
}  // namespace active_jammer_localization
