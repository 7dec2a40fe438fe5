// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/building_model.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cctype>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "active_jammer_localization/world/ply_mesh.h"
#include "active_jammer_localization/world/scenario.h"

namespace active_jammer_localization
{
namespace world
{
namespace
{
constexpr double kEps = 1e-6;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

void raiseTop(ColumnRaster& columns, int i, int j, float z)
{
  float& t = columns.top[static_cast<std::size_t>(j) * columns.nx + i];
  if (std::isnan(t) || z > t)
    t = z;
}

/** Rasterise one triangle into the z-buffer: the surface z at every column centre inside its xy projection. */
void rasteriseTriangle(ColumnRaster& columns, const std::array<float, 3>& a, const std::array<float, 3>& b,
                       const std::array<float, 3>& c)
{
  const double ax = a[0], ay = a[1], bx = b[0], by = b[1], cx = c[0], cy = c[1];
  const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double scale = std::max({std::abs(bx - ax), std::abs(cx - ax), std::abs(by - ay), std::abs(cy - ay), 1e-12});
  if (std::abs(area) < 1e-9 * scale * scale)
    return;  // vertical wall (or degenerate): no roof above any column
  const double r = columns.resolution;
  const double minx = std::min({ax, bx, cx}), maxx = std::max({ax, bx, cx});
  const double miny = std::min({ay, by, cy}), maxy = std::max({ay, by, cy});
  // Column i has its centre at (key_x0 + i + 0.5) * r.
  const int i0 = ColumnRaster::firstIndex(minx / r - columns.key_x0 - 0.5 - kEps, columns.nx);
  const int i1 = ColumnRaster::lastIndex(maxx / r - columns.key_x0 - 0.5 + kEps, columns.nx);
  const int j0 = ColumnRaster::firstIndex(miny / r - columns.key_y0 - 0.5 - kEps, columns.ny);
  const int j1 = ColumnRaster::lastIndex(maxy / r - columns.key_y0 - 0.5 + kEps, columns.ny);
  for (int j = j0; j <= j1; ++j)
  {
    const double py = columns.centerY(j);
    for (int i = i0; i <= i1; ++i)
    {
      const double px = columns.centerX(i);
      // Barycentric weights from edge functions, sign-normalised by the triangle orientation.
      const double w0 = ((bx - px) * (cy - py) - (by - py) * (cx - px)) / area;
      const double w1 = ((cx - px) * (ay - py) - (cy - py) * (ax - px)) / area;
      const double w2 = 1.0 - w0 - w1;
      if (w0 < -1e-9 || w1 < -1e-9 || w2 < -1e-9)
        continue;  // inclusive edges: shared roof edges never leave a gap
      // Clamped: rounding may carry a roof of vertices near FLT_MAX past it, and that cast would be undefined.
      const double z = std::clamp(w0 * a[2] + w1 * b[2] + w2 * c[2], -static_cast<double>(FLT_MAX),
                                  static_cast<double>(FLT_MAX));
      raiseTop(columns, i, j, static_cast<float>(z));
    }
  }
}
}  // namespace

std::string columnRasterProblem(const GridGeometry& g, double resolution)
{
  if (!(resolution > 0.0) || !std::isfinite(resolution))
    return "voxel size " + std::to_string(resolution) + " m is not positive and finite";
  const double lo_x = std::floor(g.origin_x / resolution), hi_x = std::ceil((g.origin_x + g.width()) / resolution);
  const double lo_y = std::floor(g.origin_y / resolution), hi_y = std::ceil((g.origin_y + g.height()) / resolution);
  constexpr double kKeyLimit = 1073741824.0;  // 2^30: keys, their differences and +-1 stay inside int
  for (double k : {lo_x, hi_x, lo_y, hi_y})
    if (!(std::abs(k) <= kKeyLimit))
      return "voxel size " + std::to_string(resolution) + " m puts the grid's columns more than 2^30 voxels from 0";
  if ((hi_x - lo_x) * (hi_y - lo_y) > kMaxColumns)
    return "voxel size " + std::to_string(resolution) + " m needs " + std::to_string((hi_x - lo_x) * (hi_y - lo_y)) +
           " voxel columns over the grid (limit " + std::to_string(kMaxColumns) + ")";
  return "";
}

int ColumnRaster::firstIndex(double x, int n)
{
  if (std::isnan(x))
    return n;  // no column
  return static_cast<int>(std::clamp(std::ceil(x), 0.0, static_cast<double>(n)));
}

int ColumnRaster::lastIndex(double x, int n)
{
  if (std::isnan(x))
    return -1;
  return static_cast<int>(std::clamp(std::floor(x), -1.0, static_cast<double>(n) - 1.0));
}

ColumnRaster ColumnRaster::covering(const GridGeometry& geometry, double resolution)
{
  const std::string problem = columnRasterProblem(geometry, resolution);
  if (!problem.empty())
    throw std::invalid_argument("ColumnRaster::covering: " + problem);
  ColumnRaster c;
  c.resolution = resolution;
  c.key_x0 = static_cast<int>(std::floor(geometry.origin_x / resolution + kEps));
  c.key_y0 = static_cast<int>(std::floor(geometry.origin_y / resolution + kEps));
  const int kx1 = static_cast<int>(std::ceil((geometry.origin_x + geometry.width()) / resolution - kEps));
  const int ky1 = static_cast<int>(std::ceil((geometry.origin_y + geometry.height()) / resolution - kEps));
  c.nx = std::max(0, kx1 - c.key_x0);
  c.ny = std::max(0, ky1 - c.key_y0);
  c.top.assign(static_cast<std::size_t>(c.nx) * c.ny, kNaN);
  return c;
}

ColumnRaster columnsFromHeights(const GridGeometry& geometry, const std::vector<float>& heights, double resolution,
                                double ground_z)
{
  ColumnRaster columns = ColumnRaster::covering(geometry, resolution);
  for (int j = 0; j < columns.ny; ++j)
    for (int i = 0; i < columns.nx; ++i)
    {
      const Cell cell = geometry.cellAt(columns.centerX(i), columns.centerY(j));
      if (!geometry.contains(cell))
        continue;
      const float h = heights[geometry.linear(cell)];
      if (h > 0.0f)
        columns.top[static_cast<std::size_t>(j) * columns.nx + i] = static_cast<float>(ground_z + h);
    }
  return columns;
}

namespace
{
/** Every triangle of every mesh of a scene Assimp reads, node transforms baked in (map frame, z up). */
TriangleMesh importWithAssimp(const std::string& path)
{
  Assimp::Importer importer;
  // PreTransformVertices bakes node transforms into map-frame vertices; no axis conversion (z stays up).
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr)
    throw ScenarioError(path + ": cannot read mesh: " + importer.GetErrorString());
  TriangleMesh out;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh* mesh = scene->mMeshes[m];
    const auto offset = static_cast<std::uint32_t>(out.vertices.size());
    for (unsigned v = 0; v < mesh->mNumVertices; ++v)
      out.vertices.push_back({{mesh->mVertices[v].x, mesh->mVertices[v].y, mesh->mVertices[v].z}});
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
    {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices == 3)  // points and lines left after triangulation are skipped
        out.faces.push_back({{offset + face.mIndices[0], offset + face.mIndices[1], offset + face.mIndices[2]}});
    }
  }
  return out;
}

