#include "render/frame_renderer.h"

#include "render/scene_builder.h"

namespace wiper::render {

FrameRenderer::FrameRenderer(const Recording& recording, const FrameRendererOptions& options)
    : recording_(recording),
      table_(drawn_table(recording)),
      layout_(frame_layout(options.width, options.height)),
      camera_(make_camera(options.camera, table_, recording.meta.geometry, recording.meta.plant, options.width,
                          options.height, layout_.scene)),
      overlay_(recording) {
  ModelSet models = load_models(options.models_dir.empty() ? default_models_directory() : options.models_dir);
  // The unit hole becomes the whole table's pattern, once per recording.
  mesh_of(models, Model::kAirHoles) = air_hole_pattern(table_, mesh_of(models, Model::kAirHoles));
  const GlRendererOptions gl{options.width, options.height, options.antialiasing, options.cache_still_items};
  gl_ = std::make_unique<GlRenderer>(gl, models);
}

void FrameRenderer::render(int index, Image& image) {
  gl_->draw(build_scene(recording_, index, camera_, table_), image);
  overlay_.draw(image, layout_, recording_.frames.at(static_cast<size_t>(index)).t_s);
}

}  // namespace wiper::render
