#pragma once
/// Triangle soup with a material per triangle, in the world frame (metres, z up).
#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "wdt/geometry/types.hpp"
#include "wdt/scene/material.hpp"

namespace wdt {

struct TriangleMesh {
  std::vector<Eigen::Vector3f> vertices;         ///< metres, world frame, z up
  std::vector<Eigen::Vector3i> triangles;        ///< vertex indices, counter-clockwise seen from outside
  std::vector<Material> materials;               ///< one per triangle

  std::size_t triangle_count() const { return triangles.size(); }
  /// Appends another mesh (indices re-based).
  void append(const TriangleMesh& other);
  /// Appends an axis-aligned box [lo, hi] with outward-facing triangles.
  void add_box(const Vec3& lo, const Vec3& hi, Material m);
  Aabb3 bounds() const;
};

/// Materials by rule for meshes (or mesh parts) that carry no material name at all
/// (typical of scanned meshes): by surface normal and height.
struct MaterialRules {
  Material floor = Material::kConcrete;          ///< upward-facing surfaces near the floor
  Material ceiling = Material::kCeilingBoard;    ///< downward-facing surfaces near the top
  Material wall = Material::kPlasterboard;       ///< everything else
};

/// How to read a mesh file into the world frame.
struct MeshImportOptions {
  double scale = 1.0;              ///< file units -> metres (cm: 0.01, mm: 0.001)
  bool y_up = false;               ///< glTF/Gibson meshes are y-up; rotate to z-up
  /// Mesh material name -> P.2040 material. A named material missing here is an error.
  std::map<std::string, Material> material_map;
  MaterialRules rules;
};

/// Loads any mesh assimp reads (.obj, .ply, .glb/.gltf, ...). Throws Error naming the file:
/// missing file, unreadable format, no triangles, NaN/inf vertices, unknown material name.
TriangleMesh load_mesh(const std::filesystem::path& path, const MeshImportOptions& options);

/// Name assimp gives material-less meshes; treated as "no material" (rules apply).
bool is_default_material_name(std::string_view name);

}  // namespace wdt
