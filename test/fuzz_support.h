// SPDX-License-Identifier: BSD-3-Clause
// Seeded mutation fuzzing for the loaders' gtests (docs/RELIABILITY.md): a mutator of seed files, a driver that runs a
// bounded number of cases (AJL_FUZZ_CASES) and a classifier of each case's outcome (a valid result or a clean error
// of the loader's documented type naming the file; anything else is a fault, reported with seed and case index).
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_FUZZ_SUPPORT_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_FUZZ_SUPPORT_H

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <regex>
#include <string>
#include <typeinfo>
#include <vector>

#include <gtest/gtest.h>

namespace ajl_fuzz
{
/** @brief splitmix64: a small, fully specified generator, so a (seed, case) pair gives the same input everywhere. */
class Rng
{
public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next()
  {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  /** @brief Uniform in [0, n) (n > 0). */
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
  bool chance(unsigned percent) { return below(100) < percent; }
  /** @brief Uniform in [0, 1). */
  double unit() { return static_cast<double>(next() >> 11) * (1.0 / 9007199254740992.0); }

private:
  std::uint64_t state_;
};

inline std::size_t envSize(const char* name, std::size_t fallback)
{
  const char* v = std::getenv(name);
  if (v == nullptr || *v == '\0')
    return fallback;
  return static_cast<std::size_t>(std::strtoull(v, nullptr, 10));
}

/** @brief Cases per loader: AJL_FUZZ_CASES, else `fallback` (the CI default). */
inline std::size_t fuzzCases(std::size_t fallback) { return envSize("AJL_FUZZ_CASES", fallback); }

/** @brief Base seed: AJL_FUZZ_SEED, else 1. */
inline std::uint64_t fuzzSeed() { return envSize("AJL_FUZZ_SEED", 1); }

/** @brief Number texts a mutation puts in place of a number: non-finite, huge, tiny, denormal, negative zero, integers
 *         past int/size_t, and things that only look like numbers. */
inline const std::vector<std::string>& extremeNumbers()
{
  static const std::vector<std::string> v = {
      "nan",   "NaN",   "-nan",  "inf",   "-inf",  "1e308", "-1e308", "1e309",  "-0",  "0",     "4.9e-324",
      "2.2250738585072014e-308", "1e-300", "9223372036854775807", "18446744073709551616", "-2147483649",
      "2147483648", "99999", "1e5", "-1", "0x1p3", "1e18", ".", "-", "", "1,2", "+", "1e", "0.5", "3"};
  return v;
}

/** @brief Random edits of a seed file: byte flips, bytes set, truncation at every length class, deleted, duplicated
 *         and swapped lines, numbers replaced by extremes, random key lines, spliced chunks, deep nesting. */
class Mutator
{
public:
  explicit Mutator(Rng& rng) : rng_(rng) {}

  /** @brief 1 to 4 random edits of text. */
  std::string mutate(std::string text)
  {
    const std::size_t edits = 1 + rng_.below(4);
    for (std::size_t e = 0; e < edits; ++e)
      text = editOnce(text);
    return text;
  }

