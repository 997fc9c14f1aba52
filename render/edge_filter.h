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

#include "render/camera.h"
#include "render/image.h"

namespace wiper::render {

// Filters the pixels of `region` (clipped to the image) in place.
void soften_edges(Image& image, const Viewport& region);

}  // namespace wiper::render