bool hasPlyExtension(const std::string& path)
{
  if (path.size() < 4)
    return false;
  std::string ext = path.substr(path.size() - 4);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char ch) { return std::tolower(ch); });
  return ext == ".ply";
}
}  // namespace

ColumnRaster columnsFromMesh(const std::string& path, const GridGeometry& geometry, double resolution, double& min_z)
{
  const TriangleMesh mesh = hasPlyExtension(path) ? readPlyMesh(path) : importWithAssimp(path);
  ColumnRaster columns = ColumnRaster::covering(geometry, resolution);
  min_z = std::numeric_limits<double>::infinity();
  for (std::size_t f = 0; f < mesh.faces.size(); ++f)
  {
    const auto& a = mesh.vertices[mesh.faces[f][0]];
    const auto& b = mesh.vertices[mesh.faces[f][1]];
    const auto& c = mesh.vertices[mesh.faces[f][2]];
    if (!std::isfinite(a[0] + a[1] + a[2] + b[0] + b[1] + b[2] + c[0] + c[1] + c[2]))
      throw ScenarioError(path + ": face " + std::to_string(f) + " has a non-finite vertex");
    min_z = std::min({min_z, static_cast<double>(a[2]), static_cast<double>(b[2]), static_cast<double>(c[2])});
    rasteriseTriangle(columns, a, b, c);
  }
  if (mesh.faces.empty())
    throw ScenarioError(path + ": mesh holds no triangles");
  return columns;
}

