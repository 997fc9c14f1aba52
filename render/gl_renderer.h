#pragma once
// Draws Scenes offscreen with OpenGL (an OSMesa core-profile context): GLSL
// shading with a directional light, a depth buffer, anti-aliasing, and the
// frame read back as an Image (rows top-down). The meshes are uploaded once,
// at construction; the still part of a scene is drawn once and reused while it
// stays the same (GlRendererOptions::cache_still_items).

#include <memory>
#include <string>

#include "render/image.h"
#include "render/mesh.h"
#include "render/scene.h"

namespace wiper::render {

enum class Antialiasing {
  kNone,
  kEdgeFilter,   // a post-process on the read-back frame (edge_filter.h): the fast default
  kMultisample,  // 4x multisampling, resolved by a blit: sharper, about 4 times the cost on llvmpipe
};
const char* to_string(Antialiasing antialiasing);
// "none", "edge" or "msaa"; throws ParameterError otherwise.
Antialiasing antialiasing_from_string(const std::string& name);

struct GlRendererOptions {
  int width = 1280;
  int height = 720;
  Antialiasing antialiasing = Antialiasing::kEdgeFilter;
  // Draw the scene's still items (DrawItem::still: the table, its air holes,
  // the stand) once into a background kept with its depth, and start every
  // frame from a copy of it; with the edge filter, filter again only where a
  // frame differs from that background. The frames are the same bytes either
  // way (tests/render/frame_image_test.cc); false is the benchmarks' baseline.
  bool cache_still_items = true;
};

class GlRenderer {
 public:
  // Throws RenderError when no context can be made or a shader fails.
  GlRenderer(const GlRendererOptions& options, const ModelSet& models);
  ~GlRenderer();
  GlRenderer(const GlRenderer&) = delete;
  GlRenderer& operator=(const GlRenderer&) = delete;

  // Draws the scene (its camera's viewport; the rest of the image is the
  // background) into `image`, resized as needed.
  void draw(const Scene& scene, Image& image);
  Image draw(const Scene& scene) {
    Image image;
    draw(scene, image);
    return image;
  }
  // Clears and reads back only: the floor of any frame's cost (benchmarks).
  void clear_and_read(Image& image);

  // Times the still background was drawn (once per camera and recording).
  int still_draws() const;
  // Samples per pixel of the scene's framebuffer (4 for multisampling, else 1).
  int samples() const;
  const std::string& gl_version() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace wiper::render
