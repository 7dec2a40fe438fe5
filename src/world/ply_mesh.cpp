// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/ply_mesh.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace world
{
namespace
{
enum class Format
{
  kAscii,
  kLittle,
  kBig
};

/** Size in bytes of a PLY scalar type, 0 when the name is not one. */
std::size_t typeSize(const std::string& t)
{
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8")
    return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16")
    return 2;
  if (t == "int" || t == "uint" || t == "int32" || t == "uint32" || t == "float" || t == "float32")
    return 4;
  if (t == "double" || t == "float64")
    return 8;
  return 0;
}

struct Property
{
  std::string name;
  std::string type;        // scalar type, or the index type of a list
  std::string count_type;  // list only
  bool list = false;
};

struct Element
{
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

/** Sequential reader of the body: binary scalars or ASCII tokens, bounds-checked. */
class Body
{
public:
  Body(const std::string& data, std::size_t pos, Format f) : data_(data), pos_(pos), format_(f) {}

  /** Next scalar of type t as a double; false at the end of the data or on a malformed ASCII number. */
  bool read(const std::string& t, double& out)
  {
    if (format_ == Format::kAscii)
      return readToken(out);
    const std::size_t n = typeSize(t);
    if (n == 0 || data_.size() - pos_ < n)
      return false;
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, n);
    pos_ += n;
    if (format_ == Format::kBig)
      for (std::size_t k = 0; k < n / 2; ++k)
        std::swap(b[k], b[n - 1 - k]);
    const bool is_signed = t == "char" || t == "int8" || t == "short" || t == "int16" || t == "int" || t == "int32";
    if (t == "float" || t == "float32")
    {
      float v;
      std::memcpy(&v, b, 4);
      out = v;
    }
    else if (n == 8)
    {
      std::memcpy(&out, b, 8);
    }
    else
    {
      std::uint32_t u = 0;
      for (std::size_t k = 0; k < n; ++k)
        u |= static_cast<std::uint32_t>(b[k]) << (8 * k);
      if (is_signed && n < 4 && (u >> (8 * n - 1)) != 0)
        u |= ~((1u << (8 * n)) - 1u);  // sign-extend
      out = is_signed ? static_cast<double>(static_cast<std::int32_t>(u)) : static_cast<double>(u);
    }
    return true;
  }

  /** Bytes (binary) or characters (ASCII) left. */
  std::size_t left() const { return data_.size() - pos_; }

private:
  bool readToken(double& out)
  {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_])))
      ++pos_;
    const std::size_t start = pos_;
    while (pos_ < data_.size() && !std::isspace(static_cast<unsigned char>(data_[pos_])))
      ++pos_;
    if (pos_ == start)
      return false;
    const std::string token = data_.substr(start, pos_ - start);
    char* end = nullptr;
    out = std::strtod(token.c_str(), &end);
    return end == token.c_str() + token.size();
  }

  const std::string& data_;
  std::size_t pos_;
  Format format_;
};

bool isCoordinate(const std::string& n)
{
  return n == "x" || n == "y" || n == "z";
}
}  // namespace