std::unique_ptr<octomap::OcTree> octreeFromColumns(const ColumnRaster& columns, double ground_z)
{
  auto tree = std::make_unique<octomap::OcTree>(columns.resolution);
  const double r = columns.resolution;
  const float occupied = tree->getClampingThresMaxLog();
  // Clamped: a ground far outside the octree's key range (a stray vertex) leaves every column outside it below.
  const int kz0 = static_cast<int>(std::clamp(std::floor(ground_z / r + kEps), -1073741824.0, 1073741824.0));
  for (int j = 0; j < columns.ny; ++j)
    for (int i = 0; i < columns.nx; ++i)
    {
      const float top = columns.top[static_cast<std::size_t>(j) * columns.nx + i];
      if (!(top > ground_z))
        continue;
      octomap::OcTreeKey key;
      if (!tree->coordToKeyChecked(columns.centerX(i), columns.centerY(j), (kz0 + 0.5) * r, key))
        continue;  // outside the octree's +-2^15 voxel range
      // Voxel k spans [k r, (k+1) r): occupied while its bottom is below the roof (conservative for ray casts).
      // At most up to the octree's last key: a roof far above it (a stray vertex) must not loop for ever.
      const double above = std::ceil(top / r - kEps) - kz0;
      const int n = static_cast<int>(std::min(above, 65535.0 - key[2]));
      for (int k = 0; k < n; ++k)
      {
        octomap::OcTreeKey kk = key;
        kk[2] = static_cast<octomap::key_type>(key[2] + k);
        tree->setNodeValue(kk, occupied, true);
      }
    }
  tree->updateInnerOccupancy();
  tree->prune();
  return tree;
}

namespace
{
/**
 * Bytes used by the node tree of an OctoMap file from `pos` (the recursion of OctoMap's readers, without building
 * anything), or npos when the data ends early or nests deeper than the 16 levels of an OcTree. OctoMap 1.9 checks
 * neither: on a truncated or corrupt file it reads past the end and allocates until the process is killed.
 * binary: .bt nodes (2 bytes of 2-bit child codes, 11 = inner); else .ot nodes (a float, then a child bitset).
 */
std::size_t octomapNodesEnd(const std::string& data, std::size_t pos, bool binary, int depth)
{
  constexpr std::size_t kBad = std::string::npos;
  const std::size_t node = binary ? 2 : 5;
  if (pos == kBad || data.size() - pos < node)
    return kBad;
  int children = 0, recurse = 0;  // children of any kind; those whose own nodes follow in the data
  for (int i = 0; i < 8; ++i)
  {
    if (binary)
    {
      const unsigned code = (static_cast<unsigned char>(data[pos + i / 4]) >> (2 * (i % 4))) & 3u;
      children += code != 0 ? 1 : 0;
      recurse += code == 3 ? 1 : 0;
    }
    else if ((static_cast<unsigned char>(data[pos + 4]) >> i) & 1u)
    {
      ++children;
      ++recurse;
    }
  }
  if (children > 0 && depth >= 16)
    return kBad;
  pos += node;
  for (int k = 0; k < recurse && pos != kBad; ++k)
    pos = octomapNodesEnd(data, pos, binary, depth + 1);
  return pos;
}

/** The header fields OctoMap's AbstractOcTree::readHeader reads, parsed the same way; false when it would fail. */
bool octomapHeader(std::istream& s, std::string& id, unsigned& size, double& res)
{
  id.clear();
  size = 0;
  res = 0.0;
  std::string token;
  bool header_read = false;
  auto skipLine = [&s] {
    char c = 0;
    do
      c = static_cast<char>(s.get());
    while (s.good() && c != '\n');
  };
  while (s.good() && !header_read)
  {
    s >> token;
    if (token == "data")
    {
      header_read = true;
      skipLine();
    }
    else if (token.compare(0, 1, "#") == 0)
      skipLine();
    else if (token == "id")
      s >> id;
    else if (token == "res")
      s >> res;
    else if (token == "size")
      s >> size;
    else
      skipLine();
  }
  if (id == "1")
    id = "OcTree";
  return header_read && !id.empty() && res > 0.0;
}

std::unique_ptr<octomap::OcTree> checkedResolution(std::unique_ptr<octomap::OcTree> tree, const std::string& path)
{
  const double r = tree->getResolution();
  if (!(r > 0.0) || !std::isfinite(r))
    throw ScenarioError(path + ": OctoMap resolution " + std::to_string(r) + " is not a positive, finite voxel size");
  return tree;
}
}  // namespace

std::unique_ptr<octomap::OcTree> readOctomapFile(const std::string& path)
{
  std::ifstream file(path, std::ios::binary);
  if (!file)
    throw ScenarioError(path + ": cannot open OctoMap file");
  const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  const std::string ext = path.size() >= 3 ? path.substr(path.size() - 3) : "";
  const bool binary = ext == ".bt";
  // Check the whole structure first (see octomapNodesEnd), then let OctoMap read the same bytes.
  {
    std::istringstream s(data);
    std::string first, id;
    std::getline(s, first);
    const std::string magic = binary ? "# Octomap OcTree binary file" : "# Octomap OcTree file";
    unsigned size = 0;
    double res = 0.0;
    if (first.compare(0, magic.size(), magic) != 0 || !octomapHeader(s, id, size, res))
      throw ScenarioError(path + ": not an OctoMap " + (binary ? "binary (.bt)" : "(.ot)") +
                          " file: bad first line or header (id, res > 0, data)");
    if (id != "OcTree")
      throw ScenarioError(path + ": OctoMap type '" + id + "' is not an OcTree");
    const std::size_t start = s.good() ? static_cast<std::size_t>(s.tellg()) : data.size();
    if (size > 0 && octomapNodesEnd(data, start, binary, 0) == std::string::npos)
      throw ScenarioError(path + ": OctoMap node data truncated or nested deeper than 16 levels");
  }
  std::istringstream s(data);
  if (binary)
  {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(s))
      throw ScenarioError(path + ": cannot read binary OctoMap (.bt)");
    return checkedResolution(std::move(tree), path);
  }
  std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(s));
  if (!any)
    throw ScenarioError(path + ": cannot read OctoMap (.ot)");
  auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
  if (tree == nullptr)
    throw ScenarioError(path + ": OctoMap type '" + any->getTreeType() + "' is not an OcTree");
  any.release();
  return checkedResolution(std::unique_ptr<octomap::OcTree>(tree), path);
}

