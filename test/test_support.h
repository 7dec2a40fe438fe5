// SPDX-License-Identifier: BSD-3-Clause
// Helpers shared by the gtest binaries of several modules: a self-removing temp directory and a text writer.
#ifndef ACTIVE_JAMMER_LOCALIZATION_TEST_TEST_SUPPORT_H
#define ACTIVE_JAMMER_LOCALIZATION_TEST_TEST_SUPPORT_H

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

namespace ajl_test_support
{
/** A fresh temporary directory, removed with everything in it on destruction. */
class TempDir
{
public:
  explicit TempDir(const std::string& prefix = "ajl_test")
  {
    std::string tmpl = (std::filesystem::temp_directory_path() / (prefix + "_XXXXXX")).string();
    if (mkdtemp(tmpl.data()) == nullptr)
      throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir()
  {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::string& path() const { return path_; }
  std::string file(const std::string& name) const { return path_ + "/" + name; }

private:
  std::string path_;
};

inline void writeText(const std::string& path, const std::string& text)
{
  std::ofstream out(path);
  out << text;
}

/** The whole file as text ("" when it cannot be read). */
inline std::string readText(const std::string& path)
{
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/** what() of the exception of type E that f() throws, or "" when it throws none. */
template <typename E, typename F>
std::string errorOf(F&& f)
{
  try
  {
    f();
  }
  catch (const E& e)
  {
    return e.what();
  }
  return "";
}

}  // namespace ajl_test_support

#endif  // ACTIVE_JAMMER_LOCALIZATION_TEST_TEST_SUPPORT_H
