#include "render/hud_text.h"

#include <GL/gl.h>
#include <GL/glext.h>
#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <vector>

#include "render/gl_program.h"
#include "cartpole/core/error.h"

namespace cartpole {
namespace {

constexpr const char* text_vertex_shader = R"(#version 330 core
layout(location = 0) in vec2 pixel;
layout(location = 1) in vec2 uv;
layout(location = 2) in vec4 rgba;
uniform vec2 frame_size;
out vec2 atlas_uv;
out vec4 color;
void main() {
  atlas_uv = uv;
  color = rgba;
  gl_Position = vec4(2.0 * pixel.x / frame_size.x - 1.0, 1.0 - 2.0 * pixel.y / frame_size.y, 0.0, 1.0);
}
)";

constexpr const char* text_fragment_shader = R"(#version 330 core
in vec2 atlas_uv;
in vec4 color;
uniform sampler2D atlas;
out vec4 fragment;
void main() { fragment = vec4(color.rgb, color.a * texture(atlas, atlas_uv).r); }
)";

struct FreeTypeFace {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  ~FreeTypeFace() {
    if (face != nullptr) FT_Done_Face(face);
    if (library != nullptr) FT_Done_FreeType(library);
  }
};

}  // namespace

HudText::HudText(const std::string& font_path, int pixel_size) {
  FreeTypeFace ft;
  if (FT_Init_FreeType(&ft.library) != 0) throw Error("FreeType: initialisation failed");
  if (FT_New_Face(ft.library, font_path.c_str(), 0, &ft.face) != 0) {
    throw Error(font_path + ": FreeType cannot load this font (expected a TrueType file; Debian package "
                "fonts-dejavu-core)");
  }
  FT_Set_Pixel_Sizes(ft.face, 0, static_cast<FT_UInt>(pixel_size));
  line_height_ = static_cast<int>(ft.face->size->metrics.height >> 6);

  // One row of glyphs with a 1-pixel gap; a solid 2x2 block at the start serves panels.
  const int cell = pixel_size * 2;
  const int atlas_width = cell * (last_char - first_char + 2);
  const int atlas_height = cell;
  std::vector<unsigned char> atlas(static_cast<size_t>(atlas_width) * static_cast<size_t>(atlas_height), 0);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 2; ++x) atlas[static_cast<size_t>(y * atlas_width + x)] = 255;
  white_u_ = 1.0f / static_cast<float>(atlas_width);
  white_v_ = 1.0f / static_cast<float>(atlas_height);
  int pen = cell;
  for (int c = first_char; c <= last_char; ++c) {
    if (FT_Load_Char(ft.face, static_cast<FT_ULong>(c), FT_LOAD_RENDER) != 0) {
      throw Error(font_path + ": FreeType cannot render the character '" + std::string(1, static_cast<char>(c)) + "'");
    }
    const FT_GlyphSlot slot = ft.face->glyph;
    const int w = std::min(static_cast<int>(slot->bitmap.width), cell - 1);
    const int h = std::min(static_cast<int>(slot->bitmap.rows), cell - 1);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        atlas[static_cast<size_t>(y * atlas_width + pen + x)] = slot->bitmap.buffer[y * slot->bitmap.pitch + x];
    Glyph& g = glyphs_[static_cast<size_t>(c - first_char)];
    g.width = w;
    g.height = h;
    g.bearing_x = slot->bitmap_left;
    g.bearing_y = slot->bitmap_top;
    g.advance = static_cast<float>(slot->advance.x) / 64.0f;
    g.u0 = static_cast<float>(pen) / static_cast<float>(atlas_width);
    g.u1 = static_cast<float>(pen + w) / static_cast<float>(atlas_width);
    g.v0 = 0.0f;
    g.v1 = static_cast<float>(h) / static_cast<float>(atlas_height);
    pen += cell;
  }

  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, atlas_width, atlas_height, 0, GL_RED, GL_UNSIGNED_BYTE, atlas.data());
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);

  glGenVertexArrays(1, &vertex_array_);
  glBindVertexArray(vertex_array_);
  glGenBuffers(1, &vertex_buffer_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  const GLsizei stride = 8 * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, stride, nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(2 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 4, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<const void*>(4 * sizeof(float)));
  glBindVertexArray(0);
  program_ = std::make_unique<GlProgram>("hud text", text_vertex_shader, text_fragment_shader);
}

HudText::~HudText() {
  glDeleteBuffers(1, &vertex_buffer_);
  glDeleteVertexArrays(1, &vertex_array_);
  glDeleteTextures(1, &texture_);
}

float HudText::text_width(const std::string& text) const {
  float w = 0.0f;
  for (char c : text) {
    if (c >= first_char && c <= last_char) w += glyphs_[static_cast<size_t>(c - first_char)].advance;
  }
  return w;
}

void HudText::add_quad(float x0, float y0, float x1, float y1, float u0, float v0, float u1, float v1,
                       const Eigen::Vector4f& c) {
  const float r = c[0], g = c[1], b = c[2], a = c[3];
  queued_.insert(queued_.end(), {x0, y0, u0, v0, r, g, b, a, x1, y0, u1, v0, r, g, b, a, x1, y1, u1, v1, r, g, b, a,
                                 x0, y0, u0, v0, r, g, b, a, x1, y1, u1, v1, r, g, b, a, x0, y1, u0, v1, r, g, b, a});
}

void HudText::add_text(const std::string& text, float x, float y, const Eigen::Vector4f& rgba) {
  float pen = x;
  for (char c : text) {
    if (c < first_char || c > last_char) continue;
    const Glyph& g = glyphs_[static_cast<size_t>(c - first_char)];
    const float x0 = pen + static_cast<float>(g.bearing_x);
    const float y0 = y - static_cast<float>(g.bearing_y);
    add_quad(x0, y0, x0 + static_cast<float>(g.width), y0 + static_cast<float>(g.height), g.u0, g.v0, g.u1, g.v1, rgba);
    pen += g.advance;
  }
}

void HudText::add_rectangle(float x, float y, float w, float h, const Eigen::Vector4f& rgba) {
  add_quad(x, y, x + w, y + h, white_u_, white_v_, white_u_, white_v_, rgba);
}

void HudText::flush(int width, int height) {
  if (queued_.empty()) return;
  program_->use();
  program_->set("frame_size", Eigen::Vector2f(static_cast<float>(width), static_cast<float>(height)));
  program_->set("atlas", 0);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glBindVertexArray(vertex_array_);
  glBindBuffer(GL_ARRAY_BUFFER, vertex_buffer_);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(queued_.size() * sizeof(float)), queued_.data(), GL_STREAM_DRAW);
  glDisable(GL_DEPTH_TEST);
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(queued_.size() / 8));
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  queued_.clear();
}

}  // namespace cartpole