  std::string editOnce(std::string t)
  {
    switch (rng_.below(12))
    {
      case 0:  // flip one bit
        if (!t.empty())
          t[rng_.below(t.size())] ^= static_cast<char>(1u << rng_.below(8));
        return t;
      case 1:  // set one byte to a random or a syntactically interesting value
      {
        if (t.empty())
          return t;
        static const std::string interesting("\0\n\r\t ,:-[]{}#&*!|>'\"%@`\\\xff\x80", 26);
        t[rng_.below(t.size())] =
            rng_.chance(50) ? interesting[rng_.below(interesting.size())] : static_cast<char>(rng_.below(256));
        return t;
      }
      case 2:
        return truncate(t);
      case 3:  // delete a line
      {
        const auto lines = lineStarts(t);
        const std::size_t k = rng_.below(lines.size());
        return t.erase(lines[k], lineEnd(t, lines[k]) - lines[k]);
      }
      case 4:  // duplicate a line (possibly many times: long files, duplicated keys)
      {
        const auto lines = lineStarts(t);
        const std::size_t k = rng_.below(lines.size());
        const std::string line = t.substr(lines[k], lineEnd(t, lines[k]) - lines[k]);
        std::string copies;
        const std::size_t n = rng_.chance(10) ? 1 + rng_.below(200) : 1;
        for (std::size_t c = 0; c < n; ++c)
          copies += line;
        return t.insert(lines[k], copies);
      }
      case 5:  // swap two lines
      {
        const auto lines = lineStarts(t);
        std::size_t a = rng_.below(lines.size()), b = rng_.below(lines.size());
        if (a == b)
          return t;
        if (a > b)
          std::swap(a, b);
        const std::string la = t.substr(lines[a], lineEnd(t, lines[a]) - lines[a]);
        const std::string lb = t.substr(lines[b], lineEnd(t, lines[b]) - lines[b]);
        t.replace(lines[b], lb.size(), la);
        return t.replace(lines[a], la.size(), lb);
      }
      case 6:
      case 7:
        return replaceNumber(t);
      case 8:  // a random key line (YAML) or row (CSV) at a line start
      {
        const auto lines = lineStarts(t);
        std::string key;
        const std::size_t len = 1 + rng_.below(12);
        for (std::size_t c = 0; c < len; ++c)
          key.push_back(static_cast<char>('a' + rng_.below(26)));
        static const std::vector<std::string> forms = {"%: 1\n", "  %: [1, 2]\n", "%:\n  - x\n", "%,1,2\n",
                                                       "%: {a: *x}\n", "  %: &x 3\n", "%\n", "<<: %\n"};
        std::string line = forms[rng_.below(forms.size())];
        line.replace(line.find('%'), 1, key);
        return t.insert(lines[rng_.below(lines.size())], line);
      }
      case 9:  // splice: copy a chunk of the file elsewhere
      {
        if (t.empty())
          return t;
        const std::size_t from = rng_.below(t.size());
        const std::size_t len = 1 + rng_.below(std::min<std::size_t>(t.size() - from, 256));
        return t.insert(rng_.below(t.size() + 1), t.substr(from, len));
      }
      case 10:  // random bytes
      {
        std::string bytes;
        const std::size_t len = 1 + rng_.below(8);
        for (std::size_t c = 0; c < len; ++c)
          bytes.push_back(static_cast<char>(rng_.below(256)));
        return t.insert(rng_.below(t.size() + 1), bytes);
      }
      default:  // deep nesting (recursive parsers)
      {
        static const std::vector<std::string> opens = {"[", "{", "- ", "{a: ", "<a>"};
        const std::string& o = opens[rng_.below(opens.size())];
        std::string nest;
        const std::size_t n = 1 + rng_.below(rng_.chance(20) ? 20000 : 64);
        for (std::size_t c = 0; c < n; ++c)
          nest += o;
        return t.insert(rng_.below(t.size() + 1), nest);
      }
    }
  }

  /** @brief Cut at a length of every class: empty, one byte, a few bytes, mid-file, one short, a line boundary. */
  std::string truncate(const std::string& t)
  {
    if (t.empty())
      return t;
    std::size_t len = 0;
    switch (rng_.below(6))
    {
      case 0:
        len = 0;
        break;
      case 1:
        len = 1;
        break;
      case 2:
        len = std::min(t.size(), 2 + rng_.below(15));
        break;
      case 3:
        len = rng_.below(t.size());
        break;
      case 4:
        len = t.size() - 1;
        break;
      default:
      {
        const auto lines = lineStarts(t);
        len = lines[rng_.below(lines.size())];
      }
    }
    return t.substr(0, len);
  }

