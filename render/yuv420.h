#pragma once
// RGB frames to the Y'CbCr 4:2:0 planes H.264 encodes (BT.709 matrix,
// limited range: Y' 16..235, Cb and Cr 16..240), done by the encoder's writer
// thread so that ffmpeg only encodes: its own rgb24 conversion cost it about
// 3 ms a 1280x720 frame, on the cores the renderer needs too, and the planes
// are half the bytes of RGB down the pipe. Integer arithmetic only: the same
// frame gives the same bytes everywhere. Chroma is the mean of each 2 x 2 block.

#include <cstdint>
#include <vector>

#include "render/image.h"

namespace wiper::render {

// The Y plane (width x height), then Cb and Cr (width/2 x height/2 each), of
// an image of even width and height, into `planes` (resized).
void rgb_to_yuv420(const Image& image, std::vector<std::uint8_t>& planes);

}  // namespace wiper::render
