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

struct GlRenderer::Impl {
  OffscreenContext context;
  Antialiasing antialiasing;
  int samples = 1;
  std::unique_ptr<ShadedProgram> program;
  std::vector<GpuMesh> meshes;
  // The scene is drawn into `scene`; `resolved` holds the finished frame
  // (the same target without multisampling).
  Target scene, resolved;
  std::vector<std::uint8_t> readback;

  Impl(int w, int h, Antialiasing a) : context(w, h), antialiasing(a) {}
};

GlRenderer::GlRenderer(const GlRendererOptions& options, const ModelSet& models)
    : impl_(std::make_unique<Impl>(options.width, options.height, options.antialiasing)) {
  const int w = options.width, h = options.height;
  impl_->program = std::make_unique<ShadedProgram>();
  for (const Mesh& mesh : models) impl_->meshes.push_back(upload(mesh));
  switch (options.antialiasing) {
    case Antialiasing::kNone:
    case Antialiasing::kEdgeFilter:
      impl_->scene = impl_->resolved = make_target(w, h, 0, true);
      break;
    case Antialiasing::kMultisample: {
      GLint max_samples = 1;
      glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
      impl_->samples = std::min(4, static_cast<int>(max_samples));
      impl_->scene = make_target(w, h, impl_->samples, true);
      impl_->resolved = make_target(w, h, 0, false);
      break;
    }
  }
  glEnable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);  // the left arm is drawn mirrored; its triangles turn the other way
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  if (glGetError() != GL_NO_ERROR) throw RenderError("OpenGL failed while setting up the renderer");
}

GlRenderer::~GlRenderer() = default;

int GlRenderer::samples() const { return impl_->samples; }
const std::string& GlRenderer::gl_version() const { return impl_->context.gl_version(); }

namespace {

void read_back(int width, int height, GLuint from, std::vector<std::uint8_t>& rows, Image& image) {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, from);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  rows.resize(static_cast<size_t>(width) * static_cast<size_t>(height) * 3);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, rows.data());
  if (image.width != width || image.height != height) image = Image(width, height);
  // GL's rows come bottom-up.
  const size_t stride = static_cast<size_t>(width) * 3;
  for (int y = 0; y < height; ++y)
    std::memcpy(&image.pixels[static_cast<size_t>(y) * stride],
                &rows[static_cast<size_t>(height - 1 - y) * stride], stride);
}

}  // namespace

void GlRenderer::clear_and_read(Image& image) {
  const int w = impl_->context.width(), h = impl_->context.height();
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->resolved.framebuffer);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT);
  read_back(w, h, impl_->resolved.framebuffer, impl_->readback, image);
}

void GlRenderer::draw(const Scene& scene, Image& image) {
  const int w = impl_->context.width(), h = impl_->context.height();
  glBindFramebuffer(GL_FRAMEBUFFER, impl_->scene.framebuffer);
  glViewport(0, 0, w, h);
  glClearColor(scene.background.r, scene.background.g, scene.background.b, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  const Viewport& v = scene.camera.viewport;
  glViewport(v.x, h - (v.y + v.height), v.width, v.height);  // GL counts rows from the bottom

  ShadedProgram& program = *impl_->program;
  program.use();
  const Eigen::Matrix4d view_projection = scene.camera.projection * scene.camera.view;
  program.set_light(scene.camera.towards_light);
  const auto draw_item = [&](const DrawItem& item) {
    const Eigen::Matrix4d model = item.transform.matrix();
    const Eigen::Matrix3d normal = item.transform.linear().inverse().transpose();
    program.set_item(to_gl(view_projection * model), normal, item.colour);
    const GpuMesh& mesh = impl_->meshes.at(static_cast<size_t>(item.model));
    glBindVertexArray(mesh.vertex_array);
    glDrawElements(GL_TRIANGLES, mesh.index_count, GL_UNSIGNED_INT, nullptr);
  };
  // Opaque first; then the translucent ones, depth-tested but not hiding each other.
  for (const DrawItem& item : scene.items)
    if (item.colour.a >= 1) draw_item(item);
  glEnable(GL_BLEND);
  glDepthMask(GL_FALSE);
  for (const DrawItem& item : scene.items)
    if (item.colour.a < 1) draw_item(item);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glBindVertexArray(0);

  if (impl_->antialiasing == Antialiasing::kMultisample) {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, impl_->scene.framebuffer);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, impl_->resolved.framebuffer);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  }
  read_back(w, h, impl_->resolved.framebuffer, impl_->readback, image);
  if (impl_->antialiasing == Antialiasing::kEdgeFilter) soften_edges(image, scene.camera.viewport);
  if (const GLenum error = glGetError(); error != GL_NO_ERROR)
    throw RenderError("OpenGL error " + std::to_string(error) + " while drawing a frame");
}

}  // namespace wiper::render
