#pragma once
// Triangle meshes on the CPU side, as loaded from models/ (models/README.md
// gives each file's units, origin and axes), and the set of models a scene
// draws. No GL here.

#include <array>
#include <cstdint>
#include <filesystem>
#include <vector>

#include <Eigen/Geometry>

namespace wiper::render {

struct Mesh {
  std::vector<Eigen::Vector3f> positions;
  std::vector<Eigen::Vector3f> normals;  // one per position
  std::vector<std::uint32_t> indices;    // three per triangle

  size_t triangle_count() const { return indices.size() / 3; }
  // Appends `other` moved by `transform` (normals by its rotation part).
  void append(const Mesh& other, const Eigen::Affine3f& transform);
};

// Everything a scene may draw. Each file of models/ is one of these; kAirHoles
// is built per recording from air_hole.obj (scene_layout.h).
enum class Model { kTable, kAirHoles, kPuck, kPuckMark, kArm, kPivot, kMotor };
inline constexpr int kModelCount = 7;

using ModelSet = std::array<Mesh, kModelCount>;
inline Mesh& mesh_of(ModelSet& set, Model m) { return set[static_cast<size_t>(m)]; }
inline const Mesh& mesh_of(const ModelSet& set, Model m) { return set[static_cast<size_t>(m)]; }

// Loads one mesh file with assimp (triangulated, normals generated where the
// file has none). Throws RenderError naming the file when it is missing, does
// not parse, or holds no triangles.
Mesh load_mesh(const std::filesystem::path& file);

// The directory of the project's models: $WIPER_MODELS_DIR when set, else the
// installed share/wiper/models beside the program's bin/ when there is one,
// else (in the build tree) the source tree's models/.
std::filesystem::path default_models_directory();

// Loads table.obj, air_hole.obj (into kAirHoles, as the single unit hole),
// puck.obj, puck_mark.obj, arm.obj, pivot.obj and motor.obj.
ModelSet load_models(const std::filesystem::path& directory);

}  // namespace wiper::render
