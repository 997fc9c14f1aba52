#include "render/gl_renderer.h"

#include <algorithm>
#include <array>
#include <cstring>

#include "render/gl_api.h"
#include "core/parameter_error.h"
#include "render/edge_filter.h"
#include "render/gl_shader.h"
#include "render/offscreen_context.h"
#include "render/render_error.h"

namespace wiper::render {

namespace {

struct GpuMesh {
  GLuint vertex_array = 0, vertex_buffer = 0, index_buffer = 0;
  GLsizei index_count = 0;
};

GpuMesh upload(const Mesh& mesh) {
  std::vector<float> interleaved;
  interleaved.reserve(mesh.positions.size() * 6);
  for (size_t i = 0; i < mesh.positions.size(); ++i)
    for (const Eigen::Vector3f& v : {mesh.positions[i], mesh.normals[i]})
      interleaved.insert(interleaved.end(), {v.x(), v.y(), v.z()});
  GpuMesh gpu;
  gpu.index_count = static_cast<GLsizei>(mesh.indices.size());
  glGenVertexArrays(1, &gpu.vertex_array);
  glBindVertexArray(gpu.vertex_array);
  glGenBuffers(1, &gpu.vertex_buffer);
  glBindBuffer(GL_ARRAY_BUFFER, gpu.vertex_buffer);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(interleaved.size() * sizeof(float)), interleaved.data(),
               GL_STATIC_DRAW);
  glGenBuffers(1, &gpu.index_buffer);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, gpu.index_buffer);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
               mesh.indices.data(), GL_STATIC_DRAW);
  const auto stride = static_cast<GLsizei>(6 * sizeof(float));
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  return gpu;
}

// A framebuffer object with colour and depth renderbuffers.
struct Target {
  GLuint framebuffer = 0, colour = 0, depth = 0;
};

// samples 0: single-sampled.
Target make_target(int width, int height, int samples, bool with_depth) {
  Target t;
  glGenFramebuffers(1, &t.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, t.framebuffer);
  glGenRenderbuffers(1, &t.colour);
  glBindRenderbuffer(GL_RENDERBUFFER, t.colour);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, t.colour);
  if (with_depth) {
    glGenRenderbuffers(1, &t.depth);
    glBindRenderbuffer(GL_RENDERBUFFER, t.depth);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, t.depth);
  }
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw RenderError("the offscreen framebuffer (" + std::to_string(samples) + " samples) is incomplete");
  return t;
}

std::array<float, 16> to_gl(const Eigen::Matrix4d& m) {
  std::array<float, 16> out{};
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) out[static_cast<size_t>(c * 4 + r)] = static_cast<float>(m(r, c));
  return out;
}

}  // namespace

const char* to_string(Antialiasing a) {
  switch (a) {
    case Antialiasing::kNone: return "none";
    case Antialiasing::kEdgeFilter: return "edge";
    case Antialiasing::kMultisample: return "msaa";
  }
  return "?";
}

Antialiasing antialiasing_from_string(const std::string& name) {
  for (Antialiasing a : {Antialiasing::kNone, Antialiasing::kEdgeFilter, Antialiasing::kMultisample})
    if (name == to_string(a)) return a;
  throw ParameterError("--antialias", name, "none, edge, msaa");
}

namespace {

// Reads the colour of `from` into `image`, rows top-down. With
// GL_MESA_pack_invert GL packs them top-down itself, straight into the image;
// else they come bottom-up into `rows` and are turned over.
void read_back(int width, int height, GLuint from, bool pack_inverted, std::vector<std::uint8_t>& rows, Image& image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  if (image.width != width || image.height != height) image = Image(width, height);
  if (pack_inverted) {
    glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, image.pixels.data());
    return;
  }
  rows.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(&image.pixels[static_cast<size_t>(y) * stride],
                &rows[static_cast<size_t>(height - 1 - y) * stride], stride);
}