double lowestOccupiedZ(const octomap::OcTree& tree)
{
  double z = std::numeric_limits<double>::infinity();
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    if (tree.isNodeOccupied(*it))
      z = std::min(z, it.getZ() - 0.5 * it.getSize());
  return std::isfinite(z) ? z : std::numeric_limits<double>::quiet_NaN();
}

std::vector<float> cellHeightsFromColumns(const ColumnRaster& columns, const GridGeometry& g, double ground_z,
                                          double min_cover)
{
  std::vector<float> heights(g.cellCount(), 0.0f);
  const double r = columns.resolution;
  // Column range whose centres (key0 + c + 0.5) r lie in [lo, hi).
  auto range = [r](double lo, double hi, int key0, int n, int& c0, int& c1) {
    c0 = std::max(0, static_cast<int>(std::ceil(lo / r - key0 - 0.5 - kEps)));
    c1 = std::min(n - 1, static_cast<int>(std::ceil(hi / r - key0 - 0.5 - kEps)) - 1);
  };
  std::vector<float> in_cell;
  for (int j = 0; j < g.ny; ++j)
  {
    int cj0 = 0, cj1 = -1;
    range(g.origin_y + j * g.resolution, g.origin_y + (j + 1) * g.resolution, columns.key_y0, columns.ny, cj0, cj1);
    for (int i = 0; i < g.nx; ++i)
    {
      int ci0 = 0, ci1 = -1;
      range(g.origin_x + i * g.resolution, g.origin_x + (i + 1) * g.resolution, columns.key_x0, columns.nx, ci0, ci1);
      in_cell.clear();
      for (int cj = cj0; cj <= cj1; ++cj)
        for (int ci = ci0; ci <= ci1; ++ci)
        {
          const float t = columns.top[static_cast<std::size_t>(cj) * columns.nx + ci];
          in_cell.push_back(std::isnan(t) ? 0.0f : std::max(0.0f, static_cast<float>(t - ground_z)));
        }
      if (in_cell.empty())
        continue;
      const std::size_t k =
          std::clamp<std::size_t>(static_cast<std::size_t>(std::ceil(min_cover * in_cell.size() - kEps)), 1,
                                  in_cell.size());
      std::nth_element(in_cell.begin(), in_cell.begin() + (k - 1), in_cell.end(), std::greater<float>());
      heights[static_cast<std::size_t>(j) * g.nx + i] = in_cell[k - 1];
    }
  }
  return heights;
}

std::vector<float> projectOctomap(const octomap::OcTree& tree, const GridGeometry& g, double ground_z,
                                  double min_cover)
{
  ColumnRaster columns = ColumnRaster::covering(g, tree.getResolution());
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
  {
    if (!tree.isNodeOccupied(*it))
      continue;
    const double half = 0.5 * it.getSize();
    const float top = static_cast<float>(it.getZ() + half);
    // Columns whose centres lie inside the leaf's footprint (leaves are aligned to the voxel grid).
    const double r = columns.resolution;
    const int i0 = ColumnRaster::firstIndex((it.getX() - half) / r - columns.key_x0 - 0.5, columns.nx);
    const int i1 = ColumnRaster::lastIndex((it.getX() + half) / r - columns.key_x0 - 0.5, columns.nx);
    const int j0 = ColumnRaster::firstIndex((it.getY() - half) / r - columns.key_y0 - 0.5, columns.ny);
    const int j1 = ColumnRaster::lastIndex((it.getY() + half) / r - columns.key_y0 - 0.5, columns.ny);
    for (int j = j0; j <= j1; ++j)
      for (int i = i0; i <= i1; ++i)
      {
        float& t = columns.top[static_cast<std::size_t>(j) * columns.nx + i];
        if (std::isnan(t) || top > t)
          t = top;
      }
  }
  return cellHeightsFromColumns(columns, g, ground_z, min_cover);
}

}  // namespace world
}  // namespace active_jammer_localization
