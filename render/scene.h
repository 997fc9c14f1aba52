#pragma once
// A frame to draw, as data: a camera and a list of models with their poses
// and colours. It knows no GL; gl_renderer.h draws it, and tests can check it
// without drawing.

#include <vector>

#include <Eigen/Geometry>

#include "render/camera.h"
#include "render/mesh.h"
#include "render/palette.h"

namespace wiper::render {

struct DrawItem {
  Model model = Model::kTable;
  Eigen::Affine3d transform = Eigen::Affine3d::Identity();  // model to world
  Rgba colour;  // a < 1: translucent, drawn after every opaque item
  // Part of the still background (the table, its holes, the stand): the same
  // in every frame of a recording, so the renderer may draw it once and copy
  // it (gl_renderer.h). Still items come before the others in `items`.
  bool still = false;
};

struct Scene {
  Camera camera;
  Rgba background = palette::kBackground;
  std::vector<DrawItem> items;
};

}  // namespace wiper::render
