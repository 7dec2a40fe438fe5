// SPDX-License-Identifier: BSD-3-Clause
#include "active_jammer_localization/world/building_model.h"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>
#include <octomap/OcTree.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>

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
void rasteriseTriangle(ColumnRaster& columns, const aiVector3D& a, const aiVector3D& b, const aiVector3D& c)
{
  const double ax = a.x, ay = a.y, bx = b.x, by = b.y, cx = c.x, cy = c.y;
  const double area = (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
  const double scale = std::max({std::abs(bx - ax), std::abs(cx - ax), std::abs(by - ay), std::abs(cy - ay), 1e-12});
  if (std::abs(area) < 1e-9 * scale * scale)
    return;  // vertical wall (or degenerate): no roof above any column
  const double r = columns.resolution;
  const double minx = std::min({ax, bx, cx}), maxx = std::max({ax, bx, cx});
  const double miny = std::min({ay, by, cy}), maxy = std::max({ay, by, cy});
  // Column i has its centre at (key_x0 + i + 0.5) * r.
  const int i0 = std::max(0, static_cast<int>(std::ceil(minx / r - columns.key_x0 - 0.5 - kEps)));
  const int i1 = std::min(columns.nx - 1, static_cast<int>(std::floor(maxx / r - columns.key_x0 - 0.5 + kEps)));
  const int j0 = std::max(0, static_cast<int>(std::ceil(miny / r - columns.key_y0 - 0.5 - kEps)));
  const int j1 = std::min(columns.ny - 1, static_cast<int>(std::floor(maxy / r - columns.key_y0 - 0.5 + kEps)));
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
      raiseTop(columns, i, j, static_cast<float>(w0 * a.z + w1 * b.z + w2 * c.z));
    }
  }
}
}  // namespace

ColumnRaster ColumnRaster::covering(const GridGeometry& geometry, double resolution)
{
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

ColumnRaster columnsFromMesh(const std::string& path, const GridGeometry& geometry, double resolution, double& min_z)
{
  Assimp::Importer importer;
  // PreTransformVertices bakes node transforms into map-frame vertices; no axis conversion (z stays up).
  const aiScene* scene = importer.ReadFile(path, aiProcess_Triangulate | aiProcess_PreTransformVertices);
  if (scene == nullptr)
    throw ScenarioError(path + ": cannot read mesh: " + importer.GetErrorString());
  ColumnRaster columns = ColumnRaster::covering(geometry, resolution);
  std::size_t triangles = 0;
  min_z = std::numeric_limits<double>::infinity();
  for (unsigned m = 0; m < scene->mNumMeshes; ++m)
  {
    const aiMesh* mesh = scene->mMeshes[m];
    for (unsigned f = 0; f < mesh->mNumFaces; ++f)
    {
      const aiFace& face = mesh->mFaces[f];
      if (face.mNumIndices != 3)
        continue;  // points and lines left after triangulation
      const aiVector3D& a = mesh->mVertices[face.mIndices[0]];
      const aiVector3D& b = mesh->mVertices[face.mIndices[1]];
      const aiVector3D& c = mesh->mVertices[face.mIndices[2]];
      if (!std::isfinite(a.x + a.y + a.z + b.x + b.y + b.z + c.x + c.y + c.z))
        throw ScenarioError(path + ": mesh " + std::to_string(m) + " face " + std::to_string(f) +
                            " has a non-finite vertex");
      min_z = std::min({min_z, static_cast<double>(a.z), static_cast<double>(b.z), static_cast<double>(c.z)});
      rasteriseTriangle(columns, a, b, c);
      ++triangles;
    }
  }
  if (triangles == 0)
    throw ScenarioError(path + ": mesh holds no triangles");
  return columns;
}

std::unique_ptr<octomap::OcTree> octreeFromColumns(const ColumnRaster& columns, double ground_z)
{
  auto tree = std::make_unique<octomap::OcTree>(columns.resolution);
  const double r = columns.resolution;
  const float occupied = tree->getClampingThresMaxLog();
  const int kz0 = static_cast<int>(std::floor(ground_z / r + kEps));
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
      const int n = static_cast<int>(std::ceil(top / r - kEps)) - kz0;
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

std::unique_ptr<octomap::OcTree> readOctomapFile(const std::string& path)
{
  const std::string ext = path.size() >= 3 ? path.substr(path.size() - 3) : "";
  if (ext == ".bt")
  {
    auto tree = std::make_unique<octomap::OcTree>(0.1);
    if (!tree->readBinary(path))
      throw ScenarioError(path + ": cannot read binary OctoMap (.bt)");
    return tree;
  }
  std::unique_ptr<octomap::AbstractOcTree> any(octomap::AbstractOcTree::read(path));
  if (!any)
    throw ScenarioError(path + ": cannot read OctoMap (.ot)");
  auto* tree = dynamic_cast<octomap::OcTree*>(any.get());
  if (tree == nullptr)
    throw ScenarioError(path + ": OctoMap type '" + any->getTreeType() + "' is not an OcTree");
  any.release();
  return std::unique_ptr<octomap::OcTree>(tree);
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
    const int i0 = std::max(0, static_cast<int>(std::ceil((it.getX() - half) / r - columns.key_x0 - 0.5)));
    const int i1 = std::min(columns.nx - 1, static_cast<int>(std::floor((it.getX() + half) / r - columns.key_x0 - 0.5)));
    const int j0 = std::max(0, static_cast<int>(std::ceil((it.getY() - half) / r - columns.key_y0 - 0.5)));
    const int j1 = std::min(columns.ny - 1, static_cast<int>(std::floor((it.getY() + half) / r - columns.key_y0 - 0.5)));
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
