// SPDX-License-Identifier: BSD-3-Clause
// .osm building footprints -> ColumnRaster. libosmium is header-only but optional: without it (AJL_HAVE_OSMIUM
// undefined) the reader reports a clear error instead.
#include "active_jammer_localization/world/building_model.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>

#include "active_jammer_localization/world/scenario.h"

#ifdef AJL_HAVE_OSMIUM
// GCC 12 false positive inside libosmium's AreaBuilder (strlen on an empty user name); not our code. Clang has no
// such warning (and would warn about the unknown group).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wstringop-overread"
#endif
#include <osmium/area/assembler.hpp>
#include <osmium/area/multipolygon_manager.hpp>
#include <osmium/handler.hpp>
#include <osmium/handler/node_locations_for_ways.hpp>
#include <osmium/index/map/flex_mem.hpp>
#include <osmium/io/any_input.hpp>
#include <osmium/relations/relations_manager.hpp>
#include <osmium/tags/tags_filter.hpp>
#include <osmium/visitor.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
#endif

namespace active_jammer_localization
{
namespace world
{
#ifdef AJL_HAVE_OSMIUM
namespace
{
constexpr double kPi = 3.14159265358979323846;

/** Local tangent-plane (ENU) projection around geo_origin on the WGS84 ellipsoid; cm-accurate over a few km. */
struct LocalEnu
{
  explicit LocalEnu(const std::array<double, 2>& origin) : lat0(origin[0]), lon0(origin[1])
  {
    const double a = 6378137.0, e2 = 6.69437999014e-3;
    const double s = std::sin(lat0 * kPi / 180.0);
    const double w = 1.0 - e2 * s * s;
    m_per_deg_lat = a * (1.0 - e2) / std::pow(w, 1.5) * kPi / 180.0;
    m_per_deg_lon = a / std::sqrt(w) * std::cos(lat0 * kPi / 180.0) * kPi / 180.0;
  }
  double x(double lon) const { return (lon - lon0) * m_per_deg_lon; }
  double y(double lat) const { return (lat - lat0) * m_per_deg_lat; }
  double lat0, lon0, m_per_deg_lat = 0.0, m_per_deg_lon = 0.0;
};

/** Leading number of a tag value ("12", "12.5 m", "12m"); NaN when there is none. */
double leadingNumber(const char* v)
{
  if (v == nullptr)
    return std::numeric_limits<double>::quiet_NaN();
  char* end = nullptr;
  const double x = std::strtod(v, &end);
  return end == v || !std::isfinite(x) ? std::numeric_limits<double>::quiet_NaN() : x;
}

/** A plain decimal coordinate: optional '-', 1 to 3 digits, optionally '.' and 1 to 12 digits. */
bool plainCoordinate(const std::string& v)
{
  std::size_t k = v.size() > 0 && v[0] == '-' ? 1 : 0;
  const std::size_t int_start = k;
  while (k < v.size() && std::isdigit(static_cast<unsigned char>(v[k])))
    ++k;
  if (k == int_start || k - int_start > 3)
    return false;
  if (k == v.size())
    return true;
  if (v[k] != '.')
    return false;
  const std::size_t frac_start = ++k;
  while (k < v.size() && std::isdigit(static_cast<unsigned char>(v[k])))
    ++k;
  return k == v.size() && k > frac_start && k - frac_start <= 12;
}

/**
 * Every lat/lon attribute of an .osm XML text is a plain decimal coordinate, else a ScenarioError naming the line.
 * libosmium 2.19 scales a coordinate such as "1e18" or a long digit run by repeated * 10 in int64 before its
 * range check (signed overflow, undefined behaviour), so such values must not reach it.
 */
void checkOsmCoordinates(const std::string& path)
{
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".pbf") == 0)
    return;  // binary: libosmium's PBF decoder reads integers
  std::ifstream in(path, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  static const char* const kNames[] = {"lat", "lon", "minlat", "minlon", "maxlat", "maxlon"};
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.size(); ++i)
  {
    if (text[i] == '\n')
      ++line;
    if (i == 0 || !std::isspace(static_cast<unsigned char>(text[i - 1])))
      continue;
    for (const char* name : kNames)
    {
      const std::size_t n = std::strlen(name);
      if (text.compare(i, n, name) != 0)
        continue;
      std::size_t k = i + n;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
        ++k;
      if (k >= text.size() || text[k] != '=')
        continue;
      ++k;
      while (k < text.size() && std::isspace(static_cast<unsigned char>(text[k])))
        ++k;
      if (k >= text.size() || (text[k] != '"' && text[k] != '\''))
        continue;
      const std::size_t end = text.find(text[k], k + 1);
      const std::string value = text.substr(k + 1, end == std::string::npos ? std::string::npos : end - k - 1);
      if (end == std::string::npos || !plainCoordinate(value))
        throw ScenarioError(path + ":" + std::to_string(line) + ": attribute " + name + "='" + value.substr(0, 40) +
                            "' is not a plain decimal coordinate");
    }
  }
}

class FootprintHandler : public osmium::handler::Handler
{
public:
  FootprintHandler(ColumnRaster& columns, const OsmParams& params) : columns_(columns), params_(params), enu_(params.geo_origin) {}

