#include "render/osmesa_context.h"

#include <GL/osmesa.h>
#include <GL/glext.h>

#include <mutex>
#include <string>

#include "cartpole/core/error.h"

namespace cartpole {
namespace {

// OSMesa sets up its one gallium screen (llvmpipe's rasterizer threads, its shader cache) when the
// first context is created: contexts are created and destroyed one at a time, so threads starting
// to render together never race on that set-up. Drawing with separate contexts is then
// concurrent on their threads, rasterization going to the screen's one pool (engine-notes.md,
// OSMesa); tests/render/parallel_frames_test.cc checks the frames against one thread's.
std::mutex& context_lifetime_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

OsmesaContext::OsmesaContext(int width, int height, int samples) : width_(width), height_(height) {
  if (width < 1 || height < 1) {
    throw Error("OSMesa: frame size must be positive (got " + std::to_string(width) + "x" +
                std::to_string(height) + ")");
  }
  pixels_.assign(static_cast<size_t>(width) * static_cast<size_t>(height) * 4, 0);
  const std::lock_guard<std::mutex> lock(context_lifetime_mutex());
  const int attributes[] = {OSMESA_FORMAT, OSMESA_RGBA, OSMESA_DEPTH_BITS, 24,
                            OSMESA_PROFILE, OSMESA_CORE_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 3,
                            OSMESA_CONTEXT_MINOR_VERSION, 3, 0};
  OSMesaContext context = OSMesaCreateContextAttribs(attributes, nullptr);
  if (context == nullptr) {
    throw Error("OSMesa: could not create an OpenGL 3.3 core-profile context (this Mesa's libOSMesa "
                "lacks core-profile support; Debian 12's libosmesa6 has it)");
  }
  context_ = context;
  if (OSMesaMakeCurrent(context, pixels_.data(), GL_UNSIGNED_BYTE, width, height) == 0) {
    OSMesaDestroyContext(context);
    throw Error("OSMesa: could not make the context current at " + std::to_string(width) + "x" +
                std::to_string(height));
  }
  // The user buffer is bottom row first, the GL convention.
  OSMesaPixelStore(OSMESA_Y_UP, 1);
  const GLubyte* renderer = glGetString(GL_RENDERER);
  gl_renderer_ = renderer != nullptr ? reinterpret_cast<const char*>(renderer) : "unknown";

  GLint max_size = 0;
  glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &max_size);
  if (width > max_size || height > max_size) {
    OSMesaDestroyContext(context);
    throw Error("OSMesa: frame size " + std::to_string(width) + "x" + std::to_string(height) +
                " exceeds the renderer's limit of " + std::to_string(max_size));
  }
  glGenFramebuffers(1, &framebuffer_);
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glGenRenderbuffers(1, &color_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, color_buffer_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_buffer_);
  glGenRenderbuffers(1, &depth_buffer_);
  glBindRenderbuffer(GL_RENDERBUFFER, depth_buffer_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_buffer_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    glDeleteRenderbuffers(1, &depth_buffer_);
    glDeleteRenderbuffers(1, &color_buffer_);
    glDeleteFramebuffers(1, &framebuffer_);
    OSMesaDestroyContext(context);
    throw Error("OSMesa: the " + std::to_string(samples) + "x multisampled framebuffer is incomplete");
  }
}

OsmesaContext::~OsmesaContext() {
  const std::lock_guard<std::mutex> lock(context_lifetime_mutex());
  make_current();
  glDeleteRenderbuffers(1, &depth_buffer_);
  glDeleteRenderbuffers(1, &color_buffer_);
  glDeleteFramebuffers(1, &framebuffer_);
  OSMesaDestroyContext(static_cast<OSMesaContext>(context_));
}

void OsmesaContext::make_current() {
  OSMesaMakeCurrent(static_cast<OSMesaContext>(context_), pixels_.data(), GL_UNSIGNED_BYTE, width_, height_);
}

void OsmesaContext::begin_frame() {
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer_);
  glViewport(0, 0, width_, height_);
}

void OsmesaContext::finish_frame() {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, framebuffer_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glFinish();
}

}  // namespace cartpole
