// An offscreen OpenGL 3.3 core context on OSMesa (llvmpipe), RAII. Drawing goes to a 4x
// multisampled framebuffer; finish_frame() resolves it into the OSMesa user buffer, which then
// holds the RGBA frame, bottom row first (engine-notes.md, OSMesa). A context is current on the
// thread that created it: several threads may each render with their own context.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace cartpole {

class OsmesaContext {
 public:
  // Throws cartpole::Error when OSMesa cannot give a GL 3.3 core context (e.g. a Mesa without
  // OSMesa core-profile support at run time) or the size is out of range.
  OsmesaContext(int width, int height, int samples = 4);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  // Binds the multisampled framebuffer for drawing.
  void begin_frame();
  // Resolves the multisampled framebuffer and waits for GL; rgba() is then the frame.
  void finish_frame();

  // Makes this context current on the calling thread again (another one may have been made
  // current there since).
  void make_current();

  int width() const { return width_; }
  int height() const { return height_; }
  // RGBA8, width*height*4 bytes, bottom row first.
  const std::uint8_t* rgba() const { return pixels_.data(); }
  // glGetString(GL_RENDERER), e.g. "llvmpipe (LLVM 15.0.6, 256 bits)": which rasterizer made the frames.
  const std::string& gl_renderer() const { return gl_renderer_; }

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> pixels_;
  std::string gl_renderer_;
  void* context_ = nullptr;  // OSMesaContext
  unsigned framebuffer_ = 0;
  unsigned color_buffer_ = 0;
  unsigned depth_buffer_ = 0;
};

}  // namespace cartpole