  /** @brief Replace one number of the text (a digit run with sign, dot and exponent) by an extreme text. */
  std::string replaceNumber(std::string t)
  {
    static const std::regex number("[-+]?[0-9]*\\.?[0-9]+([eE][-+]?[0-9]+)?");
    // Search a window only: a regex over a 50 kB raster for every case would dominate the run time.
    const std::size_t start = t.empty() ? 0 : rng_.below(t.size());
    const std::size_t len = std::min<std::size_t>(t.size() - start, 200);
    const std::string window = t.substr(start, len);
    std::vector<std::pair<std::size_t, std::size_t>> found;
    for (auto it = std::sregex_iterator(window.begin(), window.end(), number); it != std::sregex_iterator(); ++it)
      found.emplace_back(start + static_cast<std::size_t>(it->position()), static_cast<std::size_t>(it->length()));
    if (found.empty())
      return t;
    const auto& f = found[rng_.below(found.size())];
    const auto& x = extremeNumbers();
    return t.replace(f.first, f.second, x[rng_.below(x.size())]);
  }

private:
  static std::vector<std::size_t> lineStarts(const std::string& t)
  {
    std::vector<std::size_t> s{0};
    for (std::size_t k = 0; k + 1 < t.size(); ++k)
      if (t[k] == '\n')
        s.push_back(k + 1);
    return s;
  }
  static std::size_t lineEnd(const std::string& t, std::size_t start)
  {
    const std::size_t e = t.find('\n', start);
    return e == std::string::npos ? t.size() : e + 1;
  }

