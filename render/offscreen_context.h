#pragma once
// An OpenGL 3.3+ core-profile context without a display or a GPU: OSMesa
// (Mesa's llvmpipe rasteriser) drawing into memory. One context per object;
// it is made current on construction, on the calling thread, and again by
// make_current() (several renderers may live at once; each draws in its own).

#include <memory>
#include <string>

namespace wiper::render {

class OffscreenContext {
 public:
  // Throws RenderError when OSMesa returns no context, cannot make it current,
  // or the context answers no GL_VERSION (a sign of calls going to a
  // context-less dispatch, e.g. when libGL was linked as well).
  OffscreenContext(int width, int height);
  ~OffscreenContext();
  OffscreenContext(const OffscreenContext&) = delete;
  OffscreenContext& operator=(const OffscreenContext&) = delete;

  // Makes this context the calling thread's current one (nothing when it is).
  void make_current();

  int width() const { return width_; }
  int height() const { return height_; }
  const std::string& gl_version() const { return gl_version_; }
  const std::string& renderer() const { return renderer_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int width_, height_;
  std::string gl_version_, renderer_;
};

}  // namespace wiper::render
