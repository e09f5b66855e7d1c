#include "wdt/scene/mesh.hpp"

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include <cmath>

#include "wdt/core/error.hpp"

namespace wdt {

void TriangleMesh::append(const TriangleMesh& other) {
  const int base = static_cast<int>(vertices.size());
  vertices.insert(vertices.end(), other.vertices.begin(), other.vertices.end());
  for (const auto& t : other.triangles) triangles.emplace_back(t.array() + base);
  materials.insert(materials.end(), other.materials.begin(), other.materials.end());
}

void TriangleMesh::add_box(const Vec3& lo, const Vec3& hi, Material m) {
  const int b = static_cast<int>(vertices.size());
  for (int i = 0; i < 8; ++i) {
    vertices.emplace_back(static_cast<float>((i & 1) ? hi.x() : lo.x()),
                          static_cast<float>((i & 2) ? hi.y() : lo.y()),
                          static_cast<float>((i & 4) ? hi.z() : lo.z()));
  }
  // Faces as quads of corner indices, counter-clockwise seen from outside.
  static constexpr int kQuads[6][4] = {
      {0, 2, 3, 1},  // z = lo (normal -z)
      {4, 5, 7, 6},  // z = hi (+z)
      {0, 1, 5, 4},  // y = lo (-y)
      {2, 6, 7, 3},  // y = hi (+y)
      {0, 4, 6, 2},  // x = lo (-x)
      {1, 3, 7, 5},  // x = hi (+x)
  };
  for (const auto& q : kQuads) {
    triangles.emplace_back(b + q[0], b + q[1], b + q[2]);
    triangles.emplace_back(b + q[0], b + q[2], b + q[3]);
    materials.push_back(m);
    materials.push_back(m);
  }
}

Aabb3 TriangleMesh::bounds() const {
  Aabb3 box;
  for (const auto& v : vertices) box.extend(v.cast<double>());
  return box;
}

bool is_default_material_name(std::string_view name) {
  // assimp names material-less geometry "DefaultMaterial" (AI_DEFAULT_MATERIAL_NAME); PLY and
  // some OBJ exporters leave it empty.
  return name.empty() || name == "DefaultMaterial" || name == AI_DEFAULT_MATERIAL_NAME;
}

namespace {

/// Material by rule from the triangle's normal and height (for meshes without material names).
Material material_by_rule(const Eigen::Vector3f& n, float z_mid, float z_lo, float z_hi,
                          const MaterialRules& rules) {
  const float span = std::max(1e-3f, z_hi - z_lo);
  if (n.z() > 0.9f && z_mid < z_lo + 0.25f * span) return rules.floor;
  if (n.z() < -0.9f && z_mid > z_hi - 0.25f * span) return rules.ceiling;
  return rules.wall;
}

}  // namespace

TriangleMesh load_mesh(const std::filesystem::path& path, const MeshImportOptions& options) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw Error(file, "", "mesh file not found");
  Assimp::Importer importer;
  // Read raw first so NaN/inf vertices are seen before post-processing merges or drops them.
  const aiScene* ai = importer.ReadFile(file, 0);
  if (ai == nullptr || ai->mRootNode == nullptr) {
    throw Error(file, "", std::string("cannot read mesh: ") + importer.GetErrorString());
  }
  for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
    const aiMesh* am = ai->mMeshes[mi];
    for (unsigned vi = 0; vi < am->mNumVertices; ++vi) {
      const aiVector3D& v = am->mVertices[vi];
      if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) {
        throw Error(file, "vertices", "vertex " + std::to_string(vi) + " of mesh '" + am->mName.C_Str() +
                                          "' is NaN or infinite");
      }
    }
  }
  ai = importer.ApplyPostProcessing(aiProcess_Triangulate | aiProcess_JoinIdenticalVertices |
                                    aiProcess_PreTransformVertices | aiProcess_SortByPType);
  if (ai == nullptr) throw Error(file, "", std::string("cannot process mesh: ") + importer.GetErrorString());
  TriangleMesh mesh;
  std::vector<bool> by_rule;  // per triangle: material still to be assigned by rule
  for (unsigned mi = 0; mi < ai->mNumMeshes; ++mi) {
    const aiMesh* am = ai->mMeshes[mi];
    if ((am->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) == 0) continue;
    std::string mat_name;
    if (am->mMaterialIndex < ai->mNumMaterials) {
      aiString s;
      if (ai->mMaterials[am->mMaterialIndex]->Get(AI_MATKEY_NAME, s) == AI_SUCCESS) mat_name = s.C_Str();
    }
    bool rule = is_default_material_name(mat_name);
    Material mat = Material::kConcrete;
    if (!rule) {
      auto it = options.material_map.find(mat_name);
      if (it == options.material_map.end()) {
        // Names equal to a P.2040 material need no mapping entry.
        auto direct = material_from_name(mat_name);
        if (!direct) {
          throw Error(file, "materials", "unknown material '" + mat_name +
                                             "' (map it in the map file's materials section)");
        }
        mat = *direct;
      } else {
        mat = it->second;
      }
    }
    const int base = static_cast<int>(mesh.vertices.size());
    for (unsigned vi = 0; vi < am->mNumVertices; ++vi) {
      const aiVector3D& v = am->mVertices[vi];
      const double s = options.scale;
      // y-up files (glTF, Gibson): (x, y, z)_file -> (x, -z, y)_world keeps handedness.
      Eigen::Vector3f w = options.y_up ? Eigen::Vector3f(v.x, -v.z, v.y) : Eigen::Vector3f(v.x, v.y, v.z);
      mesh.vertices.push_back((w.cast<double>() * s).cast<float>());
    }
    for (unsigned fi = 0; fi < am->mNumFaces; ++fi) {
      const aiFace& f = am->mFaces[fi];
      if (f.mNumIndices != 3) continue;
      mesh.triangles.emplace_back(base + static_cast<int>(f.mIndices[0]), base + static_cast<int>(f.mIndices[1]),
                                  base + static_cast<int>(f.mIndices[2]));
      mesh.materials.push_back(mat);
      by_rule.push_back(rule);
    }
  }
  if (mesh.triangles.empty()) throw Error(file, "", "mesh has no triangles");
  const Aabb3 box = mesh.bounds();
  const auto z_lo = static_cast<float>(box.lo.z()), z_hi = static_cast<float>(box.hi.z());
  for (std::size_t t = 0; t < mesh.triangles.size(); ++t) {
    if (!by_rule[t]) continue;
    const auto& tri = mesh.triangles[t];
    const Eigen::Vector3f a = mesh.vertices[static_cast<std::size_t>(tri[0])];
    const Eigen::Vector3f b = mesh.vertices[static_cast<std::size_t>(tri[1])];
    const Eigen::Vector3f c = mesh.vertices[static_cast<std::size_t>(tri[2])];
    Eigen::Vector3f n = (b - a).cross(c - a);
    const float len = n.norm();
    n = len > 0 ? Eigen::Vector3f(n / len) : Eigen::Vector3f(0, 0, 0);
    mesh.materials[t] = material_by_rule(n, (a.z() + b.z() + c.z()) / 3.0f, z_lo, z_hi, options.rules);
  }
  return mesh;
}

}  // namespace wdt
