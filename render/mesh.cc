#include "render/mesh.h"

#include <cstdlib>

#include <assimp/Importer.hpp>
#include <assimp/postprocess.h>
#include <assimp/scene.h>

#include "core/installed_files.h"
#include "render/render_error.h"

namespace wiper::render {

void Mesh::append(const Mesh& other, const Eigen::Affine3f& transform) {
  const auto base = static_cast<std::uint32_t>(positions.size());
  const Eigen::Matrix3f normal_matrix = transform.linear().inverse().transpose();
  for (size_t i = 0; i < other.positions.size(); ++i) {
    positions.push_back(transform * other.positions[i]);
    normals.push_back((normal_matrix * other.normals[i]).normalized());
  }
  for (std::uint32_t index : other.indices) indices.push_back(base + index);
}

Mesh load_mesh(const std::filesystem::path& file) {
  Assimp::Importer importer;
  // No unit or axis conversion: the files are written in the axes
  // models/README.md documents, and the scene scales them.
  const aiScene* scene = importer.ReadFile(
      file.string(), aiProcess_Triangulate | aiProcess_GenNormals | aiProcess_JoinIdenticalVertices);
  if (!scene || !scene->mRootNode)
    throw RenderError("cannot load the model " + file.string() + ": " + importer.GetErrorString());
  Mesh mesh;
  for (unsigned m = 0; m < scene->mNumMeshes; ++m) {
    const aiMesh* part = scene->mMeshes[m];
    // After triangulation a mesh may still hold points or lines beside its triangles.
    if (!(part->mPrimitiveTypes & aiPrimitiveType_TRIANGLE) || !part->HasNormals()) continue;
    Mesh piece;
    for (unsigned v = 0; v < part->mNumVertices; ++v) {
      piece.positions.emplace_back(part->mVertices[v].x, part->mVertices[v].y, part->mVertices[v].z);
      piece.normals.emplace_back(part->mNormals[v].x, part->mNormals[v].y, part->mNormals[v].z);
    }
    for (unsigned f = 0; f < part->mNumFaces; ++f) {
      const aiFace& face = part->mFaces[f];
      if (face.mNumIndices != 3) continue;
      for (unsigned k = 0; k < 3; ++k) piece.indices.push_back(face.mIndices[k]);
    }
    mesh.append(piece, Eigen::Affine3f::Identity());
  }
  if (mesh.indices.empty()) throw RenderError("the model " + file.string() + " holds no triangles");
  return mesh;
}

std::filesystem::path default_models_directory() {
  if (const char* dir = std::getenv("WIPER_MODELS_DIR"); dir && *dir) return dir;
  if (auto installed = installed_directory(WIPER_INSTALLED_MODELS_DIR)) return *installed;
  return WIPER_SOURCE_MODELS_DIR;
}

ModelSet load_models(const std::filesystem::path& directory) {
  ModelSet set;
  mesh_of(set, Model::kTable) = load_mesh(directory / "table.obj");
  mesh_of(set, Model::kAirHoles) = load_mesh(directory / "air_hole.obj");
  mesh_of(set, Model::kPuck) = load_mesh(directory / "puck.obj");
  mesh_of(set, Model::kPuckMark) = load_mesh(directory / "puck_mark.obj");
  mesh_of(set, Model::kArm) = load_mesh(directory / "arm.obj");
  mesh_of(set, Model::kPivot) = load_mesh(directory / "pivot.obj");
  mesh_of(set, Model::kMotor) = load_mesh(directory / "motor.obj");
  return set;
}

}  // namespace wiper::render