bool has_extension(const char* name) {
  GLint count = 0;
  glGetIntegerv(GL_NUM_EXTENSIONS, &count);
  for (GLint i = 0; i < count; ++i) {
    const GLubyte* e = glGetStringi(GL_EXTENSIONS, static_cast<GLuint>(i));
    if (e && std::strcmp(reinterpret_cast<const char*>(e), name) == 0) return true;
  }
  return false;
}

}  // namespace

struct GlRenderer::Impl {
  OffscreenContext context;
  GlRendererOptions options;
  int samples = 1;
  std::unique_ptr<ShadedProgram> program;
  std::vector<GpuMesh> meshes;
  // The scene is drawn into `scene`; `resolved` holds the finished frame
  // (the same target without multisampling); `still` the still background,
  // with the scene's samples.
  Target scene, resolved, still;
  // What `still` holds: the still items and the camera and background they
  // were drawn with (an empty camera name: nothing yet).
  std::vector<DrawItem> still_items;
  Camera still_camera;
  Rgba still_background;
  int still_draws = 0;
  bool pack_inverted = false;  // GL_MESA_pack_invert: read-back rows come top-down
  std::vector<std::uint8_t> readback;
  Image unfiltered;  // the frame before the edge filter
  IncrementalEdgeFilter edge_filter;

  explicit Impl(const GlRendererOptions& o) : context(o.width, o.height), options(o) {}

  void draw_items(const Scene& scene, bool still, bool opaque);
  bool still_background_holds(const Scene& scene) const;
  void draw_still_background(const Scene& scene);
};

GlRenderer::GlRenderer(const GlRendererOptions& options, const ModelSet& models)
    : impl_(std::make_unique<Impl>(options)) {
  const int w = options.width, h = options.height;
  impl_->program = std::make_unique<ShadedProgram>();
  if (has_extension("GL_MESA_pack_invert")) {
    glPixelStorei(GL_PACK_INVERT_MESA, GL_TRUE);
    impl_->pack_inverted = glGetError() == GL_NO_ERROR;
  }
  for (const Mesh& mesh : models) impl_->meshes.push_back(upload(mesh));
  switch (options.antialiasing) {
    case Antialiasing::kNone:
    case Antialiasing::kEdgeFilter:
      impl_->scene = impl_->resolved = make_target(w, h, 0, true);
      if (options.cache_still_items) impl_->still = make_target(w, h, 0, true);
      break;
    case Antialiasing::kMultisample: {
      GLint max_samples = 1;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      impl_->samples = std::min(4, static_cast<int>(max_samples));
      impl_->scene = make_target(w, h, impl_->samples, true);
      impl_->resolved = make_target(w, h, 0, false);
      if (options.cache_still_items) impl_->still = make_target(w, h, impl_->samples, true);
      break;
    }
  }
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // the left arm is drawn mirrored; its triangles turn the other way
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL failed while setting up the renderer");
}

GlRenderer::~GlRenderer() = default;

int GlRenderer::still_draws() const { return impl_->still_draws; }
int GlRenderer::samples() const { return impl_->samples; }
const std::string& GlRenderer::gl_version() const { return impl_->context.gl_version(); }


void GlRenderer::clear_and_read(Image& image) {
  impl_->context.make_current();
  const int w = impl_->context.width(), h = impl_->context.height();
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->resolved.framebuffer);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  read_back(w, h, impl_->resolved.framebuffer, impl_->pack_inverted, impl_->readback, image);
}

namespace {

bool same(const Rgba& a, const Rgba& b) { return a.r == b.r && a.g == b.g && a.b == b.b && a.a == b.a; }

bool same(const DrawItem& a, const DrawItem& b) {
  return a.model == b.model && a.still == b.still && same(a.colour, b.colour) &&
         a.transform.matrix() == b.transform.matrix();
}

bool same(const Camera& a, const Camera& b) {
  return a.name == b.name && a.view == b.view && a.projection == b.projection && a.viewport.x == b.viewport.x &&
         a.viewport.y == b.viewport.y && a.viewport.width == b.viewport.width &&
         a.viewport.height == b.viewport.height && a.towards_light == b.towards_light;
}

// Cached: opaque still items only (a translucent one blends with what is
// drawn before it, so it is drawn with the moving ones).
bool cached(const DrawItem& item) { return item.still && item.colour.a >= 1; }

}  // namespace