TriangleMesh readPlyMesh(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw ScenarioError(path + ": cannot open mesh file");
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());

  // Header: text lines up to "end_header".
  std::size_t pos = 0, line_no = 0;
  Format format = Format::kAscii;
  bool have_format = false;
  std::vector<Element> elements;
  auto fail = [&](const std::string& what) -> void { throw ScenarioError(path + ":" + std::to_string(line_no) + ": " + what); };
  while (true)
  {
    if (pos >= data.size())
    {
      ++line_no;
      fail("PLY header ends without 'end_header'");
    }
    std::size_t end = data.find('\n', pos);
    if (end == std::string::npos)
      end = data.size();
    std::string line = data.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r')
      line.pop_back();
    std::istringstream ls(line);
    std::string word;
    ls >> word;
    if (line_no == 1)
    {
      if (line != "ply")
        fail("not a PLY file (first line is not 'ply')");
      continue;
    }
    if (word == "end_header")
      break;
    if (word == "comment" || word == "obj_info" || word.empty())
      continue;
    if (word == "format")
    {
      std::string f;
      ls >> f;
      if (f == "ascii")
        format = Format::kAscii;
      else if (f == "binary_little_endian")
        format = Format::kLittle;
      else if (f == "binary_big_endian")
        format = Format::kBig;
      else
        fail("unknown PLY format '" + f + "'");
      have_format = true;
    }
    else if (word == "element")
    {
      Element e;
      std::string count;
      ls >> e.name >> count;
      char* stop = nullptr;
      errno = 0;
      const unsigned long long n = std::strtoull(count.c_str(), &stop, 10);
      // Every element takes at least one byte (binary) or character (ASCII): a larger count is a corrupt header.
      if (e.name.empty() || count.empty() || *stop != '\0' || count[0] == '-' || errno == ERANGE || n > data.size())
        fail("bad element line '" + line + "' (count larger than the file, or not a count)");
      e.count = static_cast<std::size_t>(n);
      elements.push_back(e);
    }
    else if (word == "property")
    {
      if (elements.empty())
        fail("property before any element");
      Property p;
      std::string t;
      ls >> t;
      if (t == "list")
      {
        p.list = true;
        ls >> p.count_type >> p.type >> p.name;
        if (typeSize(p.count_type) == 0 || typeSize(p.type) == 0 || p.count_type == "float" ||
            p.count_type == "float32" || p.count_type == "double" || p.count_type == "float64")
          fail("bad list property '" + line + "'");
      }
      else
      {
        p.type = t;
        ls >> p.name;
        if (typeSize(p.type) == 0)
          fail("unknown property type in '" + line + "'");
      }
      if (p.name.empty())
        fail("property without a name: '" + line + "'");
      elements.back().properties.push_back(p);
    }
    else
      fail("unknown PLY header line '" + line.substr(0, 60) + "'");
  }
  if (!have_format)
    fail("PLY header has no 'format' line");

  TriangleMesh mesh;
  Body body(data, pos, format);
  for (const Element& e : elements)
  {
    const bool vertex = e.name == "vertex";
    const bool face = e.name == "face";
    int coord[3] = {-1, -1, -1};
    int indices = -1;
    for (std::size_t k = 0; k < e.properties.size(); ++k)
    {
      const Property& p = e.properties[k];
      if (vertex && !p.list && isCoordinate(p.name))
        coord[p.name[0] - 'x'] = static_cast<int>(k);
      if (face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index"))
        indices = static_cast<int>(k);
    }
    if (vertex && (coord[0] < 0 || coord[1] < 0 || coord[2] < 0))
      throw ScenarioError(path + ": element 'vertex' lacks an x, y or z property");
    if (vertex)
      mesh.vertices.reserve(std::min(e.count, body.left()));
    for (std::size_t i = 0; i < e.count; ++i)
    {
      const std::string where = path + ": element '" + e.name + "' " + std::to_string(i);
      std::array<float, 3> v{{0.0f, 0.0f, 0.0f}};
      for (std::size_t k = 0; k < e.properties.size(); ++k)
      {
        const Property& p = e.properties[k];
        double x = 0.0;
        if (!p.list)
        {
          if (!body.read(p.type, x))
            throw ScenarioError(where + ": property '" + p.name + "' truncated or not a number");
          for (int c = 0; c < 3; ++c)
            if (vertex && static_cast<int>(k) == coord[c])
            {
              if (!(std::abs(x) <= 3.4e38))  // what a float holds; NaN fails too
                throw ScenarioError(where + ": coordinate " + p.name + " is not a finite float");
              v[c] = static_cast<float>(x);
            }
          continue;
        }
        double count = 0.0;
        if (!body.read(p.count_type, count) || !(count >= 0.0) || count != std::floor(count) ||
            count > static_cast<double>(body.left()))
          throw ScenarioError(where + ": list '" + p.name + "' has a bad length");
        std::vector<std::uint32_t> polygon;
        for (std::size_t c = 0; c < static_cast<std::size_t>(count); ++c)
        {
          if (!body.read(p.type, x))
            throw ScenarioError(where + ": list '" + p.name + "' truncated or not a number");
          if (static_cast<int>(k) == indices)
          {
            if (!(x >= 0.0) || x != std::floor(x) || x >= static_cast<double>(mesh.vertices.size()))
              throw ScenarioError(where + ": vertex index " + std::to_string(x) + " is not one of the " +
                                  std::to_string(mesh.vertices.size()) + " vertices before it");
            polygon.push_back(static_cast<std::uint32_t>(x));
          }
        }
        for (std::size_t c = 2; c < polygon.size(); ++c)  // fan triangulation
          mesh.faces.push_back({{polygon[0], polygon[c - 1], polygon[c]}});
      }
      if (vertex)
        mesh.vertices.push_back(v);
    }
  }
  return mesh;
}

}  // namespace world
}  // namespace active_jammer_localization
