#include "render/offscreen_context.h"

#include <vector>

#include "render/gl_api.h"
#include "render/render_error.h"

namespace wiper::render {

struct OffscreenContext::Impl {
  OSMesaContext context = nullptr;
  // OSMesa's own colour buffer. Frames are drawn into framebuffer objects, so
  // this only has to exist for MakeCurrent.
  std::vector<unsigned char> buffer;
};

namespace {
std::string gl_string(GLenum name) {
  const GLubyte* text = glGetString(name);
  return text ? std::string(reinterpret_cast<const char*>(text)) : std::string();
}
}  // namespace

OffscreenContext::OffscreenContext(int width, int height)
    : impl_(std::make_unique<Impl>()), width_(width), height_(height) {
  if (width < 1 || height < 1 || width > 16384 || height > 16384)
    throw RenderError("offscreen context: size " + std::to_string(width) + "x" + std::to_string(height) +
                      " outside 1x1 .. 16384x16384");
  // A 3.3 core profile request; llvmpipe answers with its newest core profile.
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24, OSMESA_STENCIL_BITS, 0,
                            OSMESA_ACCUM_BITS, 0, OSMESA_PROFILE, OSMESA_CORE_PROFILE,
                            OSMESA_CONTEXT_MAJOR_VERSION, 3, OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  impl_->context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (!impl_->context)
    throw RenderError(
        "OSMesa returned no OpenGL 3.3 core-profile context (is Debian's libosmesa6 installed, with Mesa's "
        "llvmpipe?)");
  impl_->buffer.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height)) {
    OSMesaDestroyContext(impl_->context);
    throw RenderError("OSMesa could not make its context current");
  }
  gl_version_ = gl_string(GL_VERSION);
  renderer_ = gl_string(GL_RENDERER);
  if (gl_version_.empty()) {
    OSMesaDestroyContext(impl_->context);
    throw RenderError(
        "the OSMesa context reports no GL_VERSION: GL calls reach no context (was libGL linked beside "
        "libOSMesa?)");
  }
}

void OffscreenContext::make_current() {
  if (OSMesaGetCurrentContext() == impl_->context) return;
  if (!OSMesaMakeCurrent(impl_->context, impl_->buffer.data(), GL_UNSIGNED_BYTE, width_, height_))
    throw RenderError("OSMesa could not make its context current");
}

OffscreenContext::~OffscreenContext() {
  if (impl_ && impl_->context) OSMesaDestroyContext(impl_->context);
}

}  // namespace wiper::render
