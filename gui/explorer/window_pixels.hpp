#pragma once
// The Screenshot button's picture of the window: the default framebuffer's
// w × h pixels as drawn this frame (read before the buffers are swapped, or
// in a browser before the frame's callback returns and the page composites
// the canvas), top row first and opaque. The desktop and the browser shells
// both write it with render::write_png.
#include "femxdem/render/image.hpp"

namespace femxdem::explorer {

render::Image read_window(int w, int h);

}  // namespace femxdem::explorer