  void area(const osmium::Area& area)
  {
    const char* b = area.tags()["building"];
    if (b == nullptr || std::strcmp(b, "no") == 0)
      return;
    double h = leadingNumber(area.tags()["height"]);
    if (!(h > 0.0))
    {
      const double levels = leadingNumber(area.tags()["building:levels"]);
      h = levels > 0.0 ? levels * params_.level_height_m : params_.default_height_m;
    }
    for (const auto& outer : area.outer_rings())
    {
      std::vector<std::vector<std::pair<double, double>>> rings;
      rings.push_back(toLocal(outer));
      for (const auto& inner : area.inner_rings(outer))
        rings.push_back(toLocal(inner));
      fill(rings, static_cast<float>(params_.ground_z + h));
    }
    ++count_;
  }

  std::size_t count() const { return count_; }

private:
  template <typename Ring>
  std::vector<std::pair<double, double>> toLocal(const Ring& ring) const
  {
    std::vector<std::pair<double, double>> pts;
    for (const auto& nr : ring)
      if (nr.location().valid())
        pts.emplace_back(enu_.x(nr.location().lon()), enu_.y(nr.location().lat()));
    return pts;
  }

  /** Even-odd fill over the outer ring and its inner rings: courtyards stay free. */
  void fill(const std::vector<std::vector<std::pair<double, double>>>& rings, float top)
  {
    if (rings.front().size() < 3)
      return;  // nodes without a location: no footprint
    double minx = 1e300, maxx = -1e300, miny = 1e300, maxy = -1e300;
    for (const auto& p : rings.front())
    {
      minx = std::min(minx, p.first);
      maxx = std::max(maxx, p.first);
      miny = std::min(miny, p.second);
      maxy = std::max(maxy, p.second);
    }
    const double r = columns_.resolution;
    const int i0 = ColumnRaster::firstIndex(minx / r - columns_.key_x0 - 0.5, columns_.nx);
    const int i1 = ColumnRaster::lastIndex(maxx / r - columns_.key_x0 - 0.5, columns_.nx);
    const int j0 = ColumnRaster::firstIndex(miny / r - columns_.key_y0 - 0.5, columns_.ny);
    const int j1 = ColumnRaster::lastIndex(maxy / r - columns_.key_y0 - 0.5, columns_.ny);
    for (int j = j0; j <= j1; ++j)
    {
      const double py = columns_.centerY(j);
      for (int i = i0; i <= i1; ++i)
      {
        const double px = columns_.centerX(i);
        bool inside = false;
        for (const auto& ring : rings)
          for (std::size_t a = 0, b = ring.size() - 1; a < ring.size(); b = a++)
          {
            const auto& pa = ring[a];
            const auto& pb = ring[b];
            if ((pa.second > py) != (pb.second > py) &&
                px < (pb.first - pa.first) * (py - pa.second) / (pb.second - pa.second) + pa.first)
              inside = !inside;
          }
        if (inside)
        {
          float& t = columns_.top[static_cast<std::size_t>(j) * columns_.nx + i];
          if (std::isnan(t) || top > t)
            t = top;
        }
      }
    }
  }

  ColumnRaster& columns_;
  OsmParams params_;
  LocalEnu enu_;
  std::size_t count_ = 0;
};
}  // namespace

bool osmSupported()
{
  return true;
}

ColumnRaster columnsFromOsm(const std::string& path, const GridGeometry& geometry, double resolution,
                            const OsmParams& params)
{
  ColumnRaster columns = ColumnRaster::covering(geometry, resolution);
  checkOsmCoordinates(path);
  try
  {
    const osmium::io::File file(path);
    osmium::area::Assembler::config_type config;
    osmium::TagsFilter filter(false);
    filter.add_rule(true, "building");
    osmium::area::MultipolygonManager<osmium::area::Assembler> manager(config, filter);
    osmium::relations::read_relations(file, manager);  // pass 1: multipolygon relations

    using Index = osmium::index::map::FlexMem<osmium::unsigned_object_id_type, osmium::Location>;
    Index index;
    osmium::handler::NodeLocationsForWays<Index> locations(index);
    locations.ignore_errors();  // ways with nodes outside the extract keep their valid nodes
    FootprintHandler handler(columns, params);
    osmium::io::Reader reader(file, osmium::osm_entity_bits::object);
    osmium::apply(reader, locations, manager.handler([&handler](osmium::memory::Buffer&& buffer) {
      osmium::apply(buffer, handler);
    }));
    reader.close();
  }
  catch (const ScenarioError&)
  {
    throw;
  }
  catch (const std::exception& e)
  {
    throw ScenarioError(path + ": cannot read OpenStreetMap file: " + e.what());
  }
  return columns;
}

#else

bool osmSupported()
{
  return false;
}

ColumnRaster columnsFromOsm(const std::string& path, const GridGeometry&, double, const OsmParams&)
{
  throw ScenarioError(path + ": .osm buildings need libosmium, which was not found when this package was built");
}

#endif

}  // namespace world
}  // namespace active_jammer_localization
