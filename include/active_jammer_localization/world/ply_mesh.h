// SPDX-License-Identifier: BSD-3-Clause
#ifndef ACTIVE_JAMMER_LOCALIZATION_WORLD_PLY_MESH_H
#define ACTIVE_JAMMER_LOCALIZATION_WORLD_PLY_MESH_H

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace active_jammer_localization
{
namespace world
{
/** @brief Vertices and triangles of a mesh file, map frame [m]. */
struct TriangleMesh
{
  std::vector<std::array<float, 3>> vertices;       //!< x, y, z [m] (single precision, as Assimp stores them)
  std::vector<std::array<std::uint32_t, 3>> faces;  //!< vertex indices, each < vertices.size()
};

/**
 * @brief Read a PLY mesh (ascii, binary_little_endian or binary_big_endian): `element vertex` with x, y, z of any
 *        scalar type, `element face` with a list property `vertex_indices` (or `vertex_index`); other elements and
 *        properties are skipped, polygons are fan-triangulated.
 *
 * Our own reader, not Assimp's: Assimp 5.2's PLY importer crashes or hangs on malformed files (docs/RELIABILITY.md).
 * Every count is checked against the file size before anything is allocated.
 * @throw ScenarioError naming the file and the header line, or the element and its index, on any malformed input
 */
TriangleMesh readPlyMesh(const std::string& path);

}  // namespace world
}  // namespace active_jammer_localization

#endif  // ACTIVE_JAMMER_LOCALIZATION_WORLD_PLY_MESH_H
