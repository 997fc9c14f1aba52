#pragma once
// One recording, drawn frame by frame: the scene of each recorded frame (with
// its camera) drawn by the GL renderer, then the overlay band. What
// render_run_directory loops over, and what the image tests look at.

#include <memory>

#include "render/camera.h"
#include "render/gl_renderer.h"
#include "render/image.h"
#include "render/overlay.h"
#include "render/recording.h"

namespace wiper::render {

struct FrameRendererOptions {
  int width = 1280, height = 720;
  std::string camera = "table";
  Antialiasing antialiasing = Antialiasing::kEdgeFilter;
  std::filesystem::path models_dir;  // empty: default_models_directory()
  bool cache_still_items = true;     // GlRendererOptions::cache_still_items
};

class FrameRenderer {
 public:
  // Keeps a reference to `recording`, which must outlive the renderer.
  FrameRenderer(const Recording& recording, const FrameRendererOptions& options);
  // Draws recorded frame `index` into `image`.
  void render(int index, Image& image);
  Image render(int index) {
    Image image;
    render(index, image);
    return image;
  }
  const Camera& camera() const { return camera_; }
  const TableExtent& table() const { return table_; }
  // How often the still background was drawn (gl_renderer.h).
  int still_draws() const { return gl_->still_draws(); }
  const FrameLayout& layout() const { return layout_; }

 private:
  const Recording& recording_;
  TableExtent table_;
  FrameLayout layout_;
  Camera camera_;
  std::unique_ptr<GlRenderer> gl_;
  OverlayPainter overlay_;
};

}  // namespace wiper::render