  Rng& rng_;
};

inline std::string readBytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

inline void writeBytes(const std::string& path, const std::string& bytes)
{
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/** @brief Printable preview of an input for a failure message. */
inline std::string preview(const std::string& bytes, std::size_t max = 300)
{
  std::string out;
  for (std::size_t k = 0; k < bytes.size() && k < max; ++k)
  {
    const unsigned char c = static_cast<unsigned char>(bytes[k]);
    if (c == '\n')
      out += "\\n";
    else if (c >= 32 && c < 127)
      out.push_back(static_cast<char>(c));
    else
    {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out.push_back(hex[c >> 4]);
      out.push_back(hex[c & 15]);
    }
  }
  if (bytes.size() > max)
    out += "... (" + std::to_string(bytes.size()) + " bytes)";
  return out;
}

/** @brief What a case did: "" = a clean outcome; otherwise the fault. */
struct Verdict
{
  bool valid = false;  //!< the loader returned a result (that passed the case's checks)
  std::string fault;   //!< non-empty: a crash-free fault (wrong exception type, unclear message, invalid result)
};

/**
 * @brief Run `load` and classify: a return is valid (load returns "" or the reason the result is invalid); an
 *        exception of exactly type Error (or a subclass when exact is false) is clean when its what() names the file
 *        (`file_hint`) and, when need_line_or_key, a line (":<n>:") or a key ("key '"); any other exception is a fault.
 */
template <typename Error, typename F>
Verdict classify(F&& load, const std::string& file_hint, bool need_line_or_key, bool exact = false)
{
  Verdict v;
  try
  {
    v.fault = load();
    v.valid = v.fault.empty();
    if (!v.fault.empty())
      v.fault = "invalid result: " + v.fault;
  }
  catch (const Error& e)
  {
    const std::string msg = e.what();
    static const std::regex line_or_key(":[0-9]+:|key '");
    if (exact && typeid(e) != typeid(Error))
      v.fault = std::string("escaped ") + typeid(e).name() + " (not exactly the documented type): " + msg;
    else if (msg.find(file_hint) == std::string::npos)
      v.fault = "error does not name the file '" + file_hint + "': " + msg;
    else if (need_line_or_key && !std::regex_search(msg, line_or_key))
      v.fault = "error names neither a line nor a key: " + msg;
  }
  catch (const std::exception& e)
  {
    v.fault = std::string("escaped ") + typeid(e).name() + ": " + e.what();
  }
  catch (...)
  {
    v.fault = "escaped a non-std exception";
  }
  return v;
}

/** @brief Run `f` (returns "" or the reason its result is invalid) where no exception is allowed at all. */
template <typename F>
Verdict mustNotThrow(F&& f)
{
  Verdict v;
  try
  {
    v.fault = f();
    v.valid = v.fault.empty();
    if (!v.valid)
      v.fault = "invalid result: " + v.fault;
  }
  catch (const std::exception& e)
  {
    v.fault = std::string("escaped ") + typeid(e).name() + ": " + e.what();
  }
  catch (...)
  {
    v.fault = "escaped a non-std exception";
  }
  return v;
}

/** @brief Totals of one fuzz run, for the test's assertions and its summary line. */
struct Totals
{
  std::size_t cases = 0;
  std::size_t valid = 0;
  std::size_t errors = 0;
  std::size_t faults = 0;
};

/** @brief Cases 0..seeds-1 run the unmutated seeds: a seed that does not load is a fault of the test itself. */
inline Verdict seedMustLoad(std::size_t k, std::size_t seeds, const Verdict& v)
{
  if (k < seeds && !v.valid)
    return Verdict{false, "unmutated seed does not load: " + v.fault};
  return v;
}

/** @brief No fault; and past the seeds, some mutations were refused and some loaded (the driver reaches both). */
inline void expectCleanRun(const Totals& t, std::size_t seeds)
{
  EXPECT_EQ(t.faults, 0u);
  if (t.cases > seeds)
  {
    EXPECT_GT(t.errors, 0u);
    EXPECT_GT(t.valid, std::min<std::size_t>(seeds, t.cases));
  }
}

/**
 * @brief Run cases 0..n-1 (only case AJL_FUZZ_CASE when set) of `name`. Case k draws everything from
 *        Rng(seed * 1000003 + k); `one_case` writes its input into `input` and returns its Verdict. A fault is
 *        reported with seed and case index (and the input saved under <tmp>/ajl_fuzz_failures/), at most 5 per run.
 */
inline Totals runFuzz(const std::string& name, std::size_t n,
                      const std::function<Verdict(std::size_t, Rng&, std::string&)>& one_case)
{
  const std::uint64_t seed = fuzzSeed();
  const char* only = std::getenv("AJL_FUZZ_CASE");
  const bool single = only != nullptr && *only != '\0';
  const std::size_t first = single ? envSize("AJL_FUZZ_CASE", 0) : 0;
  const std::size_t last = single ? first + 1 : n;
  Totals t;
  for (std::size_t k = first; k < last; ++k)
  {
    Rng rng(seed * 1000003ull + k);
    std::string input;
    const Verdict v = one_case(k, rng, input);
    ++t.cases;
    if (v.valid)
      ++t.valid;
    else if (v.fault.empty())
      ++t.errors;
    else
    {
      ++t.faults;
      if (t.faults <= 5)
      {
        std::error_code ec;
        const auto dir = std::filesystem::temp_directory_path() / "ajl_fuzz_failures";
        std::filesystem::create_directories(dir, ec);
        const std::string saved = (dir / (name + "_seed" + std::to_string(seed) + "_case" + std::to_string(k))).string();
        writeBytes(saved, input);
        ADD_FAILURE() << "[fuzz " << name << "] seed " << seed << " case " << k << ": " << v.fault
                      << "\n  reproduce: AJL_FUZZ_SEED=" << seed << " AJL_FUZZ_CASE=" << k
                      << " (input saved to " << saved << ")\n  input: " << preview(input);
      }
    }
  }
  std::cout << "[fuzz " << name << "] seed " << seed << ": " << t.cases << " cases, " << t.valid << " valid, "
            << t.errors << " clean errors, " << t.faults << " faults" << std::endl;
  return t;
}

}  // namespace ajl_fuzz

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_FUZZ_SUPPORT_H