// Draws the scene's items that are (or are not) cached still ones and are
// (or are not) opaque, in the scene's order, into the bound framebuffer.
void GlRenderer::Impl::draw_items(const Scene& s, bool still_ones, bool opaque) {
  const int h = context.height();
  const Viewport& v = s.camera.viewport;
  glViewport(v.x, h - (v.y + v.height), v.width, v.height);  // GL counts rows from the bottom
  program->use();
  const Eigen::Matrix4d view_projection = s.camera.projection * s.camera.view;
  program->set_light(s.camera.towards_light);
  for (const DrawItem& item : s.items) {
    if (cached(item) != still_ones || (item.colour.a >= 1) != opaque) continue;
    const Eigen::Matrix4d model = item.transform.matrix();
    const Eigen::Matrix3d normal = item.transform.linear().inverse().transpose();
    program->set_item(to_gl(view_projection * model), normal, item.colour);
    const GpuMesh& mesh = meshes.at(static_cast<size_t>(item.model));
    glBindVertexArray(mesh.vertex_array);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  }
  glBindVertexArray(0);
}

bool GlRenderer::Impl::still_background_holds(const Scene& s) const {
  if (still_camera.name.empty() || !same(still_camera, s.camera) || !same(still_background, s.background)) return false;
  size_t n = 0;
  for (const DrawItem& item : s.items) {
    if (!cached(item)) continue;
    if (n >= still_items.size() || !same(item, still_items[n])) return false;
    ++n;
  }
  return n == still_items.size();
}

void GlRenderer::Impl::draw_still_background(const Scene& s) {
  const int w = context.width(), h = context.height();
  glBindFramebuffer(GL_FRAMEBUFFER, still.framebuffer);
  glViewport(0, 0, w, h);
  glClearColor(s.background.r, s.background.g, s.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  draw_items(s, true, true);
  still_items.clear();
  for (const DrawItem& item : s.items)
    if (cached(item)) still_items.push_back(item);
  still_camera = s.camera;
  still_background = s.background;
  ++still_draws;
  if (options.antialiasing == Antialiasing::kEdgeFilter) {
    // The edge filter's background: the still picture as read back.
    Image background;
    read_back(w, h, still.framebuffer, pack_inverted, readback, background);
    edge_filter.set_background(background, s.camera.viewport);
  }
}

void GlRenderer::draw(const Scene& scene, Image& image) {
  Impl& d = *impl_;
  d.context.make_current();
  const int w = d.context.width(), h = d.context.height();
  const bool use_still = d.options.cache_still_items;
  if (use_still && !d.still_background_holds(scene)) d.draw_still_background(scene);
  glBindFramebuffer(GL_FRAMEBUFFER, d.scene.framebuffer);
  if (use_still) {
    // The frame starts as the still background, colour and depth.
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.still.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.scene.framebuffer);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, d.scene.framebuffer);
  } else {
    glViewport(0, 0, w, h);
    glClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    d.draw_items(scene, true, true);
  }
  // Opaque first; then the translucent ones, depth-tested but not hiding each other.
  d.draw_items(scene, false, true);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  d.draw_items(scene, false, false);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);

  if (d.options.antialiasing == Antialiasing::kMultisample) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, d.scene.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, d.resolved.framebuffer);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  if (d.options.antialiasing == Antialiasing::kEdgeFilter) {
    read_back(w, h, d.resolved.framebuffer, d.pack_inverted, d.readback, d.unfiltered);
    d.edge_filter.apply(d.unfiltered, image, scene.camera.viewport);
  } else {
    read_back(w, h, d.resolved.framebuffer, d.pack_inverted, d.readback, image);
  }
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw RenderError("OpenGL error " + std::to_string(error) + " while drawing a frame");
}

}  // namespace wiper::render
