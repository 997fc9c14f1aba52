#pragma once
// The renderer's one GLSL program (330 core): positions by a model-view-
// projection matrix, normals by the model's normal matrix, a colour per item,
// ambient plus Lambert light from one direction, lit on both sides (the
// mirrored left arm and the open air-hole discs have no inside).
// Needs a current context; private to render/.

#include <array>

#include <Eigen/Core>

#include "render/palette.h"

namespace wiper::render {

// Compiles and links a vertex and a fragment shader; throws RenderError with
// the compiler's log, naming the program.
unsigned link_program(const char* vertex_source, const char* fragment_source, const char* name);

class ShadedProgram {
 public:
  // Throws RenderError with the compiler's log when a shader does not build.
  ShadedProgram();
  ~ShadedProgram();
  ShadedProgram(const ShadedProgram&) = delete;
  ShadedProgram& operator=(const ShadedProgram&) = delete;

  void use() const;
  void set_light(const Eigen::Vector3d& towards_light) const;
  void set_item(const std::array<float, 16>& mvp, const Eigen::Matrix3d& normal_matrix, Rgba colour) const;

 private:
  unsigned program_ = 0;
  int mvp_ = -1, normal_matrix_ = -1, colour_ = -1, light_ = -1;
};

}  // namespace wiper::render
