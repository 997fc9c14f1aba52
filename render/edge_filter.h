#pragma once
// Anti-aliasing as a post-process on the read-back frame (the renderer's
// fast default). Where the luminance of a pixel and its four neighbours
// varies (an edge), the pixel is blended with its two neighbours across the
// edge, by up to a half: staircases soften, flat regions stay exactly as
// drawn, and a shape's centroid does not move (the blend is symmetric).
// Edges are found by luminance, so two colours of equal luminance keep a hard
// edge (a limit FXAA shares; the palette avoids such pairs). Cruder than
// multisampling; on llvmpipe 4x multisampling costs about 24 ms
// of CPU per 1280x720 frame, this a few (docs/rendering.md has the figures).
// Integer arithmetic only: the same frame gives the same bytes everywhere.

#include <vector>

#include "render/camera.h"
#include "render/image.h"

namespace wiper::render {

// Filters the pixels of `region` (clipped to the image) in place.
void soften_edges(Image& image, const Viewport& region);

// The same filter for a stream of frames that differ from a fixed background
// only in a few places (a video: the table does not move). A filtered pixel
// depends only on itself and its four neighbours, so wherever a frame equals
// the background in that cross it equals the filtered background there; only
// the rows' spans that differ are filtered again. The result is byte for byte
// soften_edges' (tests/render/edge_filter_test.cc checks it).
class IncrementalEdgeFilter {
 public:
  // `background`: the frame as drawn with nothing moving on it (unfiltered).
  void set_background(const Image& background, const Viewport& region);
  bool has_background() const { return !background_.pixels.empty(); }
  // Writes into `out` the filtered `frame` (both of the background's size).
  // Falls back to filtering the whole region without a matching background.
  void apply(const Image& frame, Image& out, const Viewport& region);

 private:
  Image background_, filtered_;
  Viewport region_;
  std::vector<unsigned char> dirty_;  // [row * blocks + block]: differs from the background
  std::vector<unsigned char> luma_;   // three rows of luminance
};

}  // namespace wiper::render
